"""Body geometry: rotation, the body's outline and hips, hulls, headings,
the knots drawn as snapshots, the side view's path and the extent of the
views."""

import math

import numpy as np


def rotation(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll): body frame to world."""
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


BODY_FILL = 0.7       # the body's footprint: this share of the nominal feet's box
BODY_MIN_HALF = 0.04  # [m] half extent of a body whose feet share one point


def nominal_feet(plan):
    """Each leg's nominal foot in the body frame [m] (x forward, y left): its
    stance feet about the CoM, turned by the heading and averaged; None for
    a leg that never touches down."""
    yaw, _ = headings(plan)
    nominal = []
    for leg in range(plan.k):
        on = np.flatnonzero(plan.contact[:, leg])
        if on.size == 0:
            nominal.append(None)
            continue
        rel = plan.feet[on, leg, :2] - plan.com[on, :2]
        c, s_ = np.cos(yaw[on]), np.sin(yaw[on])
        nominal.append((np.mean(c * rel[:, 0] + s_ * rel[:, 1]),
                        np.mean(-s_ * rel[:, 0] + c * rel[:, 1])))
    return nominal


def body_half_extents(nominal):
    """Half length, width and height of the drawn body [m]: the box of the
    nominal feet, shrunk by BODY_FILL."""
    known = [p for p in nominal if p is not None]
    half = BODY_FILL * np.abs(np.asarray(known)).max(axis=0) if known else np.zeros(2)
    half = np.maximum(half, BODY_MIN_HALF)
    return np.array([half[0], half[1], max(BODY_MIN_HALF, 0.25 * half[0])])


def hip_offsets(nominal, body_half):
    """[K][3] hips in the body frame [m]: the nominal feet shrunk to the
    body's footprint, on the body's underside (as plan.html draws them)."""
    return np.array([(0.0, 0.0, -body_half[2]) if p is None else
                     (BODY_FILL * p[0], BODY_FILL * p[1], -body_half[2]) for p in nominal])


def hips(plan, i):
    """[K][3] world positions of the hips at knot i: c + R h."""
    return plan.com[i] + plan.hip_offsets @ rotation(*plan.attitude(i)).T


BOX_SIGNS = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)], float)


def body_corners(plan, i):
    """[8][3] world corners of the body box at knot i."""
    return plan.com[i] + (BOX_SIGNS * plan.body_half) @ rotation(*plan.attitude(i)).T


def body_outline(plan, i, axes):
    """The body box at knot i seen along the missing axis: the convex hull of
    its eight corners projected onto axes (0, 1 for the top view, 0, 2 for
    the x-z view)."""
    return convex_hull(body_corners(plan, i)[:, list(axes)])


def convex_hull(points):
    """Counter-clockwise hull of 2-D points (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.round(points, 12)))
    if len(pts) <= 2:
        return np.asarray(pts)

    def half(seq):
        chain = []
        for p in seq:
            while len(chain) >= 2 and ((chain[-1][0] - chain[-2][0]) * (p[1] - chain[-2][1]) -
                                       (chain[-1][1] - chain[-2][1]) * (p[0] - chain[-2][0])) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]
    return np.asarray(half(pts) + half(reversed(pts)))


BODY_STYLE = {"facecolor": (0.55, 0.62, 0.66, 0.2), "edgecolor": (0.17, 0.24, 0.31, 0.7),
              "lw": 0.9}


def draw_bodies(ax, plan, axes, knots, zorder=3, label="body"):
    from matplotlib.patches import Polygon
    for j, i in enumerate(knots):
        ax.add_patch(Polygon(body_outline(plan, i, axes), closed=True, zorder=zorder,
                             gid="body", label=label if j == 0 else None, **BODY_STYLE))


def snapshot_knots(plan, count=5):
    return np.unique(np.linspace(0, plan.n - 1, count).round().astype(int))


SNAPSHOT_CANDIDATES = 9  # knots, evenly spaced in time, tried as snapshots


def spread_snapshots(plan, outline):
    """The knots, in time order, whose outlines (outline(i): points in the
    view) have bounding boxes clear of those kept before, tried first and
    last first, then in time order: the bodies of a view never merge into
    one slab, and the start and the end are shown when they stand apart."""
    kept, boxes = [], []
    candidates = snapshot_knots(plan, SNAPSHOT_CANDIDATES)
    for i in [candidates[0], candidates[-1], *candidates[1:-1]]:
        pts = np.asarray(outline(i), float)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        if all((hi < b_lo).any() or (lo > b_hi).any() for b_lo, b_hi in boxes):
            kept.append(int(i))
            boxes.append((lo, hi))
    return sorted(set(kept))


class SidePath:
    """The horizontal axis of the side view: the arc length along the
    reference path (else the CoM path) on the ground, the path continued
    straight beyond its ends. A path shorter than MIN_LENGTH is the x axis
    itself (arc length = x), so that a plan that stays in place is seen
    along x."""

    MIN_LENGTH = 0.05  # [m]
    REACH = 100.0      # [m] the straight continuation beyond each end

    def __init__(self, plan):
        xy = plan.ref["com"][:, :2] if "com" in plan.ref else plan.com[:, :2]
        step = np.hypot(*np.diff(xy, axis=0).T)
        xy = xy[np.concatenate(([True], step > 1e-9))]
        self.length = float(step.sum())
        self.along_x = self.length < self.MIN_LENGTH
        if self.along_x:
            xy = np.array([[0.0, xy[0, 1]], [1.0, xy[0, 1]]])
        s = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))
        ends = [(xy[1] - xy[0]) / s[1], (xy[-1] - xy[-2]) / (s[-1] - s[-2])]
        self.points = np.vstack([xy[0] - self.REACH * ends[0], xy, xy[-1] + self.REACH * ends[1]])
        self.s = np.concatenate(([-self.REACH], s, [s[-1] + self.REACH]))

    def point(self, s):
        """[n][2] ground points at arc lengths s."""
        s = np.asarray(s, float)
        return np.column_stack([np.interp(s, self.s, self.points[:, a]) for a in (0, 1)])

    def project(self, xy):
        """Arc lengths of the points of the path nearest to the points xy [..][2]."""
        xy = np.asarray(xy, float)
        q = xy.reshape(-1, 2)[:, None, :]
        a, b = self.points[:-1], self.points[1:]
        d = b - a
        u = np.clip(((q - a) * d).sum(axis=2) / (d * d).sum(axis=1), 0.0, 1.0)
        dist = np.linalg.norm(q - (a + u[..., None] * d), axis=2)
        seg = np.argmin(dist, axis=1)
        rows = np.arange(len(seg))
        s = self.s[seg] + u[rows, seg] * (self.s[seg + 1] - self.s[seg])
        return s.reshape(xy.shape[:-1])

    def view(self, points):
        """[..][2] (arc length, z) of 3-D points [..][3]."""
        points = np.asarray(points, float)
        return np.stack([self.project(points[..., :2]), points[..., 2]], axis=-1)


def runs(mask):
    """(first, last) index pairs of the maximal True runs of a 1-D mask."""
    padded = np.concatenate(([False], np.asarray(mask, bool), [False]))
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return list(zip(edges[0::2], edges[1::2] - 1))


def view_limits(plan, margin=0.12):
    """(lo, hi) corners in x, y of everything the views show, with a margin."""
    pts = [plan.com[:, :2], plan.feet[:, :, :2].reshape(-1, 2)]
    if "com" in plan.ref:
        pts.append(plan.ref["com"][:, :2])
    for fh in plan.footholds:
        pts.append(np.array([fh["position"][:2], fh["desired"][:2]]))
    for region in plan.ground.no_go:
        if "circle" in region:
            x, y, r = region["circle"]
            pts.append(np.array([[x - r, y - r], [x + r, y + r]]))
        else:
            pts.append(np.asarray(region["polygon"], float))
    pts = np.vstack(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = max(margin, 0.06 * (hi - lo).max())
    return lo - pad, hi + pad


def headings(plan):
    """Heading angle per knot: the planned yaw, else the reference yaw, else
    the direction of travel."""
    if plan.orientation is not None:
        return plan.orientation[:, 2], np.ones(plan.n + 1, bool)
    if "yaw" in plan.ref:
        return plan.ref["yaw"], np.ones(plan.n + 1, bool)
    v = plan.lin_mom[:, :2]
    speed = np.hypot(v[:, 0], v[:, 1])
    return np.arctan2(v[:, 1], v[:, 0]), speed > 0.05 * max(speed.max(), 1e-9)
