"""plan.gif: an animation of feet, legs, body, CoM and contact forces, seen
from the side along the path (as side_view.png) and from above."""

import sys

import numpy as np

from .geometry import BODY_STYLE, SidePath, body_corners, convex_hull, hips, view_limits
from .output import AXIS_COLORS, atomic_path, leg_color, new_figure, set_equal_scale
from .side_view import path_axis_label, side_limits
from .terrain import PROFILE_SAMPLES, draw_ground_profile, draw_obstacles, draw_terrain_map


GIF_SIZE = (12.0, 5.4)  # [in], at GIF_DPI: 960 x 432 px
GIF_DPI = 80
GIF_MAX_FRAMES = 60
# Font sizes [pt] of the GIF: at GIF_DPI a point is 80/72 px, so that the
# smallest (ticks) is 11 px and reads at the GIF's own size.
GIF_FONT = {"tick": 10.0, "label": 10.5, "legend": 10.0, "clock": 11.0, "title": 12.0}
GIF_AXES = {"left": 0.065, "right": 0.985, "top": 0.76, "bottom": 0.13, "wspace": 0.18}


def write_animation(plan, writer):
    """plan.gif: the background is drawn once, each frame blits the moving
    artists over it (a full redraw per frame would take seconds)."""
    from matplotlib import animation
    if not animation.writers.is_available("pillow"):
        print("kleg: warning: plan.gif skipped: Pillow is not installed "
              "(apt-get install python3-pil)", file=sys.stderr)
        return
    from PIL import Image
    median_cut = getattr(Image, "Quantize", Image).MEDIANCUT   # Pillow < 9.1: Image.*
    no_dither = getattr(Image, "Dither", Image).NONE
    fig, scene = animation_figure(plan)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    size = canvas.get_width_height()
    count = min(plan.n + 1, GIF_MAX_FRAMES)
    frames, palette = [], None
    for i in np.unique(np.linspace(0, plan.n, count).round().astype(int)):
        canvas.restore_region(background)
        scene.update(i)
        for artist in scene.artists:
            fig.draw_artist(artist)
        rgb = Image.frombuffer("RGBA", size, bytes(canvas.buffer_rgba()),
                               "raw", "RGBA", 0, 1).convert("RGB")
        if palette is None:  # one palette for all frames: no flicker
            palette = rgb.quantize(colors=255, method=median_cut)
        frames.append(rgb.quantize(palette=palette, dither=no_dither))
    duration = plan.t[-1] - plan.t[0]
    frame_ms = int(round(1000.0 * np.clip(duration / len(frames), 0.04, 0.25)))
    final = writer.path("plan.gif")
    with atomic_path(final) as tmp:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                       duration=frame_ms, loop=0)
    writer.written.append(final)


def animation_figure(plan):
    """The GIF's figure at its pixel size, and its scene."""
    fig = new_figure(GIF_SIZE, GIF_DPI)
    side, top = fig.subplots(1, 2, width_ratios=[1.25, 1.0], gridspec_kw=GIF_AXES)
    return fig, AnimationScene(plan, side, top)


class AnimationScene:
    """Static background in two views (x-z, x-y) and the artists that move."""

    def __init__(self, plan, side, top):
        self.plan = plan
        path = SidePath(plan)
        s_lo, s_hi = side_limits(plan, path)
        lo, hi = view_limits(plan)
        zs = np.concatenate([plan.com[:, 2], plan.feet[:, :, 2].ravel()])
        z_pad = 0.1 * max(np.ptp(zs), 0.1)
        floor = zs.min() - z_pad
        span = s_hi - s_lo
        s = np.linspace(s_lo - 2 * span, s_hi + 2 * span, PROFILE_SAMPLES)
        draw_ground_profile(side, plan, s, path.point(s), floor)
        com = path.view(plan.com)
        side.plot(com[:, 0], com[:, 1], color="0.6", lw=0.8)
        set_equal_scale(side, (s_lo, s_hi), (floor, zs.max() + z_pad), y_from_floor=True)
        draw_terrain_map(top, plan, contours=False)
        draw_obstacles(top, plan, legend=False)
        top.plot(plan.com[:, 0], plan.com[:, 1], color="0.5", lw=0.8)
        set_equal_scale(top, (lo[0], hi[0]), (lo[1], hi[1]))
        for ax, x_label, y_label in ((side, path_axis_label(plan, path), "z [m]"),
                                     (top, "x [m]", "y [m]")):
            ax.grid(False)
            ax.set_xlabel(x_label, fontsize=GIF_FONT["label"])
            ax.set_ylabel(y_label, fontsize=GIF_FONT["label"])
            ax.tick_params(labelsize=GIF_FONT["tick"])
        weight = plan.mass * max(np.linalg.norm(plan.gravity), 1e-9)
        height = np.median(plan.com[:, 2]) - np.median(plan.feet[:, :, 2])
        self.force_scale = 0.6 * max(height, 0.1) / weight  # [m/N]: m g -> 0.6 h
        self.draw_force_scale(side, weight, zs.max() + z_pad)
        self.views = [self._moving(side, path.view), self._moving(top, lambda p: p[..., :2])]
        self.clock = side.set_title("t = 0.00 s", loc="left", fontsize=GIF_FONT["clock"])
        side.figure.suptitle(plan.title, fontsize=GIF_FONT["title"], y=0.985)
        self.legend = self.draw_legend(side.figure)
        self.artists = [a for view in self.views for a in view[1:]] + [self.clock]
        for artist in self.artists:
            artist.set_animated(True)

    def draw_force_scale(self, ax, weight, ceiling):
        """A fixed arrow of the weight m g at the force arrows' scale, in the
        top left corner, above the robot; its value in the title's right end,
        where the robot never walks under it."""
        length = self.force_scale * weight
        x_left, x_right = ax.get_xlim()
        x = x_left + 0.04 * (x_right - x_left)
        z = ceiling - length
        ax.annotate("", (x, z + length), (x, z), zorder=9, gid="force_scale",
                    arrowprops={"arrowstyle": "-|>", "color": AXIS_COLORS[0], "lw": 1.6,
                                "shrinkA": 0, "shrinkB": 0})
        ax.set_title(f"force scale (arrow, top left): m g = {weight:.4g} N", loc="right",
                     fontsize=GIF_FONT["legend"], color=AXIS_COLORS[0])

    def draw_legend(self, fig):
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
        handles = [Line2D([], [], color=leg_color(leg), lw=2, marker="o", ms=5,
                          mec="k", mew=0.4, label=name)
                   for leg, name in enumerate(self.plan.legs)]
        handles += [Line2D([], [], ls="none", marker="o", color="k", ms=6, label="CoM"),
                    Patch(label="body", **BODY_STYLE),
                    Line2D([], [], color=AXIS_COLORS[0], lw=1.6, label="contact force")]
        # One row when it fits the figure's width, else as few rows as fit.
        renderer = fig.canvas.get_renderer()
        for ncol in range(len(handles), 0, -1):
            legend = fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.93),
                                ncol=ncol, fontsize=GIF_FONT["legend"], frameon=False,
                                columnspacing=1.2, handletextpad=0.5)
            if legend.get_window_extent(renderer).width <= 0.98 * fig.bbox.width or ncol == 1:
                return legend
            legend.remove()

    def _moving(self, ax, project):
        """The moving artists of one view; project maps world points [..][3]
        to the view's coordinates [..][2]."""
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Polygon
        k = self.plan.k
        colors = [leg_color(leg) for leg in range(k)]
        legs = LineCollection([], colors=colors, linewidths=1.5, zorder=5)
        forces = LineCollection([], colors=AXIS_COLORS[0], linewidths=1.6, zorder=6)
        ax.add_collection(legs)
        ax.add_collection(forces)
        feet = ax.scatter(np.zeros(k), np.zeros(k), s=22, zorder=7, c=colors,
                          edgecolors="k", linewidths=0.4)
        body, = ax.plot([], [], "o", color="k", ms=6, zorder=8)
        box = ax.add_patch(Polygon(np.zeros((1, 2)), closed=True,
                                   zorder=4, gid="body", **BODY_STYLE))
        return project, legs, forces, feet, body, box

    def update(self, i):
        """Knot i: legs from the hips to the feet, the forces (of interval i,
        at knot N the last) from the feet in contact, the body box and the
        CoM, in every view."""
        plan = self.plan
        on = np.flatnonzero(~plan.in_air[i])
        feet = plan.feet[i]
        points = np.vstack([feet, hips(plan, i), feet + self.force_scale *
                            plan.force[plan.interval(i)], plan.com[i][None], body_corners(plan, i)])
        k = plan.k
        for project, legs, forces, scatter, body, box in self.views:
            p = project(points)
            feet, hip, tips, c = p[:k], p[k:2 * k], p[2 * k:3 * k], p[3 * k]
            box.set_xy(convex_hull(p[3 * k + 1:]))
            legs.set_segments(np.stack([hip, feet], axis=1))
            forces.set_segments(np.stack([feet[on], tips[on]], axis=1))
            scatter.set_offsets(feet)
            scatter.set_sizes(np.where(plan.in_air[i], 8.0, 28.0))
            body.set_data([c[0]], [c[1]])
        self.clock.set_text(f"t = {plan.t[i]:.2f} s")
