"""side_view.png: the plan seen from the side at true scale."""

import numpy as np

from .geometry import body_outline, draw_bodies, snapshot_knots, view_limits
from .output import REF_STYLE, leg_color, margins, new_figure
from .terrain import draw_ground_xz
from .top_view import foothold_handles


def figure_side_view(plan, writer):
    fig = new_figure()
    ax = fig.add_subplot(fig.add_gridspec(1, 1, **margins(left=0.06))[0, 0])
    lo, hi = view_limits(plan)
    zs = np.concatenate([plan.com[:, 2], plan.foot[:, :, 2].ravel()])
    z_pad = 0.15 * max(np.ptp(zs), 0.1)
    floor, ceiling = zs.min() - z_pad, zs.max() + z_pad
    draw_ground_xz(ax, plan, lo[0], hi[0], floor)
    draw_snapshots_xz(ax, plan)
    for leg in range(plan.k):
        ax.plot(plan.foot[:, leg, 0], plan.foot[:, leg, 2], color=leg_color(leg),
                lw=1.3, zorder=4, label=foot_label(plan.legs[leg]))
    for fh in plan.footholds:
        c = leg_color(fh["leg"])
        ax.plot(fh["desired"][0], fh["desired"][2], "o", ms=9, mfc="none", mec=c,
                mew=1.4, zorder=5)
        ax.plot(fh["position"][0], fh["position"][2], "o", ms=6, color=c, mec="k",
                mew=0.5, zorder=6)
    if "com" in plan.ref:
        ax.plot(plan.ref["com"][:, 0], plan.ref["com"][:, 2], zorder=5,
                label="reference CoM", **REF_STYLE)
    ax.plot(plan.com[:, 0], plan.com[:, 2], color="k", lw=2.0, zorder=6, label="CoM")
    set_true_scale(ax, (lo[0], hi[0]), (floor, ceiling))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]   (true scale: z as x, no exaggeration)")
    handles = ax.get_legend_handles_labels()[0] + foothold_handles(plan)[-2:]
    ax.legend(handles=handles, loc="upper right", ncol=3, fontsize=9.5)
    fig.suptitle(f"Side view (x–z) — {plan.title}")
    writer.save(fig, "side_view.png")


def set_true_scale(ax, xlim, zlim):
    """One scale for every plan, z as x, so that heights and slopes look as
    they are: the limits are widened (z upward from the floor, else x about
    its middle) to the axes' shape."""
    pos = ax.get_position()
    width, height = ax.figure.get_size_inches()
    ratio = (pos.height * height) / (pos.width * width)
    x_span, z_span = xlim[1] - xlim[0], zlim[1] - zlim[0]
    if x_span * ratio >= z_span:
        zlim = (zlim[0], zlim[0] + x_span * ratio)
    else:
        mid = 0.5 * (xlim[0] + xlim[1])
        xlim = (mid - 0.5 * z_span / ratio, mid + 0.5 * z_span / ratio)
    ax.set_xlim(*xlim)
    ax.set_ylim(*zlim)
    ax.set_aspect(1.0, adjustable="datalim")


def foot_label(leg_name):
    return leg_name if "foot" in leg_name.lower() else f"foot {leg_name}"


def draw_snapshots_xz(ax, plan):
    """Thin stick figures at a few knots: the body box, CoM to every foot in
    contact, and the knot's time above it."""
    knots = snapshot_knots(plan)
    draw_bodies(ax, plan, (0, 2), knots)
    for i in knots:
        c = plan.com[i]
        for leg in np.flatnonzero(plan.contact[i]):
            f = plan.foot[i, leg]
            ax.plot([c[0], f[0]], [c[2], f[2]], color="0.6", lw=0.9, zorder=3)
        ax.plot(c[0], c[2], "o", color="0.5", ms=4.5, zorder=3)
        top = body_outline(plan, i, (0, 2))[:, 1].max()
        ax.annotate(f"t = {plan.t[i]:.2f} s", (c[0], top), xytext=(0, 4),
                    textcoords="offset points", ha="center", va="bottom",
                    fontsize=9, color="0.3", zorder=7, gid="snapshot_time")
