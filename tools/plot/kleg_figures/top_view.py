"""top_view.png: terrain, body path, headings and footholds seen from above."""

import numpy as np

from .geometry import body_outline, draw_bodies, headings, spread_snapshots, view_limits
from .output import REF_STYLE, keep_apart, leg_color, margins, new_figure, set_equal_scale
from .reach import draw_reach_box
from .terrain import draw_obstacles, draw_terrain_map


def figure_top_view(plan, writer):
    fig = new_figure()
    grid = fig.add_gridspec(1, 2, width_ratios=[1.0, 0.2],
                            **margins(left=0.06, right=0.99, wspace=0.04))
    ax = fig.add_subplot(grid[0, 0])
    side = grid[0, 1].subgridspec(2, 2, height_ratios=[1.0, 0.8],
                                  width_ratios=[0.14, 1.0], hspace=0.05, wspace=0.0)
    legend_ax = fig.add_subplot(side[0, :])
    legend_ax.axis("off")
    cbar_ax = fig.add_subplot(side[1, 0]) if plan.ground.varies() else None
    draw_terrain_map(ax, plan, cbar_ax)
    draw_obstacles(ax, plan)
    for leg in range(plan.k):
        ax.plot(plan.feet[:, leg, 0], plan.feet[:, leg, 1], color=leg_color(leg),
                lw=FOOT_PATH_WIDTH, alpha=0.55, zorder=3, gid="foot_path")
    if "com" in plan.ref:
        ax.plot(plan.ref["com"][:, 0], plan.ref["com"][:, 1], zorder=4,
                label="reference path", **REF_STYLE)
    ax.plot(plan.com[:, 0], plan.com[:, 1], color="k", lw=2.0, zorder=5,
            label="CoM path")
    knots = spread_snapshots(plan, lambda i: body_outline(plan, i, (0, 1)))
    draw_bodies(ax, plan, (0, 1), knots)
    draw_headings(ax, plan)
    draw_reach_box(ax, plan, lambda p: np.asarray(p)[..., :2])
    ax.plot(*plan.com[0, :2], "s", color="k", ms=8, zorder=7, label="start")
    ax.plot(*plan.com[-1, :2], "*", color="k", ms=13, zorder=7, label="end")
    lo, hi = view_limits(plan)
    set_equal_scale(ax, (lo[0], hi[0]), (lo[1], hi[1]))
    label_bodies(ax, plan, knots)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    handles = ax.get_legend_handles_labels()[0] + foothold_handles(plan)
    draw_footholds_xy(ax, plan)
    legend_ax.legend(handles=handles, loc="upper left", fontsize=10,
                     borderaxespad=0.0, frameon=False)
    kind = f" over {plan.ground.type} terrain" if plan.ground.type else ""
    fig.suptitle(f"Top view{kind} — {plan.title}")
    writer.save(fig, "top_view.png")


FOOT_PATH_WIDTH = 0.8


def label_bodies(ax, plan, knots):
    """Each body's time beside it (above its outline), clear of the others."""
    labels = []
    for i in knots:
        outline = body_outline(plan, i, (0, 1))
        labels.append(ax.annotate(
            f"t = {plan.t[i]:.2f} s", (outline[:, 0].mean(), outline[:, 1].max()),
            xytext=(0, 3), textcoords="offset points", ha="center", va="bottom",
            fontsize=9, color="0.2", zorder=8, gid="snapshot_time",
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7}))
    keep_apart(labels)


HEADING_ZORDER = 4   # under the CoM path (5), so that arrows never hide it


def draw_headings(ax, plan):
    """Short thin arrows along the path; none whose tip would reach past the
    goal (the last CoM)."""
    yaw, valid = headings(plan)
    lo, hi = view_limits(plan)
    length = 0.035 * (hi - lo).max()
    step = max(1, plan.n // 8)
    to_goal = np.linalg.norm(plan.com[:, :2] - plan.com[-1, :2], axis=1)
    idx = np.asarray([i for i in range(step // 2, plan.n + 1, step)
                      if valid[i] and to_goal[i] >= 1.5 * length], int)
    if idx.size == 0:
        return
    ax.quiver(plan.com[idx, 0], plan.com[idx, 1], length * np.cos(yaw[idx]),
              length * np.sin(yaw[idx]), angles="xy", scale_units="xy", scale=1,
              width=0.0015, headwidth=6.5, headlength=6.5, headaxislength=6,
              color="#2e86c1", zorder=HEADING_ZORDER, label="heading")


def draw_footholds_xy(ax, plan):
    for fh in plan.footholds:
        c = leg_color(fh["leg"])
        (px, py, _), (dx, dy, _) = fh["position"], fh["desired"]
        ax.plot([dx, px], [dy, py], color=c, lw=0.8, zorder=5)
        ax.plot(dx, dy, "o", ms=9, mfc="none", mec=c, mew=1.5, zorder=6)
        ax.plot(px, py, "o", ms=6.5, color=c, mec="k", mew=0.5, zorder=6)


def foothold_handles(plan):
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], lw=FOOT_PATH_WIDTH, marker="o", ms=7, color=leg_color(leg),
                      mec="k", mew=0.5, label=f"leg {name}")
               for leg, name in enumerate(plan.legs)]
    handles += [Line2D([], [], ls="none", marker="o", ms=9, mfc="none", mec="0.3",
                       mew=1.5, label="desired foothold"),
                Line2D([], [], ls="none", marker="o", ms=6.5, color="0.3",
                       label="optimized foothold")]
    return handles
