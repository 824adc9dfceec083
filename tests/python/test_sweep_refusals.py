"""kleg sweep refuses what it cannot sweep before its first point (exit 2,
one line naming the option and its value, nothing planned or written), reads
a grid's values as YAML, bounds the grid, replaces its output folder whole
and streams its table into it."""

import fcntl
import os
import shutil
import signal
import socket
import subprocess
import time

import pandas
import pytest

import kleg
from kleg.sweep import DASK_CONNECT_TIMEOUT, MAX_POINTS, grid_points, plan_point
from kleg.__main__ import parse_grid, positive_count

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "..", "examples")
TROT = os.path.join(EXAMPLES, "quadruped_trot.yaml")
KLEG = os.environ.get("KLEG_BINARY", os.path.join(HERE, "..", "..", "build", "bin", "kleg"))
JUMP_PLUGIN = os.environ.get("KLEG_JUMP_PLUGIN", os.path.join(HERE, "..", "..", "build", "plugins",
                                                              "libkleg_jump_phase.so"))
# One iteration: a point plans in milliseconds (status max_iterations, exit 1).
QUICK = ["--set", "solver.max_iterations=1", "--quiet"]


def kleg_sweep(*words, scenario=TROT):
    return subprocess.run([KLEG, "sweep", str(scenario), *map(str, words)], capture_output=True, text=True,
                          timeout=120)


def assert_refused(run, *message_parts):
    """Exit 2, one line on stderr holding every part, nothing planned."""
    assert run.returncode == 2, run.stderr
    lines = run.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("kleg: "), run.stderr
    for part in message_parts:
        assert part in lines[0], lines[0]
    assert run.stdout == ""  # no table: no point ran


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("grid, message", [
    # An unknown key, with the loader's own message; refused, not 12 points of input_error.
    (["robot.mss=10,12"], "kleg: sweep: --grid robot.mss=10: robot.mss: unknown key, did you mean mass? (expected one of: mass,"),
    # The first bad value, named with its key.
    (["robot.mass=10,-1,-2"], "kleg: sweep: --grid robot.mass=-1: robot.mass: must be positive"),
    # Bad beside every other value too: a dt that divides no swing of the grid.
    (["gait.dt=0.02,0.03", "gait.pattern.swing=0.2,0.4"], "kleg: sweep: --grid gait.dt=0.03: "),
    (["robot.mass=10", "robot.mass=12"], "kleg: sweep: --grid robot.mass=12: robot.mass has a --grid already"),
    (["robot.mass=10,,12"], "kleg: sweep: --grid robot.mass=10,,12: value 2 is empty"),
    (["robot.legs.0.range=[0.1,0.1,0.1],[0.2"], "kleg: sweep: --grid robot.legs.0.range=[0.1,0.1,0.1],[0.2: "
                                                "']' is not closed"),
    (["robot.mass"], "kleg: sweep: --grid robot.mass: expected KEY=V1,V2,..."),
])
def test_a_bad_grid_is_refused_before_any_point(grid, message, tmp_path):
    out = tmp_path / "sweep"
    words = [w for item in grid for w in ("--grid", item)]
    assert_refused(kleg_sweep(*words, "--out", out, *QUICK), message)
    assert not out.exists()


def test_a_grid_larger_than_the_limit_is_refused_with_its_count(tmp_path):
    out = tmp_path / "sweep"
    values = ",".join(str(10 + k) for k in range(22))  # 22³ = 10 648 points
    start = time.monotonic()
    run = kleg_sweep("--grid", f"robot.mass={values}", "--grid", f"robot.nominal_height={values}",
                     "--grid", f"robot.max_normal_force={values}", "--out", out, *QUICK)
    assert_refused(run, f"kleg: sweep: --grid: 10648 points (22 × 22 × 22 values) is more than the "
                        f"{MAX_POINTS} a sweep plans")
    assert not out.exists() and time.monotonic() - start < 30


def test_points_are_made_one_at_a_time():
    grid = grid_points({"a": range(100), "b": range(100)})
    assert len(grid) == MAX_POINTS
    points = iter(grid)
    assert next(points) == {"a": 0, "b": 0} and next(points) == {"a": 0, "b": 1}
    assert not isinstance(points, (list, tuple))
    with pytest.raises(ValueError, match="10100 points"):
        grid_points({"a": range(100), "b": range(101)})
    with pytest.raises(ValueError, match="more than 10000 values"):
        grid_points({"a": iter(range(10 ** 12))})  # never drawn whole


def test_grid_values_are_a_yaml_flow_sequence_body():
    assert parse_grid(["robot.legs.0.range=[0.1,0.1,0.1],[0.2,0.1,0.1]"]) == {
        "robot.legs.0.range": ["[0.1,0.1,0.1]", "[0.2,0.1,0.1]"]}
    assert parse_grid(["robot.legs.0.range=[0.1,0.1,0.1]"]) == {"robot.legs.0.range": ["[0.1,0.1,0.1]"]}
    assert parse_grid(["environment.terrain={type: step, x: 0.5, height: 0.1}, {type: flat}"]) == {
        "environment.terrain": ["{type: step, x: 0.5, height: 0.1}", "{type: flat}"]}
    assert parse_grid(["name='a,b',c", "gait.dt=0.02, 0.025", "solver.max_iterations=1,+5"]) == {
        "name": ["'a,b'", "c"], "gait.dt": [0.02, 0.025], "solver.max_iterations": [1, 5]}


def test_a_list_valued_key_is_swept_over_its_lists(tmp_path):
    out = tmp_path / "sweep"
    run = kleg_sweep("--grid", "robot.legs.0.range=[0.15,0.1,0.1],[0.2,0.1,0.1]", "--workers", 1,
                     "--out", out, *QUICK)
    assert run.returncode == 1, run.stderr  # one iteration: max_iterations
    table = pandas.read_csv(out / "sweep.csv", index_col="point").sort_index()
    assert table["robot.legs.0.range"].tolist() == ["[0.15,0.1,0.1]", "[0.2,0.1,0.1]"]
    assert table["status"].tolist() == ["max_iterations"] * 2
    for folder in table["folder"]:
        assert os.path.exists(os.path.join(folder, "solution.json"))


@pytest.mark.parametrize("workers", ["-1", "0", "1.5", "two"])
def test_workers_must_be_a_positive_whole_number(workers, tmp_path):
    out = tmp_path / "sweep"
    assert_refused(kleg_sweep("--grid", "robot.mass=10,12", "--workers", workers, "--out", out, *QUICK),
                   f"kleg: sweep: --workers {workers}: must be a positive whole number")
    assert not out.exists()
    with pytest.raises(ValueError, match=f"--workers {workers}"):
        positive_count(workers)
    with pytest.raises(ValueError, match="--workers 0"):
        kleg.sweep(TROT, {"robot.mass": [10]}, workers=0, out=out)


@pytest.mark.parametrize("address", ["notaurl", "dask", "tcp://host", "tcp://host:0", "http:/x:1"])
def test_a_dask_address_that_is_none_is_refused(address, tmp_path):
    out = tmp_path / "sweep"
    assert_refused(kleg_sweep("--grid", "robot.mass=10,12", "--dask", address, "--out", out, *QUICK),
                   f"kleg: sweep: --dask {address}: not a scheduler address (expected [tcp://]HOST:PORT")
    assert not out.exists()


def test_a_scheduler_nobody_runs_is_refused_within_the_connect_timeout(tmp_path):
    out = tmp_path / "sweep"
    address = f"tcp://127.0.0.1:{free_port()}"
    start = time.monotonic()
    run = kleg_sweep("--grid", "robot.mass=10,12", "--dask", address, "--out", out, *QUICK)
    assert_refused(run, f"kleg: sweep: --dask {address}: no Dask scheduler answered within "
                        f"{DASK_CONNECT_TIMEOUT:g} s")
    assert time.monotonic() - start < DASK_CONNECT_TIMEOUT + 15
    assert not out.exists()


def test_an_unknown_solver_is_refused(tmp_path):
    out = tmp_path / "sweep"
    assert_refused(kleg_sweep("--grid", "robot.mass=10,12", "--solver", "nope", "--out", out, *QUICK),
                   "kleg: sweep: --solver nope: solver.name: unknown solver 'nope'")
    assert not out.exists()


def test_an_out_that_is_a_file_is_refused_before_any_point(tmp_path):
    out = tmp_path / "results.txt"
    out.write_text("mine\n")
    assert_refused(kleg_sweep("--grid", "robot.mass=10,12", "--out", out, *QUICK),
                   f"kleg: sweep: --out {out}: it is not a folder")
    assert out.read_text() == "mine\n"


def test_an_out_holding_what_a_sweep_did_not_write_is_left_alone(tmp_path):
    out = tmp_path / "sweep"
    (out / "000_robot.mass=10").mkdir(parents=True)
    (out / "000_robot.mass=10" / "notes.txt").write_text("mine\n")
    (out / "sweep.csv").write_text("point\n")
    assert_refused(kleg_sweep("--grid", "robot.mass=10,12", "--out", out, *QUICK),
                   f"kleg: sweep: --out {out}: it holds 000_robot.mass=10/notes.txt, which kleg sweep did not write")
    assert sorted(os.listdir(out)) == ["000_robot.mass=10", "sweep.csv"]
    assert (out / "000_robot.mass=10" / "notes.txt").read_text() == "mine\n"
    # A kleg plan's folder is not a sweep's either.
    plan = tmp_path / "plan"
    plan.mkdir()
    (plan / "solution.json").write_text("{}\n")
    assert_refused(kleg_sweep("--grid", "robot.mass=10", "--out", plan, *QUICK), "it holds solution.json")
    assert os.listdir(plan) == ["solution.json"]


def inputs_beside_out(tmp_path):
    """A scenario reading a heightmap and a plugin, each in a folder of its own."""
    for folder in ("scenario", "maps", "plugins"):
        (tmp_path / folder).mkdir()
    shutil.copy(os.path.join(EXAMPLES, "heightmap_mound.csv"), tmp_path / "maps" / "mound.csv")
    plugin = tmp_path / "plugins" / "jump.so"
    shutil.copy(JUMP_PLUGIN, plugin)
    text = open(os.path.join(EXAMPLES, "heightmap.yaml")).read()
    scenario = tmp_path / "scenario" / "s.yaml"
    scenario.write_text(text.replace("heightmap_mound.csv", "../maps/mound.csv"))
    assert "../maps/mound.csv" in scenario.read_text()
    return scenario, plugin


@pytest.mark.parametrize("out, reads", [
    ("scenario", "scenario/s.yaml"), ("scenario/s.yaml", "scenario/s.yaml"), (".", "scenario/s.yaml"),
    ("maps", "maps/mound.csv"), ("plugins", "plugins/jump.so")])
def test_an_out_that_is_or_holds_an_input_is_refused(out, reads, tmp_path):
    scenario, plugin = inputs_beside_out(tmp_path)
    before = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    run = kleg_sweep("--grid", "robot.mass=10,12", "--plugin", plugin, "--out", tmp_path / out, *QUICK,
                     scenario=scenario)
    kind = "it is" if out == reads else "it holds"
    assert_refused(run, f"kleg: sweep: --out {tmp_path / out}: {kind} ", f"{reads}, which the sweep reads "
                        "(an output is never one of its inputs)")
    assert {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()} == before


def test_a_grid_value_naming_a_heightmap_makes_it_an_input(tmp_path):
    scenario, _ = inputs_beside_out(tmp_path)
    (tmp_path / "other").mkdir()
    shutil.copy(tmp_path / "maps" / "mound.csv", tmp_path / "other" / "mound.csv")
    run = kleg_sweep("--grid", "environment.terrain.file=../maps/mound.csv,../other/mound.csv",
                     "--out", tmp_path / "other", *QUICK, scenario=scenario)
    assert_refused(run, "it holds", "other/mound.csv, which the sweep reads")
    assert os.listdir(tmp_path / "other") == ["mound.csv"]


def test_a_folder_another_kleg_writes_into_is_refused(tmp_path):
    out = tmp_path / "sweep"
    with open(tmp_path / ".sweep.kleg-lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        assert_refused(kleg_sweep("--grid", "robot.mass=10", "--out", out, *QUICK),
                       f"kleg: sweep: --out {out}: another kleg is still writing into it")
    assert not out.exists()
    run = kleg_sweep("--grid", "robot.mass=10", "--out", out, *QUICK)  # the lock let go
    assert run.returncode == 1, run.stderr
    assert sorted(os.listdir(tmp_path)) == ["sweep"]  # the lock file removed with it


def test_a_sweep_replaces_an_earlier_one_whole(tmp_path):
    out = tmp_path / "sweep"
    first = kleg_sweep("--grid", "robot.mass=10,11,12", "--out", out, *QUICK)
    assert first.returncode == 1, first.stderr
    assert len(os.listdir(out)) == 4
    # What a point killed while it was saved leaves beside it is a sweep's too.
    (out / ".001_robot.mass=11.kleg-lock").write_text("")
    (out / ".001_robot.mass=11.kleg-new-123").mkdir()
    second = kleg_sweep("--grid", "robot.mass=20", "--grid", "robot.nominal_height=0.4,0.45", "--out", out, *QUICK)
    assert second.returncode == 1, second.stderr
    table = pandas.read_csv(out / "sweep.csv", index_col="point")
    assert sorted(os.listdir(out)) == sorted(["sweep.csv", *(os.path.basename(f) for f in table["folder"])])
    assert sorted(table.index) == [0, 1] and set(table["robot.mass"]) == {20}


def test_the_table_streams_in_as_points_finish(tmp_path):
    """A sweep stopped at its third point leaves a table of the two done."""
    out = tmp_path / "sweep"
    seen = []

    def stops_at_the_third(scenario, point, solver, folder):
        table = pandas.read_csv(out / "sweep.csv", index_col="point")
        seen.append(len(table))  # the header came first, then a row per point done
        if len(seen) == 3:
            raise KeyboardInterrupt
        return plan_point(scenario, point, solver, folder)

    with pytest.raises(KeyboardInterrupt):
        kleg.sweep(TROT, {"robot.mass": [10, 11, 12, 13]}, executor="sequential", out=out,
                   task=stops_at_the_third)
    assert seen == [0, 1, 2]
    table = pandas.read_csv(out / "sweep.csv", index_col="point")
    assert table.index.tolist() == [0, 1] and table["robot.mass"].tolist() == [10, 11]
    assert (table["status"] == "converged").all()
    assert sorted(os.listdir(out)) == sorted(["sweep.csv", *(os.path.basename(f) for f in table["folder"])])


def test_a_killed_sweep_leaves_the_table_of_its_points_done(tmp_path):
    out = tmp_path / "sweep"
    # A session of its own: the kill takes the sweep's worker processes too.
    sweep = subprocess.Popen([KLEG, "sweep", TROT, "--grid",
                              # 390 masses the trot's 800 N feet can carry
                              "robot.mass=" + ",".join(f"{10 + 0.1 * k:.1f}" for k in range(390)),
                              "--workers", "1", "--quiet", "--out", str(out)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if (out / "sweep.csv").exists() and len((out / "sweep.csv").read_text().splitlines()) >= 4:
                break
            time.sleep(0.05)
    finally:
        os.killpg(sweep.pid, signal.SIGKILL)
        sweep.wait()
    table = pandas.read_csv(out / "sweep.csv", index_col="point")
    assert 3 <= len(table) < 390
    assert table.index.tolist() == list(range(len(table)))  # one worker: in order
    for folder in table["folder"]:
        assert os.path.exists(os.path.join(folder, "solution.json"))


def test_the_documented_limits_are_the_code_s():
    def doc(name):
        with open(os.path.join(HERE, "..", "..", "docs", name), encoding="utf-8") as f:
            return " ".join(f.read().split())  # a sentence may break across lines
    cli, python = doc("cli.md"), doc("python.md")
    assert f"a grid of more than {MAX_POINTS} points" in cli
    assert f"does not answer within {DASK_CONNECT_TIMEOUT:g} s" in cli
    assert f"at most {MAX_POINTS} points" in python
    assert f"does not answer within {DASK_CONNECT_TIMEOUT:g} s is refused" in python
