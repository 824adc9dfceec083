"""Checks on a drawn figure's artists, in display coordinates: texts that
overlap, legends that cover data, lines the legend does not name, texts cut
by the figure's edge. The figures use them to place their labels; the tests
run them on every figure."""

from matplotlib.colors import to_hex

TOUCH = 1.0  # [px] boxes that share no more than this do not overlap


def renderer_of(fig):
    return fig.canvas.get_renderer()


def is_drawn(text, renderer):
    """Visible, not empty, and (an annotation) with its point in view."""
    if not text.get_visible() or not text.get_text().strip():
        return False
    check = getattr(text, "_check_xy", None)   # an annotation outside its axes is not drawn
    return check is None or check(renderer)


def legends(fig):
    found = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    return found + list(fig.legends)


def text_boxes(fig):
    """(artist, box) of every drawn text outside a legend, and of every
    legend as one box: figure texts and the title, axes texts, annotations,
    titles and axis labels."""
    renderer = renderer_of(fig)
    texts = list(fig.texts)
    for ax in fig.axes:
        texts += list(ax.texts)
        texts += [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label]
    boxes = [(t, t.get_window_extent(renderer)) for t in texts if is_drawn(t, renderer)]
    boxes += [(legend, legend.get_window_extent(renderer)) for legend in legends(fig)
              if legend.get_visible()]
    return boxes


def overlap(a, b, touch=TOUCH):
    """Whether two display boxes share more than touch pixels each way."""
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > touch and
            min(a.y1, b.y1) - max(a.y0, b.y0) > touch)


def overlapping_texts(fig):
    """Pairs of texts (a legend counts as one) whose boxes overlap."""
    boxes = text_boxes(fig)
    return [(a, b) for j, (a, box_a) in enumerate(boxes)
            for b, box_b in boxes[j + 1:] if overlap(box_a, box_b)]


def texts_outside(fig):
    """Texts that reach past the figure's edge (cut off in the image)."""
    page = fig.bbox
    return [t for t, box in text_boxes(fig)
            if box.x0 < page.x0 - TOUCH or box.y0 < page.y0 - TOUCH
            or box.x1 > page.x1 + TOUCH or box.y1 > page.y1 + TOUCH]


STEP = 4.0  # [px] the spacing of the points taken along a line's segments


def line_points(line):
    """Display points along a line's drawn segments (every STEP pixels) and
    its markers, those inside its axes."""
    import numpy as np
    xy = np.asarray(line.get_transform().transform(line.get_xydata()), float)
    a, b = xy[:-1], xy[1:]
    drawn = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    a, b = a[drawn], b[drawn]
    count = np.clip(np.ceil(np.hypot(*(b - a).T) / STEP), 1, 10_000).astype(int)
    seg = np.repeat(np.arange(len(a)), count)
    frac = (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)) / \
        np.repeat(count, count)
    pts = np.vstack([a[seg] + frac[:, None] * (b[seg] - a[seg]), xy[np.isfinite(xy).all(axis=1)]])
    box = line.axes.bbox
    inside = ((pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1) &
              (pts[:, 1] >= box.y0) & (pts[:, 1] <= box.y1))
    return pts[inside]


def legends_over_lines(fig):
    """(legend, line, points covered) for every plotted line with points
    under a legend's box."""
    renderer = renderer_of(fig)
    found = []
    for legend in legends(fig):
        box = legend.get_window_extent(renderer)
        for ax in fig.axes:
            for line in ax.lines:
                if not line.get_visible():
                    continue
                pts = line_points(line)
                covered = int(((pts[:, 0] > box.x0 + TOUCH) & (pts[:, 0] < box.x1 - TOUCH) &
                               (pts[:, 1] > box.y0 + TOUCH) & (pts[:, 1] < box.y1 - TOUCH)).sum())
                if covered:
                    found.append((legend, line, covered))
    return found


def style_keys(artist):
    """What a line looks like: its stroke (colour, dash) when it has one,
    its marker (shape, filled or hollow) when it has one."""
    keys = set()
    if artist.get_linestyle() not in ("None", "none", "", " ") and artist.get_linewidth() > 0:
        keys.add(("stroke", to_hex(artist.get_color()), artist.get_linestyle()))
    marker = artist.get_marker()
    if marker not in (None, "None", "none", "", " "):
        hollow = artist.get_markerfacecolor() in ("none", "None")
        keys.add(("marker", str(marker), hollow))
    return keys


def unlisted_lines(ax, legend):
    """The lines of ax whose stroke or marker no entry of the legend shows."""
    handles = getattr(legend, "legend_handles", None) or legend.legendHandles
    shown = set()
    for handle in handles:
        if hasattr(handle, "get_marker"):
            shown |= style_keys(handle)
    return [line for line in ax.lines
            if line.get_visible() and len(line.get_xydata()) and not style_keys(line) <= shown]
