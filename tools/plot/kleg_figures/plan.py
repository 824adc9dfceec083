"""The solution as numpy arrays, with the quantities the figures share."""

import numpy as np

from .geometry import body_half_extents, headings, hip_offsets, nominal_feet, runs
from .inputs import KNOT_VECTORS
from .reach import reach_boxes
from .terrain import Ground


class Plan:
    """The solution as numpy arrays, with the derived quantities figures share."""

    def __init__(self, doc, terrain, scenario_legs=None):
        """scenario_legs: the scenario's robot.legs, which give the reach
        boxes when solution.json has no `robot` (a robot not read from a URDF)."""
        self.legs = doc["legs"]
        self.n, self.k = len(doc["time"]) - 1, len(self.legs)
        self.mass = float(doc["mass"])
        self.gravity = np.asarray(doc["gravity"], float)
        self.mu = float(doc["friction"])
        self.fmax = doc.get("max_normal_force")
        self.t = np.asarray(doc["time"], float)
        self.com = np.asarray(doc["com"], float)
        self.lin_mom = np.asarray(doc["lin_mom"], float)
        self.ang_mom = np.asarray(doc["ang_mom"], float)
        self.contact = np.asarray(doc["contact"], bool)
        self.force = np.asarray(doc["force"], float)
        self.foot = np.asarray(doc["foot"], float)
        self.in_air, self.feet = knot_feet(self.foot, doc["swing"])
        self.footholds = doc["footholds"]
        ref = doc.get("reference") or {}
        self.ref = {key: np.asarray(ref[key], float)
                    for key in KNOT_VECTORS + ("yaw",) if ref.get(key) is not None}
        self.terrain = terrain or {}
        self.ground = Ground(self.terrain, self.footholds)
        self.t_mid = 0.5 * (self.t[:-1] + self.t[1:])
        self.title = f"{doc['scenario']}  ({doc['solver']}, {doc['status']})"
        self.model = doc.get("model")
        self.orientation = (np.asarray(doc["orientation"], float)
                            if doc.get("orientation") is not None else None)
        self.objective_terms = doc.get("objective_terms") or {}
        # A robot read from its URDF: the plan in joint space (joints.png).
        self.joints = doc.get("joints")
        # Optimized durations: the knot times above are the optimized ones.
        self.durations = doc.get("durations")
        self.written_durations = doc.get("written_durations")
        nominal = nominal_feet(self)
        self.body_half = body_half_extents(nominal)
        self.hip_offsets = hip_offsets(nominal, self.body_half)
        self.reach = reach_boxes(doc, scenario_legs)

    def interval(self, i):
        """The interval whose contacts and forces hold at knot i (knot N: the last)."""
        return min(i, self.n - 1)

    def attitude(self, i):
        """(roll, pitch, yaw) at knot i: the planned orientation, else level
        at the heading."""
        if self.orientation is not None:
            return self.orientation[i]
        yaw, _ = headings(self)
        return np.array([0.0, 0.0, yaw[i]])

    def contact_runs(self, leg):
        """(first, last) interval of each maximal run in contact."""
        return runs(self.contact[:, leg])

    def flight_runs(self):
        return runs(~self.contact.any(axis=1))

    def contact_phase_runs(self):
        """(first, last) interval of each maximal run of one set of legs in
        contact, flights included: where the contact set changes, the
        momenta bend."""
        change = np.flatnonzero((self.contact[1:] != self.contact[:-1]).any(axis=1)) + 1
        starts = np.concatenate(([0], change))
        ends = np.concatenate((change - 1, [len(self.contact) - 1]))
        return list(zip(starts, ends))


def knot_feet(foot, swing):
    """([N+1][K] in the air, [N+1][K][3] feet at the knots): `swing` where a
    leg is in the air, else its foothold from `foot` (at knot N the last
    interval's): one path per foot through lift-off and touch-down."""
    n, k = foot.shape[:2]
    in_air = np.array([[p is not None for p in row] for row in swing], bool).reshape(n + 1, k)
    feet = np.concatenate([foot, foot[-1:]])
    for i, leg in zip(*np.nonzero(in_air)):
        feet[i, leg] = swing[i][leg]
    return in_air, feet
