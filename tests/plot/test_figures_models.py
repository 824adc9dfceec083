"""models.png's objective terms on the drawn figure: the log axis spans the
meaningful decades, not down to a 1e-13 left by the solver; every bar is
labelled with its value; and no two texts of the figure overlap. On the
three models of `kleg compare --models` and on synthetic terms.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -p 'test_figures_*.py' -v
"""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

from test_figures_checks import overlapping_labels, renderer_of
from test_plot import EXAMPLES, KLEG, Capture, real_plan
from kleg_figures import models
from kleg_figures.plan import Plan

MODELS = ("point_mass", "centroidal", "rigid_body")


def compared_models():
    """The plans of kleg compare --models on the default trot."""
    out = os.path.join(tempfile.mkdtemp(prefix="kleg_figures_models_"), "cmp")
    result = subprocess.run([KLEG, "compare", os.path.join(EXAMPLES, "quadruped_trot.yaml"),
                             "--models", ",".join(MODELS), "--out", out, "--no-plots"],
                            capture_output=True, text=True, timeout=300)
    if result.returncode != 0:
        raise AssertionError(f"kleg compare: {result.stdout}{result.stderr}")
    docs = []
    for name in MODELS:
        with open(os.path.join(out, name, "solution.json"), encoding="utf-8") as f:
            docs.append(json.load(f))
    return docs


def draw_models(docs, labels):
    capture = Capture()
    models.figure_models([Plan(doc, None) for doc in docs], list(labels), capture)
    fig = capture.figures["models.png"]
    return fig, fig.axes[-1], renderer_of(fig)


def value_labels(bars):
    return [t for t in bars.texts if t.get_gid() == "term_value"]


class ObjectiveTerms(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.docs = compared_models()

    def test_the_log_axis_spans_six_decades_under_the_largest_term(self):
        terms = [v for doc in self.docs for v in doc["objective_terms"].values()]
        self.assertLess(min(v for v in terms if v > 0), 1e-9, "no tiny term left to hide")
        fig, bars, _ = draw_models(self.docs, MODELS)
        self.assertEqual(bars.get_xscale(), "log")
        top = 10.0 ** np.floor(np.log10(max(terms)))
        left, right = bars.get_xlim()
        self.assertAlmostEqual(np.log10(left), np.log10(top) - models.LOG_DECADES)
        self.assertGreater(right, max(terms))
        # The tiny term reads as below the floor, and its bar has no length.
        point_mass = self.docs[0]["objective_terms"]
        tiny = [name for name, v in point_mass.items() if 0 < v < left]
        self.assertTrue(tiny)
        texts = [t.get_text() for t in value_labels(bars)]
        self.assertIn(f"< 1e{round(np.log10(left))}", texts)

    def test_every_bar_carries_its_value_at_its_end(self):
        fig, bars, _ = draw_models(self.docs, MODELS)
        names = [t.get_text() for t in bars.get_yticklabels()]
        labels = value_labels(bars)
        self.assertEqual(len(labels), len(names) * len(MODELS))
        floor = bars.get_xlim()[0]
        patches = [p for p in bars.patches if p.get_gid() == "objective"]
        self.assertEqual(len(patches), len(labels))
        for j, doc in enumerate(self.docs):
            for r, name in enumerate(names):
                label = labels[j * len(names) + r]
                patch = patches[j * len(names) + r]
                value = doc["objective_terms"].get(name)
                text = label.get_text()
                if value is None:
                    self.assertEqual(text, "none")
                elif value == 0.0:
                    self.assertEqual(text, "0")
                elif value < floor:
                    self.assertTrue(text.startswith("< "), text)
                else:
                    self.assertAlmostEqual(float(text), value, delta=5e-3 * value)
                    self.assertAlmostEqual(patch.get_x() + patch.get_width(), value, delta=1e-9 * value)
                self.assertAlmostEqual(label.xy[0], patch.get_x() + patch.get_width())
                self.assertAlmostEqual(label.xy[1], patch.get_y() + 0.5 * patch.get_height())

    def test_no_two_texts_of_the_figure_overlap(self):
        fig, bars, renderer = draw_models(self.docs, MODELS)
        self.assertEqual(overlapping_labels(fig), [])
        # Nor leave the figure: the largest value's label stays inside the axes.
        box = bars.get_window_extent(renderer)
        for label in value_labels(bars):
            self.assertLessEqual(label.get_window_extent(renderer).x1, box.x1 + 1.0, label.get_text())

    def test_close_terms_on_a_linear_axis_are_labelled_too(self):
        doc, _ = real_plan("quadruped_trot")
        many = []
        for j in range(5):   # five models of eight terms each, all within a factor 10
            d = json.loads(json.dumps(doc))
            d["objective_terms"] = {f"term {r}": 1.0 + r + 0.3 * j for r in range(8)}
            many.append(d)
        labels = [f"model {j}" for j in range(5)]
        fig, bars, renderer = draw_models(many, labels)
        self.assertEqual(bars.get_xscale(), "linear")
        self.assertEqual(len(value_labels(bars)), 40)
        self.assertEqual(overlapping_labels(fig), [])
        self.assertIn("9.2", [t.get_text() for t in value_labels(bars)])


if __name__ == "__main__":
    unittest.main()
