"""layout.png: the problem's variable and constraint blocks and the
Jacobian's sparsity pattern; the blocks too narrow for a label on their bar
are named in a side table."""

import re

import matplotlib as mpl
import numpy as np

from .output import FIG_SIZE, new_figure


INDIVIDUAL_LABELS = 30  # up to this many blocks, every block is labelled


def family_key(name):
    """The name with its last number made "#": the blocks of one family
    ("foothold L1 #0" … "#4") differ only there, while the number of a leg
    ("L1", "L2") keeps families apart."""
    return re.sub(r"\d+(?=\D*$)", "#", name)


def kind_key(name):
    """The name with every number made "#": the blocks of a kind share a hue."""
    return re.sub(r"\d+", "#", name)


def family_name(key, count):
    """A family's label: its blocks' name without their numbers, and how
    many there are ("foothold LF #0" … "#5": "foothold LF, 6 blocks")."""
    name = re.sub(r"\s+", " ", re.sub(r"#+", "", key)).strip(" ,.-_:")
    return f"{name or 'block'}, {count} blocks"


def block_families(blocks):
    """Blocks sorted by offset, and the runs of adjacent blocks whose names
    differ only in their numbers, as (label, start, end) families."""
    blocks = sorted((b for b in blocks if b["size"] > 0), key=lambda b: b["offset"])
    families = []
    for b in blocks:
        key = family_key(b["name"])
        last = families[-1] if families else None
        if last and last["key"] == key and last["end"] == b["offset"]:
            last["end"] = b["offset"] + b["size"]
            last["count"] += 1
        else:
            families.append({"key": key, "name": b["name"], "count": 1,
                             "start": b["offset"], "end": b["offset"] + b["size"]})
    labelled = [(f["name"] if f["count"] == 1 else family_name(f["key"], f["count"]),
                 f["start"], f["end"]) for f in families]
    return blocks, labelled


def block_labels(blocks, families, total, max_labels):
    """Tick positions and labels, and the items left without one: every
    block when there are few, else the families; labels at least
    total/max_labels apart, the widest kept first."""
    if len(blocks) <= INDIVIDUAL_LABELS:
        items = [(b["name"], b["offset"], b["offset"] + b["size"]) for b in blocks]
    else:
        items = families
    gap = total / max_labels
    kept, dropped = [], []
    for label, start, end in sorted(items, key=lambda f: f[1] - f[2]):
        centre = 0.5 * (start + end - 1)
        if all(abs(centre - other) >= gap for other, _ in kept):
            kept.append((centre, label))
        else:
            dropped.append((label, start, end))
    kept.sort()
    return [c for c, _ in kept], [name for _, name in kept], sorted(dropped, key=lambda f: f[1])


RANGES_SHOWN = 2  # index ranges a side-table row lists before it counts the rest


def unlabelled_rows(dropped):
    """The side table's rows: each name the bar leaves unlabelled once, in
    index order, with the index ranges it covers ("friction: 131–290,
    501–580, … (12 runs)")."""
    ranges = {}
    for label, start, end in dropped:
        ranges.setdefault(label, []).append(f"{start}–{end - 1}")
    rows = []
    for label, spans in ranges.items():
        shown = ", ".join(spans[:RANGES_SHOWN])
        more = f", … ({len(spans)}\u00a0runs)" if len(spans) > RANGES_SHOWN else ""  # kept whole
        rows.append(f"{label}: {shown}{more}")
    return rows


TABLE_FONT = 9.0       # [pt]
TABLE_MIN_FONT = 8.0   # [pt] the smallest the table shrinks to, to fit the figure's width
TABLE_WRAP = 40        # characters a row's line holds before its ranges go on to the next
TABLE_LINE = 1.25      # line spacing, in font sizes
TABLE_WIDTH = 0.3      # the side table's width, a share of the matrix's


def table_lines(sections, max_lines):
    """The table's lines: each section's title and its rows, indented, a
    long row wrapped after TABLE_WRAP characters, in at most max_lines; the
    rows beyond them told as a count (the names are in layout.json)."""
    import textwrap
    lines = []
    for title, rows in sections:
        wrapped = [textwrap.wrap(row, TABLE_WRAP, initial_indent="  ", subsequent_indent="      ",
                                 break_on_hyphens=False) for row in rows]
        room = max_lines - len(lines) - (2 if lines else 1)   # a blank line, the title
        fits = len(wrapped)
        while fits and sum(map(len, wrapped[:fits])) + (fits < len(rows)) > room:
            fits -= 1
        if fits == 0:
            break
        lines += ([""] if lines else []) + [title] + [line for row in wrapped[:fits] for line in row]
        if fits < len(rows):
            lines.append(f"  … and {len(rows) - fits} more (see layout.json)")
    return lines


def draw_unlabelled_table(ax, variables, constraints):
    """The names the bars leave out, variables above constraints, as text in
    the axes ax (its frame hidden), as many lines as its height holds, the
    font shrunk (not below TABLE_MIN_FONT) to the figure's width."""
    ax.axis("off")
    sections = [(title, rows) for title, rows in
                (("variables not named on the bar", variables),
                 ("constraint rows not named on the bar", constraints)) if rows]
    if not sections:
        return None
    fig = ax.figure
    fig.canvas.draw()  # the constrained layout places ax
    height_pt = ax.get_window_extent().height * 72.0 / fig.dpi
    lines = table_lines(sections, int(height_pt / (TABLE_MIN_FONT * TABLE_LINE)))
    text = ax.text(0.0, 1.0, "\n".join(lines), transform=ax.transAxes, va="top", ha="left",
                   fontsize=TABLE_FONT, linespacing=TABLE_LINE, gid="unlabelled_blocks")
    box = text.get_window_extent(fig.canvas.get_renderer())
    room = fig.bbox.x1 - 4.0 - box.x0
    fit = min(room / box.width, ax.get_window_extent().height / box.height)
    if fit < 1.0:
        text.set_fontsize(max(TABLE_MIN_FONT, TABLE_FONT * fit))
    return text


def block_bar(ax, blocks, vertical):
    """One coloured span per block: a hue per kind, alternating shades
    between the blocks of a family."""
    from matplotlib.collections import PolyCollection
    pairs = mpl.colormaps["tab20"].colors
    hues, previous, shade = {}, None, 0
    boxes, colors = [], []
    for b in blocks:
        key = family_key(b["name"])
        hue = hues.setdefault(kind_key(b["name"]), len(hues) % 10)
        shade = 1 - shade if key == previous else 0
        previous = key
        lo, hi = b["offset"] - 0.5, b["offset"] + b["size"] - 0.5
        box = [(lo, 0), (hi, 0), (hi, 1), (lo, 1)]
        boxes.append([(y, x) for x, y in box] if vertical else box)
        colors.append(pairs[2 * hue + shade])
    ax.add_collection(PolyCollection(boxes, facecolors=colors, edgecolors="none"))
    if vertical:
        ax.set_xlim(0, 1)
    else:
        ax.set_ylim(0, 1)
    ax.grid(False)
    for edge in ("top", "right", "bottom", "left"):
        ax.spines[edge].set_visible(False)


def spy_marker_size(n, m, axes_inches):
    """Marker edge [pt] of one matrix cell, within readable bounds."""
    width_pt, height_pt = 72.0 * axes_inches[0], 72.0 * axes_inches[1]
    return float(np.clip(min(width_pt / max(n, 1), height_pt / max(m, 1)), 0.6, 6.0))


def figure_layout(layout, writer):
    n, m = layout["variable_count"], layout["constraint_count"]
    rows = np.asarray(layout["jacobian"]["rows"], int)
    cols = np.asarray(layout["jacobian"]["cols"], int)
    var_blocks, var_families = block_families(layout["variables"])
    con_blocks, con_families = block_families(layout["constraints"])
    fig = new_figure(layout="constrained")
    grid = fig.add_gridspec(2, 3, width_ratios=[0.028, 1.0, TABLE_WIDTH],
                            height_ratios=[0.04, 1.0])
    spy = fig.add_subplot(grid[1, 1])
    vbar = fig.add_subplot(grid[0, 1])
    cbar = fig.add_subplot(grid[1, 0])
    table = fig.add_subplot(grid[1, 2])
    xlim, ylim = (-0.5, max(n, 1) - 0.5), (max(m, 1) - 0.5, -0.5)
    spy.set_xlim(*xlim)
    spy.set_ylim(*ylim)
    vbar.set_xlim(*xlim)
    cbar.set_ylim(*ylim)
    size = spy_marker_size(n, m, (0.8 * FIG_SIZE[0], 0.72 * FIG_SIZE[1]))
    spy.plot(cols, rows, ls="none", marker="s", ms=size, mew=0, color="#1a1a2e")
    draw_block_lines(spy, var_blocks, var_families, True, "#2c6fbb")
    draw_block_lines(spy, con_blocks, con_families, False, "#c0392b")
    spy.grid(False)
    spy.set_xlabel("variable index")
    spy.set_ylabel("constraint row")
    spy.yaxis.set_label_position("right")
    spy.yaxis.tick_right()
    for edge in ("top", "right"):
        spy.spines[edge].set_visible(True)
    block_bar(vbar, var_blocks, vertical=False)
    ticks, labels, var_dropped = block_labels(var_blocks, var_families, max(n, 1), 45)
    vbar.tick_params(axis="x", top=True, labeltop=True, bottom=False,
                     labelbottom=False, length=2)
    vbar.set_xticks(ticks, labels, rotation=40, ha="left", rotation_mode="anchor",
                    fontsize=9.5)
    vbar.set_yticks([])
    block_bar(cbar, con_blocks, vertical=True)
    ticks, labels, con_dropped = block_labels(con_blocks, con_families, max(m, 1), 38)
    cbar.set_yticks(ticks, labels, fontsize=9.5)
    cbar.tick_params(axis="y", length=2)
    cbar.set_xticks([])
    draw_unlabelled_table(table, unlabelled_rows(var_dropped), unlabelled_rows(con_dropped))
    density = 100.0 * len(rows) / max(n * m, 1)
    fig.suptitle(f"Problem layout: {n} variables, {m} constraint rows, "
                 f"{len(rows)} Jacobian nonzeros ({density:.2g} % dense)")
    writer.save(fig, "layout.png")


def draw_block_lines(ax, blocks, families, vertical, color):
    """Family boundaries as lines; single block boundaries fainter when few."""
    from matplotlib.collections import LineCollection
    starts = sorted({start for _, start, _ in families[1:]})
    inner = [b["offset"] for b in blocks[1:] if b["offset"] not in set(starts)] \
        if len(blocks) <= 120 else []
    for positions, width, alpha in ((starts, 0.6, 0.7), (inner, 0.3, 0.25)):
        if vertical:
            segments = [[(p - 0.5, 0), (p - 0.5, 1)] for p in positions]
            transform = ax.get_xaxis_transform()
        else:
            segments = [[(0, p - 0.5), (1, p - 0.5)] for p in positions]
            transform = ax.get_yaxis_transform()
        ax.add_collection(LineCollection(segments, colors=color, linewidths=width,
                                         alpha=alpha, transform=transform))
