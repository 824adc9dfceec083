"""The legs' reach boxes (docs/model.md, constraints at the contacts): the box
r_λ ± b_λ about the CoM in the frame of the body's attitude (the heading for
a level model), and how far a foot lies beyond its box."""

import numpy as np

from .geometry import BOX_SIGNS, rotation


def reach_boxes(doc, scenario_legs):
    """[K] of (nominal r_λ [3], half extents b_λ [3]) [m]: solution.json's
    reach, else its robot.legs (a robot read from its URDF, in a file written
    before reach was), else the scenario's legs; None when none is at hand."""
    legs = doc.get("reach") or (doc.get("robot") or {}).get("legs") or scenario_legs
    if not legs:
        return None
    return [(np.asarray(leg["nominal"], float), np.asarray(leg["range"], float)) for leg in legs]


def beyond_box(plan, i, leg):
    """max over the axes of |q − r_λ| − b_λ [m], q = R_iᵀ (p − c_i) the foot
    of `leg` at knot i in its box's frame: negative inside, by that much."""
    nominal, half = plan.reach[leg]
    q = rotation(*plan.attitude(i)).T @ (plan.feet[i, leg] - plan.com[i])
    return float((np.abs(q - nominal) - half).max())


def swing_knots(plan):
    """[N+1][K]: where a foot is in the air away from its lift-off foothold,
    the knots kleg's swing check counts: in the air, but not at the knot of
    lift-off (an air knot after a knot in contact), where the foot still
    stands on the foothold it leaves."""
    lifting = np.zeros_like(plan.in_air)
    lifting[1:] = plan.in_air[1:] & ~plan.in_air[:-1]
    return plan.in_air & ~lifting


def farthest_swing(plan):
    """(knot, leg, distance beyond its box [m]) of the swing foot that lies
    farthest out of its box over swing_knots; None without reach boxes or
    such knots."""
    knots = swing_knots(plan)
    if plan.reach is None or not knots.any():
        return None
    return max(((int(i), int(leg), beyond_box(plan, i, leg)) for i, leg in zip(*np.nonzero(knots))),
               key=lambda found: found[2])


def box_corners(plan, i, leg):
    """[8][3] world corners of the reach box of `leg` at knot i: c_i + R_i (r_λ ± b_λ)."""
    nominal, half = plan.reach[leg]
    return plan.com[i] + (nominal + BOX_SIGNS * half) @ rotation(*plan.attitude(i)).T


REACH_STYLE = {"facecolor": "none", "lw": 1.2, "ls": (0, (4, 2))}


def draw_reach_box(ax, plan, project):
    """The reach box of the swing foot farthest out of it, at that knot, as
    the outline of its corners seen in the view (project: world points
    [..][3] to the view's [..][2]), and that foot marked ×, both in the
    legend (gids "reach_box" and "reach_foot"). Nothing without reach boxes
    or swing knots."""
    from matplotlib.patches import Polygon
    from .geometry import convex_hull
    from .output import leg_color
    found = farthest_swing(plan)
    if found is None:
        return None
    i, leg, beyond = found
    color = leg_color(leg)
    # To the nanometre, as the summary's swing check: a foot on its box's edge is inside.
    where = "beyond" if round(beyond, 9) > 0 else "inside"
    patch = ax.add_patch(Polygon(convex_hull(project(box_corners(plan, i, leg))), closed=True,
                                 edgecolor=color, zorder=7, gid="reach_box",
                                 label=f"reach box, {plan.legs[leg]} at {plan.t[i]:.2f} s", **REACH_STYLE))
    foot = project(plan.feet[i, leg])
    ax.plot(foot[0], foot[1], "x", color=color, ms=8, mew=1.6, zorder=8, gid="reach_foot",
            label=f"its swing foot, farthest\nout: {abs(beyond):.3f} m {where}")
    return patch
