"""plan.gif on the frames it draws: every text reads at the GIF's own pixel
size, no two texts overlap, and no text lies over the robot as it moves, for
plans of `kleg plan` with one, four, six and eight legs and a gap.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import unittest

import numpy as np

from test_figures_checks import (all_texts, overlapping_labels, renderer_of, segment_hits_box,
                                 tick_labels)
from test_plot import real_plan
from kleg_figures import animation, artists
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

    def test_the_legend_fits_the_frame_with_every_leg(self):
        fig, scene, renderer, _ = next(self.frames("octopod_alternating"))
        legend = scene.legend.get_window_extent(renderer)
        self.assertLessEqual(legend.width, fig.bbox.width)
        names = [t.get_text() for t in scene.legend.get_texts()]
        self.assertEqual(names[:8], ["L1", "R1", "L2", "R2", "L3", "R3", "L4", "R4"])


if __name__ == "__main__":
    unittest.main()
