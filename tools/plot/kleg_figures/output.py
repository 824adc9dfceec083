"""Where figures go and how they look: atomic writes, the figure and its
margins, matplotlib's settings and the shared colours."""

import contextlib
import os
import tempfile

FIG_SIZE = (12.0, 8.0)  # [in], at DPI: 1200 x 800 px
DPI = 100

AXIS_COLORS = ("#c0392b", "#27864a", "#2c6fbb")  # x, y, z
LEG_COLORS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a",
              "#66a61e", "#e6ab02", "#a6761d", "#666666")
REF_STYLE = {"color": "0.25", "ls": "--", "lw": 1.2}
FLIGHT_COLOR = "#dbe7f3"
PHASE_BAND_COLOR = "0.95"  # every other run of one contact set, behind the curves
SWING_COLOR = "0.93"
FRICTION_COLOR = "#8fb8de"
GROUND_COLOR = "#d9cbb3"
GROUND_EDGE = "#8c7a5b"
NO_GO_COLOR = "#c0392b"


def current_umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(final_path):
    """Yields a temporary path beside final_path; renames it on success."""
    folder, name = os.path.split(final_path)
    stem, ext = os.path.splitext(name)
    fd, tmp = tempfile.mkstemp(prefix=f".{stem}.", suffix=ext, dir=folder or ".")
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~current_umask())  # mkstemp makes it private
        os.replace(tmp, final_path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


class Writer:
    """Saves figures atomically into one folder and remembers what it wrote."""

    def __init__(self, folder):
        self.folder = folder
        self.written = []

    def path(self, name):
        return os.path.join(self.folder, name)

    def save(self, fig, name):
        final = self.path(name)
        with atomic_path(final) as tmp:
            fig.savefig(tmp, format="png", dpi=DPI)
        self.written.append(final)


# matplotlib, once import_matplotlib() has found it: the input is checked
# first, without numpy or matplotlib.
mpl = None


def import_matplotlib():
    global mpl
    import numpy  # noqa: F401  (raises ImportError as matplotlib would)
    import matplotlib
    matplotlib.use("Agg")
    mpl = matplotlib
    mpl.rcParams.update({
        "font.family": "STIXGeneral",
        "mathtext.fontset": "stix",
        "font.size": 12,
        "axes.titlesize": 13,
        "axes.labelsize": 12,
        "legend.fontsize": 10,
        "xtick.labelsize": 10.5,
        "ytick.labelsize": 10.5,
        "figure.titlesize": 15,
        "axes.grid": True,
        "grid.color": "0.85",
        "grid.linewidth": 0.6,
        "axes.spines.top": False,
        "axes.spines.right": False,
        "axes.linewidth": 0.8,
        "lines.linewidth": 1.6,
        "legend.frameon": True,
        "legend.framealpha": 0.9,
        "legend.edgecolor": "0.8",
        "savefig.facecolor": "white",
    })


def new_figure(size=FIG_SIZE, dpi=DPI, layout=None):
    """A figure on an Agg canvas. The plan figures place their axes with fixed
    margins (MARGINS): an automatic layout pass would double the render time."""
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig = Figure(figsize=size, dpi=dpi, layout=layout)
    FigureCanvasAgg(fig)
    return fig


MARGINS = {"left": 0.068, "right": 0.985, "top": 0.925, "bottom": 0.075}


def margins(**overrides):
    return {**MARGINS, **overrides}


EDGE_PAD = 4.0  # [px] room kept between the texts and the figure's left edge


def keep_left_labels_in(fig):
    """Moves the figure's grids right until every axes' labels clear the
    left edge: the margins are fixed, while a long tick label (−0.0075) pushes
    its axis label further left."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    left = min(ax.get_tightbbox(renderer).x0 for ax in fig.axes if ax.get_visible())
    if left >= fig.bbox.x0 + EDGE_PAD:
        return
    shift = (fig.bbox.x0 + EDGE_PAD - left) / fig.bbox.width
    grids = {ax.get_subplotspec().get_topmost_subplotspec().get_gridspec()
             for ax in fig.axes if ax.get_subplotspec() is not None}
    for grid in grids:
        current = grid.left if grid.left is not None else fig.subplotpars.left
        grid.update(left=current + shift)
    for ax in fig.axes:          # GridSpec.update leaves the axes where they were
        if ax.get_subplotspec() is not None:
            ax.set_position(ax.get_subplotspec().get_position(fig))


def set_equal_scale(ax, xlim, ylim, y_from_floor=False):
    """One scale on both axes with every limit in view: the short span is
    widened to the axes' shape (about its middle, or y upward from its floor)
    before the aspect is set, since an equal aspect left to matplotlib may
    shrink a span to its data and cut what it did not count as data (feet
    drawn later, patches)."""
    pos = ax.get_position()
    width, height = ax.figure.get_size_inches()
    ratio = (pos.height * height) / (pos.width * width)
    x_span, y_span = xlim[1] - xlim[0], ylim[1] - ylim[0]
    if x_span * ratio >= y_span:
        y_mid = ylim[0] + 0.5 * x_span * ratio if y_from_floor else 0.5 * (ylim[0] + ylim[1])
        ylim = (y_mid - 0.5 * x_span * ratio, y_mid + 0.5 * x_span * ratio)
    else:
        x_mid = 0.5 * (xlim[0] + xlim[1])
        xlim = (x_mid - 0.5 * y_span / ratio, x_mid + 0.5 * y_span / ratio)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect(1.0, adjustable="datalim")


def leg_color(index):
    if index < len(LEG_COLORS):
        return LEG_COLORS[index]
    return mpl.colormaps["tab20"](index % 20)


LABEL_TRIES = 6  # rows an annotation may be moved up to clear the others


def keep_apart(labels):
    """Moves each annotation (offset in points) up by its own height, row by
    row, until its box clears every text already in the figure; a label that
    finds no room is hidden rather than drawn over another."""
    from .artists import overlap, renderer_of, text_boxes
    if not labels:
        return
    fig = labels[0].figure
    for ax in {label.axes for label in labels}:
        ax.apply_aspect()  # the limits an equal aspect sets, before boxes are measured
    renderer = renderer_of(fig)
    placed = [box for artist, box in text_boxes(fig) if artist not in labels]
    for label in labels:
        dx, dy = label.xyann
        for _ in range(LABEL_TRIES):
            box = label.get_window_extent(renderer)
            if not any(overlap(box, other) for other in placed):
                break
            dy += box.height * 72.0 / fig.dpi
            label.xyann = (dx, dy)
        else:
            box = label.get_window_extent(renderer)
            if any(overlap(box, other) for other in placed):
                label.set_visible(False)
                continue
        placed.append(label.get_window_extent(renderer))
