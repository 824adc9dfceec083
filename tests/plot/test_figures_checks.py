"""Checks on a drawn figure's artists that kleg_figures.artists leaves to
its callers, shared by the tests of tests/figures_*: the texts of
artists.text_boxes and the tick labels together, a turned label's box
turned with it (its upright box is far wider than the label); and a
segment of a collection (legs, forces) through a box. The tests here show
that each check finds what it looks for and passes what is clear.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.abspath(os.path.join(HERE, "..", "..", "tools", "plot")))
from kleg_figures import artists, output  # noqa: E402

output.import_matplotlib()

OVERLAP_PX = artists.TOUCH  # [px] texts may touch by this much


def renderer_of(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def text_corners(text, renderer):
    """The four corners of a text's box in display pixels, turned with it.
    The upright box matplotlib reports around a turned text is wider than the
    text: it is the text's own box at no angle, turned about its anchor and
    moved to where the drawn one lies."""
    extent = text.get_window_extent(renderer)
    angle = text.get_rotation() % 180.0
    if min(angle % 90.0, 90.0 - angle % 90.0) < 1e-6:
        return np.array([[extent.x0, extent.y0], [extent.x1, extent.y0],
                         [extent.x1, extent.y1], [extent.x0, extent.y1]])
    rotation = text.get_rotation()
    text.set_rotation(0.0)
    flat = text.get_window_extent(renderer)
    text.set_rotation(rotation)
    anchor = np.asarray(text.get_transform().transform(text.get_unitless_position()))
    corners = np.array([[flat.x0, flat.y0], [flat.x1, flat.y0],
                        [flat.x1, flat.y1], [flat.x0, flat.y1]]) - anchor
    theta = np.radians(rotation)
    turn = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])
    corners = corners @ turn.T
    return corners - corners.min(axis=0) + [extent.x0, extent.y0]


def polygons_overlap(a, b, tolerance=OVERLAP_PX):
    """Whether two convex polygons overlap by more than `tolerance` pixels
    along every axis of their edges (the separating axis test)."""
    for poly in (a, b):
        for i in range(len(poly)):
            edge = poly[(i + 1) % len(poly)] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            norm = np.hypot(*axis)
            if norm == 0.0:
                continue
            pa, pb = a @ axis / norm, b @ axis / norm
            if min(pa.max(), pb.max()) - max(pa.min(), pb.min()) <= tolerance:
                return False
    return True


def undrawn_tick_labels(fig):
    """The tick labels matplotlib keeps but does not draw: those of ticks
    outside the axis' view (their positions are stale)."""
    hidden = set()
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            slack = 1e-9 * max(abs(lo), abs(hi), 1.0)
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                if not lo - slack <= tick.get_loc() <= hi + slack:
                    hidden.update((id(tick.label1), id(tick.label2)))
    return hidden


def tick_labels(fig):
    """The tick labels a figure draws."""
    renderer, hidden = renderer_of(fig), undrawn_tick_labels(fig)
    return [t for ax in fig.axes for axis in (ax.xaxis, ax.yaxis)
            for t in axis.get_ticklabels(which="both")
            if id(t) not in hidden and artists.is_drawn(t, renderer)]


def all_texts(fig):
    """Every text a figure draws, a legend's one by one and the tick labels."""
    from matplotlib.text import Text
    renderer, hidden = renderer_of(fig), undrawn_tick_labels(fig)
    return [t for t in fig.findobj(Text) if id(t) not in hidden and artists.is_drawn(t, renderer)]


def box_corners(box):
    return np.array([[box.x0, box.y0], [box.x1, box.y0], [box.x1, box.y1], [box.x0, box.y1]])


def overlapping_labels(fig):
    """The pairs (by their text) among the texts and legends of
    artists.text_boxes and the drawn tick labels whose boxes overlap, each
    text's box turned with it."""
    renderer = renderer_of(fig)
    items = artists.text_boxes(fig) + [(t, None) for t in tick_labels(fig)]
    shapes = [box_corners(box) if hasattr(artist, "get_texts") else text_corners(artist, renderer)
              for artist, box in items]
    names = ["legend" if hasattr(a, "get_texts") else a.get_text() for a, _ in items]
    return [(names[i], names[j])
            for i in range(len(items)) for j in range(i + 1, len(items))
            if polygons_overlap(shapes[i], shapes[j])]


def segment_hits_box(p, q, box):
    """Whether the segment p-q (display pixels) passes through the box
    (Liang-Barsky clipping)."""
    t0, t1 = 0.0, 1.0
    d = q - p
    for delta, low, high, start in ((d[0], box.x0, box.x1, p[0]), (d[1], box.y0, box.y1, p[1])):
        if abs(delta) < 1e-12:
            if start < low or start > high:
                return False
            continue
        a, b = (low - start) / delta, (high - start) / delta
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
        if t0 > t1:
            return False
    return True


class TextOverlap(unittest.TestCase):

    def figure(self):
        fig = output.new_figure((4.0, 3.0), 100)
        return fig, fig.add_subplot(1, 1, 1)

    def test_texts_and_tick_labels_on_one_spot_overlap_and_apart_do_not(self):
        fig, ax = self.figure()
        ax.set_xlim(0, 1)
        ax.set_xticks([0.5], ["a tick label"])
        ax.set_yticks([])
        ax.text(0.2, 0.5, "first label", transform=ax.transAxes)
        ax.text(0.25, 0.5, "second label", transform=ax.transAxes)
        ax.text(0.2, 0.8, "far away", transform=ax.transAxes)
        self.assertEqual(overlapping_labels(fig), [("first label", "second label")])
        ax.text(0.5, -0.03, "under the axis", transform=ax.transAxes, ha="center", va="top")
        self.assertIn(("under the axis", "a tick label"), overlapping_labels(fig))

    def test_turned_tick_labels_side_by_side_do_not_overlap_though_their_upright_boxes_do(self):
        fig, ax = self.figure()
        ax.set_xlim(0, 1)
        ax.set_yticks([])
        ax.set_xticks([0.1, 0.18, 0.26], [f"a long turned label {j}" for j in range(3)],
                      rotation=40, rotation_mode="anchor", ha="right")
        renderer = renderer_of(fig)
        upright = [t.get_window_extent(renderer) for t in tick_labels(fig)]
        self.assertEqual(len(upright), 3)
        self.assertTrue(upright[0].overlaps(upright[1]))
        self.assertEqual(overlapping_labels(fig), [])
        ax.set_xticks([0.1, 0.105], ["a long turned label 0", "a long turned label x"],
                      rotation=40, rotation_mode="anchor", ha="right")
        self.assertEqual(overlapping_labels(fig), [("a long turned label 0", "a long turned label x")])

    def test_tick_labels_out_of_view_are_not_drawn(self):
        fig, ax = self.figure()
        ax.plot([0, 1], [0, 1])
        ax.set_xticks([-1.0, 0.5, 2.0])
        ax.set_xlim(0, 1)
        renderer_of(fig)
        self.assertEqual([t.get_text() for t in tick_labels(fig) if t in ax.get_xticklabels()],
                         [ax.get_xticklabels()[1].get_text()])

    def test_the_corners_of_a_turned_text_lie_in_its_upright_box(self):
        fig, ax = self.figure()
        for mode in ("anchor", "default"):
            t = ax.text(0.5, 0.5, "turned", rotation=30, rotation_mode=mode, ha="right",
                        transform=ax.transAxes)
            renderer = renderer_of(fig)
            corners, box = text_corners(t, renderer), t.get_window_extent(renderer)
            self.assertAlmostEqual(corners[:, 0].min(), box.x0, delta=0.5)
            self.assertAlmostEqual(corners[:, 0].max(), box.x1, delta=1.0)
            self.assertAlmostEqual(corners[:, 1].max(), box.y1, delta=1.0)


class SegmentThroughBox(unittest.TestCase):

    def test_a_segment_crossing_the_box_with_no_vertex_in_it_is_found(self):
        from matplotlib.transforms import Bbox
        box = Bbox([[10, 10], [20, 20]])
        self.assertTrue(segment_hits_box(np.array([0.0, 15.0]), np.array([30.0, 15.0]), box))
        self.assertFalse(segment_hits_box(np.array([0.0, 25.0]), np.array([30.0, 25.0]), box))
        self.assertFalse(segment_hits_box(np.array([0.0, 0.0]), np.array([5.0, 30.0]), box))


if __name__ == "__main__":
    unittest.main()
