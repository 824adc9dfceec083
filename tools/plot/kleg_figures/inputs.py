"""Reading and checking the input files: solution.json, terrain.json,
layout.json and the mpc.csv/mpc.json pair (plain Python, so that a malformed
file is refused without numpy or matplotlib)."""

import csv
import json
import math
import os
import stat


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
        """value must be nested lists of shape dims; leaf 'number', 'bool', or
        'vector_or_null' (null, or 3 finite numbers)."""
        self._array(value, key, key, dims, dims, leaf)
        return value

    def _array(self, value, top, key, dims, all_dims, leaf):
        if not dims and leaf == "vector_or_null":
            if value is not None:
                self._array(value, top, key, [3], all_dims + [3], "number")
            return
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


KNOT_VECTORS = ("com", "lin_mom", "ang_mom")
SOLUTION_SCHEMA = "solution.schema.json"
_HERE = os.path.dirname(os.path.abspath(__file__))
# Where the schemas are: beside the package in the wheel, share/kleg/schema
# beside share/kleg/kleg_figures when installed, docs/schema in the source tree.
SCHEMA_FOLDERS = (os.path.join(_HERE, "schemas"), os.path.join(_HERE, os.pardir, "schema"),
                  os.path.join(_HERE, os.pardir, os.pardir, os.pardir, "docs", "schema"))
_validators = {}


def schema_path(name=SOLUTION_SCHEMA):
    """The first of SCHEMA_FOLDERS that holds the schema `name`, or None."""
    for folder in SCHEMA_FOLDERS:
        candidate = os.path.normpath(os.path.join(folder, name))
        if os.path.isfile(candidate):
            return candidate
    return None


def _validator(path):
    """The draft-04 validator of solution.schema.json, made once."""
    if "solution" not in _validators:
        try:
            import jsonschema
        except ImportError:
            raise InputError(path, None, "cannot be checked: the Python module jsonschema is missing "
                                         "(tools/install-deps.sh installs python3-jsonschema)") from None
        where = schema_path()
        if where is None:
            raise InputError(path, None, f"cannot be checked: {SOLUTION_SCHEMA} is in none of "
                                         + ", ".join(os.path.normpath(f) for f in SCHEMA_FOLDERS))
        with open(where, encoding="utf-8") as f:
            _validators["solution"] = jsonschema.Draft4Validator(json.load(f))
    return _validators["solution"]


def _key_path(parts):
    """("footholds", 1, "desired") as footholds[1].desired."""
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


# A schema's types in the words kleg view uses for them.
_TYPE_WORDS = {"number": "a number", "integer": "a whole number", "string": "a string", "boolean": "true or false",
               "array": "an array", "object": "an object", "null": "null"}


def _schema_fault(error):
    """The key and the message of a jsonschema error, the key's path in full."""
    key = _key_path(error.absolute_path)
    join = (lambda name: f"{key}.{name}" if key else name)
    instance, rule = error.instance, error.validator
    if rule == "required" and isinstance(instance, dict):
        return join(next(r for r in error.validator_value if r not in instance)), "missing"
    if rule == "additionalProperties" and isinstance(instance, dict):
        known = error.schema.get("properties", {})
        return join(next(name for name in instance if name not in known)), "not a key the schema knows"
    if rule == "type":
        kinds = error.validator_value if isinstance(error.validator_value, list) else [error.validator_value]
        return key, "must be " + " or ".join(_TYPE_WORDS.get(kind, kind) for kind in kinds)
    return key, error.message[:120]


def check_by_schema(doc, path):
    """Refuses a document that does not match docs/schema/solution.schema.json,
    naming the key of the fault jsonschema finds most relevant."""
    import jsonschema
    error = jsonschema.exceptions.best_match(_validator(path).iter_errors(doc))
    if error is not None:
        key, message = _schema_fault(error)
        raise InputError(path, key or None, message)


def check_solution(doc, path):
    """Validate a solution.json document by its schema, then what the figures
    need that a schema cannot say: one N and one K throughout, a time axis
    that steps by dt (or sums the durations), footholds in contact, finite
    numbers and an increasing terrain grid; returns it."""
    check_by_schema(doc, path)
    ck = _Checker(path)
    time = ck.array(doc["time"], "time", [None])
    n = len(time) - 1
    k = len(doc["legs"])
    dt = doc["dt"]
    timed = doc.get("durations") is not None
    for i in range(n):
        step = time[i + 1] - time[i]
        if step <= 0 or (not timed and abs(step - dt) > 1e-3 * dt):
            ck.fail("time", f"time[{i + 1}] - time[{i}] = {step:.6g} "
                            f"does not match dt = {dt:.6g}")
    if timed:
        _check_durations(ck, doc, time)
    ck.array(doc["gravity"], "gravity", [3])
    for key in KNOT_VECTORS:
        ck.array(doc[key], key, [n + 1, 3])
    ck.array(doc["contact"], "contact", [n, k], leaf="bool")
    ck.array(doc["force"], "force", [n, k, 3])
    ck.array(doc["foot"], "foot", [n, k, 3])
    ck.array(doc["swing"], "swing", [n + 1, k], leaf="vector_or_null")
    ck.array(doc["external_force"], "external_force", [n, 3])
    _check_footholds(ck, doc["footholds"], n, k, doc["contact"])
    _check_reference(ck, doc["reference"], n)
    if doc.get("orientation") is not None:
        ck.array(doc["orientation"], "orientation", [n + 1, 3])
    if doc.get("reach") is not None and len(doc["reach"]) != k:
        ck.fail("reach", f"{len(doc['reach'])} boxes for {k} legs")
    for name in doc["objective_terms"]:
        ck.number(doc["objective_terms"], name, prefix="objective_terms.")
    fmax = doc["max_normal_force"]
    if fmax is not None and (not _is_number(fmax) or fmax <= 0):
        ck.fail("max_normal_force", "expected a positive number or null")
    check_terrain(doc["terrain"], path, "terrain.")
    return doc


def _check_footholds(ck, footholds, n, k, contact):
    """Each contact run on a leg and intervals of the plan, in contact throughout."""
    for j, fh in enumerate(footholds):
        key = f"footholds[{j}]"
        leg = ck.integer(fh, "leg", 0, k - 1, prefix=key + ".")
        first = ck.integer(fh, "first_interval", 0, n - 1, prefix=key + ".")
        last = ck.integer(fh, "last_interval", first, n - 1, prefix=key + ".")
        for sub in ("position", "desired"):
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
    for key in KNOT_VECTORS:
        ck.array(ref[key], f"reference.{key}", [n + 1, 3])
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
    stones = terrain.get("stones") or []
    if not isinstance(stones, list):
        ck.fail(prefix + "stones", "expected an array")
    for j, stone in enumerate(stones):
        key = f"{prefix}stones[{j}]"
        if not isinstance(stone, dict) or not isinstance(stone.get("height"), (int, float)):
            ck.fail(key, "expected {circle: [x, y, r] | polygon: [[x, y], ...], height}")
        if "circle" in stone:
            ck.array(stone["circle"], key + ".circle", [3])
        else:
            ck.array(stone.get("polygon"), key + ".polygon", [None, 2])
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


def load_columns(csv_path, needed, empty):
    """The columns of a CSV file by header, as float arrays (a column that is
    not numeric as strings); InputError when it cannot be read, has no rows
    (`empty` says what is missing) or lacks a needed column."""
    import numpy as np
    try:
        with open(csv_path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(csv_path, None, f"cannot read: {e.strerror}") from None
    if not rows:
        raise InputError(csv_path, None, empty)
    for key in needed:
        if key not in rows[0]:
            raise InputError(csv_path, key, "no such column")
    columns = {}
    for key in rows[0]:
        try:
            columns[key] = np.array([float(r[key]) for r in rows])
        except ValueError:
            columns[key] = [r[key] for r in rows]
    return columns


def load_mpc(folder):
    """The columns of mpc.csv (as float arrays, status as strings) and mpc.json."""
    needed = ("time", "solve_seconds", "setup_seconds", "com_x", "com_y", "com_z",
              "planned_com_x", "planned_com_y", "open_loop_com_x", "open_loop_com_y",
              "push_x", "push_y")
    columns = load_columns(os.path.join(folder, "mpc.csv"), needed, "no ticks")
    return columns, load_json(os.path.join(folder, "mpc.json"))


def simulated_solution_path(folder, summary_path, summary, given):
    """The plan a simulation ran: `given`, else simulate.json's `solution` as
    written (relative to the working directory of the run), else beside the
    folder (kleg simulate's default folder is `simulate` beside the plan)."""
    if given:
        return given
    recorded = summary.get("solution")
    if not isinstance(recorded, str) or not recorded:
        raise InputError(summary_path, "solution", "names no plan: give --solution")
    beside = os.path.join(os.path.dirname(os.path.abspath(folder)), os.path.basename(recorded))
    for path in (recorded, beside):
        if os.path.isfile(path):
            return path
    raise InputError(summary_path, "solution", f"{recorded} is not found (nor {beside}): give --solution")


def load_simulate(folder, solution_path=None):
    """The columns of simulate.csv, simulate.json and the plan it ran."""
    summary_path = os.path.join(folder, "simulate.json")
    summary = load_json(summary_path)
    for key in ("com_error_max", "orientation_error_max", "slip_max"):
        if key not in summary:
            raise InputError(summary_path, key, "missing")
    path = simulated_solution_path(folder, summary_path, summary, solution_path)
    solution = check_solution(load_json(path), path)
    if "joints" not in solution:
        raise InputError(path, "joints", "missing: the plan of a robot from its URDF has them")
    needed = ["time", "base_qx", "base_qy", "base_qz", "base_qw"]
    needed += [f"{kind}_{axis}" for kind in ("com", "planned_com") for axis in "xyz"]
    needed += [f"force_{leg}_z" for leg in solution["legs"]] + [f"slip_{leg}" for leg in solution["legs"]]
    columns = load_columns(os.path.join(folder, "simulate.csv"), needed, "no rows")
    return columns, summary, solution
