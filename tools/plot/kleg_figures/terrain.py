"""The terrain: heights under a point, the height map, the ground profile
along the path, obstacles and gaps."""

import numpy as np

from .geometry import runs
from .output import GROUND_COLOR, GROUND_EDGE, NO_GO_COLOR


class Ground:
    """Terrain height: bilinear in the samples, else the nearest foothold's z."""

    def __init__(self, terrain, footholds):
        samples = terrain.get("samples")
        self.has_samples = samples is not None
        if self.has_samples:
            self.x = np.asarray(samples["x"], float)
            self.y = np.asarray(samples["y"], float)
            self.h = np.asarray(samples["height"], float)
        pts = [fh["position"] for fh in footholds]
        self.points = np.asarray(pts, float).reshape(-1, 3)
        self.gaps = terrain.get("gaps") or []
        self.no_go = terrain.get("no_go") or []
        self.stones = terrain.get("stones") or []
        self.type = terrain.get("type", "flat" if not self.has_samples else "")

    def varies(self):
        """Whether the sampled heights differ: level ground has no colourbar."""
        return self.has_samples and float(np.ptp(self.h)) > 1e-6

    def slope(self, x, y, step=1e-3):
        """(∂h/∂x, ∂h/∂y) by central differences of the drawn surface."""
        hx = (self.height(x + step, y) - self.height(x - step, y)) / (2 * step)
        hy = (self.height(x, y + step) - self.height(x, y - step)) / (2 * step)
        return hx, hy

    def height(self, x, y):
        x = np.asarray(x, float)
        y = np.broadcast_to(np.asarray(y, float), x.shape)
        if self.has_samples:
            return self._bilinear(x, y)
        if len(self.points) == 0:
            return np.zeros_like(x)
        d2 = (x[..., None] - self.points[:, 0]) ** 2 + \
             (y[..., None] - self.points[:, 1]) ** 2
        return self.points[np.argmin(d2, axis=-1), 2]

    def _bilinear(self, x, y):
        def locate(grid, v):
            v = np.clip(v, grid[0], grid[-1])
            i = np.clip(np.searchsorted(grid, v) - 1, 0, len(grid) - 2)
            return i, (v - grid[i]) / (grid[i + 1] - grid[i])
        i, fx = locate(self.x, x)
        j, fy = locate(self.y, y)
        h = self.h
        return ((1 - fy) * ((1 - fx) * h[j, i] + fx * h[j, i + 1])
                + fy * ((1 - fx) * h[j + 1, i] + fx * h[j + 1, i + 1]))

    def in_no_go(self, x, y):
        """Whether the points (x, y) are inside a no-go region."""
        from matplotlib.path import Path
        xy = np.column_stack([np.ravel(x), np.ravel(y)])
        inside = np.zeros(len(xy), bool)
        for region in self.no_go:
            if "circle" in region:
                cx, cy, r = region["circle"]
                inside |= np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) <= r
            else:
                inside |= Path(np.asarray(region["polygon"], float)).contains_points(xy)
        return inside.reshape(np.shape(x))

    def in_gap(self, x):
        x = np.asarray(x, float)
        inside = np.zeros(x.shape, bool)
        for x0, x1 in self.gaps:
            inside |= (x >= x0) & (x <= x1)
        return inside


def terrain_colormap():
    from matplotlib.colors import LinearSegmentedColormap
    return LinearSegmentedColormap.from_list(
        "kleg_terrain", ["#fbfaf6", "#e4dccb", "#b9ab8e", "#8c7a5b"])


def draw_terrain_map(ax, plan, colorbar_axes=None, contours=True):
    """Heights as an image with a colourbar; level ground as one plain colour,
    named in the axes corner (a colourbar of one height says nothing)."""
    g = plan.ground
    if not g.varies():
        ax.set_facecolor("#fbfaf6")
        level = float(g.h.flat[0]) if g.has_samples else None
        if level is not None:
            ax.text(0.01, 0.01, f"level ground at z = {level:.3g} m", fontsize=9,
                    color="0.35", transform=ax.transAxes, zorder=9)
        return
    ax.set_facecolor("0.94")  # outside the sampled terrain
    lo, hi = float(g.h.min()), float(g.h.max())
    # Each sample its own cell, not blended with its neighbours: a step's edge
    # stays as sharp as the samples make it.
    ax.grid(False)  # else pcolormesh removes the grid itself, with a warning
    image = ax.pcolormesh(g.x, g.y, g.h, shading="nearest", cmap=terrain_colormap(),
                          vmin=lo, vmax=hi, zorder=0, gid="terrain")
    ax.grid(True)
    if contours and g.type not in STEPPED_TERRAINS:
        ax.contour(g.x, g.y, g.h, levels=8, colors="k", linewidths=0.35,
                   alpha=0.3, zorder=1)
    if colorbar_axes is not None:
        colorbar_axes.grid(False)
        bar = ax.figure.colorbar(image, cax=colorbar_axes)
        bar.set_label("terrain height [m]")


def add_shapes(ax, shapes, label, style):
    """Each {circle: [x, y, r]} or {polygon: [[x, y], ...]} as a patch, the
    first one labelled."""
    from matplotlib.patches import Circle, Polygon
    for j, shape in enumerate(shapes):
        name = label if j == 0 else None
        if "circle" in shape:
            x, y, r = shape["circle"]
            ax.add_patch(Circle((x, y), r, label=name, **style))
        else:
            ax.add_patch(Polygon(shape["polygon"], closed=True, label=name, **style))


def draw_obstacles(ax, plan, legend=True):
    add_shapes(ax, plan.ground.no_go, "no-go region" if legend else None,
               {"facecolor": NO_GO_COLOR, "alpha": 0.3, "edgecolor": NO_GO_COLOR,
                "lw": 1.2, "hatch": "xx", "zorder": 2})
    for j, (x0, x1) in enumerate(plan.ground.gaps):
        ax.axvspan(x0, x1, facecolor="white", edgecolor="0.3", hatch="//",
                   alpha=0.85, lw=0.8, zorder=1, gid="gap",
                   label="gap (no foothold)" if legend and j == 0 else None)
    # Stepping stones by their outlines: the height map's samples are coarser.
    add_shapes(ax, plan.ground.stones, "stepping stone" if legend else None,
               {"facecolor": "none", "edgecolor": GROUND_EDGE, "lw": 1.2,
                "zorder": 2, "gid": "stone"})


STEPPED_TERRAINS = ("step", "stairs", "stones")


def vertical_risers(xs, h):
    """A profile of flat treads with each change of height made a vertical
    riser at the middle of the stretch over which the samples blend it (the
    terrain's own edge is far narrower than a sample cell)."""
    changing = np.abs(np.diff(h)) > 1e-9
    out_x, out_h = [xs[0]], [h[0]]
    for a, b in runs(changing):          # samples a .. b + 1 blend one edge
        mid = 0.5 * (xs[a] + xs[b + 1])
        out_x += [xs[a], mid, mid]
        out_h += [h[a], h[a], h[b + 1]]
    out_x.append(xs[-1])
    out_h.append(h[-1])
    return np.asarray(out_x), np.asarray(out_h)


PROFILE_SAMPLES = 1500


def draw_ground_profile(ax, plan, s, xy, floor):
    """The terrain under the ground points xy, drawn over the increasing
    horizontal coordinates s and filled down to far below floor; steps and
    stairs with vertical risers; a gap as a hatched band down out of view."""
    span = s[-1] - s[0]
    h = plan.ground.height(xy[:, 0], xy[:, 1])
    bands = gap_ranges(plan.ground, s, xy[:, 0])
    if plan.ground.type in STEPPED_TERRAINS:
        s_in, s, h = s, *vertical_risers(s, h)
        xy = np.column_stack([np.interp(s, s_in, xy[:, a]) for a in (0, 1)])
    gap = plan.ground.in_gap(xy[:, 0])
    bottom = floor - 10.0 * max(span, 1.0)
    ax.fill_between(s, bottom, np.where(gap, np.nan, h), color=GROUND_COLOR,
                    lw=0, zorder=1, label="terrain")
    ax.plot(s, np.where(gap, np.nan, h), color=GROUND_EDGE, lw=1.2, zorder=2,
            gid="ground")
    for j, (g0, g1) in enumerate(bands):
        top = max(np.interp(g0, s, h), np.interp(g1, s, h))
        ax.fill_between([g0, g1], bottom, top, facecolor="white", edgecolor="0.3",
                        hatch="//", lw=0, zorder=1, gid="gap",
                        label="gap (no foothold)" if j == 0 else None)


def gap_ranges(ground, s, x):
    """(s0, s1) of each stretch of the samples whose x is in a gap, its ends
    where x(s), linear between the samples, crosses the gap's edge."""
    inside = ground.in_gap(x)
    edges = [e for gap in ground.gaps for e in gap]

    def crossing(i, j):  # between samples i and j, one inside and one out
        between = [e for e in edges if min(x[i], x[j]) <= e <= max(x[i], x[j])]
        if not between or x[i] == x[j]:
            return s[j]
        return s[i] + (between[0] - x[i]) / (x[j] - x[i]) * (s[j] - s[i])
    return [(crossing(a - 1, a) if a > 0 else s[0],
             crossing(b + 1, b) if b + 1 < len(s) else s[-1]) for a, b in runs(inside)]
