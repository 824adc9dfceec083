#!/usr/bin/env python3
"""Figures for a kleg plan: CoM, momenta, contact forces, feet, top and side
views over the terrain, an animation, and the problem layout.

Usage
    kleg_plot.py SOLUTION.json --out DIR [--terrain TERRAIN.json] [--no-animation]
    kleg_plot.py --layout LAYOUT.json --out DIR
    kleg_plot.py SOLUTION.json --layout LAYOUT.json --out DIR     (both at once)
    kleg_plot.py models --out DIR --labels A,B,... SOL_A.json SOL_B.json ...
    kleg_plot.py mpc --out DIR MPC_FOLDER        (mpc.csv and mpc.json of kleg mpc)
    --jobs J draws J figures at a time in forked processes (default: the CPUs,
    at most 4; --jobs 1 draws everything in this process).
    --only NAME,... draws only the figures of these names (the file stems:
    com, momentum, forces, feet, top_view, side_view, orientation, plan, layout).
    --progress prints a line per figure with its seconds and the total in
    place of the paths; --drawn-before COUNT SECONDS adds to that total the
    figures the caller drew (kleg plan's plan.html).

Figures written to DIR (PNG, 1200 x 800 px):
    com.png         CoM x, y, z over time, with the reference when given
    momentum.png    linear and angular momentum per axis, references dashed
    forces.png      contact force per leg with the friction pyramid
                    (|f_x|, |f_y| <= mu f_z) and f_max, and the gait diagram
    feet.png        foot x, y, z over time, one column per leg
    top_view.png    terrain, body path, heading, desired and optimized
                    footholds, gaps and no-go regions
    side_view.png   x-z view at true scale: terrain profile along the path
                    (vertical risers for steps and stairs), CoM, feet, and
                    the body at a few knots labelled with their times
    orientation.png roll, pitch, yaw against (0, 0, reference yaw) and the
                    ground's roll and pitch under the CoM (only with
                    `orientation`)
    plan.gif        animation (960 x 432 px) of feet, body, CoM and contact
                    forces with a leg legend and a force scale (skipped with
                    --no-animation or when Pillow is missing)
    models.png      (models form) CoM, momenta and objective terms of one
                    scenario under several models
    mpc_tracking.png (mpc form) per tick of the closed loop: the distance of
                    the CoM from the first plan's, and the solve and setup
                    time against the tick's deadline
    mpc_top_view.png (mpc form) top view of the first plan, its open-loop
                    replay and the closed loop under the same push
    layout.png      variable blocks, constraint blocks and the Jacobian
                    sparsity pattern (layout mode)

SOLUTION.json: the keys of docs/outputs.md (scenario, solver, status, dt, mass,
gravity[3], friction, legs, time[N+1], com/lin_mom/ang_mom[N+1][3],
contact[N][K], force[N][K][3], foot[N][K][3], footholds, external_force[N][3]),
and optionally
    model             str (point_mass, centroidal, rigid_body)
    orientation       [N+1][3] roll, pitch, yaw of the base per knot [rad]
    objective_terms   {name: number}
    reference         {com, lin_mom, ang_mom: [N+1][3], yaw: [N+1]}, each optional
    max_normal_force  number or null
    durations, written_durations
                      [phases] optimized and written phase durations [s];
                      with them time[] is the optimized time (steps need
                      not be dt) and the figures are drawn on it
    terrain           {type: str,
                       samples: {x: [nx], y: [ny], height: [ny][nx]},
                       gaps: [[x0, x1], ...],
                       no_go: [{circle: [x, y, r]} | {polygon: [[x, y], ...]}]}
TERRAIN.json holds the same terrain object (bare, or as {"terrain": {...}}) and
takes precedence over the one in SOLUTION.json. Without samples the ground is
drawn from the foothold heights (0 when there are none).

LAYOUT.json:
    {"variables":   [{"name": str, "offset": int, "size": int}, ...],
     "constraints": [{"name": str, "offset": int, "size": int}, ...],
     "jacobian":    {"rows": [int, ...], "cols": [int, ...]},
     "variable_count": int, "constraint_count": int}
Offsets are 0-based indices into the variable vector and the constraint rows;
jacobian holds one (row, col) pair per structural nonzero.

Exit status: 0 written; 2 bad usage or malformed input (one line on stderr
naming the file and the key, nothing written); 3 matplotlib is not installed.
The paths written are printed one per line.
"""

import argparse
import csv
import contextlib
import json
import math
import os
import re
import stat
import sys
import tempfile
import time

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

FIG_SIZE = (12.0, 8.0)  # [in], at DPI: 1200 x 800 px
DPI = 100
GIF_SIZE = (12.0, 5.4)  # [in], at GIF_DPI: 960 x 432 px
GIF_DPI = 80
GIF_MAX_FRAMES = 60

AXIS_COLORS = ("#c0392b", "#27864a", "#2c6fbb")  # x, y, z
LEG_COLORS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a",
              "#66a61e", "#e6ab02", "#a6761d", "#666666")
REF_STYLE = {"color": "0.25", "ls": "--", "lw": 1.2}
FLIGHT_COLOR = "#dbe7f3"
SWING_COLOR = "0.93"
FRICTION_COLOR = "#8fb8de"
GROUND_COLOR = "#d9cbb3"
GROUND_EDGE = "#8c7a5b"
NO_GO_COLOR = "#c0392b"


# --------------------------------------------------------------------------
# Input checking (plain Python, so that it works without numpy/matplotlib)
# --------------------------------------------------------------------------

class InputError(Exception):
    """A malformed input file; str() is the one-line message."""

    def __init__(self, path, key, message):
        where = f"{path}: key '{key}'" if key else path
        super().__init__(f"kleg: {where}: {message}")


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) \
        and math.isfinite(v)


def _is_int(v):
    return isinstance(v, int) and not isinstance(v, bool)


def _dims_text(dims):
    return "".join(f"[{'n' if d is None else d}]" for d in dims)


class _Checker:
    """Checks the shape and leaf type of nested JSON arrays."""

    def __init__(self, path):
        self.path = path

    def fail(self, key, message):
        raise InputError(self.path, key, message)

    def array(self, value, key, dims, leaf="number"):
        """value must be nested lists of shape dims; leaf 'number' or 'bool'."""
        self._array(value, key, key, dims, dims, leaf)
        return value

    def _array(self, value, top, key, dims, all_dims, leaf):
        if not dims:
            ok = isinstance(value, bool) if leaf == "bool" else _is_number(value)
            if not ok:
                kind = "true/false" if leaf == "bool" else "a finite number"
                self.fail(top, f"{key} is {json.dumps(value)[:40]}, expected {kind}")
            return
        if not isinstance(value, list):
            self.fail(top, f"expected an array of shape {_dims_text(all_dims)}, "
                           f"{key} is not an array")
        if dims[0] is not None and len(value) != dims[0]:
            self.fail(top, f"expected shape {_dims_text(all_dims)}, "
                           f"{key} has length {len(value)}")
        for i, item in enumerate(value):
            self._array(item, top, f"{key}[{i}]", dims[1:], all_dims, leaf)

    def number(self, obj, key, positive=False, prefix=""):
        if key not in obj:
            self.fail(prefix + key, "missing")
        v = obj[key]
        if not _is_number(v) or (positive and v <= 0):
            kind = "a positive number" if positive else "a finite number"
            self.fail(prefix + key, f"is {json.dumps(v)[:40]}, expected {kind}")
        return float(v)

    def integer(self, obj, key, lo, hi, prefix=""):
        if key not in obj:
            self.fail(prefix + key, "missing")
        v = obj[key]
        if not _is_int(v) or not lo <= v <= hi:
            self.fail(prefix + key, f"is {json.dumps(v)[:40]}, "
                                    f"expected an integer in [{lo}, {hi}]")
        return v

    def string(self, obj, key, prefix=""):
        if key not in obj:
            self.fail(prefix + key, "missing")
        if not isinstance(obj[key], str):
            self.fail(prefix + key, "expected a string")
        return obj[key]

    def mapping(self, obj, key):
        if not isinstance(obj, dict):
            self.fail(key, "expected an object")
        return obj


# The most bytes an input file may have: limits::kSolutionBytes of
# core/input/limits.h, the largest solution.json kleg writes with room to spare.
SOLUTION_BYTES = 256 << 20


def read_input(path, max_bytes=SOLUTION_BYTES):
    """The bytes of a regular file of at most max_bytes. Devices and pipes
    are refused before anything is read: they may never end. Opened without
    blocking (a pipe would wait for a writer) and checked by the descriptor."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        raise InputError(path, None, f"cannot read: {e.strerror}") from None
    with os.fdopen(fd, "rb") as f:
        status = os.fstat(f.fileno())
        if stat.S_ISDIR(status.st_mode):
            raise InputError(path, None, "is a directory, not a file")
        if not stat.S_ISREG(status.st_mode):
            raise InputError(path, None, "is not a regular file (a device, a pipe or a socket)")
        if status.st_size > max_bytes:
            raise InputError(path, None, f"is {status.st_size} bytes, more than the "
                                         f"{max_bytes} bytes kleg reads")
        data = f.read(max_bytes + 1)  # one byte past: a file that grew is caught too
    if len(data) > max_bytes:
        raise InputError(path, None, f"has grown, more than the {max_bytes} bytes kleg reads")
    return data


def load_json(path):
    try:
        text = read_input(path).decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(path, None, "not valid JSON: not UTF-8 text") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}", None,
                         f"not valid JSON: {e.msg}") from None
    except RecursionError:
        raise InputError(path, None, "not valid JSON: nested too deep") from None


REQUIRED_SCALARS = ("dt", "mass", "friction")
KNOT_VECTORS = ("com", "lin_mom", "ang_mom")


def check_solution(doc, path):
    """Validate a solution.json document; returns it."""
    ck = _Checker(path)
    if not isinstance(doc, dict):
        ck.fail(None, "expected a JSON object at the top level")
    for key in ("scenario", "solver", "status"):
        ck.string(doc, key)
    for key in REQUIRED_SCALARS:
        ck.number(doc, key, positive=True)
    for key in ("gravity", "legs", "time") + KNOT_VECTORS + (
            "contact", "force", "foot", "footholds", "external_force"):
        if key not in doc:
            ck.fail(key, "missing")
    ck.array(doc["gravity"], "gravity", [3])
    legs = doc["legs"]
    if not isinstance(legs, list) or not legs:
        ck.fail("legs", "expected a non-empty array of leg names")
    for leg, name in enumerate(legs):
        if not isinstance(name, str):
            ck.fail(f"legs[{leg}]", "must be a string")
    time = ck.array(doc["time"], "time", [None])
    n = len(time) - 1
    k = len(legs)
    if n < 1:
        ck.fail("time", "expected at least 2 knots")
    dt = doc["dt"]
    timed = doc.get("durations") is not None
    for i in range(n):
        step = time[i + 1] - time[i]
        if step <= 0 or (not timed and abs(step - dt) > 1e-3 * dt):
            ck.fail("time", f"time[{i + 1}] - time[{i}] = {step:.6g} "
                            f"does not match dt = {dt:.6g}")
    if timed:
        _check_durations(ck, doc, time)
    for key in KNOT_VECTORS:
        ck.array(doc[key], key, [n + 1, 3])
    ck.array(doc["contact"], "contact", [n, k], leaf="bool")
    ck.array(doc["force"], "force", [n, k, 3])
    ck.array(doc["foot"], "foot", [n, k, 3])
    ck.array(doc["external_force"], "external_force", [n, 3])
    _check_footholds(ck, doc["footholds"], n, k, doc["contact"])
    _check_reference(ck, doc.get("reference"), n)
    if doc.get("model") is not None and not isinstance(doc["model"], str):
        ck.fail("model", "expected a string")
    if doc.get("orientation") is not None:
        ck.array(doc["orientation"], "orientation", [n + 1, 3])
    terms = doc.get("objective_terms")
    if terms is not None:
        ck.mapping(terms, "objective_terms")
        for name in terms:
            ck.number(terms, name, prefix="objective_terms.")
    fmax = doc.get("max_normal_force")
    if fmax is not None and (not _is_number(fmax) or fmax <= 0):
        ck.fail("max_normal_force", "expected a positive number or null")
    if doc.get("terrain") is not None:
        check_terrain(doc["terrain"], path, "terrain.")
    return doc


def _check_footholds(ck, footholds, n, k, contact):
    if not isinstance(footholds, list):
        ck.fail("footholds", "expected an array")
    for j, fh in enumerate(footholds):
        key = f"footholds[{j}]"
        if not isinstance(fh, dict):
            ck.fail(key, "expected an object")
        leg = ck.integer(fh, "leg", 0, k - 1, prefix=key + ".")
        first = ck.integer(fh, "first_interval", 0, n - 1, prefix=key + ".")
        last = ck.integer(fh, "last_interval", first, n - 1, prefix=key + ".")
        for sub in ("position", "desired"):
            if sub not in fh:
                ck.fail(f"{key}.{sub}", "missing")
            ck.array(fh[sub], f"{key}.{sub}", [3])
        if not all(contact[i][leg] for i in range(first, last + 1)):
            ck.fail(key, f"leg {leg} is not in contact on every interval "
                         f"{first}..{last}")


def _check_durations(ck, doc, time):
    """Optimized durations: positive, one written duration each, and
    together the optimized horizon time[-1]."""
    durations = ck.array(doc["durations"], "durations", [None])
    if len(durations) < 1 or min(durations) <= 0:
        ck.fail("durations", "expected positive phase durations")
    ck.array(doc.get("written_durations"), "written_durations", [len(durations)])
    total = sum(durations)
    if abs(total - (time[-1] - time[0])) > 1e-6 * max(1.0, total):
        ck.fail("durations", f"sum to {total:.6g} s, the time axis spans "
                             f"{time[-1] - time[0]:.6g} s")


def _check_reference(ck, ref, n):
    if ref is None:
        return
    ck.mapping(ref, "reference")
    for key in KNOT_VECTORS:
        if ref.get(key) is not None:
            ck.array(ref[key], f"reference.{key}", [n + 1, 3])
    if ref.get("yaw") is not None:
        ck.array(ref["yaw"], "reference.yaw", [n + 1])


def check_terrain(terrain, path, prefix=""):
    """Validate a terrain object (see the module docstring)."""
    ck = _Checker(path)
    if not isinstance(terrain, dict):
        ck.fail(prefix.rstrip(".") or None, "expected a terrain object")
    if "type" in terrain and not isinstance(terrain["type"], str):
        ck.fail(prefix + "type", "expected a string")
    samples = terrain.get("samples")
    if samples is not None:
        key = prefix + "samples"
        ck.mapping(samples, key)
        for axis in ("x", "y", "height"):
            if axis not in samples:
                ck.fail(f"{key}.{axis}", "missing")
        xs = ck.array(samples["x"], key + ".x", [None])
        ys = ck.array(samples["y"], key + ".y", [None])
        for name, values in (("x", xs), ("y", ys)):
            if len(values) < 2 or any(b <= a for a, b in zip(values, values[1:])):
                ck.fail(f"{key}.{name}", "expected at least 2 increasing values")
        ck.array(samples["height"], key + ".height", [len(ys), len(xs)])
    gaps = terrain.get("gaps") or []
    ck.array(gaps, prefix + "gaps", [None, 2])
    for j, (x0, x1) in enumerate(gaps):
        if x1 <= x0:
            ck.fail(f"{prefix}gaps[{j}]", "expected [x0, x1] with x0 < x1")
    no_go = terrain.get("no_go") or []
    if not isinstance(no_go, list):
        ck.fail(prefix + "no_go", "expected an array")
    for j, region in enumerate(no_go):
        key = f"{prefix}no_go[{j}]"
        if isinstance(region, dict) and "circle" in region:
            ck.array(region["circle"], key + ".circle", [3])
            if region["circle"][2] <= 0:
                ck.fail(key + ".circle", "radius must be positive")
        elif isinstance(region, dict) and "polygon" in region:
            ck.array(region["polygon"], key + ".polygon", [None, 2])
            if len(region["polygon"]) < 3:
                ck.fail(key + ".polygon", "expected at least 3 vertices")
        else:
            ck.fail(key, "expected {circle: [x, y, r]} or {polygon: [[x, y], ...]}")
    return terrain


def load_terrain_file(path):
    doc = load_json(path)
    if isinstance(doc, dict) and isinstance(doc.get("terrain"), dict):
        return check_terrain(doc["terrain"], path, "terrain.")
    return check_terrain(doc, path)


def check_layout(doc, path):
    """Validate a layout.json document (see the module docstring)."""
    ck = _Checker(path)
    if not isinstance(doc, dict):
        ck.fail(None, "expected a JSON object at the top level")
    n = ck.integer(doc, "variable_count", 0, 1 << 40)
    m = ck.integer(doc, "constraint_count", 0, 1 << 40)
    for key, count in (("variables", n), ("constraints", m)):
        blocks = doc.get(key)
        if not isinstance(blocks, list):
            ck.fail(key, "missing or not an array")
        for j, block in enumerate(blocks):
            bkey = f"{key}[{j}]"
            if not isinstance(block, dict):
                ck.fail(bkey, "expected an object")
            ck.string(block, "name", prefix=bkey + ".")
            offset = ck.integer(block, "offset", 0, count, prefix=bkey + ".")
            ck.integer(block, "size", 0, count - offset, prefix=bkey + ".")
    jac = doc.get("jacobian")
    if not isinstance(jac, dict):
        ck.fail("jacobian", "missing or not an object")
    for key, count in (("rows", m), ("cols", n)):
        values = jac.get(key)
        if not isinstance(values, list):
            ck.fail(f"jacobian.{key}", "missing or not an array")
        for j, v in enumerate(values):
            if not _is_int(v) or not 0 <= v < count:
                ck.fail(f"jacobian.{key}", f"entry {j} is {json.dumps(v)[:40]}, "
                                           f"expected an integer in [0, {count - 1}]")
    if len(jac["rows"]) != len(jac["cols"]):
        ck.fail("jacobian", f"rows has {len(jac['rows'])} entries, "
                            f"cols has {len(jac['cols'])}")
    return doc


# --------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------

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


# --------------------------------------------------------------------------
# Plotting (numpy and matplotlib are imported by main() once input is valid)
# --------------------------------------------------------------------------

np = None
mpl = None


def import_matplotlib():
    global np, mpl
    import numpy
    import matplotlib
    matplotlib.use("Agg")
    np, mpl = numpy, matplotlib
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


def leg_color(index):
    if index < len(LEG_COLORS):
        return LEG_COLORS[index]
    return mpl.colormaps["tab20"](index % 20)


class Plan:
    """The solution as numpy arrays, with the derived quantities figures share."""

    def __init__(self, doc, terrain):
        self.legs = doc["legs"]
        self.n, self.k = len(doc["time"]) - 1, len(self.legs)
        self.mass = float(doc["mass"])
        self.gravity = np.asarray(doc["gravity"], float)
        self.mu = float(doc["friction"])
        self.fmax = doc.get("max_normal_force")
        self.t = np.asarray(doc["time"], float)
        self.com = np.asarray(doc["com"], float)
        self.lin_mom = np.asarray(doc["lin_mom"], float)
        self.ang_mom = np.asarray(doc["ang_mom"], float)
        self.contact = np.asarray(doc["contact"], bool)
        self.force = np.asarray(doc["force"], float)
        self.foot = np.asarray(doc["foot"], float)
        self.footholds = doc["footholds"]
        ref = doc.get("reference") or {}
        self.ref = {key: np.asarray(ref[key], float)
                    for key in KNOT_VECTORS + ("yaw",) if ref.get(key) is not None}
        self.terrain = terrain or {}
        self.ground = Ground(self.terrain, self.footholds)
        self.t_mid = 0.5 * (self.t[:-1] + self.t[1:])
        self.title = f"{doc['scenario']}  ({doc['solver']}, {doc['status']})"
        self.model = doc.get("model")
        self.orientation = (np.asarray(doc["orientation"], float)
                            if doc.get("orientation") is not None else None)
        self.objective_terms = doc.get("objective_terms") or {}
        # Optimized durations: the knot times above are the optimized ones.
        self.durations = doc.get("durations")
        self.written_durations = doc.get("written_durations")
        self.body_half = body_half_extents(self)

    def attitude(self, i):
        """(roll, pitch, yaw) at knot i: the planned orientation, else level
        at the heading."""
        if self.orientation is not None:
            return self.orientation[i]
        yaw, _ = headings(self)
        return np.array([0.0, 0.0, yaw[i]])

    def contact_runs(self, leg):
        """(first, last) interval of each maximal run in contact."""
        return runs(self.contact[:, leg])

    def flight_runs(self):
        return runs(~self.contact.any(axis=1))


def rotation(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll): body frame to world."""
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


BODY_FILL = 0.7       # the body's footprint: this share of the nominal feet's box
BODY_MIN_HALF = 0.04  # [m] half extent of a body whose feet share one point


def body_half_extents(plan):
    """Half length, width and height of the drawn body [m]: the box of the
    nominal feet in the body frame (the stance feet about the CoM, turned by
    the heading and averaged per leg), shrunk by BODY_FILL."""
    yaw, _ = headings(plan)
    nominal = []
    for leg in range(plan.k):
        on = np.flatnonzero(plan.contact[:, leg])
        if on.size == 0:
            continue
        rel = plan.foot[on, leg, :2] - plan.com[on, :2]
        c, s_ = np.cos(yaw[on]), np.sin(yaw[on])
        nominal.append([np.mean(c * rel[:, 0] + s_ * rel[:, 1]),
                        np.mean(-s_ * rel[:, 0] + c * rel[:, 1])])
    half = BODY_FILL * np.abs(np.asarray(nominal)).max(axis=0) if nominal else np.zeros(2)
    half = np.maximum(half, BODY_MIN_HALF)
    return np.array([half[0], half[1], max(BODY_MIN_HALF, 0.25 * half[0])])


def body_outline(plan, i, axes):
    """The body box at knot i seen along the missing axis: the convex hull of
    its eight corners projected onto axes (0, 1 for the top view, 0, 2 for
    the side view)."""
    signs = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)])
    corners = plan.com[i] + (signs * plan.body_half) @ rotation(*plan.attitude(i)).T
    return convex_hull(corners[:, list(axes)])


def convex_hull(points):
    """Counter-clockwise hull of 2-D points (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.round(points, 12)))
    if len(pts) <= 2:
        return np.asarray(pts)

    def half(seq):
        chain = []
        for p in seq:
            while len(chain) >= 2 and ((chain[-1][0] - chain[-2][0]) * (p[1] - chain[-2][1]) -
                                       (chain[-1][1] - chain[-2][1]) * (p[0] - chain[-2][0])) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]
    return np.asarray(half(pts) + half(reversed(pts)))


BODY_STYLE = {"facecolor": (0.55, 0.62, 0.66, 0.2), "edgecolor": (0.17, 0.24, 0.31, 0.7),
              "lw": 0.9}


def draw_bodies(ax, plan, axes, knots, zorder=3, label="body"):
    from matplotlib.patches import Polygon
    for j, i in enumerate(knots):
        ax.add_patch(Polygon(body_outline(plan, i, axes), closed=True, zorder=zorder,
                             gid="body", label=label if j == 0 else None, **BODY_STYLE))


def snapshot_knots(plan, count=5):
    return np.unique(np.linspace(0, plan.n - 1, count).round().astype(int))


def runs(mask):
    """(first, last) index pairs of the maximal True runs of a 1-D mask."""
    padded = np.concatenate(([False], np.asarray(mask, bool), [False]))
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return list(zip(edges[0::2], edges[1::2] - 1))


class Ground:
    """Terrain height: bilinear in the samples, else the nearest foothold's z."""

    def __init__(self, terrain, footholds):
        samples = terrain.get("samples")
        self.has_samples = samples is not None
        if self.has_samples:
            self.x = np.asarray(samples["x"], float)
            self.y = np.asarray(samples["y"], float)
            self.h = np.asarray(samples["height"], float)
        pts = [fh["position"] for fh in footholds]
        self.points = np.asarray(pts, float).reshape(-1, 3)
        self.gaps = terrain.get("gaps") or []
        self.no_go = terrain.get("no_go") or []
        self.type = terrain.get("type", "flat" if not self.has_samples else "")

    def varies(self):
        """Whether the sampled heights differ: level ground has no colourbar."""
        return self.has_samples and float(np.ptp(self.h)) > 1e-6

    def slope(self, x, y, step=1e-3):
        """(∂h/∂x, ∂h/∂y) by central differences of the drawn surface."""
        hx = (self.height(x + step, y) - self.height(x - step, y)) / (2 * step)
        hy = (self.height(x, y + step) - self.height(x, y - step)) / (2 * step)
        return hx, hy

    def height(self, x, y):
        x = np.asarray(x, float)
        y = np.broadcast_to(np.asarray(y, float), x.shape)
        if self.has_samples:
            return self._bilinear(x, y)
        if len(self.points) == 0:
            return np.zeros_like(x)
        d2 = (x[..., None] - self.points[:, 0]) ** 2 + \
             (y[..., None] - self.points[:, 1]) ** 2
        return self.points[np.argmin(d2, axis=-1), 2]

    def _bilinear(self, x, y):
        def locate(grid, v):
            v = np.clip(v, grid[0], grid[-1])
            i = np.clip(np.searchsorted(grid, v) - 1, 0, len(grid) - 2)
            return i, (v - grid[i]) / (grid[i + 1] - grid[i])
        i, fx = locate(self.x, x)
        j, fy = locate(self.y, y)
        h = self.h
        return ((1 - fy) * ((1 - fx) * h[j, i] + fx * h[j, i + 1])
                + fy * ((1 - fx) * h[j + 1, i] + fx * h[j + 1, i + 1]))

    def in_gap(self, x):
        x = np.asarray(x, float)
        inside = np.zeros(x.shape, bool)
        for x0, x1 in self.gaps:
            inside |= (x >= x0) & (x <= x1)
        return inside


# ---- shared axis helpers ---------------------------------------------------

def shade_flight(ax, plan, label=True):
    for j, (a, b) in enumerate(plan.flight_runs()):
        ax.axvspan(plan.t[a], plan.t[b + 1], color=FLIGHT_COLOR, lw=0, zorder=0,
                   label="flight" if label and j == 0 else None)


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


# ---- figures ---------------------------------------------------------------

def figure_com(plan, writer):
    fig = new_figure()
    axes = fig.subplots(3, 1, sharex=True,
                        gridspec_kw=margins(hspace=0.1))
    ref = plan.ref.get("com")
    span = max(1e-2, 0.02 * np.ptp(plan.com, axis=0).max())
    for a, ax in enumerate(axes):
        shade_flight(ax, plan, label=a == 0)
        ax.plot(plan.t, plan.com[:, a], color=AXIS_COLORS[a], label="optimized")
        if ref is not None:
            ax.plot(plan.t, ref[:, a], label="reference", **REF_STYLE)
        ax.set_ylabel(f"$c_{'xyz'[a]}$ [m]")
        ensure_span(ax, span)
        time_axis(ax, plan, label=a == 2)
    axes[0].legend(loc="best", ncol=3)
    fig.suptitle(f"Centre of mass — {plan.title}")
    writer.save(fig, "com.png")


def figure_momentum(plan, writer):
    fig = new_figure()
    axes = fig.subplots(2, 3, sharex=True,
                        gridspec_kw=margins(left=0.06, top=0.9, hspace=0.16, wspace=0.3))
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
            shade_flight(ax, plan, label=r == 0 and a == 0)
            ax.plot(plan.t, values[:, a], color=AXIS_COLORS[a], label="optimized")
            if ref is not None:
                ax.plot(plan.t, ref[:, a], label="reference", **REF_STYLE)
            ax.set_ylabel(f"${symbol}_{'xyz'[a]}$ [{unit}]")
            ensure_span(ax, span)
            time_axis(ax, plan, label=r == 1)
        axes[r, 0].set_title("Linear momentum" if r == 0 else "Angular momentum",
                             loc="left", fontweight="bold")
    axes[0, 0].legend(loc="best")
    fig.suptitle(f"Centroidal momentum — {plan.title}")
    writer.save(fig, "momentum.png")


def leg_grid(k):
    """(columns, rows) of the per-leg panels: one column up to four legs."""
    cols = 1 if k <= 4 else 2
    return cols, -(-k // cols)


def force_limits(plan):
    """y limits shared by the force panels, and whether f_max is inside them."""
    f = plan.force
    hi = max(f[:, :, 2].max(), 1.0)
    fmax_shown = plan.fmax is not None and plan.fmax <= 1.6 * hi
    if fmax_shown:
        hi = max(hi, plan.fmax)
    lo = min(f.min(), -plan.mu * f[:, :, 2].max())
    return (lo - 0.08 * (hi - lo), hi + 0.1 * (hi - lo)), fmax_shown


def figure_forces(plan, writer):
    fig = new_figure()
    cols, rows = leg_grid(plan.k)
    gait_height = 0.35 + 0.22 * plan.k / cols
    grid = fig.add_gridspec(rows + 1, cols, height_ratios=[1.0] * rows + [gait_height],
                            **margins(top=0.875, hspace=0.5, wspace=0.1))
    limits, fmax_shown = force_limits(plan)
    first = None
    for leg in range(plan.k):
        ax = fig.add_subplot(grid[leg // cols, leg % cols], sharex=first, sharey=first)
        first = first or ax
        plot_leg_force(ax, plan, leg, fmax_shown)
        if leg % cols == 0:
            ax.set_ylabel("force [N]")
        time_axis(ax, plan, label=False)
        ax.tick_params(labelbottom=cols > 1 and leg // cols == rows - 1)
    first.set_ylim(*limits)
    fig.legend(*first.get_legend_handles_labels(), loc="upper center",
               bbox_to_anchor=(0.5, 0.945), ncol=7, fontsize=10)
    gait = fig.add_subplot(grid[rows, :], sharex=first if cols == 1 else None)
    plot_gait(gait, plan)
    fig.suptitle(f"Contact forces and gait — {plan.title}")
    writer.save(fig, "forces.png")


def plot_leg_force(ax, plan, leg, fmax_shown):
    t, f = plan.t, plan.force[:, leg, :]
    for j, (a, b) in enumerate(runs(~plan.contact[:, leg])):
        ax.axvspan(t[a], t[b + 1], color=SWING_COLOR, lw=0, zorder=0,
                   label="no contact" if j == 0 else None)
    cone = plan.mu * np.maximum(f[:, 2], 0.0)
    # One band per contact run, from its first interval's start to its last
    # interval's end: step="post" needs the last value repeated at t[b + 1].
    for j, (a, b) in enumerate(plan.contact_runs(leg)):
        band = np.append(cone[a:b + 1], cone[b])
        ax.fill_between(t[a:b + 2], -band, band, step="post", color=FRICTION_COLOR,
                        alpha=0.35, lw=0, gid="friction",
                        label=r"friction $\pm\mu f_z$" if j == 0 else None)
    names = ("$f_x$", "$f_y$", "$f_z$")
    for a in range(3):
        ax.stairs(f[:, a], t, color=AXIS_COLORS[a], lw=1.4, label=names[a],
                  baseline=None)
    if plan.fmax is not None:
        note = "" if fmax_shown else " (off scale)"
        ax.axhline(plan.fmax, color="k", ls=":", lw=1.2,
                   label=rf"$f_{{\max}}$ = {plan.fmax:g} N{note}")
    ax.axhline(0.0, color="0.4", lw=0.6)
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
    under = plan.ground.height(plan.foot[:, :, 0], plan.foot[:, :, 1])
    z = plan.foot[:, :, 2]
    z_pad = 0.12 * max(np.ptp(z), 0.05)
    z_floor = min(z.min(), under.min()) - z_pad
    for leg in range(plan.k):
        for a in range(3):
            ax = axes[a, leg]
            for j, (s0, s1) in enumerate(runs(~plan.contact[:, leg])):
                ax.axvspan(plan.t[s0], plan.t[s1 + 1], color=SWING_COLOR, lw=0,
                           zorder=0, label="swing" if j == 0 else None)
            if a == 2:
                ax.fill_between(plan.t_mid, under[:, leg], z_floor - 1.0,
                                color=GROUND_COLOR, lw=0, zorder=1,
                                label="terrain under foot")
            ax.plot(plan.t_mid, plan.foot[:, leg, a], color=AXIS_COLORS[a],
                    zorder=3, label="foot")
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
    writer.save(fig, "feet.png")


def plot_desired_footholds(ax, plan, leg, axis):
    first = True
    for fh in plan.footholds:
        if fh["leg"] != leg:
            continue
        t0, t1 = plan.t[fh["first_interval"]], plan.t[fh["last_interval"] + 1]
        ax.plot([t0, t1], [fh["desired"][axis]] * 2, zorder=4,
                label="desired foothold" if first else None, **REF_STYLE)
        first = False


def view_limits(plan, margin=0.12):
    """(lo, hi) corners in x, y of everything the views show, with a margin."""
    pts = [plan.com[:, :2], plan.foot[:, :, :2].reshape(-1, 2)]
    if "com" in plan.ref:
        pts.append(plan.ref["com"][:, :2])
    for fh in plan.footholds:
        pts.append(np.array([fh["position"][:2], fh["desired"][:2]]))
    for region in plan.ground.no_go:
        if "circle" in region:
            x, y, r = region["circle"]
            pts.append(np.array([[x - r, y - r], [x + r, y + r]]))
        else:
            pts.append(np.asarray(region["polygon"], float))
    pts = np.vstack(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = max(margin, 0.06 * (hi - lo).max())
    return lo - pad, hi + pad


def terrain_colormap():
    from matplotlib.colors import LinearSegmentedColormap
    return LinearSegmentedColormap.from_list(
        "kleg_terrain", ["#fbfaf6", "#e4dccb", "#b9ab8e", "#8c7a5b"])


def draw_terrain_map(ax, plan, colorbar_axes=None, contours=True):
    """Heights as an image with a colourbar; level ground as one plain colour,
    named in the axes corner (a colourbar of one height says nothing)."""
    g = plan.ground
    if not g.varies():
        ax.set_facecolor("#fbfaf6")
        level = float(g.h.flat[0]) if g.has_samples else None
        if level is not None:
            ax.text(0.01, 0.01, f"level ground at z = {level:.3g} m", fontsize=9,
                    color="0.35", transform=ax.transAxes, zorder=9)
        return
    ax.set_facecolor("0.94")  # outside the sampled terrain
    lo, hi = float(g.h.min()), float(g.h.max())
    image = ax.imshow(g.h, origin="lower", extent=(g.x[0], g.x[-1], g.y[0], g.y[-1]),
                      cmap=terrain_colormap(), vmin=lo, vmax=hi,
                      interpolation="bilinear", aspect="auto", zorder=0)
    if contours and np.ptp(g.h) > 1e-6:
        ax.contour(g.x, g.y, g.h, levels=8, colors="k", linewidths=0.35,
                   alpha=0.3, zorder=1)
    if colorbar_axes is not None:
        colorbar_axes.grid(False)
        bar = ax.figure.colorbar(image, cax=colorbar_axes)
        bar.set_label("terrain height [m]")


def draw_obstacles(ax, plan, legend=True):
    from matplotlib.patches import Circle, Polygon
    style = {"facecolor": NO_GO_COLOR, "alpha": 0.3, "edgecolor": NO_GO_COLOR,
             "lw": 1.2, "hatch": "xx", "zorder": 2}
    for j, region in enumerate(plan.ground.no_go):
        label = "no-go region" if legend and j == 0 else None
        if "circle" in region:
            x, y, r = region["circle"]
            ax.add_patch(Circle((x, y), r, label=label, **style))
        else:
            ax.add_patch(Polygon(region["polygon"], closed=True, label=label, **style))
    for j, (x0, x1) in enumerate(plan.ground.gaps):
        ax.axvspan(x0, x1, facecolor="white", edgecolor="0.3", hatch="//",
                   alpha=0.85, lw=0.8, zorder=1, gid="gap",
                   label="gap (no foothold)" if legend and j == 0 else None)


def headings(plan):
    """Heading angle per knot: the planned yaw, else the reference yaw, else
    the direction of travel."""
    if plan.orientation is not None:
        return plan.orientation[:, 2], np.ones(plan.n + 1, bool)
    if "yaw" in plan.ref:
        return plan.ref["yaw"], np.ones(plan.n + 1, bool)
    v = plan.lin_mom[:, :2]
    speed = np.hypot(v[:, 0], v[:, 1])
    return np.arctan2(v[:, 1], v[:, 0]), speed > 0.05 * max(speed.max(), 1e-9)


def figure_top_view(plan, writer):
    fig = new_figure()
    grid = fig.add_gridspec(1, 2, width_ratios=[1.0, 0.2],
                            **margins(left=0.06, right=0.99, wspace=0.04))
    ax = fig.add_subplot(grid[0, 0])
    side = grid[0, 1].subgridspec(2, 2, height_ratios=[1.0, 0.8],
                                  width_ratios=[0.14, 1.0], hspace=0.05, wspace=0.0)
    legend_ax = fig.add_subplot(side[0, :])
    legend_ax.axis("off")
    cbar_ax = fig.add_subplot(side[1, 0]) if plan.ground.varies() else None
    draw_terrain_map(ax, plan, cbar_ax)
    draw_obstacles(ax, plan)
    for leg in range(plan.k):
        ax.plot(plan.foot[:, leg, 0], plan.foot[:, leg, 1], color=leg_color(leg),
                lw=0.8, alpha=0.55, zorder=3)
    if "com" in plan.ref:
        ax.plot(plan.ref["com"][:, 0], plan.ref["com"][:, 1], zorder=4,
                label="reference path", **REF_STYLE)
    ax.plot(plan.com[:, 0], plan.com[:, 1], color="k", lw=2.0, zorder=5,
            label="CoM path")
    draw_bodies(ax, plan, (0, 1), snapshot_knots(plan))
    draw_headings(ax, plan)
    ax.plot(*plan.com[0, :2], "s", color="k", ms=8, zorder=7, label="start")
    ax.plot(*plan.com[-1, :2], "*", color="k", ms=13, zorder=7, label="end")
    lo, hi = view_limits(plan)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    handles = ax.get_legend_handles_labels()[0] + foothold_handles(plan)
    draw_footholds_xy(ax, plan)
    legend_ax.legend(handles=handles, loc="upper left", fontsize=10,
                     borderaxespad=0.0, frameon=False)
    kind = f" over {plan.ground.type} terrain" if plan.ground.type else ""
    fig.suptitle(f"Top view{kind} — {plan.title}")
    writer.save(fig, "top_view.png")


HEADING_ZORDER = 4   # under the CoM path (5), so that arrows never hide it


def draw_headings(ax, plan):
    """Short thin arrows along the path; none whose tip would reach past the
    goal (the last CoM)."""
    yaw, valid = headings(plan)
    lo, hi = view_limits(plan)
    length = 0.035 * (hi - lo).max()
    step = max(1, plan.n // 8)
    to_goal = np.linalg.norm(plan.com[:, :2] - plan.com[-1, :2], axis=1)
    idx = np.asarray([i for i in range(step // 2, plan.n + 1, step)
                      if valid[i] and to_goal[i] >= 1.5 * length], int)
    if idx.size == 0:
        return
    ax.quiver(plan.com[idx, 0], plan.com[idx, 1], length * np.cos(yaw[idx]),
              length * np.sin(yaw[idx]), angles="xy", scale_units="xy", scale=1,
              width=0.0015, headwidth=6.5, headlength=6.5, headaxislength=6,
              color="#2e86c1", zorder=HEADING_ZORDER, label="heading")


def draw_footholds_xy(ax, plan):
    for fh in plan.footholds:
        c = leg_color(fh["leg"])
        (px, py, _), (dx, dy, _) = fh["position"], fh["desired"]
        ax.plot([dx, px], [dy, py], color=c, lw=0.8, zorder=5)
        ax.plot(dx, dy, "o", ms=9, mfc="none", mec=c, mew=1.5, zorder=6)
        ax.plot(px, py, "o", ms=6.5, color=c, mec="k", mew=0.5, zorder=6)


def foothold_handles(plan):
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], ls="none", marker="o", ms=7, color=leg_color(leg),
                      mec="k", mew=0.5, label=f"leg {name}")
               for leg, name in enumerate(plan.legs)]
    handles += [Line2D([], [], ls="none", marker="o", ms=9, mfc="none", mec="0.3",
                       mew=1.5, label="desired foothold"),
                Line2D([], [], ls="none", marker="o", ms=6.5, color="0.3",
                       label="optimized foothold")]
    return handles


def ground_profile(plan, xs):
    """Terrain height under x, at the y of the knot nearest in x."""
    nearest = np.argmin(np.abs(plan.com[None, :, 0] - xs[:, None]), axis=1)
    return plan.ground.height(xs, plan.com[nearest, 1])


STEPPED_TERRAINS = ("step", "stairs")


def vertical_risers(xs, h):
    """A profile of flat treads with each change of height made a vertical
    riser at the middle of the stretch over which the samples blend it (the
    terrain's own edge is far narrower than a sample cell)."""
    changing = np.abs(np.diff(h)) > 1e-9
    out_x, out_h = [xs[0]], [h[0]]
    for a, b in runs(changing):          # samples a .. b + 1 blend one edge
        mid = 0.5 * (xs[a] + xs[b + 1])
        out_x += [xs[a], mid, mid]
        out_h += [h[a], h[a], h[b + 1]]
    out_x.append(xs[-1])
    out_h.append(h[-1])
    return np.asarray(out_x), np.asarray(out_h)


def draw_ground_xz(ax, plan, x0, x1, floor):
    """Terrain profile along the path, filled down to far below floor; steps
    and stairs with vertical risers."""
    span = x1 - x0
    xs = np.linspace(x0 - 2 * span, x1 + 2 * span, 1500)
    h = ground_profile(plan, xs)
    if plan.ground.type in STEPPED_TERRAINS:
        xs, h = vertical_risers(xs, h)
    gap = plan.ground.in_gap(xs)
    bottom = floor - 10.0 * max(span, 1.0)
    ax.fill_between(xs, bottom, np.where(gap, np.nan, h), color=GROUND_COLOR,
                    lw=0, zorder=1, label="terrain")
    ax.plot(xs, np.where(gap, np.nan, h), color=GROUND_EDGE, lw=1.2, zorder=2,
            gid="ground")
    for j, (g0, g1) in enumerate(plan.ground.gaps):
        top = max(np.interp(g0, xs, h), np.interp(g1, xs, h))
        ax.fill_between([g0, g1], bottom, top, facecolor="white", edgecolor="0.3",
                        hatch="//", lw=0, zorder=1, gid="gap",
                        label="gap (no foothold)" if j == 0 else None)


def figure_side_view(plan, writer):
    fig = new_figure()
    ax = fig.add_subplot(fig.add_gridspec(1, 1, **margins(left=0.06))[0, 0])
    lo, hi = view_limits(plan)
    zs = np.concatenate([plan.com[:, 2], plan.foot[:, :, 2].ravel()])
    z_pad = 0.15 * max(np.ptp(zs), 0.1)
    floor, ceiling = zs.min() - z_pad, zs.max() + z_pad
    draw_ground_xz(ax, plan, lo[0], hi[0], floor)
    draw_snapshots_xz(ax, plan)
    for leg in range(plan.k):
        ax.plot(plan.foot[:, leg, 0], plan.foot[:, leg, 2], color=leg_color(leg),
                lw=1.3, zorder=4, label=foot_label(plan.legs[leg]))
    for fh in plan.footholds:
        c = leg_color(fh["leg"])
        ax.plot(fh["desired"][0], fh["desired"][2], "o", ms=9, mfc="none", mec=c,
                mew=1.4, zorder=5)
        ax.plot(fh["position"][0], fh["position"][2], "o", ms=6, color=c, mec="k",
                mew=0.5, zorder=6)
    if "com" in plan.ref:
        ax.plot(plan.ref["com"][:, 0], plan.ref["com"][:, 2], zorder=5,
                label="reference CoM", **REF_STYLE)
    ax.plot(plan.com[:, 0], plan.com[:, 2], color="k", lw=2.0, zorder=6, label="CoM")
    set_true_scale(ax, (lo[0], hi[0]), (floor, ceiling))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]   (true scale: z as x, no exaggeration)")
    handles = ax.get_legend_handles_labels()[0] + foothold_handles(plan)[-2:]
    ax.legend(handles=handles, loc="upper right", ncol=3, fontsize=9.5)
    fig.suptitle(f"Side view (x–z) — {plan.title}")
    writer.save(fig, "side_view.png")


def set_true_scale(ax, xlim, zlim):
    """One scale for every plan, z as x, so that heights and slopes look as
    they are: the limits are widened (z upward from the floor, else x about
    its middle) to the axes' shape."""
    pos = ax.get_position()
    width, height = ax.figure.get_size_inches()
    ratio = (pos.height * height) / (pos.width * width)
    x_span, z_span = xlim[1] - xlim[0], zlim[1] - zlim[0]
    if x_span * ratio >= z_span:
        zlim = (zlim[0], zlim[0] + x_span * ratio)
    else:
        mid = 0.5 * (xlim[0] + xlim[1])
        xlim = (mid - 0.5 * z_span / ratio, mid + 0.5 * z_span / ratio)
    ax.set_xlim(*xlim)
    ax.set_ylim(*zlim)
    ax.set_aspect(1.0, adjustable="datalim")


def foot_label(leg_name):
    return leg_name if "foot" in leg_name.lower() else f"foot {leg_name}"


def draw_snapshots_xz(ax, plan):
    """Thin stick figures at a few knots: the body box, CoM to every foot in
    contact, and the knot's time above it."""
    knots = snapshot_knots(plan)
    draw_bodies(ax, plan, (0, 2), knots)
    for i in knots:
        c = plan.com[i]
        for leg in np.flatnonzero(plan.contact[i]):
            f = plan.foot[i, leg]
            ax.plot([c[0], f[0]], [c[2], f[2]], color="0.6", lw=0.9, zorder=3)
        ax.plot(c[0], c[2], "o", color="0.5", ms=4.5, zorder=3)
        top = body_outline(plan, i, (0, 2))[:, 1].max()
        ax.annotate(f"t = {plan.t[i]:.2f} s", (c[0], top), xytext=(0, 4),
                    textcoords="offset points", ha="center", va="bottom",
                    fontsize=9, color="0.3", zorder=7, gid="snapshot_time")


# ---- orientation ----------------------------------------------------------

def ground_attitude(plan):
    """(roll, pitch) of the ground under the CoM at each knot, in the frame
    turned by the heading: roll = atan(∂h/∂(left)), pitch = −atan(∂h/∂(forward)),
    the attitude of a body lying on that ground [rad]."""
    yaw, _ = headings(plan)
    hx, hy = plan.ground.slope(plan.com[:, 0], plan.com[:, 1])
    forward = np.cos(yaw) * hx + np.sin(yaw) * hy
    left = -np.sin(yaw) * hx + np.cos(yaw) * hy
    return np.arctan(left), -np.arctan(forward)


def figure_orientation(plan, writer):
    """Roll, pitch, yaw against θ_d = (0, 0, ψ_ref), with the ground's roll
    and pitch under the CoM; only for a plan with `orientation`."""
    if plan.orientation is None:
        return
    fig = new_figure()
    axes = fig.subplots(3, 1, sharex=True, gridspec_kw=margins(hspace=0.1))
    angles = np.degrees(plan.orientation.copy())
    angles[:, 2] = np.degrees(np.unwrap(plan.orientation[:, 2]))
    reference = np.zeros((plan.n + 1, 3))
    if "yaw" in plan.ref:
        reference[:, 2] = plan.ref["yaw"]
    reference = np.degrees(reference)
    reference[:, 2] = np.degrees(np.unwrap(np.radians(reference[:, 2])))
    ground = np.degrees(np.column_stack(ground_attitude(plan)))
    names = ("roll φ", "pitch θ", "yaw ψ")
    for a, ax in enumerate(axes):
        shade_flight(ax, plan, label=a == 0)
        if a < 2 and plan.ground.has_samples:
            ax.plot(plan.t, ground[:, a], color=GROUND_EDGE, lw=1.2, gid="ground",
                    label="ground under the CoM")
        ax.plot(plan.t, reference[:, a], label="reference", **REF_STYLE)
        ax.plot(plan.t, angles[:, a], color=AXIS_COLORS[a], label="optimized")
        ax.set_ylabel(f"{names[a]} [deg]")
        ensure_span(ax, 2.0)
        time_axis(ax, plan, label=a == 2)
    entries = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, handle)
    axes[0].legend(entries.values(), entries.keys(), loc="best", ncol=4)
    fig.suptitle(f"Base orientation — {plan.title}")
    writer.save(fig, "orientation.png")


# ---- models ------------------------------------------------------------------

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


# ---- animation -------------------------------------------------------------

def write_animation(plan, writer):
    """plan.gif: the background is drawn once, each frame blits the moving
    artists over it (a full redraw per frame would take seconds)."""
    from matplotlib import animation
    if not animation.writers.is_available("pillow"):
        print("kleg: warning: plan.gif skipped: Pillow is not installed "
              "(apt-get install python3-pil)", file=sys.stderr)
        return
    from PIL import Image
    median_cut = getattr(Image, "Quantize", Image).MEDIANCUT   # Pillow < 9.1: Image.*
    no_dither = getattr(Image, "Dither", Image).NONE
    fig = new_figure(GIF_SIZE, GIF_DPI)
    side, top = fig.subplots(1, 2, width_ratios=[1.25, 1.0], gridspec_kw={
        "left": 0.06, "right": 0.985, "top": 0.8, "bottom": 0.12, "wspace": 0.16})
    scene = AnimationScene(plan, side, top)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    size = canvas.get_width_height()
    count = min(plan.n, GIF_MAX_FRAMES)
    frames, palette = [], None
    for i in np.unique(np.linspace(0, plan.n - 1, count).round().astype(int)):
        canvas.restore_region(background)
        scene.update(i)
        for artist in scene.artists:
            fig.draw_artist(artist)
        rgb = Image.frombuffer("RGBA", size, bytes(canvas.buffer_rgba()),
                               "raw", "RGBA", 0, 1).convert("RGB")
        if palette is None:  # one palette for all frames: no flicker
            palette = rgb.quantize(colors=255, method=median_cut)
        frames.append(rgb.quantize(palette=palette, dither=no_dither))
    duration = plan.t[-1] - plan.t[0]
    frame_ms = int(round(1000.0 * np.clip(duration / len(frames), 0.04, 0.25)))
    final = writer.path("plan.gif")
    with atomic_path(final) as tmp:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                       duration=frame_ms, loop=0)
    writer.written.append(final)


class AnimationScene:
    """Static background in two views (x-z, x-y) and the artists that move."""

    def __init__(self, plan, side, top):
        self.plan = plan
        lo, hi = view_limits(plan)
        zs = np.concatenate([plan.com[:, 2], plan.foot[:, :, 2].ravel()])
        z_pad = 0.1 * max(np.ptp(zs), 0.1)
        floor = zs.min() - z_pad
        draw_ground_xz(side, plan, lo[0], hi[0], floor)
        side.plot(plan.com[:, 0], plan.com[:, 2], color="0.6", lw=0.8)
        side.set_xlim(lo[0], hi[0])
        side.set_ylim(floor, zs.max() + z_pad)
        side.set_aspect("equal", adjustable="datalim")
        draw_terrain_map(top, plan, contours=False)
        draw_obstacles(top, plan, legend=False)
        top.plot(plan.com[:, 0], plan.com[:, 1], color="0.5", lw=0.8)
        top.set_xlim(lo[0], hi[0])
        top.set_ylim(lo[1], hi[1])
        top.set_aspect("equal", adjustable="datalim")
        for ax, label in ((side, "z [m]"), (top, "y [m]")):
            ax.grid(False)
            ax.set_xlabel("x [m]", fontsize=9)
            ax.set_ylabel(label, fontsize=9)
            ax.tick_params(labelsize=8)
        weight = plan.mass * max(np.linalg.norm(plan.gravity), 1e-9)
        height = np.median(plan.com[:, 2]) - np.median(plan.foot[:, :, 2])
        self.force_scale = 0.6 * max(height, 0.1) / weight  # [m/N]: m g -> 0.6 h
        self.draw_force_scale(side, weight, lo[0], zs.max() + z_pad)
        self.views = [self._moving(side, (0, 2)), self._moving(top, (0, 1))]
        self.clock = side.set_title("t = 0.00 s", loc="left", fontsize=10)
        side.figure.suptitle(plan.title, fontsize=11)
        self.legend = self.draw_legend(side.figure)
        self.artists = [a for view in self.views for a in view[1:]] + [self.clock]
        for artist in self.artists:
            artist.set_animated(True)

    def draw_force_scale(self, ax, weight, x_left, ceiling):
        """A fixed arrow of the weight m g at the force arrows' scale, in the
        top left corner, above the robot."""
        length = self.force_scale * weight
        x = x_left + 0.04 * np.ptp(ax.get_xlim())
        z = ceiling - length
        ax.annotate("", (x, z + length), (x, z), zorder=9, gid="force_scale",
                    arrowprops={"arrowstyle": "-|>", "color": AXIS_COLORS[0], "lw": 1.6,
                                "shrinkA": 0, "shrinkB": 0})
        ax.text(x, z + 0.5 * length, f"  force scale: m g = {weight:.4g} N",
                fontsize=9, va="center", color=AXIS_COLORS[0], zorder=9)

    def draw_legend(self, fig):
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
        handles = [Line2D([], [], color=leg_color(leg), lw=2, marker="o", ms=5,
                          mec="k", mew=0.4, label=name)
                   for leg, name in enumerate(self.plan.legs)]
        handles += [Line2D([], [], ls="none", marker="o", color="k", ms=6, label="CoM"),
                    Patch(label="body", **BODY_STYLE),
                    Line2D([], [], color=AXIS_COLORS[0], lw=1.6, label="contact force")]
        return fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.935),
                          ncol=len(handles), fontsize=9, frameon=False)

    def _moving(self, ax, axes):
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Polygon
        k = self.plan.k
        colors = [leg_color(leg) for leg in range(k)]
        legs = LineCollection([], colors=colors, linewidths=1.5, zorder=5)
        forces = LineCollection([], colors=AXIS_COLORS[0], linewidths=1.6, zorder=6)
        ax.add_collection(legs)
        ax.add_collection(forces)
        feet = ax.scatter(np.zeros(k), np.zeros(k), s=22, zorder=7, c=colors,
                          edgecolors="k", linewidths=0.4)
        body, = ax.plot([], [], "o", color="k", ms=6, zorder=8)
        box = ax.add_patch(Polygon(body_outline(self.plan, 0, axes), closed=True,
                                   zorder=4, gid="body", **BODY_STYLE))
        return axes, legs, forces, feet, body, box

    def update(self, i):
        plan = self.plan
        c, feet, on = plan.com[i], plan.foot[i], plan.contact[i]
        tips = feet + self.force_scale * plan.force[i]
        for (a, b), legs, forces, scatter, body, box in self.views:
            box.set_xy(body_outline(plan, i, (a, b)))
            legs.set_segments([[(c[a], c[b]), (f[a], f[b])] for f in feet])
            forces.set_segments([[(feet[j, a], feet[j, b]), (tips[j, a], tips[j, b])]
                                 for j in np.flatnonzero(on)])
            scatter.set_offsets(feet[:, [a, b]])
            scatter.set_sizes(np.where(on, 28.0, 8.0))
            body.set_data([c[a]], [c[b]])
        self.clock.set_text(f"t = {plan.t[i]:.2f} s")


# ---- layout ----------------------------------------------------------------

INDIVIDUAL_LABELS = 30  # up to this many blocks, every block is labelled


def family_key(name):
    return re.sub(r"\d+", "#", name)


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
    labelled = [(f["name"] if f["count"] == 1
                 else f"{f['key'].replace('#', '*')} (×{f['count']})",
                 f["start"], f["end"]) for f in families]
    return blocks, labelled


def block_labels(blocks, families, total, max_labels):
    """Tick positions and labels: every block when there are few, else the
    families; at least total/max_labels apart, the widest kept first."""
    if len(blocks) <= INDIVIDUAL_LABELS:
        items = [(b["name"], b["offset"], b["offset"] + b["size"]) for b in blocks]
    else:
        items = families
    gap = total / max_labels
    kept = []
    for label, start, end in sorted(items, key=lambda f: f[1] - f[2]):
        centre = 0.5 * (start + end - 1)
        if all(abs(centre - other) >= gap for other, _ in kept):
            kept.append((centre, label))
    kept.sort()
    return [c for c, _ in kept], [name for _, name in kept]


def block_bar(ax, blocks, vertical):
    """One coloured span per block: a hue per family, alternating shades."""
    from matplotlib.collections import PolyCollection
    pairs = mpl.colormaps["tab20"].colors
    hues, previous, shade = {}, None, 0
    boxes, colors = [], []
    for b in blocks:
        key = family_key(b["name"])
        hue = hues.setdefault(key, len(hues) % 10)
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
    grid = fig.add_gridspec(2, 2, width_ratios=[0.028, 1.0], height_ratios=[0.04, 1.0])
    spy = fig.add_subplot(grid[1, 1])
    vbar = fig.add_subplot(grid[0, 1])
    cbar = fig.add_subplot(grid[1, 0])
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
    ticks, labels = block_labels(var_blocks, var_families, max(n, 1), 45)
    vbar.tick_params(axis="x", top=True, labeltop=True, bottom=False,
                     labelbottom=False, length=2)
    vbar.set_xticks(ticks, labels, rotation=40, ha="left", rotation_mode="anchor",
                    fontsize=9.5)
    vbar.set_yticks([])
    block_bar(cbar, con_blocks, vertical=True)
    ticks, labels = block_labels(con_blocks, con_families, max(m, 1), 38)
    cbar.set_yticks(ticks, labels, fontsize=9.5)
    cbar.tick_params(axis="y", length=2)
    cbar.set_xticks([])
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


# --------------------------------------------------------------------------

# The figures by file stem, in drawing order: (stem, draws it, needs).
FIGURES = (("com", figure_com, "solution"), ("momentum", figure_momentum, "solution"),
           ("forces", figure_forces, "solution"), ("feet", figure_feet, "solution"),
           ("top_view", figure_top_view, "solution"),
           ("side_view", figure_side_view, "solution"),
           ("orientation", figure_orientation, "solution"),
           ("plan", write_animation, "solution"), ("layout", figure_layout, "layout"))
FIGURE_NAMES = tuple(name for name, _, _ in FIGURES)
MAX_JOBS = 4


def run_task(task):
    """Draws one figure; returns the paths written and the seconds it took."""
    figure, data, folder = task
    start = time.perf_counter()
    writer = Writer(folder)
    figure(data, writer)
    return writer.written, time.perf_counter() - start


def warm_up():
    """Loads the fonts once, so that forked workers inherit them."""
    fig = new_figure((1.0, 1.0), 50)
    fig.text(0.5, 0.5, r"warm $f_z$ [N]", fontweight="bold")
    fig.canvas.draw()


def render(tasks, jobs):
    """Runs the tasks, in forked worker processes when jobs > 1; yields
    (paths, seconds) per task as each finishes."""
    import multiprocessing
    jobs = min(jobs, len(tasks))
    if jobs <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        yield from map(run_task, tasks)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed
    warm_up()
    try:
        pool = ProcessPoolExecutor(max_workers=jobs,
                                   mp_context=multiprocessing.get_context("fork"))
    except OSError:  # no semaphores here (e.g. no /dev/shm): draw in turn
        yield from map(run_task, tasks)
        return
    with pool:
        futures = [pool.submit(run_task, task) for task in tasks]
        for future in as_completed(futures):
            yield future.result()


def default_jobs():
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:
        cpus = os.cpu_count() or 1
    return max(1, min(MAX_JOBS, cpus))


def figure_list(text, parser):
    names = [name.strip() for name in text.split(",") if name.strip()]
    unknown = [name for name in names if name not in FIGURE_NAMES]
    if unknown or not names:
        parser.error(f"--only: unknown figure '{(unknown or [text])[0]}' "
                     f"(one of: {', '.join(FIGURE_NAMES)})")
    return set(names)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="kleg_plot.py", description="Figures for a kleg plan.")
    parser.add_argument("solution", nargs="?", help="solution.json written by kleg plan")
    parser.add_argument("--out", required=True, help="folder for the figures")
    parser.add_argument("--terrain", help="terrain.json (overrides the solution's terrain)")
    parser.add_argument("--layout", help="layout.json: draw layout.png")
    parser.add_argument("--no-animation", action="store_true", help="skip plan.gif")
    parser.add_argument("--only", metavar="NAME,...",
                        help="draw only these figures, by file stem: " + ", ".join(FIGURE_NAMES))
    parser.add_argument("--progress", action="store_true",
                        help="a line per figure with its seconds and the total, "
                             "in place of the paths")
    parser.add_argument("--drawn-before", nargs=2, type=float, default=[0, 0.0], metavar=("COUNT", "SECONDS"),
                        help="figures the caller drew and their seconds, counted in --progress's total")
    parser.add_argument("--jobs", type=int, default=default_jobs(),
                        help="figures drawn in parallel (default: CPUs, at most "
                             f"{MAX_JOBS}; 1 draws them in this process)")
    args = parser.parse_args(argv)
    if args.solution is None and args.layout is None:
        parser.error("give SOLUTION.json, --layout LAYOUT.json, or both")
    if args.terrain and args.solution is None:
        parser.error("--terrain needs SOLUTION.json")
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    args.only = figure_list(args.only, parser) if args.only is not None else set(FIGURE_NAMES)
    if args.no_animation:
        args.only.discard("plan")
    return args


def parse_models_args(argv):
    parser = argparse.ArgumentParser(
        prog="kleg_plot.py models",
        description="models.png: the plans of one scenario under several models.")
    parser.add_argument("solutions", nargs="+", metavar="SOLUTION.json")
    parser.add_argument("--out", required=True, help="folder for models.png")
    parser.add_argument("--labels", required=True,
                        help="comma-separated names of the models, one per solution")
    args = parser.parse_args(argv)
    args.labels = [label.strip() for label in args.labels.split(",")]
    if len(args.labels) != len(args.solutions):
        parser.error(f"--labels names {len(args.labels)} models for "
                     f"{len(args.solutions)} solutions")
    return args


def prepare_out(folder):
    """Creates the output folder; returns an exit status, or None when done."""
    try:
        import_matplotlib()
    except ImportError:
        print("kleg: plots skipped: matplotlib is not installed "
              "(apt-get install python3-matplotlib)", file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        print(f"kleg: {folder}: cannot create the output folder: {e.strerror}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    return None


def main_models(argv):
    args = parse_models_args(argv)
    try:
        docs = [check_solution(load_json(path), path) for path in args.solutions]
    except InputError as e:
        print(e, file=sys.stderr)
        return EXIT_BAD_INPUT
    failed = prepare_out(args.out)
    if failed is not None:
        return failed
    writer = Writer(args.out)
    figure_models([Plan(doc, doc.get("terrain")) for doc in docs], args.labels, writer)
    for path in writer.written:
        print(path)
    return 0

# ---- mpc ---------------------------------------------------------------------

def load_mpc(folder):
    """The columns of mpc.csv (as float arrays, status as strings) and mpc.json."""
    csv_path, json_path = os.path.join(folder, "mpc.csv"), os.path.join(folder, "mpc.json")
    try:
        with open(csv_path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(csv_path, None, f"cannot read: {e.strerror}") from None
    summary = load_json(json_path)
    needed = ("time", "solve_seconds", "setup_seconds", "com_x", "com_y", "com_z",
              "planned_com_x", "planned_com_y", "open_loop_com_x", "open_loop_com_y",
              "push_x", "push_y")
    if not rows:
        raise InputError(csv_path, None, "no ticks")
    for key in needed:
        if key not in rows[0]:
            raise InputError(csv_path, key, "no such column")
    columns = {}
    for key in rows[0]:
        try:
            columns[key] = np.array([float(r[key]) for r in rows])
        except ValueError:
            columns[key] = [r[key] for r in rows]
    return columns, summary


def figure_mpc_tracking(columns, summary, writer):
    """mpc_tracking.png: tracking error and solve time per tick."""
    fig = new_figure()
    err_ax, time_ax = fig.subplots(2, 1, sharex=True, gridspec_kw=margins(hspace=0.25, top=0.9))
    t = columns["time"]
    error = np.hypot(np.hypot(columns["com_x"] - columns["planned_com_x"],
                              columns["com_y"] - columns["planned_com_y"]),
                     columns["com_z"] - columns["planned_com_z"])
    err_ax.plot(t, 100.0 * error, color="C0", label="closed loop |c - c_plan|")
    pushed = np.hypot(columns["push_x"], columns["push_y"]) > 0.0
    for n, (first, last) in enumerate(runs(pushed)):
        err_ax.axvspan(t[first], t[last] + summary.get("tick_seconds", 0.0), color="C3",
                       alpha=0.15, label="push" if n == 0 else None)
    err_ax.set_ylabel("tracking error [cm]")
    err_ax.legend(loc="upper right")
    err_ax.grid(True, alpha=0.3)
    time_ax.plot(t, 1e3 * columns["solve_seconds"], color="C1", label="solve")
    time_ax.plot(t, 1e3 * columns["setup_seconds"], color="C2", label="setup")
    deadline = 1e3 * summary.get("tick_seconds", 0.0)
    if deadline > 0.0:
        time_ax.axhline(deadline, color="k", linestyle="--", label=f"deadline {deadline:.0f} ms")
    time_ax.set_xlabel("t [s]")
    time_ax.set_ylabel("per tick [ms]")
    time_ax.set_title(f"{summary.get('solver', '')}: solve median "
                      f"{1e3 * summary['solve_seconds']['median']:.2f} ms, "
                      f"p99 {1e3 * summary['solve_seconds']['p99']:.2f} ms")
    time_ax.legend(loc="upper right")
    time_ax.grid(True, alpha=0.3)
    fig.suptitle(f"{summary.get('scenario', '')}: closed loop at {summary.get('rate', 0):.4g} Hz, "
                 f"window {summary.get('horizon', 0):.3g} s")
    writer.save(fig, "mpc_tracking.png")


def figure_mpc_top_view(columns, summary, writer):
    """mpc_top_view.png: the first plan, its open-loop replay and the closed loop."""
    fig = new_figure()
    ax = fig.subplots(1, 1, gridspec_kw=margins())
    ax.plot(columns["planned_com_x"], columns["planned_com_y"], color="k", linestyle="--",
            label="first plan")
    ax.plot(columns["open_loop_com_x"], columns["open_loop_com_y"], color="C3",
            label=f"open-loop replay (ends {summary['open_loop']['final_position_error']:.2f} m off)")
    ax.plot(columns["com_x"], columns["com_y"], color="C0",
            label=f"closed loop (ends {summary['final_position_error']:.3f} m off)")
    pushed = np.hypot(columns["push_x"], columns["push_y"]) > 0.0
    if pushed.any():
        i = int(np.argmax(pushed))
        scale = 0.3 / max(1e-9, np.hypot(columns["push_x"][i], columns["push_y"][i]))
        ax.annotate("", xy=(columns["com_x"][i] + scale * columns["push_x"][i],
                            columns["com_y"][i] + scale * columns["push_y"][i]),
                    xytext=(columns["com_x"][i], columns["com_y"][i]),
                    arrowprops={"arrowstyle": "->", "color": "C3", "lw": 2})
        ax.plot([], [], color="C3", marker=r"$\rightarrow$", linestyle="none", label="push")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(f"{summary.get('scenario', '')}: top view of the CoM under the same push")
    writer.save(fig, "mpc_top_view.png")


def main_mpc(argv):
    parser = argparse.ArgumentParser(
        prog="kleg_plot.py mpc",
        description="mpc_tracking.png and mpc_top_view.png from the folder of kleg mpc.")
    parser.add_argument("folder", metavar="MPC_FOLDER", help="holds mpc.csv and mpc.json")
    parser.add_argument("--out", required=True, help="folder for the figures")
    args = parser.parse_args(argv)
    failed = prepare_out(args.out)
    if failed is not None:
        return failed
    try:
        columns, summary = load_mpc(args.folder)
    except InputError as e:
        print(e, file=sys.stderr)
        return EXIT_BAD_INPUT
    writer = Writer(args.out)
    figure_mpc_tracking(columns, summary, writer)
    figure_mpc_top_view(columns, summary, writer)
    for path in writer.written:
        print(path)
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["models"]:
        return main_models(argv[1:])
    if argv[:1] == ["mpc"]:
        return main_mpc(argv[1:])
    args = parse_args(argv)
    try:
        solution = layout = terrain = None
        if args.solution:
            solution = check_solution(load_json(args.solution), args.solution)
            terrain = solution.get("terrain")
            if args.terrain:
                terrain = load_terrain_file(args.terrain)
        if args.layout:
            layout = check_layout(load_json(args.layout), args.layout)
    except InputError as e:
        print(e, file=sys.stderr)
        return EXIT_BAD_INPUT
    failed = prepare_out(args.out)
    if failed is not None:
        return failed
    start = time.perf_counter() - args.drawn_before[1]
    data = {"solution": Plan(solution, terrain) if solution is not None else None,
            "layout": layout}
    tasks = [(figure, data[needs], args.out) for name, figure, needs in FIGURES
             if name in args.only and data[needs] is not None]
    count = int(args.drawn_before[0])
    for paths, seconds in render(tasks, args.jobs):
        for path in paths:
            count += 1
            if args.progress:
                print(f"  drew {os.path.basename(path):<16} {seconds:6.2f} s", flush=True)
            else:
                print(path, flush=True)
    if args.progress:
        print(f"figures: {count} drawn in {time.perf_counter() - start:.2f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
