"""layout.png on the drawn figure: a family of blocks is labelled with its
blocks' name and count ("foothold LF, 6 blocks"), not a pattern of stars;
every family is named, on its bar or in the side table; no two labels
overlap and none leaves the figure, for the layouts `kleg plan` writes (one,
two, four, six and eight legs) and a synthetic one.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import os
import re
import unittest

from test_figures_checks import overlapping_labels, renderer_of
from test_plot import Capture, make_layout, real_plan
from kleg_figures import artists, inputs, layout

EXAMPLES = ("quadruped_trot", "hexapod_tripod", "octopod_alternating", "biped_walk",
            "biped_turn", "hopper_hop")
READABLE_PT = 8.0  # the smallest font of the side table, as docs/outputs.md gives it
FAMILY = re.compile(r"^(?P<name>\S.*\S), (?P<count>\d+) blocks$")


def real_layout(example):
    _, folder = real_plan(example)
    path = os.path.join(folder, "layout.json")
    return inputs.check_layout(inputs.load_json(path), path)


def table_text(fig):
    found = [t for ax in fig.axes for t in ax.texts if t.get_gid() == "unlabelled_blocks"]
    return found[0].get_text() if found else ""


def drawn(doc):
    capture = Capture()
    layout.figure_layout(doc, capture)
    fig = capture.figures["layout.png"]
    return fig, renderer_of(fig)


def bar_labels(fig):
    """The block labels of the variable bar (x) and the constraint bar (y)."""
    _, vbar, cbar, _ = fig.axes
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
                    last_number = r"#?\d+(?=\D*$)"
                    self.assertEqual(re.sub(r"\s+", " ", re.sub(last_number, "", b["name"])).strip(),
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

    def test_every_family_is_named_on_its_bar_or_in_the_table(self):
        docs = [(example, real_layout(example)) for example in EXAMPLES]
        docs.append(("synthetic", make_layout(n_knots=81, legs=6)))
        for name, doc in docs:
            fig, _ = drawn(doc)
            on_bars, table = bar_labels(fig), table_text(fig)
            for kind in ("variables", "constraints"):
                blocks, families = layout.block_families(doc[kind])
                items = families if len(blocks) > layout.INDIVIDUAL_LABELS else \
                    [(b["name"], b["offset"], b["offset"] + b["size"]) for b in blocks]
                for label, start, end in items:
                    self.assertTrue(label in on_bars or f"  {label}:" in table,
                                    f"{name}: {kind} {label!r} is named nowhere")
            self.assertEqual(artists.texts_outside(fig), [], name)
            self.assertEqual(overlapping_labels(fig), [], name)
            table_font = [t.get_fontsize() for ax in fig.axes for t in ax.texts
                          if t.get_gid() == "unlabelled_blocks"]
            self.assertTrue(all(size >= READABLE_PT for size in table_font), name)

    def test_families_of_legs_with_numbers_stay_apart(self):
        doc = real_layout("hexapod_tripod")
        _, families = layout.block_families(doc["variables"])
        names = [label for label, _, _ in families if label.startswith("foothold")]
        self.assertEqual(names, [f"foothold {leg}, 5 blocks" for leg in
                                 ("L1", "R1", "L2", "R2", "L3", "R3")])
        self.assertIn("foothold R2, 5 blocks: 954–968", table_text(drawn(doc)[0]))

    def test_a_table_row_names_each_run_once_and_counts_the_rest(self):
        rows = layout.unlabelled_rows([("friction", 131, 291), ("initial state", 291, 300),
                                       ("friction", 501, 581), ("friction", 731, 811)])
        self.assertEqual(rows, ["friction: 131–290, 501–580, … (3\u00a0runs)", "initial state: 291–299"])
        lines = layout.table_lines([("variables", [f"v{i}" for i in range(10)]),
                                    ("constraints", ["c0"])], 8)
        self.assertEqual(lines, ["variables", *[f"  v{i}" for i in range(6)],
                                 "  … and 4 more (see layout.json)"])
        self.assertEqual(len(layout.table_lines([("variables", ["v0"]), ("constraints", ["c0"])],
                                                5)), 5)
        long_row = "force R phase, 2 blocks: 2397–2456, 2547–2606, … (3\u00a0runs)"
        self.assertEqual(layout.table_lines([("variables", [long_row])], 10),
                         ["variables", "  force R phase, 2 blocks: 2397–2456,",
                          "      2547–2606, … (3\u00a0runs)"])

    def test_a_name_of_numbers_only_still_reads(self):
        self.assertEqual(layout.family_name(layout.family_key("#3"), 4), "block, 4 blocks")
        self.assertEqual(layout.family_name(layout.family_key("force RF phase 12"), 7),
                         "force RF phase, 7 blocks")


if __name__ == "__main__":
    unittest.main()
