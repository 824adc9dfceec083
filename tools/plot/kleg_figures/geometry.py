"""Body geometry: rotation, the body's outline, hulls, headings, the knots
drawn as snapshots and the extent of the views."""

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


def body_half_extents(plan):
    """Half length, width and height of the drawn body [m]: the box of the
    nominal feet in the body frame (the stance feet about the CoM, turned by
    the heading and averaged per leg), shrunk by BODY_FILL."""
    yaw, _ = headings(plan)
    nominal = []
    for leg in range(plan.k):
        on = np.flatnonzero(plan.contact[:, leg])
        if on.size == 0:
            continue
        rel = plan.foot[on, leg, :2] - plan.com[on, :2]
        c, s_ = np.cos(yaw[on]), np.sin(yaw[on])
        nominal.append([np.mean(c * rel[:, 0] + s_ * rel[:, 1]),
                        np.mean(-s_ * rel[:, 0] + c * rel[:, 1])])
    half = BODY_FILL * np.abs(np.asarray(nominal)).max(axis=0) if nominal else np.zeros(2)
    half = np.maximum(half, BODY_MIN_HALF)
    return np.array([half[0], half[1], max(BODY_MIN_HALF, 0.25 * half[0])])


def body_outline(plan, i, axes):
    """The body box at knot i seen along the missing axis: the convex hull of
    its eight corners projected onto axes (0, 1 for the top view, 0, 2 for
    the side view)."""
    signs = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)])
    corners = plan.com[i] + (signs * plan.body_half) @ rotation(*plan.attitude(i)).T
    return convex_hull(corners[:, list(axes)])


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


def runs(mask):
    """(first, last) index pairs of the maximal True runs of a 1-D mask."""
    padded = np.concatenate(([False], np.asarray(mask, bool), [False]))
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return list(zip(edges[0::2], edges[1::2] - 1))


def view_limits(plan, margin=0.12):
    """(lo, hi) corners in x, y of everything the views show, with a margin."""
    pts = [plan.com[:, :2], plan.foot[:, :, :2].reshape(-1, 2)]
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
