"""orientation.png: roll, pitch and yaw of the base against the ground's."""

import numpy as np

from .geometry import headings
from .output import AXIS_COLORS, GROUND_EDGE, REF_STYLE, keep_left_labels_in, margins, new_figure
from .timeline import ensure_span, shade_flight, time_axis


def ground_attitude(plan):
    """(roll, pitch) of the ground under the CoM at each knot, in the frame
    turned by the heading: roll = atan(∂h/∂(left)), pitch = −atan(∂h/∂(forward)),
    the attitude of a body lying on that ground [rad]."""
    yaw, _ = headings(plan)
    hx, hy = plan.ground.slope(plan.com[:, 0], plan.com[:, 1])
    forward = np.cos(yaw) * hx + np.sin(yaw) * hy
    left = -np.sin(yaw) * hx + np.cos(yaw) * hy
    return np.arctan(left), -np.arctan(forward)


def figure_orientation(plan, writer):
    """Roll, pitch, yaw against θ_d = (0, 0, ψ_ref), with the ground's roll
    and pitch under the CoM; only for a plan with `orientation`."""
    if plan.orientation is None:
        return
    fig = new_figure()
    axes = fig.subplots(3, 1, sharex=True, gridspec_kw=margins(top=0.89, hspace=0.1))
    angles = np.degrees(plan.orientation.copy())
    angles[:, 2] = np.degrees(np.unwrap(plan.orientation[:, 2]))
    reference = np.zeros((plan.n + 1, 3))
    if "yaw" in plan.ref:
        reference[:, 2] = plan.ref["yaw"]
    reference = np.degrees(reference)
    reference[:, 2] = np.degrees(np.unwrap(np.radians(reference[:, 2])))
    ground = np.degrees(np.column_stack(ground_attitude(plan)))
    names = ("roll φ", "pitch θ", "yaw ψ")
    for a, ax in enumerate(axes):
        shade_flight(ax, plan, label=a == 0)
        if a < 2 and plan.ground.has_samples:
            ax.plot(plan.t, ground[:, a], color=GROUND_EDGE, lw=1.2, gid="ground",
                    label="ground under the CoM")
        ax.plot(plan.t, reference[:, a], label="reference", **REF_STYLE)
        ax.plot(plan.t, angles[:, a], color=AXIS_COLORS[a], label="optimized")
        ax.set_ylabel(f"{names[a]} [deg]")
        ensure_span(ax, 2.0)
        time_axis(ax, plan, label=a == 2)
    entries = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, handle)
    # Above the panels: a roll that swings over the whole panel leaves no
    # corner of it clear.
    axes[0].legend(entries.values(), entries.keys(), loc="lower left", bbox_to_anchor=(0.0, 1.01),
                   borderaxespad=0.0, ncol=4, frameon=False)
    fig.suptitle(f"Base orientation — {plan.title}")
    keep_left_labels_in(fig)
    writer.save(fig, "orientation.png")
