"""mpc_tracking.png and mpc_top_view.png on the drawn figures of a closed
loop of `kleg mpc` (the pushed quadruped): solve times of a millisecond
read on a log axis beside the deadline, the legends cover neither the
deadline nor the data, and the closed loop's centimetres of deviation show
in a panel of their own beside the open loop's metres.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import functools
import os
import subprocess
import tempfile
import unittest

import numpy as np

from test_figures_checks import overlapping_labels, renderer_of
from test_plot import EXAMPLES, KLEG, Capture
from kleg_figures import artists, inputs, mpc


@functools.lru_cache(maxsize=None)
def closed_loop():
    """mpc.csv and mpc.json of kleg mpc on the pushed quadruped, read back
    (run once for every test)."""
    out = os.path.join(tempfile.mkdtemp(prefix="kleg_figures_mpc_"), "mpc")
    result = subprocess.run([KLEG, "mpc", os.path.join(EXAMPLES, "quadruped_mpc.yaml"),
                             "--out", out, "--no-plots"], capture_output=True, text=True,
                            timeout=600)
    # 1: a tick missed its deadline or failed (a busy machine); the files are written all the same.
    if result.returncode not in (0, 1):
        raise AssertionError(f"kleg mpc: {result.stdout}{result.stderr}")
    return inputs.load_mpc(out)


def drawn(figure, columns, summary, name):
    capture = Capture()
    figure(columns, summary, capture)
    fig = capture.figures[name]
    return fig, renderer_of(fig)


class Tracking(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.columns, cls.summary = closed_loop()

    def draw(self):
        fig, renderer = drawn(mpc.figure_mpc_tracking, self.columns, self.summary,
                              "mpc_tracking.png")
        err_ax, time_ax = fig.axes
        return fig, renderer, err_ax, time_ax

    def test_solve_times_are_on_a_log_axis_that_holds_them_and_the_deadline(self):
        fig, _, _, time_ax = self.draw()
        self.assertEqual(time_ax.get_yscale(), "log")
        low, high = time_ax.get_ylim()
        solve = 1e3 * self.columns["solve_seconds"]
        deadline = 1e3 * self.summary["tick_seconds"]
        self.assertLessEqual(low, solve[solve > 0].min())
        self.assertGreaterEqual(high, max(solve.max(), deadline))
        self.assertLessEqual(high / low, 1e5, "the axis spans more decades than the data")
        # The median solve (about a millisecond) stands well off the bottom: not flattened.
        median = 1e3 * self.summary["solve_seconds"]["median"]
        share = (np.log10(median) - np.log10(low)) / (np.log10(high) - np.log10(low))
        self.assertGreater(share, 0.2)
        line = next(l for l in time_ax.lines if l.get_gid() == "deadline")
        self.assertTrue(np.allclose(line.get_ydata(), deadline))

    def test_the_legends_cover_neither_the_deadline_nor_the_data(self):
        fig, renderer, err_ax, time_ax = self.draw()
        self.assertEqual(artists.legends_over_lines(fig), [])
        for ax in (err_ax, time_ax):
            box = ax.get_legend().get_window_extent(renderer)
            self.assertFalse(box.overlaps(ax.get_window_extent(renderer)), ax.get_ylabel())
        self.assertEqual(artists.texts_outside(fig), [], "a legend leaves the figure")
        labels = [t.get_text() for t in time_ax.get_legend().get_texts()]
        self.assertIn(f"deadline {1e3 * self.summary['tick_seconds']:.0f} ms", labels)
        self.assertEqual(overlapping_labels(fig), [])


class TopView(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.columns, cls.summary = closed_loop()

    def test_a_panel_zooms_on_the_closed_loop_and_names_its_max_deviation(self):
        c = self.columns
        fig, _ = drawn(mpc.figure_mpc_top_view, c, self.summary, "mpc_top_view.png")
        self.assertEqual(len(fig.axes), 2)
        main, zoom = fig.axes
        deviation = np.hypot(c["com_x"] - c["planned_com_x"], c["com_y"] - c["planned_com_y"])
        open_loop = np.hypot(c["open_loop_com_x"] - c["planned_com_x"],
                             c["open_loop_com_y"] - c["planned_com_y"])
        self.assertGreater(open_loop.max(), 20 * deviation.max(), "no open loop to hide it")
        # On the true-scale panel the deviation is a few pixels; on the zoom, a large share of it.
        main_px = main.transData.transform([[0, 0], [0, deviation.max()]])
        zoom_px = zoom.transData.transform([[0, 0], [0, deviation.max()]])
        self.assertLess(abs(np.diff(main_px[:, 1]))[0], 0.05 * main.bbox.height)
        self.assertGreater(abs(np.diff(zoom_px[:, 1]))[0], 0.4 * zoom.bbox.height)
        gids = {line.get_gid() for line in zoom.lines}
        self.assertTrue({"zoom_plan", "zoom_closed_loop", "max_deviation"} <= gids)
        worst = next(line for line in zoom.lines if line.get_gid() == "max_deviation")
        (x0, x1), (y0, y1) = worst.get_xdata(), worst.get_ydata()
        self.assertAlmostEqual(np.hypot(x1 - x0, y1 - y0), deviation.max(), places=9)
        label = worst.get_label()
        self.assertIn(f"max deviation {100 * deviation.max():.1f} cm", label)
        self.assertIn(label, [t.get_text() for t in zoom.get_legend().get_texts()])
        # The open loop stays off the zoom: its limits hold the closed loop and the plan only.
        low, high = zoom.get_ylim()
        self.assertLess(high - low, 0.2 * np.ptp(c["open_loop_com_y"]))
        self.assertEqual(overlapping_labels(fig), [])
        self.assertEqual(artists.legends_over_lines(fig), [])


if __name__ == "__main__":
    unittest.main()
