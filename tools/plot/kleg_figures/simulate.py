"""simulate.png of `kleg simulate`: the simulated robot against its plan.

Left, over time: the CoM's deviation from the plan per axis, the base's
rotation away from the planned orientation, and each stance foot's slip.
Right, a panel per leg: the vertical force MuJoCo measured at the foot
beside the planned one, the legs' swings shaded. The settle before the
plan (negative times) is shaded in every panel, and a fall is marked."""

import numpy as np

from .geometry import runs
from .output import AXIS_COLORS, LEG_COLORS, REF_STYLE, SWING_COLOR, margins, new_figure

SETTLE_COLOR = "0.9"
FALL_STYLE = {"color": "#c0392b", "ls": ":", "lw": 1.4}
CONTROLLERS = {"joint_pd": "joint PD", "whole_body_qp": "whole-body QP"}
LEGEND_ABOVE = {"loc": "lower left", "bbox_to_anchor": (0.0, 1.0), "borderaxespad": 0.2,
                "frameon": False}


def quaternion_angle(a, b):
    """The rotation angle [rad] between rows of unit quaternions (x y z w)."""
    dot = np.abs(np.sum(a * b, axis=1))
    return 2.0 * np.arccos(np.clip(dot, 0.0, 1.0))


def plan_knot_of(times, plan_times):
    """Per simulated row, the plan's knot at its time (knot 0 while settling)."""
    knots = np.searchsorted(plan_times, times - 1e-9)
    return np.clip(knots, 0, len(plan_times) - 1)


def orientation_error(columns, solution):
    """The base's rotation angle from the plan's [deg], per row."""
    planned = np.asarray(solution["joints"]["base"])[:, 3:7]
    knots = plan_knot_of(columns["time"], np.asarray(solution["time"]))
    simulated = np.stack([columns[f"base_q{c}"] for c in "xyzw"], axis=1)
    norms = np.linalg.norm(simulated, axis=1, keepdims=True)
    return np.degrees(quaternion_angle(simulated / norms, planned[knots]))


def shade_settle_and_fall(ax, t, summary, label=False):
    if t[0] < 0.0:
        ax.axvspan(t[0], 0.0, color=SETTLE_COLOR, zorder=0, lw=0, gid="settle",
                   label="settle" if label else None)
    if summary.get("fell"):
        ax.axvline(summary["fall_time"], **FALL_STYLE, gid="fall", label="fell" if label else None)


def draw_com(ax, columns, summary):
    t = columns["time"]
    deviation = np.stack([columns[f"com_{c}"] - columns[f"planned_com_{c}"] for c in "xyz"])
    for axis, color, values in zip("xyz", AXIS_COLORS, deviation):
        ax.plot(t, 100.0 * values, color=color, lw=1.2, label=axis)
    ax.plot(t, 100.0 * np.linalg.norm(deviation, axis=0), color="k", lw=1.4,
            label=f"distance, max {100.0 * summary['com_error_max']:.1f} cm")
    shade_settle_and_fall(ax, t, summary, label=True)
    ax.set_ylabel("CoM from plan [cm]")
    ax.legend(ncol=5, **LEGEND_ABOVE)


def draw_orientation(ax, columns, summary, solution):
    t = columns["time"]
    error = orientation_error(columns, solution)
    ax.plot(t, error, color="k", lw=1.4,
            label=f"base rotation from plan, max {np.degrees(summary['orientation_error_max']):.1f}°")
    shade_settle_and_fall(ax, t, summary)
    ax.set_ylim(bottom=0.0, top=max(1.0, 1.15 * float(np.nanmax(error))))
    ax.set_ylabel("orientation [deg]")
    ax.legend(**LEGEND_ABOVE)


def draw_slip(ax, columns, summary, legs):
    t = columns["time"]
    for n, leg in enumerate(legs):
        ax.plot(t, 100.0 * columns[f"slip_{leg}"], color=LEG_COLORS[n % len(LEG_COLORS)], lw=1.2, label=leg)
    shade_settle_and_fall(ax, t, summary)
    worst = max(summary["slip_max"].values()) if summary.get("slip_max") else 0.0
    ax.set_ylim(bottom=0.0, top=max(0.5, 115.0 * worst))
    ax.set_ylabel("slip in stance [cm]")
    ax.set_xlabel("t [s]")
    ax.legend(ncol=min(len(legs), 8), title=f"max {100.0 * worst:.1f} cm:", alignment="left",
              **{**LEGEND_ABOVE, "loc": "lower left"})


def draw_forces(axes, columns, summary, solution, legs):
    """f_z per leg: measured (solid) against planned (dashed, constant over
    each interval), the leg's air time shaded."""
    t = columns["time"]
    plan_t = np.asarray(solution["time"])
    force = np.asarray(solution["force"])        # [N][K][3]
    contact = np.asarray(solution["contact"], dtype=bool)  # [N][K]
    top = 1.1 * max(float(np.nanmax(force[:, :, 2])),
                    max(float(np.nanmax(columns[f"force_{leg}_z"])) for leg in legs), 1.0)
    for n, (ax, leg) in enumerate(zip(axes, legs)):
        k = solution["legs"].index(leg)
        for run, (first, last) in enumerate(runs(~contact[:, k])):
            ax.axvspan(plan_t[first], plan_t[last + 1], color=SWING_COLOR, lw=0, zorder=0, gid="air",
                       label="in the air" if n == 0 and run == 0 else None)
        shade_settle_and_fall(ax, t, summary)
        ax.plot(t, columns[f"force_{leg}_z"], color=LEG_COLORS[n % len(LEG_COLORS)], lw=1.2,
                label="measured (MuJoCo)" if n == 0 else None)
        ax.step(plan_t, np.append(force[:, k, 2], force[-1, k, 2]), where="post", **REF_STYLE,
                label="planned" if n == 0 else None)
        ax.set_ylim(0.0, top)
        ax.set_ylabel(f"{leg} $f_z$ [N]")
        if n < len(axes) - 1:
            ax.tick_params(labelbottom=False)
    axes[0].legend(ncol=3, **LEGEND_ABOVE)
    axes[-1].set_xlabel("t [s]")


def figure_simulate(columns, summary, solution, writer):
    """simulate.png: the plan's CoM, orientation and forces against the
    simulated robot's, with each foot's slip."""
    legs = [leg for leg in solution["legs"] if f"slip_{leg}" in columns]
    fig = new_figure()
    outer = fig.add_gridspec(1, 2, **margins(wspace=0.22, top=0.87, left=0.07))
    left = outer[0].subgridspec(3, 1, hspace=0.42)
    right = outer[1].subgridspec(len(legs), 1, hspace=0.18)
    com_ax = fig.add_subplot(left[0])
    orientation_ax = fig.add_subplot(left[1], sharex=com_ax)
    slip_ax = fig.add_subplot(left[2], sharex=com_ax)
    force_axes = [fig.add_subplot(right[0], sharex=com_ax)]
    force_axes += [fig.add_subplot(right[n], sharex=com_ax, sharey=force_axes[0]) for n in range(1, len(legs))]
    draw_com(com_ax, columns, summary)
    draw_orientation(orientation_ax, columns, summary, solution)
    draw_slip(slip_ax, columns, summary, legs)
    draw_forces(force_axes, columns, summary, solution, legs)
    for ax in (com_ax, orientation_ax):
        ax.tick_params(labelbottom=False)
    t = columns["time"]
    com_ax.set_xlim(t[0], t[-1])
    controller = CONTROLLERS.get(summary.get("controller", {}).get("name"), "")
    outcome = (f"fell at t = {summary['fall_time']:.2f} s" if summary.get("fell")
               else "ran the whole plan")
    fig.suptitle(f"{solution.get('scenario', '')} simulated in MuJoCo {summary.get('mujoco_version', '')}"
                 f" ({controller}): {outcome}")
    writer.save(fig, "simulate.png")
