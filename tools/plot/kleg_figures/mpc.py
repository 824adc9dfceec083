"""mpc_tracking.png and mpc_top_view.png of a closed loop (kleg mpc)."""

import numpy as np

from .geometry import runs
from .output import margins, new_figure


def figure_mpc_tracking(columns, summary, writer):
    """mpc_tracking.png: tracking error and solve time per tick."""
    fig = new_figure()
    err_ax, time_ax = fig.subplots(2, 1, sharex=True, gridspec_kw=margins(hspace=0.25, top=0.9))
    t = columns["time"]
    error = np.hypot(np.hypot(columns["com_x"] - columns["planned_com_x"],
                              columns["com_y"] - columns["planned_com_y"]),
                     columns["com_z"] - columns["planned_com_z"])
    err_ax.plot(t, 100.0 * error, color="C0", label="closed loop |c - c_plan|")
    pushed = np.hypot(columns["push_x"], columns["push_y"]) > 0.0
    for n, (first, last) in enumerate(runs(pushed)):
        err_ax.axvspan(t[first], t[last] + summary.get("tick_seconds", 0.0), color="C3",
                       alpha=0.15, label="push" if n == 0 else None)
    err_ax.set_ylabel("tracking error [cm]")
    err_ax.legend(loc="upper right")
    err_ax.grid(True, alpha=0.3)
    time_ax.plot(t, 1e3 * columns["solve_seconds"], color="C1", label="solve")
    time_ax.plot(t, 1e3 * columns["setup_seconds"], color="C2", label="setup")
    deadline = 1e3 * summary.get("tick_seconds", 0.0)
    if deadline > 0.0:
        time_ax.axhline(deadline, color="k", linestyle="--", label=f"deadline {deadline:.0f} ms")
    time_ax.set_xlabel("t [s]")
    time_ax.set_ylabel("per tick [ms]")
    time_ax.set_title(f"{summary.get('solver', '')}: solve median "
                      f"{1e3 * summary['solve_seconds']['median']:.2f} ms, "
                      f"p99 {1e3 * summary['solve_seconds']['p99']:.2f} ms")
    time_ax.legend(loc="upper right")
    time_ax.grid(True, alpha=0.3)
    fig.suptitle(f"{summary.get('scenario', '')}: closed loop at {summary.get('rate', 0):.4g} Hz, "
                 f"window {summary.get('horizon', 0):.3g} s")
    writer.save(fig, "mpc_tracking.png")


def figure_mpc_top_view(columns, summary, writer):
    """mpc_top_view.png: the first plan, its open-loop replay and the closed loop."""
    fig = new_figure()
    ax = fig.subplots(1, 1, gridspec_kw=margins())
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
    writer.save(fig, "mpc_top_view.png")
