"""models.png: the plans of one scenario under several models."""

import numpy as np

from .output import margins, new_figure
from .timeline import ensure_span


MODEL_STYLES = ({"ls": "-", "lw": 2.0}, {"ls": "--", "lw": 1.7}, {"ls": ":", "lw": 2.0},
                {"ls": "-.", "lw": 1.6})
MODEL_COLORS = ("#2c3e50", "#c0392b", "#2c6fbb", "#27864a", "#8e44ad", "#d35400")


def figure_models(plans, labels, writer):
    """models.png: the plans of one scenario under several models, side by side:
    CoM, linear and angular momentum per axis, and the objective terms."""
    fig = new_figure((14.0, 8.0))
    grid = fig.add_gridspec(3, 4, width_ratios=[1, 1, 1, 0.9],
                            **margins(left=0.055, right=0.985, top=0.86,
                                      hspace=0.14, wspace=0.32))
    rows = (("com", "c", "m"), ("lin_mom", "l", "kg·m/s"), ("ang_mom", "k", "kg·m²/s"))
    first = None
    for r, (key, symbol, unit) in enumerate(rows):
        for a in range(3):
            ax = fig.add_subplot(grid[r, a], sharex=first)
            first = first or ax
            for j, (plan, label) in enumerate(zip(plans, labels)):
                ax.plot(plan.t, getattr(plan, key)[:, a], label=label,
                        color=MODEL_COLORS[j % len(MODEL_COLORS)],
                        **MODEL_STYLES[j % len(MODEL_STYLES)])
            ax.set_ylabel(f"${symbol}_{'xyz'[a]}$ [{unit}]")
            ensure_span(ax, 1e-2 if r < 2 else 1e-3)
            ax.tick_params(labelbottom=r == 2)
            if r == 2:
                ax.set_xlabel("time [s]")
    bars = fig.add_subplot(grid[:, 3])
    terms = []
    for plan in plans:
        terms += [t for t in plan.objective_terms if t not in terms]
    width = 0.8 / max(len(plans), 1)
    y = np.arange(len(terms))
    for j, (plan, label) in enumerate(zip(plans, labels)):
        values = [plan.objective_terms.get(t, 0.0) for t in terms]
        bars.barh(y + (j - 0.5 * (len(plans) - 1)) * width, values, height=width,
                  color=MODEL_COLORS[j % len(MODEL_COLORS)], label=label, gid="objective")
    bars.set_yticks(y, terms)
    bars.set_ylim(len(terms) - 0.5, -0.5)
    positive = [v for p in plans for v in p.objective_terms.values() if v > 0]
    if positive and max(positive) > 100 * min(positive):
        bars.set_xscale("log")
    bars.set_xlabel("objective term")
    bars.set_title("Objective terms", loc="left", fontweight="bold")
    bars.grid(axis="y", visible=False)
    fig.legend(*first.get_legend_handles_labels(), loc="upper center",
               bbox_to_anchor=(0.5, 0.935), ncol=len(plans))
    scenarios = sorted({plan.title.split("  (")[0] for plan in plans})
    fig.suptitle(f"Models compared — {', '.join(scenarios)}")
    writer.save(fig, "models.png")
