"""models.png: the plans of one scenario under several models."""

import numpy as np

from .output import margins, new_figure
from .timeline import ensure_span


MODEL_STYLES = ({"ls": "-", "lw": 2.0}, {"ls": "--", "lw": 1.7}, {"ls": ":", "lw": 2.0},
                {"ls": "-.", "lw": 1.6})
MODEL_COLORS = ("#2c3e50", "#c0392b", "#2c6fbb", "#27864a", "#8e44ad", "#d35400")
LOG_SPREAD = 100.0   # a log axis when the largest positive term exceeds the smallest this many times
LOG_DECADES = 6      # a log axis spans this many decades below the largest term; smaller ones read "< floor"
LABEL_ROOM = 40.0    # log axis: room right of the largest bar for its value, as a factor
BAR_FONT_PT = 9.0    # the largest font of a bar's value [pt]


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
    draw_objective_terms(bars, plans, labels)
    fig.legend(*first.get_legend_handles_labels(), loc="upper center",
               bbox_to_anchor=(0.5, 0.935), ncol=len(plans))
    scenarios = sorted({plan.title.split("  (")[0] for plan in plans})
    fig.suptitle(f"Models compared — {', '.join(scenarios)}")
    writer.save(fig, "models.png")


def term_floor(values):
    """The log axis' left end: the decade of the smallest positive value, but
    no more than LOG_DECADES below the largest; None for a linear axis."""
    positive = [v for v in values if v > 0]
    if not positive or max(positive) <= LOG_SPREAD * min(positive):
        return None
    top = np.floor(np.log10(max(positive)))
    return 10.0 ** max(np.floor(np.log10(min(positive))), top - LOG_DECADES)


def term_text(value, floor):
    if value is None:
        return "none"   # the model has no such term
    if value == 0.0:
        return "0"
    if floor is not None and value < floor:
        return f"< 1e{round(np.log10(floor))}"   # the floor is a power of ten
    return f"{value:.3g}"


def draw_objective_terms(ax, plans, labels):
    """The objective terms as horizontal bars, a group per term and a bar per
    model, each bar labelled with its value ("none" where the model has no
    such term). On a log axis the bars start at the floor of term_floor; a
    value below it is drawn to the floor and labelled "< floor"."""
    terms = []
    for plan in plans:
        terms += [t for t in plan.objective_terms if t not in terms]
    values = [[plan.objective_terms.get(t) for t in terms] for plan in plans]
    given = [v for row in values for v in row if v is not None]
    floor = term_floor(given)
    width = 0.8 / max(len(plans), 1)
    y = np.arange(len(terms))
    # The values' font fits the bar's height: the axes' height shared by the bars.
    ax_height_pt = 72.0 * ax.get_position().height * ax.figure.get_figheight()
    font = min(BAR_FONT_PT, 0.75 * width * ax_height_pt / max(len(terms), 1))
    base = floor or 0.0   # where the bars start
    for j, (row, label) in enumerate(zip(values, labels)):
        at = y + (j - 0.5 * (len(plans) - 1)) * width
        drawn = [base if v is None else max(v, base) for v in row]
        ax.barh(at, [d - base for d in drawn], left=base, height=width,
                color=MODEL_COLORS[j % len(MODEL_COLORS)], label=label, gid="objective")
        for yj, d, v in zip(at, drawn, row):
            ax.annotate(term_text(v, floor), (d, yj), xytext=(3, 0), textcoords="offset points",
                        va="center", ha="left", fontsize=font, gid="term_value")
    ax.set_yticks(y, terms)
    ax.set_ylim(len(terms) - 0.5, -0.5)
    largest = max(given + [0.0])
    if floor is not None:
        ax.set_xscale("log")
        ax.set_xlim(floor, max(largest, floor) * LABEL_ROOM)
    else:
        ax.set_xlim(0.0, 1.3 * largest if largest > 0 else 1.0)
    ax.set_xlabel("objective term")
    ax.set_title("Objective terms", loc="left", fontweight="bold")
    ax.grid(axis="y", visible=False)
