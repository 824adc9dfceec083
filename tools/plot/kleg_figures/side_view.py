"""side_view.png: the plan seen from the side at true scale, along its path:
the horizontal axis is the distance along the reference path (else the CoM
path) on the ground, so that a walk in any direction, or one that turns,
is seen at its length."""

import numpy as np

from matplotlib.lines import Line2D

from .geometry import (BODY_STYLE, SidePath, body_corners, convex_hull, hips,
                       spread_snapshots)
from .output import REF_STYLE, keep_apart, leg_color, margins, new_figure, set_equal_scale
from .reach import draw_reach_box
from .terrain import PROFILE_SAMPLES, draw_ground_profile
from .top_view import foothold_handles


def figure_side_view(plan, writer):
    fig = new_figure()
    ax = fig.add_subplot(fig.add_gridspec(1, 1, **margins(left=0.06, right=0.8))[0, 0])
    path = SidePath(plan)
    feet = path.view(plan.feet)
    com = path.view(plan.com)
    lo, hi = side_limits(plan, path)
    zs = np.concatenate([plan.com[:, 2], plan.feet[:, :, 2].ravel()])
    z_pad = 0.15 * max(np.ptp(zs), 0.1)
    floor, ceiling = zs.min() - z_pad, zs.max() + z_pad
    span = hi - lo
    s = np.linspace(lo - 2 * span, hi + 2 * span, PROFILE_SAMPLES)
    draw_ground_profile(ax, plan, s, path.point(s), floor)
    for leg in range(plan.k):
        ax.plot(feet[:, leg, 0], feet[:, leg, 1], color=leg_color(leg),
                lw=1.3, zorder=4, label=foot_label(plan.legs[leg]))
    for fh in plan.footholds:
        c = leg_color(fh["leg"])
        (ds, dz), (ps, pz) = path.view([fh["desired"], fh["position"]])
        ax.plot(ds, dz, "o", ms=9, mfc="none", mec=c, mew=1.4, zorder=5)
        ax.plot(ps, pz, "o", ms=6, color=c, mec="k", mew=0.5, zorder=6)
    if "com" in plan.ref:
        ref = path.view(plan.ref["com"])
        ax.plot(ref[:, 0], ref[:, 1], zorder=5, label="reference CoM", **REF_STYLE)
    ax.plot(com[:, 0], com[:, 1], color="k", lw=2.0, zorder=6, label="CoM")
    draw_reach_box(ax, plan, path.view)
    # true scale, z as x: heights and slopes look as they are
    set_equal_scale(ax, (lo, hi), (floor, ceiling), y_from_floor=True)
    draw_snapshots(ax, plan, path)
    ax.set_xlabel(path_axis_label(plan, path))
    where = "x–z" if path.along_x else "along the path"
    ax.set_ylabel("z [m]   (true scale: z as x, no exaggeration)")
    handles = ax.get_legend_handles_labels()[0] + foothold_handles(plan)[-2:]
    handles.append(Line2D([], [], **SNAPSHOT_LEG, label="leg at a snapshot (hip to foot)"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              borderaxespad=0.0, fontsize=9.5)
    fig.suptitle(f"Side view ({where}) — {plan.title}")
    writer.save(fig, "side_view.png")


def path_axis_label(plan, path):
    """What the side view's horizontal axis measures."""
    if path.along_x:
        return "x [m]"
    return ("distance along the reference path [m]" if "com" in plan.ref
            else "distance along the CoM path [m]")


def side_limits(plan, path, margin=0.12):
    """(lo, hi) arc lengths of everything the side view shows, with a margin."""
    pts = [plan.com, plan.feet.reshape(-1, 3)]
    if "com" in plan.ref:
        pts.append(plan.ref["com"])
    pts += [np.array([fh["position"], fh["desired"]]) for fh in plan.footholds]
    s = path.project(np.vstack(pts)[:, :2])
    pad = max(margin, 0.06 * np.ptp(s))
    return s.min() - pad, s.max() + pad


def foot_label(leg_name):
    return leg_name if "foot" in leg_name.lower() else f"foot {leg_name}"


SNAPSHOT_LEG = {"color": "0.55", "lw": 0.9}


def draw_snapshots(ax, plan, path):
    """Thin stick figures at knots whose bodies stand apart: the body box,
    hip to foot for every foot in contact, and the knot's time above it,
    clear of the other labels."""
    from matplotlib.patches import Polygon

    def outline(i):
        return convex_hull(path.view(body_corners(plan, i)))
    labels = []
    for j, i in enumerate(spread_snapshots(plan, outline)):
        body = outline(i)
        ax.add_patch(Polygon(body, closed=True, zorder=3, gid="body",
                             label="body" if j == 0 else None, **BODY_STYLE))
        hip, foot = path.view(hips(plan, i)), path.view(plan.feet[i])
        for leg in np.flatnonzero(~plan.in_air[i]):
            ax.plot([hip[leg, 0], foot[leg, 0]], [hip[leg, 1], foot[leg, 1]], zorder=3,
                    gid="leg", **SNAPSHOT_LEG)
        c = path.view(plan.com[i])
        ax.plot(c[0], c[1], "o", color="0.5", ms=4.5, zorder=3, gid="snapshot_com")
        labels.append(ax.annotate(
            f"t = {plan.t[i]:.2f} s", (0.5 * (body[:, 0].min() + body[:, 0].max()),
                                      body[:, 1].max()),
            xytext=(0, 4), textcoords="offset points", ha="center", va="bottom",
            fontsize=9, color="0.3", zorder=7, gid="snapshot_time"))
    keep_apart(labels)
