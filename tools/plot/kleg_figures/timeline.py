"""Figures over time: com.png, momentum.png, forces.png and feet.png."""

import numpy as np
from matplotlib.collections import PolyCollection

from .geometry import runs
from .output import (AXIS_COLORS, FLIGHT_COLOR, FRICTION_COLOR, GROUND_COLOR, NO_GO_COLOR,
                     PHASE_BAND_COLOR, REF_STYLE, SWING_COLOR, keep_left_labels_in, leg_color, margins,
                     new_figure)


def shade_flight(ax, plan, label=True):
    for j, (a, b) in enumerate(plan.flight_runs()):
        ax.axvspan(plan.t[a], plan.t[b + 1], color=FLIGHT_COLOR, lw=0, zorder=0,
                   label="flight" if label and j == 0 else None)


def shade_contact_phases(ax, plan, label=True):
    """Every other run of one contact set in a faint band (flights in their
    own colour), so that a kink of a curve reads against the contact switch
    that causes it."""
    flights = set(plan.flight_runs())
    banded = [run for run in plan.contact_phase_runs()[1::2] if run not in flights]
    if banded:
        # One collection in data x and axes y, added without moving the data
        # limits: a legend placed "best" weighs patches as data, and bands over
        # the whole height would leave it no room.
        bands = PolyCollection([[(plan.t[a], 0), (plan.t[b + 1], 0), (plan.t[b + 1], 1), (plan.t[a], 1)]
                                for a, b in banded], transform=ax.get_xaxis_transform(),
                               facecolor=PHASE_BAND_COLOR, linewidth=0, zorder=0,
                               label="contact phases (alternate bands)" if label else None)
        ax.add_collection(bands, autolim=False)
    shade_flight(ax, plan, label)


def ensure_span(ax, span):
    """Widen the y limits to at least span, so that round-off is not magnified."""
    lo, hi = ax.get_ylim()
    if hi - lo < span:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - 0.5 * span, mid + 0.5 * span)


def time_axis(ax, plan, label=True):
    ax.set_xlim(plan.t[0], plan.t[-1])
    if label:
        ax.set_xlabel("time [s]")


def figure_com(plan, writer):
    fig = new_figure()
    axes = fig.subplots(3, 1, sharex=True,
                        gridspec_kw=margins(hspace=0.1))
    ref = plan.ref.get("com")
    span = max(1e-2, 0.02 * np.ptp(plan.com, axis=0).max())
    for a, ax in enumerate(axes):
        shade_contact_phases(ax, plan, label=a == 0)
        ax.plot(plan.t, plan.com[:, a], color=AXIS_COLORS[a], label="optimized")
        if ref is not None:
            ax.plot(plan.t, ref[:, a], label="reference", **REF_STYLE)
        ax.set_ylabel(f"$c_{'xyz'[a]}$ [m]")
        ensure_span(ax, span)
        time_axis(ax, plan, label=a == 2)
    axes[0].legend(loc="best", ncol=3)
    fig.suptitle(f"Centre of mass — {plan.title}")
    keep_left_labels_in(fig)
    writer.save(fig, "com.png")


def figure_momentum(plan, writer):
    fig = new_figure()
    axes = fig.subplots(2, 3, sharex=True,
                        gridspec_kw=margins(left=0.075, top=0.9, bottom=0.12, hspace=0.16, wspace=0.34))
    rows = (("lin_mom", plan.lin_mom, "l", "kg·m/s", 1e-2),
            ("ang_mom", plan.ang_mom, "k", "kg·m²/s", 1e-3))
    for r, (key, values, symbol, unit, floor) in enumerate(rows):
        ref = plan.ref.get(key)
        scale = np.abs(values).max()
        if ref is not None:
            scale = max(scale, np.abs(ref).max())
        span = max(floor, 0.05 * scale)
        for a in range(3):
            ax = axes[r, a]
            shade_contact_phases(ax, plan, label=r == 0 and a == 0)
            ax.plot(plan.t, values[:, a], color=AXIS_COLORS[a], label="optimized")
            if ref is not None:
                ax.plot(plan.t, ref[:, a], label="reference", **REF_STYLE)
            ax.set_ylabel(f"${symbol}_{'xyz'[a]}$ [{unit}]")
            ensure_span(ax, span)
            time_axis(ax, plan, label=r == 1)
        axes[r, 0].set_title("Linear momentum" if r == 0 else "Angular momentum",
                             loc="left", fontweight="bold")
    # Below the panels: inside one, it would cover a curve of some plan.
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="lower center", ncol=4, frameon=False)
    fig.suptitle(f"Centroidal momentum — {plan.title}")
    keep_left_labels_in(fig)
    writer.save(fig, "momentum.png")


def leg_grid(k):
    """(columns, rows) of the per-leg panels: one column up to four legs."""
    cols = 1 if k <= 4 else 2
    return cols, -(-k // cols)


def force_limits(plan):
    """y limits shared by the normal-force axes, whether f_max is inside
    them, and the limits of the tangential-force axes, scaled to f_x and f_y
    (at the f_z scale they would be lost in the line width)."""
    f = plan.force
    hi = max(f[:, :, 2].max(), 1.0)
    fmax_shown = plan.fmax is not None and plan.fmax <= 1.6 * hi
    if fmax_shown:
        hi = max(hi, plan.fmax)
    lo = min(f[:, :, 2].min(), 0.0)
    tangential = max(np.abs(f[:, :, :2]).max(), TANGENTIAL_FLOOR * hi)
    return ((lo - 0.08 * (hi - lo), hi + 0.1 * (hi - lo)), fmax_shown,
            (-1.25 * tangential, 1.25 * tangential))


TANGENTIAL_FLOOR = 0.01  # the tangential axes span at least this share of f_z's


def figure_forces(plan, writer):
    fig = new_figure()
    cols, rows = leg_grid(plan.k)
    gait_height = 0.35 + 0.22 * plan.k / cols
    grid = fig.add_gridspec(rows + 1, cols, height_ratios=[1.0] * rows + [gait_height],
                            **margins(top=0.9, right=0.76, hspace=0.5,
                                      wspace=0.1 if cols == 1 else 0.3))
    normal, fmax_shown, tangential = force_limits(plan)
    first = first_t = None
    for leg in range(plan.k):
        ax = fig.add_subplot(grid[leg // cols, leg % cols], sharex=first, sharey=first)
        side = ax.twinx()
        if first_t is not None:
            side.sharey(first_t)
        first, first_t = first or ax, first_t or side
        plot_leg_force(ax, side, plan, leg, fmax_shown)
        if leg % cols == 0:
            ax.set_ylabel("$f_z$ [N]")
        if leg % cols == cols - 1 or leg == plan.k - 1:
            side.set_ylabel("$f_x$, $f_y$ [N]")
        time_axis(ax, plan, label=False)
        ax.tick_params(labelbottom=cols > 1 and leg // cols == rows - 1)
    first.set_ylim(*normal)
    first_t.set_ylim(*tangential)
    # Beside the panels, clear of their titles and data.
    entries = {}
    for ax in (first, first_t):
        for handle, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, handle)
    fig.legend(entries.values(), entries.keys(), loc="upper left",
               bbox_to_anchor=(0.835, 0.9), fontsize=10, borderaxespad=0.0)
    gait = fig.add_subplot(grid[rows, :], sharex=first if cols == 1 else None)
    plot_gait(gait, plan)
    fig.suptitle(f"Contact forces and gait — {plan.title}")
    keep_left_labels_in(fig)
    writer.save(fig, "forces.png")


def plot_leg_force(ax, side, plan, leg, fmax_shown):
    """f_z (and f_max) on ax; f_x, f_y and the friction band on side, an
    axis of their own scale."""
    t, f = plan.t, plan.force[:, leg, :]
    for j, (a, b) in enumerate(runs(~plan.contact[:, leg])):
        ax.axvspan(t[a], t[b + 1], color=SWING_COLOR, lw=0, zorder=0,
                   label="no contact" if j == 0 else None)
    cone = plan.mu * np.maximum(f[:, 2], 0.0)
    # One band per contact run, from its first interval's start to its last
    # interval's end: step="post" needs the last value repeated at t[b + 1].
    for j, (a, b) in enumerate(plan.contact_runs(leg)):
        band = np.append(cone[a:b + 1], cone[b])
        side.fill_between(t[a:b + 2], -band, band, step="post", color=FRICTION_COLOR,
                          alpha=0.25, lw=0, gid="friction",
                          label=r"friction $\pm\mu f_z$" if j == 0 else None)
    names = ("$f_x$", "$f_y$", "$f_z$")
    for a, target in enumerate((side, side, ax)):
        target.stairs(f[:, a], t, color=AXIS_COLORS[a], lw=1.4, label=names[a],
                      baseline=None, gid=f"f{'xyz'[a]}")
    if plan.fmax is not None:
        note = "" if fmax_shown else "\n(off scale)"
        ax.axhline(plan.fmax, color="k", ls=":", lw=1.2,
                   label=rf"$f_{{\max}}$ = {plan.fmax:g} N{note}")
    side.axhline(0.0, color="0.4", lw=0.6)
    side.grid(False)
    ax.set_title(plan.legs[leg], loc="left", fontweight="bold",
                 color=leg_color(leg))


def plot_gait(ax, plan):
    for leg in range(plan.k):
        bars = [(plan.t[a], plan.t[b + 1] - plan.t[a]) for a, b in plan.contact_runs(leg)]
        ax.broken_barh(bars, (leg - 0.38, 0.76), facecolor=leg_color(leg),
                       edgecolor="white", lw=0.5)
    ax.set_yticks(range(plan.k), plan.legs)
    ax.set_ylim(plan.k - 0.5, -0.5)
    ax.grid(axis="y", visible=False)
    title = "Contact schedule (bar: in contact)"
    if plan.durations is not None:
        # Where the phases would end as written, beside where they end now.
        written = plan.t[0] + np.cumsum(plan.written_durations)[:-1]
        ax.vlines(written, -0.5, plan.k - 0.5, colors="0.35", linestyles=":",
                  lw=1.0, zorder=3, gid="written_phase_ends",
                  label="written phase ends")
        title = ("Contact schedule on the optimized durations "
                 "(bar: in contact; dotted: the written phase ends)")
    ax.set_title(title, loc="left", fontweight="bold")
    time_axis(ax, plan)


def figure_feet(plan, writer):
    fig = new_figure()
    axes = fig.subplots(3, plan.k, sharex=True, sharey="row", squeeze=False,
                        gridspec_kw=margins(top=0.84, hspace=0.1, wspace=0.06))
    under = plan.ground.height(plan.feet[:, :, 0], plan.feet[:, :, 1])
    z = plan.feet[:, :, 2]
    z_pad = 0.12 * max(np.ptp(z), 0.05)
    z_floor = min(z.min(), under.min()) - z_pad
    for leg in range(plan.k):
        for a in range(3):
            ax = axes[a, leg]
            for j, (s0, s1) in enumerate(runs(~plan.contact[:, leg])):
                ax.axvspan(plan.t[s0], plan.t[s1 + 1], color=SWING_COLOR, lw=0,
                           zorder=0, label="swing" if j == 0 else None)
            if a == 0:
                shade_gaps(ax, plan)
            if a == 2:
                ax.fill_between(plan.t, under[:, leg], z_floor - 1.0,
                                color=GROUND_COLOR, lw=0, zorder=1,
                                label="terrain under foot")
                shade_over_forbidden(ax, plan, leg)
            ax.plot(plan.t, plan.feet[:, leg, a], color=AXIS_COLORS[a],
                    zorder=3, gid="foot", label="foot")
            plot_desired_footholds(ax, plan, leg, a)
            time_axis(ax, plan, label=a == 2)
            if leg == 0:
                ax.set_ylabel(f"foot {'xyz'[a]} [m]")
        axes[0, leg].set_title(plan.legs[leg], fontweight="bold", color=leg_color(leg))
    if plan.k > 1:  # keep the end labels of neighbouring columns apart
        from matplotlib.ticker import MaxNLocator
        axes[0, 0].xaxis.set_major_locator(MaxNLocator(nbins=5, prune="upper"))
    axes[2, 0].set_ylim(z_floor, z.max() + z_pad)
    for a in range(2):
        ensure_span(axes[a, 0], 0.05)
    # Above the panels, clear of the data: one entry per kind, from every panel.
    entries = {}
    for ax in axes.ravel():
        for handle, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, handle)
    fig.legend(entries.values(), entries.keys(), loc="upper center",
               bbox_to_anchor=(0.5, 0.935), ncol=len(entries), fontsize=10)
    fig.suptitle(f"Foot positions — {plan.title}")
    keep_left_labels_in(fig)
    writer.save(fig, "feet.png")


GAP_STYLE = {"facecolor": "white", "edgecolor": "0.3", "hatch": "//", "alpha": 0.85,
             "lw": 0.0, "zorder": 1}


def shade_gaps(ax, plan):
    """The x range of each gap, across a foot-x panel."""
    for j, (x0, x1) in enumerate(plan.ground.gaps):
        ax.axhspan(x0, x1, gid="gap", label="gap in x (no foothold)" if j == 0 else None,
                   **GAP_STYLE)


def shade_over_forbidden(ax, plan, leg):
    """The intervals on which the foot is over a gap or a no-go region."""
    x, y = plan.feet[:-1, leg, 0], plan.feet[:-1, leg, 1]
    over = plan.ground.in_gap(x) | plan.ground.in_no_go(x, y)
    for j, (a, b) in enumerate(runs(over)):
        ax.axvspan(plan.t[a], plan.t[b + 1], facecolor=NO_GO_COLOR, alpha=0.18, lw=0,
                   zorder=1, gid="over_gap",
                   label="foot over a gap or no-go region" if j == 0 else None)


def plot_desired_footholds(ax, plan, leg, axis):
    first = True
    for fh in plan.footholds:
        if fh["leg"] != leg:
            continue
        t0, t1 = plan.t[fh["first_interval"]], plan.t[fh["last_interval"] + 1]
        ax.plot([t0, t1], [fh["desired"][axis]] * 2, zorder=4,
                label="desired foothold" if first else None, **REF_STYLE)
        first = False
