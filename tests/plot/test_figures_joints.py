"""joints.png: every leg's joints against their limits, drawn cleanly, and
the largest torque, or the value beyond a limit, named in the title."""

import unittest

import numpy as np

from test_plot import HEXAPOD, draw, make_trot  # puts kleg_figures on the path
from kleg_figures import artists  # noqa: E402
from kleg_figures.joints import JointPlan, figure_joints  # noqa: E402

JOINT_NAMES = ("hip_joint", "thigh_joint", "calf_joint")
LOWER, UPPER = np.array([-1.0, -1.5, -2.7]), np.array([1.0, 3.4, -0.8])
VELOCITY, EFFORT = np.array([30.0, 30.0, 20.0]), np.array([23.7, 23.7, 45.4])


def with_joints(doc, torque_scale=0.5, leg_index=True):
    """doc with a `joints` block: three joints per leg swinging inside their
    ranges, torques at torque_scale of the effort limit at their peak."""
    n, legs = len(doc["time"]) - 1, doc["legs"]
    names = [f"{leg}_{joint}" for leg in legs for joint in JOINT_NAMES]
    t = np.asarray(doc["time"], float)
    phase = 2 * np.pi * t[:, None] / t[-1] + np.arange(len(names))[None, :]
    mid, half = np.tile(0.5 * (LOWER + UPPER), len(legs)), np.tile(0.5 * (UPPER - LOWER), len(legs))
    q = mid + 0.6 * half * np.sin(phase)
    dq = np.gradient(q, t, axis=0)
    effort = np.tile(EFFORT, len(legs))
    tau = torque_scale * effort * np.cos(phase[:-1])
    doc = dict(doc)
    doc["joints"] = {
        "names": names, "q": q.tolist(), "dq": dq.tolist(), "ddq": np.zeros_like(q).tolist(),
        "tau": tau.tolist(), "base": [[0, 0, 0.3, 0, 0, 0, 1]] * (n + 1),
        "lower": np.tile(LOWER, len(legs)).tolist(), "upper": np.tile(UPPER, len(legs)).tolist(),
        "velocity": np.tile(VELOCITY, len(legs)).tolist(), "effort": effort.tolist(),
        "ik_residual": [0.0] * (n + 1), "base_wrench_residual": [[0.0] * 6] * n,
        "momentum_mismatch": [0.0] * (n + 1), "checks": checks(names, t, tau, effort)}
    if leg_index:
        doc["joints"]["leg"] = [leg for leg in legs for _ in JOINT_NAMES]
    return doc


def checks(names, t, tau, effort):
    """`checks` as kleg writes it, for the torque: the largest |τ|/effort."""
    use = np.abs(tau) / effort
    i, j = np.unravel_index(np.argmax(use), use.shape)
    torque = {"joint": names[j], "leg": names[j].split("_")[0], "time": float(t[i]),
              "value": float(tau[i, j]), "limit": float(effort[j]), "exceeded": bool(use[i, j] > 1)}
    return {"position": None, "velocity": None, "torque": torque, "warnings": []}


class JointsFigure(unittest.TestCase):

    def assertClean(self, fig, what):
        self.assertEqual(artists.overlapping_texts(fig), [], what)
        self.assertEqual([(line.get_label(), count) for _, line, count in artists.legends_over_lines(fig)],
                         [], what)
        self.assertEqual(artists.texts_outside(fig), [], what)

    def test_a_plan_without_joints_draws_none(self):
        self.assertEqual(draw(figure_joints, make_trot(40)), {})

    def test_every_leg_has_its_three_rows_with_limits_and_a_legend(self):
        for name, doc in (("trot", make_trot(40)), ("hexapod", make_trot(60, robot=HEXAPOD))):
            fig = draw(figure_joints, with_joints(doc))["joints.png"]
            self.assertClean(fig, name)
            k = len(doc["legs"])
            self.assertEqual(len(fig.axes), 3 * k, name)
            for ax in fig.axes:
                self.assertEqual(len([l for l in ax.get_lines() if l.get_gid() == "joint"]), 3, name)
                limits = [l.get_ydata()[0] for l in ax.get_lines() if l.get_gid() == "limit"]
                self.assertIn(1.0, limits, name)
                low, high = ax.get_ylim()
                self.assertLessEqual(low, min(limits))
                self.assertGreater(high, 1.0)
            # the legs' joints share their roles: one key of them
            self.assertEqual([ax for ax in fig.axes if ax.get_legend() is not None], [], name)
            self.assertEqual([[t.get_text() for t in legend.get_texts()] for legend in fig.legends],
                             [list(JOINT_NAMES)], name)
            titles = [ax.get_title(loc="left") for ax in fig.axes if ax.get_title(loc="left")]
            self.assertEqual(titles, doc["legs"], name)

    def test_legs_of_different_joints_get_a_key_each(self):
        doc = with_joints(make_trot(40))
        doc["joints"]["names"][0] = "LF_abduction"  # LF's first joint is named unlike the others'
        fig = draw(figure_joints, doc)["joints.png"]
        self.assertClean(fig, "mixed names")
        keys = [[t.get_text() for t in ax.get_legend().get_texts()] for ax in fig.axes if ax.get_legend()]
        self.assertEqual(len(keys), len(doc["legs"]))
        self.assertEqual(keys[0][0], "LF_abduction")
        self.assertEqual(fig.legends, [])

    def test_the_title_names_the_joint_beyond_its_limit(self):
        within = draw(figure_joints, with_joints(make_trot(40), torque_scale=0.5))["joints.png"]
        self.assertIn("largest torque, within its limit", within._suptitle.get_text())
        beyond = draw(figure_joints, with_joints(make_trot(40), torque_scale=1.3))["joints.png"]
        text = beyond._suptitle.get_text()
        self.assertIn("beyond its limit", text)
        self.assertIn("torque", text)
        # the torque panel shows the excess: its top clears 1.3 times the effort
        top = max(ax.get_ylim()[1] for ax in beyond.axes)
        self.assertGreater(top, 1.3)

    def test_joints_go_to_legs_by_name_without_the_leg_index(self):
        doc = with_joints(make_trot(40), leg_index=False)
        joints = JointPlan(doc["joints"], doc["legs"])
        self.assertEqual([len(members) for members in joints.leg_joints], [3] * len(doc["legs"]))
        for leg, members in zip(doc["legs"], joints.leg_joints):
            self.assertTrue(all(joints.names[j].startswith(leg + "_") for j in members))

    def test_usage_puts_the_limits_at_zero_and_one(self):
        doc = with_joints(make_trot(40))
        joints = JointPlan(doc["joints"], doc["legs"])
        joints.q[0, 0], joints.q[1, 0] = LOWER[0], UPPER[0]
        use = joints.usage("q")
        self.assertAlmostEqual(use[0, 0], 0.0)
        self.assertAlmostEqual(use[1, 0], 1.0)
        joints.tau[0, 2] = -EFFORT[2]
        self.assertAlmostEqual(joints.usage("tau")[0, 2], 1.0)


if __name__ == "__main__":
    unittest.main()
