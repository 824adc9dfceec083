"""mpc_tracking.png and mpc_top_view.png of a closed loop (kleg mpc)."""

import numpy as np

from .geometry import runs
from .output import margins, new_figure


LEGEND_RIGHT = 0.83   # the panels end here: their legends stand to the right, over no data
OUTSIDE = {"loc": "upper left", "bbox_to_anchor": (1.01, 1.0), "borderaxespad": 0.0}


def time_limits(times, deadline):
    """A log axis [ms] from the decade under the smallest positive time to
    the decade over the largest time or the deadline, so that 1 ms solves and
    a 20 ms deadline both read."""
    positive = times[times > 0.0]
    low = positive.min() if positive.size else 1e-3
    high = max(times.max() if times.size else 1.0, deadline, low)
    return 10.0 ** np.floor(np.log10(low)), 10.0 ** np.ceil(np.log10(high) + 1e-9)


def figure_mpc_tracking(columns, summary, writer):
    """mpc_tracking.png: tracking error and solve time per tick, the times on
    a log axis with the deadline as a line, the legends beside the panels."""
    fig = new_figure()
    err_ax, time_ax = fig.subplots(2, 1, sharex=True, gridspec_kw=margins(
        hspace=0.25, top=0.9, right=LEGEND_RIGHT))
    t = columns["time"]
    error = np.hypot(np.hypot(columns["com_x"] - columns["planned_com_x"],
                              columns["com_y"] - columns["planned_com_y"]),
                     columns["com_z"] - columns["planned_com_z"])
    err_ax.plot(t, 100.0 * error, color="C0", label="closed loop\n|c - c_plan|")
    pushed = np.hypot(columns["push_x"], columns["push_y"]) > 0.0
    for n, (first, last) in enumerate(runs(pushed)):
        err_ax.axvspan(t[first], t[last] + summary.get("tick_seconds", 0.0), color="C3",
                       alpha=0.15, label="push" if n == 0 else None)
    err_ax.set_ylabel("tracking error [cm]")
    err_ax.legend(**OUTSIDE)
    err_ax.grid(True, alpha=0.3)
    solve, setup = 1e3 * columns["solve_seconds"], 1e3 * columns["setup_seconds"]
    # A time of 0 has no place on a log axis: it is left out of the line.
    for values, color, label in ((solve, "C1", "solve"), (setup, "C2", "setup")):
        time_ax.plot(t, np.where(values > 0.0, values, np.nan), color=color, label=label,
                     gid=label)
    deadline = 1e3 * summary.get("tick_seconds", 0.0)
    if deadline > 0.0:
        time_ax.axhline(deadline, color="k", linestyle="--", label=f"deadline {deadline:.0f} ms",
                        gid="deadline")
    time_ax.set_yscale("log")
    time_ax.set_ylim(*time_limits(np.concatenate([solve, setup]), deadline))
    time_ax.set_xlabel("t [s]")
    time_ax.set_ylabel("per tick [ms], log scale")
    time_ax.set_title(f"{summary.get('solver', '')}: solve median "
                      f"{1e3 * summary['solve_seconds']['median']:.2f} ms, "
                      f"p99 {1e3 * summary['solve_seconds']['p99']:.2f} ms")
    time_ax.legend(**OUTSIDE)
    time_ax.grid(True, alpha=0.3)
    fig.suptitle(f"{summary.get('scenario', '')}: closed loop at {summary.get('rate', 0):.4g} Hz, "
                 f"window {summary.get('horizon', 0):.3g} s")
    writer.save(fig, "mpc_tracking.png")


def figure_mpc_top_view(columns, summary, writer):
    """mpc_top_view.png: the first plan, its open-loop replay and the closed
    loop at true scale; under it the closed loop against the first plan with
    y stretched, so that a deviation of centimetres next to an open loop of
    metres shows, marked where it is largest."""
    fig = new_figure()
    ax, zoom = fig.subplots(2, 1, height_ratios=[2.3, 1.0],
                            gridspec_kw=margins(hspace=0.32, top=0.93, bottom=0.07))
    ax.plot(columns["planned_com_x"], columns["planned_com_y"], color="k", linestyle="--",
            label="first plan")
    ax.plot(columns["open_loop_com_x"], columns["open_loop_com_y"], color="C3",
            label=f"open-loop replay (ends {summary['open_loop']['final_position_error']:.2f} m off)")
    ax.plot(columns["com_x"], columns["com_y"], color="C0",
            label=f"closed loop (ends {summary['final_position_error']:.3f} m off)")
    pushed = np.hypot(columns["push_x"], columns["push_y"]) > 0.0
    if pushed.any():
        i = int(np.argmax(pushed))
        scale = 0.3 / max(1e-9, np.hypot(columns["push_x"][i], columns["push_y"][i]))
        ax.annotate("", xy=(columns["com_x"][i] + scale * columns["push_x"][i],
                            columns["com_y"][i] + scale * columns["push_y"][i]),
                    xytext=(columns["com_x"][i], columns["com_y"][i]),
                    arrowprops={"arrowstyle": "->", "color": "C3", "lw": 2})
        ax.plot([], [], color="C3", marker=r"$\rightarrow$", linestyle="none", label="push")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(f"{summary.get('scenario', '')}: top view of the CoM under the same push")
    draw_closed_loop_zoom(zoom, columns)
    writer.save(fig, "mpc_top_view.png")


def draw_closed_loop_zoom(ax, columns):
    """The closed loop and the first plan with y scaled to their own spread,
    and the largest horizontal distance between them at one tick, drawn and
    written in cm."""
    plan_x, plan_y = columns["planned_com_x"], columns["planned_com_y"]
    x, y = columns["com_x"], columns["com_y"]
    ax.plot(plan_x, plan_y, color="k", linestyle="--", label="first plan", gid="zoom_plan")
    ax.plot(x, y, color="C0", label="closed loop", gid="zoom_closed_loop")
    distance = np.hypot(x - plan_x, y - plan_y)
    worst = int(np.argmax(distance))
    ax.plot([plan_x[worst], x[worst]], [plan_y[worst], y[worst]], color="C3", lw=2.0,
            marker="o", ms=4, gid="max_deviation",
            label=f"max deviation {100.0 * distance[worst]:.1f} cm (t = {columns['time'][worst]:.2f} s)")
    ys = np.concatenate([y, plan_y])
    pad = 0.15 * max(np.ptp(ys), 1e-3)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m], stretched")
    ax.set_title("closed loop against the first plan, y stretched", loc="left", fontsize=11)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=9)
