"""layout.png on the drawn figure: a family of blocks is labelled with its
blocks' name and count ("foothold LF, 6 blocks"), not a pattern of stars,
and no two labels overlap, for the layouts `kleg plan` writes (four, six
and eight legs) and a synthetic one.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import os
import re
import unittest

from test_figures_checks import overlapping_labels, renderer_of
from test_plot import Capture, make_layout, real_plan
from kleg_figures import inputs, layout

EXAMPLES = ("quadruped_trot", "hexapod_tripod", "octopod_alternating")
FAMILY = re.compile(r"^(?P<name>\S.*\S), (?P<count>\d+) blocks$")


def real_layout(example):
    _, folder = real_plan(example)
    path = os.path.join(folder, "layout.json")
    return inputs.check_layout(inputs.load_json(path), path)


def drawn(doc):
    capture = Capture()
    layout.figure_layout(doc, capture)
    fig = capture.figures["layout.png"]
    return fig, renderer_of(fig)


def bar_labels(fig):
    """The block labels of the variable bar (x) and the constraint bar (y)."""
    _, vbar, cbar = fig.axes
    return [t.get_text() for t in vbar.get_xticklabels() + cbar.get_yticklabels()]


class FamilyLabels(unittest.TestCase):

    def test_a_family_is_named_by_its_blocks_and_counted(self):
        doc = real_layout("quadruped_trot")
        self.assertIn("foothold LF, 6 blocks", bar_labels(drawn(doc)[0]))
        for kind in ("variables", "constraints"):
            blocks, families = layout.block_families(doc[kind])
            for label, start, end in families:
                self.assertNotIn("*", label)
                self.assertNotIn("#", label)
                match = FAMILY.match(label)
                if not match:   # a lone block keeps its own name
                    self.assertIn(label, [b["name"] for b in blocks])
                    continue
                members = [b for b in blocks if start <= b["offset"] < end]
                self.assertEqual(len(members), int(match["count"]), label)
                stem = match["name"]
                for b in members:
                    self.assertEqual(re.sub(r"\s+", " ", re.sub(r"#?\d+", "", b["name"])).strip(),
                                     stem, b["name"])

    def test_no_labels_overlap(self):
        docs = [(example, real_layout(example)) for example in EXAMPLES]
        docs.append(("synthetic", make_layout(n_knots=81, legs=6)))
        for name, doc in docs:
            fig, renderer = drawn(doc)
            labels = bar_labels(fig)
            self.assertGreater(len(labels), 5, name)
            self.assertFalse([t for t in labels if "*" in t], name)
            self.assertEqual(overlapping_labels(fig), [], name)

    def test_a_name_of_numbers_only_still_reads(self):
        self.assertEqual(layout.family_name(layout.family_key("#3"), 4), "block, 4 blocks")
        self.assertEqual(layout.family_name(layout.family_key("force RF phase 12"), 7),
                         "force RF phase, 7 blocks")


if __name__ == "__main__":
    unittest.main()
