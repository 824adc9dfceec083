"""Swing feet in the figures: every view that draws feet draws them at the
knots, an air foot where solution.json's `swing` puts it and knot N included,
on the stairs with `robot.swing: optimized`; the side and top views outline
the reach box of the swing foot farthest out of it, where the scenario puts
the box, and its excursion is the one kleg's summary gives; a bad --scenario
is refused in one line.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import math
import os
import re
import unittest

import numpy as np

from test_plot import Capture, PlotTestCase, draw, real_plan, run_script
from kleg_figures import animation, output, side_view, timeline, top_view
from kleg_figures.geometry import SidePath
from kleg_figures.plan import Plan
from kleg_figures.scenario import load_scenario_legs

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "..", "examples")
# kleg-ipm does not converge on the stairs with optimized swings yet: Ipopt does.
OPTIMIZED_STAIRS = ("stairs", "--set", "robot.swing=optimized", "--solver", "ipopt")


def scenario(example):
    return os.path.join(EXAMPLES, example + ".yaml")


def knot_feet(doc):
    """[N+1][K][3] the feet at the knots as docs/outputs.md defines them:
    `swing` in the air, else the foothold of `foot` (knot N: the last
    interval's), and [N+1][K] where a leg is in the air."""
    foot = np.asarray(doc["foot"], float)
    n, k = foot.shape[:2]
    air = np.array([[p is not None for p in row] for row in doc["swing"]])
    feet = np.array([[doc["swing"][i][leg] if air[i, leg] else foot[min(i, n - 1), leg]
                      for leg in range(k)] for i in range(n + 1)], float)
    return feet, air


def yaw_rotation(yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def farthest_out(doc, legs):
    """(knot, leg, distance) of the foot in the air away from its lift-off
    knot that lies farthest beyond its box r ± b about the CoM, turned by the
    reference yaw (docs/model.md, optimized swings)."""
    feet, air = knot_feet(doc)
    com, yaw = np.asarray(doc["com"], float), doc["reference"]["yaw"]
    best = None
    for i, leg in zip(*np.nonzero(air)):
        if i > 0 and not air[i - 1, leg]:
            continue  # lift-off: still on the foothold
        q = yaw_rotation(yaw[i]).T @ (feet[i, leg] - com[i])
        out = float((np.abs(q - legs[leg]["nominal"]) - legs[leg]["range"]).max())
        if best is None or out > best[2]:
            best = (int(i), int(leg), out)
    return best


def box_corners(doc, legs, i, leg):
    signs = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)], float)
    r, b = np.asarray(legs[leg]["nominal"]), np.asarray(legs[leg]["range"])
    return np.asarray(doc["com"][i]) + (r + signs * b) @ yaw_rotation(doc["reference"]["yaw"][i]).T


class SwingFeetInEveryView(unittest.TestCase):
    """Optimized swings on the stairs: the points each view draws at the air
    knots are `swing`'s, in contact the footholds, knot N included."""

    @classmethod
    def setUpClass(cls):
        cls.doc, _ = real_plan(*OPTIMIZED_STAIRS)
        cls.plan = Plan(cls.doc, cls.doc["terrain"])
        cls.feet, cls.air = knot_feet(cls.doc)
        cls.n = len(cls.doc["time"]) - 1

    def test_the_plan_has_air_knots_and_their_feet_are_not_the_interval_feet(self):
        self.assertGreater(self.air.sum(), 50)
        np.testing.assert_allclose(self.plan.feet, self.feet, atol=1e-12)
        np.testing.assert_array_equal(self.plan.in_air, self.air)

    def test_side_view_draws_swing_at_the_knots(self):
        ax = draw(side_view.figure_side_view, self.doc)["side_view.png"].axes[0]
        expected = SidePath(self.plan).view(self.feet)
        for leg, name in enumerate(self.doc["legs"]):
            line = next(li for li in ax.lines if li.get_label() == side_view.foot_label(name))
            xy = np.column_stack(line.get_data())
            self.assertEqual(len(xy), self.n + 1, name)            # knot N too
            np.testing.assert_allclose(xy[self.air[:, leg]], expected[self.air[:, leg], leg],
                                       atol=1e-9, err_msg=name)
            np.testing.assert_allclose(xy, expected[:, leg], atol=1e-9, err_msg=name)

    def test_top_view_draws_swing_at_the_knots(self):
        ax = draw(top_view.figure_top_view, self.doc)["top_view.png"].axes[0]
        paths = [li for li in ax.lines if li.get_gid() == "foot_path"]
        self.assertEqual(len(paths), len(self.doc["legs"]))
        for leg, line in enumerate(paths):
            xy = np.column_stack(line.get_data())
            self.assertEqual(len(xy), self.n + 1)
            np.testing.assert_allclose(xy[self.air[:, leg]], self.feet[self.air[:, leg], leg, :2], atol=1e-12)

    def test_feet_figure_draws_swing_at_the_knot_times(self):
        fig = draw(timeline.figure_feet, self.doc)["feet.png"]
        k = len(self.doc["legs"])
        t = np.asarray(self.doc["time"])
        for a in range(3):
            for leg in range(k):
                ax = fig.axes[a * k + leg]
                line = next(li for li in ax.lines if li.get_gid() == "foot")
                x, y = (np.asarray(v, float) for v in line.get_data())
                np.testing.assert_allclose(x, t)
                np.testing.assert_allclose(y[self.air[:, leg]], self.feet[self.air[:, leg], leg, a], atol=1e-12)
                np.testing.assert_allclose(y, self.feet[:, leg, a], atol=1e-12)

    def test_animation_puts_the_feet_at_swing_up_to_knot_n(self):
        fig = output.new_figure(animation.GIF_SIZE, animation.GIF_DPI)
        scene = animation.AnimationScene(self.plan, *fig.subplots(1, 2))
        side = SidePath(self.plan).view(self.feet)
        knots = sorted({*np.flatnonzero(self.air.any(axis=1))[::7], self.n})
        for i in knots:
            scene.update(i)
            (_, _, _, side_feet, _, _), (_, _, _, top_feet, _, _) = scene.views
            np.testing.assert_allclose(side_feet.get_offsets(), side[i], atol=1e-9, err_msg=f"knot {i}")
            np.testing.assert_allclose(top_feet.get_offsets(), self.feet[i, :, :2], atol=1e-12)


class ReachBoxInTheViews(PlotTestCase):
    """The reach box of the swing foot farthest out, at its knot."""

    @classmethod
    def setUpClass(cls):
        cls.plans = {}
        for example, extra in (("gap_wide", ()), ("stairs", OPTIMIZED_STAIRS[1:])):
            doc, folder = real_plan(example, *extra)
            cls.plans[example] = (doc, folder, load_scenario_legs(scenario(example), doc["legs"]))

    def box_patch(self, ax):
        boxes = [p for p in ax.patches if p.get_gid() == "reach_box"]
        self.assertEqual(len(boxes), 1)
        return boxes[0]

    def test_the_box_lies_where_the_scenario_puts_it(self):
        for example, (doc, _, legs) in self.plans.items():
            plan = Plan(doc, doc["terrain"], legs)
            i, leg, _ = farthest_out(doc, legs)
            corners = box_corners(doc, legs, i, leg)
            feet, _ = knot_feet(doc)
            for name, figure, project in (
                    ("side_view.png", side_view.figure_side_view, SidePath(plan).view),
                    ("top_view.png", top_view.figure_top_view, lambda p: np.asarray(p)[..., :2])):
                ax = draw_plan(figure, plan).axes[0]
                outline = self.box_patch(ax).get_xy()
                seen = project(corners)
                np.testing.assert_allclose(outline.min(axis=0), seen.min(axis=0), atol=1e-9,
                                           err_msg=f"{example} {name}")
                np.testing.assert_allclose(outline.max(axis=0), seen.max(axis=0), atol=1e-9,
                                           err_msg=f"{example} {name}")
                self.assertIn(f"{doc['legs'][leg]} at {doc['time'][i]:.2f} s",
                              self.box_patch(ax).get_label())
                mark = next(li for li in ax.lines if li.get_gid() == "reach_foot")
                np.testing.assert_allclose(np.ravel(mark.get_data()), project(feet[i, leg]), atol=1e-9)

    def test_the_farthest_foot_is_the_one_the_summary_names(self):
        line = re.compile(r"swing feet \((?P<mode>\w+)\), (?P<knots>\d+) knots: (?:inside the reach box by at "
                          r"least (?P<inside>\S+) m|up to (?P<beyond>\S+) m beyond the reach box) "
                          r"\((?P<leg>\w+), t = (?P<t>\S+) s\)")
        for example, (doc, folder, legs) in self.plans.items():
            with open(os.path.join(folder, "summary.txt"), encoding="utf-8") as f:
                found = line.search(f.read())
            self.assertIsNotNone(found, example)
            from kleg_figures.reach import farthest_swing, swing_knots
            plan = Plan(doc, doc["terrain"], legs)
            i, leg, out = farthest_swing(plan)
            self.assertEqual(int(swing_knots(plan).sum()), int(found["knots"]), example)
            self.assertEqual(doc["legs"][leg], found["leg"], example)
            self.assertAlmostEqual(doc["time"][i], float(found["t"]), places=6)
            stated = -float(found["inside"]) if found["inside"] else float(found["beyond"])
            # %.3g of the distance rounded to the nanometre
            self.assertAlmostEqual(out, stated, delta=abs(stated) * 5e-3 + 1e-9)

    def test_every_plan_brings_its_boxes(self):
        for example, (doc, _, legs) in self.plans.items():
            self.assertEqual([(leg["nominal"], leg["range"]) for leg in doc["reach"]],
                             [(leg["nominal"], leg["range"]) for leg in legs], example)
            for name, figure in (("side_view.png", side_view.figure_side_view),
                                 ("top_view.png", top_view.figure_top_view)):
                self.box_patch(draw(figure, doc)[name].axes[0])

    def test_the_boxes_of_a_plan_are_those_it_was_planned_with(self):
        doc, _ = real_plan("gap_wide", "--set", "robot.legs.1.range=[0.16,0.1,0.1]")
        self.assertEqual(doc["reach"][1]["range"], [0.16, 0.1, 0.1])

    def test_no_box_without_the_legs_boxes(self):
        doc, _, _ = self.plans["gap_wide"]
        doc = {key: value for key, value in doc.items() if key != "reach"}
        for name, figure in (("side_view.png", side_view.figure_side_view),
                             ("top_view.png", top_view.figure_top_view)):
            ax = draw(figure, doc)[name].axes[0]
            self.assertEqual([p for p in ax.patches if p.get_gid() == "reach_box"], [])

    def test_a_robot_read_from_its_urdf_brings_its_boxes(self):
        doc, _, legs = self.plans["gap_wide"]
        doc = {key: value for key, value in doc.items() if key != "reach"}
        doc["robot"] = {"legs": [dict(leg, frame="foot", foot_radius=0.0, max_normal_force=None) for leg in legs]}
        self.box_patch(draw(side_view.figure_side_view, doc)["side_view.png"].axes[0])

    def test_the_script_draws_the_box_of_scenario(self):
        doc, folder, _ = self.plans["gap_wide"]
        out = os.path.join(self.tmp, "plots")
        result = run_script(os.path.join(folder, "solution.json"), "--scenario", scenario("gap_wide"),
                            "--out", out, "--only", "side_view")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertGoodPng(os.path.join(out, "side_view.png"))

    def expect_refused(self, yaml_text, where, key):
        doc, folder, _ = self.plans["gap_wide"]
        bad = os.path.join(self.tmp, "bad.yaml")
        with open(bad, "w", encoding="utf-8") as f:
            f.write(yaml_text)
        out = os.path.join(self.tmp, "plots")
        result = run_script(os.path.join(folder, "solution.json"), "--scenario", bad, "--out", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(bad if where is None else f"{bad}:{where}:", lines[0])
        if key:
            self.assertIn(f"'{key}'", lines[0])
        self.assertFalse(os.path.isdir(out) and os.listdir(out), "figures written from a bad scenario")

    def test_a_bad_scenario_is_refused_naming_file_line_and_key(self):
        legs = ("robot:\n  legs:\n"
                "    - {name: LF, nominal: [0.35, 0.2, -0.45], range: [0.15, 0.1, 0.1]}\n"
                "    - {name: RF, nominal: [0.35, -0.2, -0.45], range: [0.15, 0.1, 0.1]}\n"
                "    - {name: LH, nominal: [-0.35, 0.2, -0.45], range: [0.15, 0.1, 0.1]}\n")
        self.expect_refused(legs + "    - {name: RH, nominal: [-0.35, -0.2], range: [0.15, 0.1, 0.1]}\n",
                            6, "robot.legs.3.nominal")
        self.expect_refused(legs + "    - {name: RH, nominal: [-0.35, -0.2, -0.45], range: [0.15, -0.1, 0.1]}\n",
                            6, "robot.legs.3.range")
        self.expect_refused(legs + "    - {name: RH, nominal: [-0.35, -0.2, -0.45], range: [a, 0.1, 0.1]}\n",
                            6, "robot.legs.3.range")
        self.expect_refused(legs + "    - {name: RH, nominal: [-0.35, -0.2, -0.45]}\n", 6, "robot.legs.3.range")
        self.expect_refused(legs, 3, "robot.legs")                                 # three legs of four
        self.expect_refused("robot: {mass: 30}\n", 1, "robot.legs")
        self.expect_refused("task: {goal: [1, 0]}\n", 1, "robot")
        self.expect_refused("robot: [\n", None, None)                               # not YAML


def draw_plan(figure, plan):
    """The figure figure(plan, writer) draws, kept instead of saved."""
    capture = Capture()
    figure(plan, capture)
    return next(iter(capture.figures.values()))


if __name__ == "__main__":
    unittest.main()
