"""simulate.png on the Go2 trot planned and run by `kleg simulate`: every
panel draws what the files hold (the CoM's deviation, the base's rotation
from the plan recomputed from rotation matrices, the planned and measured
f_z), the swing feet carry no force where the figure shades them in the
air, the settle and a fall are marked, and no text or legend covers
another or the data. Only where kleg was built with MuJoCo (the
environment's KLEG_SIMULATE, set by CMake), as tests/tools/test_simulate.cpp.

Run: KLEG_SIMULATE=1 /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_simulate.py' -v
"""

import copy
import functools
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

from test_figures_checks import overlapping_labels
from test_plot import EXAMPLES, KLEG, Capture
from kleg_figures import artists, inputs, simulate

PLOT_SCRIPT = os.environ.get("KLEG_PLOT_SCRIPT") or os.path.join(
    os.path.dirname(__file__), "..", "..", "tools", "plot", "kleg_plot.py")


@functools.lru_cache(maxsize=None)
def simulated_folder():
    """The folder of kleg simulate on the Go2 trot (planned first), run once."""
    root = tempfile.mkdtemp(prefix="kleg_figures_simulate_")
    plan = os.path.join(root, "plan")
    for command in ([KLEG, "plan", os.path.join(EXAMPLES, "go2_trot.yaml"), "--out", plan, "--no-plots",
                     "--quiet"],
                    [KLEG, "simulate", os.path.join(plan, "solution.json"), "--no-plots"]):
        result = subprocess.run(command, capture_output=True, text=True, timeout=600)
        if result.returncode != 0:
            raise AssertionError(f"{' '.join(command)}: {result.stdout}{result.stderr}")
    return os.path.join(root, "plan", "simulate")


def drawn(run):
    capture = Capture()
    simulate.figure_simulate(*run, capture)
    fig = capture.figures["simulate.png"]
    fig.canvas.draw()
    return fig


def rotation_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


@unittest.skipUnless(os.environ.get("KLEG_SIMULATE"), "kleg is built without MuJoCo")
class SimulateFigure(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.loaded = inputs.load_simulate(simulated_folder())
        cls.columns, cls.summary, cls.solution = cls.loaded
        cls.fig = drawn(cls.loaded)
        cls.com_ax, cls.orientation_ax, cls.slip_ax, *cls.force_axes = cls.fig.axes

    def test_no_text_or_legend_covers_another_or_the_data(self):
        self.assertEqual(overlapping_labels(self.fig), [])
        self.assertEqual(artists.legends_over_lines(self.fig), [])
        self.assertEqual(artists.texts_outside(self.fig), [])
        for ax in (self.com_ax, self.slip_ax, self.force_axes[0]):
            self.assertEqual(artists.unlisted_lines(ax, ax.get_legend()), [], ax.get_ylabel())

    def test_the_com_panel_draws_the_deviation_and_its_largest_value(self):
        t = self.columns["time"]
        for line, axis in zip(self.com_ax.lines, "xyz"):
            expected = 100.0 * (self.columns[f"com_{axis}"] - self.columns[f"planned_com_{axis}"])
            np.testing.assert_allclose(line.get_ydata(), expected)
            np.testing.assert_allclose(line.get_xdata(), t)
        distance = self.com_ax.lines[3].get_ydata()
        planned = t >= 0.0
        self.assertAlmostEqual(distance[planned].max() / 100.0, self.summary["com_error_max"], delta=2e-3)

    def test_the_orientation_error_is_the_rotation_between_the_planned_and_simulated_bases(self):
        error = self.orientation_ax.lines[0].get_ydata()
        base = np.asarray(self.solution["joints"]["base"])
        times = np.asarray(self.solution["time"])
        for row in np.linspace(0, len(error) - 1, 25).astype(int):
            t = self.columns["time"][row]
            knot = int(np.argmin(np.abs(times - max(t, 0.0))))
            simulated = np.array([self.columns[f"base_q{c}"][row] for c in "xyzw"])
            relative = rotation_matrix(base[knot, 3:7]).T @ rotation_matrix(simulated / np.linalg.norm(simulated))
            angle = np.degrees(np.arccos(np.clip((np.trace(relative) - 1.0) / 2.0, -1.0, 1.0)))
            self.assertAlmostEqual(error[row], angle, delta=1e-4, msg=f"t = {t}")

    def test_each_force_panel_holds_the_planned_and_the_measured_vertical_force(self):
        force = np.asarray(self.solution["force"])
        for k, (ax, leg) in enumerate(zip(self.force_axes, self.solution["legs"])):
            self.assertIn(leg, ax.get_ylabel())
            measured, planned = ax.lines
            np.testing.assert_allclose(measured.get_ydata(), self.columns[f"force_{leg}_z"])
            np.testing.assert_allclose(planned.get_ydata()[:-1], force[:, k, 2])
            np.testing.assert_allclose(planned.get_xdata(), self.solution["time"])

    def test_the_feet_shaded_in_the_air_carry_no_measured_force(self):
        t = self.columns["time"]
        weight = self.solution["mass"] * 9.81
        for ax, leg in zip(self.force_axes, self.solution["legs"]):
            air = [(min(x for x, _ in p.get_xy()), max(x for x, _ in p.get_xy()))
                   for p in ax.patches if p.get_gid() == "air"]
            self.assertGreater(len(air), 5, leg)
            for start, end in air:
                middle = (t > start + 0.25 * (end - start)) & (t < end - 0.25 * (end - start))
                self.assertTrue(middle.any())
                self.assertLess(self.columns[f"force_{leg}_z"][middle].max(), 0.02 * weight,
                                f"{leg} from {start:.2f} to {end:.2f} s")

    def test_the_settle_is_shaded_before_the_plan_starts(self):
        t = self.columns["time"]
        self.assertLess(t[0], 0.0)
        for ax in self.fig.axes:
            settle = [p for p in ax.patches if p.get_gid() == "settle"]
            self.assertEqual(len(settle), 1, ax.get_ylabel())
            xs = [x for x, _ in settle[0].get_xy()]
            self.assertAlmostEqual(min(xs), t[0])
            self.assertAlmostEqual(max(xs), 0.0)

    def test_a_fall_is_marked_in_every_panel_and_the_title(self):
        summary = copy.deepcopy(self.summary)
        summary.update(fell=True, fall_time=1.25)
        fig = drawn((self.columns, summary, self.solution))
        for ax in fig.axes:
            marks = [line for line in ax.lines if line.get_gid() == "fall"]
            self.assertEqual(len(marks), 1, ax.get_ylabel())
            np.testing.assert_allclose(marks[0].get_xdata(), 1.25)
        self.assertIn("fell at t = 1.25 s", fig._suptitle.get_text())
        self.assertEqual(overlapping_labels(fig), [])


@unittest.skipUnless(os.environ.get("KLEG_SIMULATE"), "kleg is built without MuJoCo")
class SimulateFigureInput(unittest.TestCase):

    def plot(self, folder, *extra):
        return subprocess.run([sys.executable, PLOT_SCRIPT, "simulate", folder, "--out", folder, *extra],
                              capture_output=True, text=True, timeout=300)

    def copied_folder(self, recorded_solution):
        """simulate.csv and simulate.json in a new folder `simulate`, the json
        naming `recorded_solution` as the plan."""
        folder = os.path.join(tempfile.mkdtemp(prefix="kleg_figures_simulate_input_"), "simulate")
        os.makedirs(folder)
        source = simulated_folder()
        with open(os.path.join(source, "simulate.csv"), encoding="utf-8") as f, \
                open(os.path.join(folder, "simulate.csv"), "w", encoding="utf-8") as g:
            g.write(f.read())
        with open(os.path.join(source, "simulate.json"), encoding="utf-8") as f:
            summary = json.load(f)
        summary["solution"] = recorded_solution
        with open(os.path.join(folder, "simulate.json"), "w", encoding="utf-8") as f:
            json.dump(summary, f)
        return folder

    def test_a_plan_not_found_is_refused_in_one_line_and_can_be_given(self):
        folder = self.copied_folder("/nowhere/solution.json")
        result = self.plot(folder)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("key 'solution'", result.stderr)
        self.assertIn("--solution", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(folder, "simulate.png")))
        solution = os.path.join(os.path.dirname(simulated_folder()), "solution.json")
        result = self.plot(folder, "--solution", solution)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.isfile(os.path.join(folder, "simulate.png")))

    def test_a_plan_moved_with_its_folder_is_found_beside_it(self):
        folder = self.copied_folder("/where/it/was/planned/solution.json")
        with open(os.path.join(os.path.dirname(simulated_folder()), "solution.json"), encoding="utf-8") as f, \
                open(os.path.join(os.path.dirname(folder), "solution.json"), "w", encoding="utf-8") as g:
            g.write(f.read())
        result = self.plot(folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.isfile(os.path.join(folder, "simulate.png")))

if __name__ == "__main__":
    unittest.main()
