"""The schemas of docs/schema against what kleg writes, read by Python's
jsonschema; and kleg.Solution against the schema of solution.json: a property
for each key, the same values, the units in the docstrings.

Run with the other tests of tests/python (ctest's python_module).
"""

import csv
import importlib
import io
import json
import math
import os
import re
import subprocess

import jsonschema
import numpy as np
import pytest

import kleg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")
SCHEMAS = os.path.join(ROOT, "docs", "schema")
KLEG = os.environ.get("KLEG_BINARY", os.path.join(ROOT, "build", "bin", "kleg"))
TROT = os.path.join(EXAMPLES, "quadruped_trot.yaml")
SWEEP = importlib.import_module("kleg.sweep")  # the module, which kleg.sweep (the function) hides
# A unit stands in brackets at the end of a schema's description.
UNIT = re.compile(r"\[([^\[\]]+)\]\.?$")


def schema(name):
    with open(os.path.join(SCHEMAS, f"{name}.schema.json"), encoding="utf-8") as f:
        return json.load(f)


def validator(name):
    return jsonschema.Draft4Validator(schema(name))


def faults(name, document):
    """Each fault as 'key.path[i]: message', the key path as kleg view names it."""
    def path(error):
        text = ""
        for part in error.absolute_path:
            text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
        return text
    return [f"{path(e)}: {e.message}" for e in validator(name).iter_errors(document)]


@pytest.fixture(scope="module")
def trot(tmp_path_factory):
    """A plan of the default example and the solution.json it saves."""
    folder = tmp_path_factory.mktemp("trot")
    solution = kleg.plan(TROT)
    solution.save(str(folder))
    with open(folder / "solution.json", encoding="utf-8") as f:
        document = json.load(f)
    return solution, document, folder


@pytest.mark.parametrize("name", ["solution", "mpc", "sweep_row"])
def test_each_schema_is_a_draft4_schema(name):
    jsonschema.Draft4Validator.check_schema(schema(name))
    assert schema(name)["$schema"] == "http://json-schema.org/draft-04/schema#"


def test_a_saved_solution_matches_its_schema(trot):
    _, document, _ = trot
    assert faults("solution", document) == []


def test_a_removed_key_or_a_wrong_type_is_named(trot):
    _, document, _ = trot
    for key in ("problem", "terrain", "violations", "dt"):
        broken = dict(document)
        del broken[key]
        assert faults("solution", broken) == [f": '{key}' is a required property"]
    broken = json.loads(json.dumps(document))
    broken["footholds"][1]["position"] = "here"
    assert faults("solution", broken) == ["footholds[1].position: 'here' is not of type 'array'"]
    broken = json.loads(json.dumps(document))
    broken["iterations"] = 2.5
    assert faults("solution", broken) == ["iterations: 2.5 is not of type 'integer'"]
    broken = json.loads(json.dumps(document))
    broken["unknown"] = 1
    assert any("unknown" in fault for fault in faults("solution", broken))


def test_the_mpc_summary_matches_its_schema(tmp_path):
    run = subprocess.run([KLEG, "mpc", os.path.join(EXAMPLES, "quadruped_mpc.yaml"), "--quiet", "--no-plots",
                          "--out", str(tmp_path / "mpc")], capture_output=True, text=True)
    assert run.returncode in (0, 1), run.stderr
    with open(tmp_path / "mpc" / "mpc.json", encoding="utf-8") as f:
        summary = json.load(f)
    assert faults("mpc", summary) == []
    del summary["solve_seconds"]["p99"]
    summary["met_rate"] = "yes"
    assert sorted(faults("mpc", summary)) == ["met_rate: 'yes' is not of type 'boolean'",
                                              "solve_seconds: 'p99' is a required property"]


def csv_row(row):
    """A row of sweep.csv with its numbers as numbers."""
    typed = dict(row)
    typed["point"], typed["iterations"] = int(row["point"]), int(row["iterations"])
    for key in ("seconds", "objective", "max_violation"):
        typed[key] = float(row[key])
    return typed


def test_the_rows_of_a_sweep_match_their_schema(tmp_path):
    out = tmp_path / "sweep"
    table = kleg.sweep(TROT, {"solver.max_iterations": [1, 100], "gait.dt": [0.05]}, out=str(out),
                       executor="sequential")
    rows = [{"point": int(point), **row} for point, row in zip(table.index, table.to_dict(orient="records"))]
    assert [row["status"] for row in rows] == ["max_iterations", "converged"]
    with open(out / "sweep.csv", newline="", encoding="utf-8") as f:
        rows += [csv_row(row) for row in csv.DictReader(f)]
    # The row of a point that was not solved, as a sweep makes it.
    rows += [{"point": 7, "gait.dt": 0.05, **SWEEP.failed_row(status, "what went wrong")}
             for status in (SWEEP.INPUT_ERROR, SWEEP.WORKER_DIED, SWEEP.ERROR)]
    assert len(rows) == 7
    for row in rows:
        assert faults("sweep_row", row) == [], row
    broken = dict(rows[-1])
    del broken["folder"]
    broken["iterations"] = "4"
    assert sorted(faults("sweep_row", broken)) == [": 'folder' is a required property",
                                                   "iterations: '4' is not of type 'integer'"]


def solution_properties():
    return {name for name, value in vars(kleg.Solution).items() if isinstance(value, property)}


def test_solution_has_a_property_for_each_key_of_the_schema_and_no_other():
    keys = set(schema("solution")["properties"])
    assert keys - solution_properties() == set(), "keys of solution.json that kleg.Solution lacks"
    assert solution_properties() - keys == set(), "properties of kleg.Solution that solution.json lacks"


def test_each_property_is_documented_with_the_schemas_unit():
    for key, spec in schema("solution")["properties"].items():
        doc = getattr(kleg.Solution, key).__doc__
        assert doc, key
        unit = UNIT.search(spec["description"])
        if unit:
            assert f"[{unit.group(1)}]" in doc, f"{key}: {doc!r} does not state [{unit.group(1)}]"


def numeric(values):
    """Whether nested lists hold numbers (or flags) alone: what a NumPy array holds."""
    return all(numeric(v) if isinstance(v, list) else isinstance(v, (int, float)) for v in values)


def with_nan(values, shape):
    """Nested lists of numbers and nulls as `shape`, each null (a number or a
    whole vector) as nan: how a property holds what JSON leaves out."""
    if values is None:
        return np.full(shape, np.nan).tolist() if shape else np.nan
    if not shape:
        return values
    return [with_nan(v, shape[1:]) for v in values]


def same(value, expected, key):
    """A property's value against solution.json's: arrays of numbers as NumPy arrays."""
    if isinstance(expected, dict):
        assert isinstance(value, dict) and set(value) == set(expected), key
        for name in expected:
            same(value[name], expected[name], f"{key}.{name}")
    elif isinstance(expected, list) and expected and numeric(expected):
        assert isinstance(value, np.ndarray), f"{key}: {type(value).__name__}, not a NumPy array"
        np.testing.assert_allclose(value, np.array(expected, dtype=value.dtype), rtol=0, atol=1e-12, err_msg=key)
    elif isinstance(expected, list) and expected and isinstance(value, np.ndarray):
        # Nulls among the numbers (swing: a leg in contact) are nan.
        np.testing.assert_allclose(value, np.array(with_nan(expected, value.shape), dtype=float), rtol=0,
                                   atol=1e-12, equal_nan=True, err_msg=key)
    elif isinstance(expected, list) and not expected:
        assert len(value) == 0, key  # an empty list, or an empty array where arrays are meant (gaps)
    elif isinstance(expected, list):
        assert isinstance(value, list) and len(value) == len(expected), key
        for i, (v, e) in enumerate(zip(value, expected)):
            same(v, e, f"{key}[{i}]")
    elif isinstance(expected, float):
        assert value == pytest.approx(expected, rel=1e-12, abs=1e-300), key
    else:
        assert value == expected and type(value) is type(expected), key


def test_each_property_holds_what_solution_json_holds(trot):
    solution, document, _ = trot
    for key, expected in document.items():
        if key not in ("solve_seconds", "setup_seconds"):  # written rounded
            same(getattr(solution, key), expected, key)
    for key in set(schema("solution")["properties"]) - set(document):
        assert getattr(solution, key) is None, f"{key}: absent from solution.json, so None"
    assert solution.footholds[0]["position"].shape == (3,)
    assert solution.terrain["gaps"].shape == (0, 2)


def test_the_optional_keys_of_a_timed_plan():
    solution = kleg.plan(os.path.join(EXAMPLES, "quadruped_trot_timed.yaml"))
    assert solution.durations.shape == solution.written_durations.shape
    assert solution.durations.sum() == pytest.approx(solution.time[-1])
    turning = kleg.plan(os.path.join(EXAMPLES, "quadruped_turn.yaml"), verbose=False)
    assert turning.orientation.shape == turning.com.shape


def test_to_pandas_is_trajectory_csv(trot):
    solution, _, folder = trot
    frame = solution.to_pandas()
    with open(folder / "trajectory.csv", encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    assert list(frame.columns) == header
    assert frame.index.name == "knot" and len(frame) == len(solution.time)
    np.testing.assert_allclose(frame[["com_x [m]", "com_y [m]", "com_z [m]"]].to_numpy(), solution.com, rtol=1e-9)
    on_ground = np.where(solution.contact[:, 1], solution.force[:, 1, 2], np.nan)  # nan off the ground
    np.testing.assert_allclose(frame["RF_force_z [N]"].to_numpy()[:-1], on_ground, rtol=1e-9)
    assert math.isnan(frame["LF_contact"].iloc[-1])


def test_repr_names_status_solver_iterations_objective_knots_and_legs(trot):
    solution, _, _ = trot
    text = repr(solution)
    assert text == (f"Solution(status='{solution.status}', solver='{solution.solver}', "
                    f"iterations={solution.iterations}, objective={solution.objective:.10g}, "
                    f"knots={len(solution.time)}, legs=['LF', 'RF', 'LH', 'RH'])")


def test_scenario_legs_are_names_like_solution_legs(trot):
    solution, _, _ = trot
    scenario = kleg.Scenario.load(TROT)
    assert scenario.legs == solution.legs == ["LF", "RF", "LH", "RH"]
    assert scenario.leg_count == 4
