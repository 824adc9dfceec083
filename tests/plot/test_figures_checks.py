"""Checks on a drawn figure's artists, shared by the tests of tests/plot:
texts whose boxes overlap (turned with the text, not the upright box around
it), and a legend box that covers plotted lines. The tests here show that
each check finds what it looks for and passes what is clear.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.abspath(os.path.join(HERE, "..", "..", "tools", "plot")))
from kleg_figures import output  # noqa: E402

output.import_matplotlib()

OVERLAP_PX = 1.0  # [px] texts may touch by this much: antialiased edges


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


def visible_texts(texts):
    return [t for t in texts if t.get_visible() and t.get_text().strip()]


def overlapping_texts(texts, renderer):
    """The pairs of texts (by their strings) whose boxes overlap."""
    texts = visible_texts(texts)
    corners = [text_corners(t, renderer) for t in texts]
    return [(texts[i].get_text(), texts[j].get_text())
            for i in range(len(texts)) for j in range(i + 1, len(texts))
            if polygons_overlap(corners[i], corners[j])]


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


def all_texts(fig):
    """Every text a figure draws: titles, labels, tick labels, legends, annotations."""
    from matplotlib.text import Text
    hidden = undrawn_tick_labels(fig)
    return visible_texts(t for t in fig.findobj(Text) if id(t) not in hidden)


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


def lines_under(box, lines):
    """The labels of the lines (Line2D) with a drawn segment or point in the box."""
    hit = []
    for line in lines:
        if not line.get_visible():
            continue
        xy = line.get_transform().transform(np.asarray(line.get_xydata(), float))
        xy = xy[np.isfinite(xy).all(axis=1)]
        if len(xy) == 1:
            inside = box.contains(*xy[0])
        else:
            inside = any(segment_hits_box(xy[i], xy[i + 1], box) for i in range(len(xy) - 1))
        if inside:
            hit.append(line.get_label())
    return hit


class TextOverlap(unittest.TestCase):

    def figure(self):
        fig = output.new_figure((4.0, 3.0), 100)
        return fig, fig.add_subplot(1, 1, 1)

    def test_texts_on_one_spot_overlap_and_apart_do_not(self):
        fig, ax = self.figure()
        a = ax.text(0.2, 0.5, "first label", transform=ax.transAxes)
        b = ax.text(0.25, 0.5, "second label", transform=ax.transAxes)
        c = ax.text(0.2, 0.1, "far away", transform=ax.transAxes)
        renderer = renderer_of(fig)
        self.assertEqual(overlapping_texts([a, b, c], renderer), [("first label", "second label")])

    def test_turned_texts_side_by_side_do_not_overlap_though_their_upright_boxes_do(self):
        fig, ax = self.figure()
        texts = [ax.text(0.1 + 0.08 * j, 0.3, f"a long turned label {j}", rotation=40,
                         rotation_mode="anchor", transform=ax.transAxes) for j in range(3)]
        renderer = renderer_of(fig)
        upright = [t.get_window_extent(renderer) for t in texts]
        self.assertTrue(upright[0].overlaps(upright[1]))
        self.assertEqual(overlapping_texts(texts, renderer), [])
        crowded = ax.text(0.1 + 0.005, 0.3 + 0.01, "a long turned label x", rotation=40,
                          rotation_mode="anchor", transform=ax.transAxes)
        self.assertEqual(overlapping_texts([texts[0], crowded], renderer_of(fig)),
                         [("a long turned label 0", "a long turned label x")])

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


class LegendOverData(unittest.TestCase):

    def test_a_line_through_the_legend_is_found_and_one_beside_it_is_not(self):
        fig = output.new_figure((4.0, 3.0), 100)
        ax = fig.add_subplot(1, 1, 1)
        ax.plot([0, 1], [0.9, 0.9], label="under")
        ax.plot([0, 1], [0.1, 0.1], label="clear")
        ax.set_ylim(0, 1)
        legend = ax.legend(loc="upper right")
        renderer_of(fig)
        box = legend.get_window_extent()
        self.assertEqual(lines_under(box, ax.lines), ["under"])

    def test_a_segment_crossing_the_box_with_no_vertex_in_it_is_found(self):
        from matplotlib.transforms import Bbox
        box = Bbox([[10, 10], [20, 20]])
        self.assertTrue(segment_hits_box(np.array([0.0, 15.0]), np.array([30.0, 15.0]), box))
        self.assertFalse(segment_hits_box(np.array([0.0, 25.0]), np.array([30.0, 25.0]), box))
        self.assertFalse(segment_hits_box(np.array([0.0, 0.0]), np.array([5.0, 30.0]), box))


if __name__ == "__main__":
    unittest.main()
