"""plan.gif on the frames it draws: every text reads at the GIF's own pixel
size, no two texts overlap, no text lies over the robot as it moves and the
robot stays in view, for plans of `kleg plan` with one, four, six and eight
legs and a gap; the legs start at the hips and the side view runs along the
path.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import math
import unittest

import numpy as np

from test_figures_checks import (all_texts, overlapping_labels, renderer_of, segment_hits_box,
                                 tick_labels)
from test_plot import arc_length, example_plan, expected_hips, make_trot, real_plan, turned
from kleg_figures import animation, artists, geometry
from kleg_figures.plan import Plan

MIN_FONT_PX = 9.0   # the smallest font a GIF frame may use, in its own pixels
EXAMPLES = ("quadruped_trot", "hopper_hop", "hexapod_tripod", "octopod_alternating", "gap_wide")


def moving_shapes(scene):
    """What moves in the frame, in display pixels: segments (legs, forces),
    points (feet, CoM) and boxes (the body)."""
    segments, points, boxes = [], [], []
    for axes, legs, forces, feet, body, box in scene.views:
        to_px = legs.axes.transData.transform
        for collection in (legs, forces):
            segments += [to_px(np.asarray(s, float)) for s in collection.get_segments()]
        points += list(to_px(feet.get_offsets()))
        points += list(to_px(np.asarray(body.get_xydata(), float)))
        boxes.append(box.get_window_extent())
    return segments, points, boxes


class AnimationFrames(unittest.TestCase):

    def frames(self, example):
        doc, _ = real_plan(example)
        plan = Plan(doc, doc.get("terrain"))
        fig, scene = animation.animation_figure(plan)
        for i in np.unique(np.linspace(0, plan.n - 1, 5).round().astype(int)):
            scene.update(i)
            yield fig, scene, renderer_of(fig), i

    def test_every_text_is_at_least_9_px_at_the_gifs_size(self):
        for example in EXAMPLES:
            fig, _, renderer, _ = next(self.frames(example))
            self.assertEqual(fig.canvas.get_width_height(), (960, 432))
            for text in all_texts(fig):
                size_px = text.get_fontsize() * fig.dpi / 72.0
                self.assertGreaterEqual(size_px, MIN_FONT_PX, f"{example}: {text.get_text()!r}")
                self.assertGreaterEqual(text.get_window_extent(renderer).height, MIN_FONT_PX,
                                        f"{example}: {text.get_text()!r}")

    def test_no_two_texts_overlap_and_every_text_is_in_the_frame(self):
        for example in EXAMPLES:
            fig, _, renderer, _ = next(self.frames(example))
            self.assertEqual(overlapping_labels(fig), [], example)
            self.assertEqual(artists.texts_outside(fig), [], example)
            for text in tick_labels(fig):
                box = text.get_window_extent(renderer)
                self.assertTrue(fig.bbox.contains(box.x0, box.y0) and fig.bbox.contains(box.x1, box.y1),
                                f"{example}: {text.get_text()!r} leaves the frame")

    def test_no_text_lies_over_the_robot_in_any_frame(self):
        for example in EXAMPLES:
            for fig, scene, renderer, i in self.frames(example):
                segments, points, boxes = moving_shapes(scene)
                for text in all_texts(fig):
                    box = text.get_window_extent(renderer)
                    where = f"{example}, knot {i}: {text.get_text()!r}"
                    self.assertFalse(any(segment_hits_box(s[0], s[1], box) for s in segments),
                                     f"{where} over a leg or a force")
                    self.assertFalse(any(box.contains(*p) for p in points), f"{where} over a foot")
                    self.assertFalse(any(box.overlaps(b) for b in boxes), f"{where} over the body")

    def test_the_feet_and_the_body_stay_in_view_in_every_frame(self):
        for example in EXAMPLES:
            for fig, scene, renderer, i in self.frames(example):
                for _, legs, _, feet, _, box in scene.views:
                    view = legs.axes.bbox
                    for x, y in legs.axes.transData.transform(feet.get_offsets()):
                        self.assertTrue(view.x0 <= x <= view.x1 and view.y0 <= y <= view.y1,
                                        f"{example}, knot {i}: a foot out of view")
                    body = box.get_window_extent(renderer)
                    self.assertTrue(view.x0 <= body.x0 and body.x1 <= view.x1 and
                                    view.y0 <= body.y0 and body.y1 <= view.y1,
                                    f"{example}, knot {i}: the body out of view")

    def test_the_legend_fits_the_frame_with_every_leg(self):
        fig, scene, renderer, _ = next(self.frames("octopod_alternating"))
        legend = scene.legend.get_window_extent(renderer)
        self.assertLessEqual(legend.width, fig.bbox.width)
        names = [t.get_text() for t in scene.legend.get_texts()]
        self.assertEqual(names[:8], ["L1", "R1", "L2", "R2", "L3", "R3", "L4", "R4"])


def scene_of(doc):
    plan = Plan(doc, doc.get("terrain"))
    fig, scene = animation.animation_figure(plan)
    return plan, fig, scene


class AnimationAlongThePath(unittest.TestCase):
    """The side view as side_view.png draws it: along the path, legs from the hips."""

    def test_legs_start_at_the_hips_in_both_views(self):
        for doc in (example_plan("biped_turn")[0], example_plan("hexapod_slope")[0], make_trot(40)):
            plan, _, scene = scene_of(doc)
            path = geometry.SidePath(plan)
            com, foot = np.asarray(doc["com"], float), np.asarray(doc["foot"], float)
            (_, side_legs, *_), (_, top_legs, *_) = scene.views
            for i in np.unique(np.linspace(0, plan.n - 1, 5).round().astype(int)):
                scene.update(i)
                hip = expected_hips(doc, i)
                side = np.asarray(side_legs.get_segments(), float)
                np.testing.assert_allclose(side[:, 0], path.view(hip), atol=1e-9)
                np.testing.assert_allclose(side[:, 1], path.view(foot[i]), atol=1e-9)
                top = np.asarray(top_legs.get_segments(), float)
                np.testing.assert_allclose(top[:, 0], hip[:, :2], atol=1e-9)
                np.testing.assert_allclose(top[:, 1], foot[i, :, :2], atol=1e-9)
                # not the CoM: the hips sit beside it
                self.assertGreater(np.linalg.norm(top[:, 0] - com[i, :2], axis=1).min(), 0.02,
                                   doc["scenario"])

    def test_a_walk_along_y_spreads_along_the_horizontal_axis(self):
        doc = turned(make_trot(40, with_terrain=False), math.pi / 2)
        plan, fig, scene = scene_of(doc)
        side = fig.axes[0]
        ref = np.asarray(doc["reference"]["com"])
        self.assertLess(np.ptp(ref[:, 0]), 0.3)                      # x hardly changes
        length = arc_length(ref[:, :2])[-1]
        com = np.asarray(doc["com"], float)
        where = []
        for i in (0, plan.n - 1):
            scene.update(i)
            body, feet = scene.views[0][4], scene.views[0][3]
            where.append((body.get_xdata()[0], np.asarray(feet.get_offsets())[:, 0].mean()))
        (com_0, feet_0), (com_1, feet_1) = where
        walked = arc_length(com[:, :2])[-1]
        self.assertAlmostEqual(com_1 - com_0, walked, delta=0.05 * walked)  # forward, at length
        self.assertGreater(feet_1 - feet_0, 0.8 * walked)
        self.assertGreater(np.ptp(side.get_xlim()), length)
        self.assertIn("along the reference path", side.get_xlabel())
        trace = next(line for line in side.lines if line.get_gid() != "ground")
        self.assertAlmostEqual(np.ptp(trace.get_xdata()), walked, delta=0.05 * walked)


if __name__ == "__main__":
    unittest.main()
