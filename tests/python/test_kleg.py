"""The Python package kleg against the command line it shares its library with.

Run by ctest (tests/CMakeLists.txt) as
    .venv/bin/python -m pytest tests/python
with PYTHONPATH=<build>/python and KLEG_BINARY, KLEG_JUMP_PLUGIN set.
"""

import glob
import json
import os
import pickle
import re
import subprocess
import threading
import time

import numpy as np
import pytest

import kleg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")
KLEG = os.environ.get("KLEG_BINARY", os.path.join(ROOT, "build", "bin", "kleg"))
JUMP_PLUGIN = os.environ.get("KLEG_JUMP_PLUGIN", os.path.join(ROOT, "build", "plugins", "libkleg_jump_phase.so"))
EXAMPLE_FILES = sorted(glob.glob(os.path.join(EXAMPLES, "*.yaml")))
BAD_FILES = sorted(glob.glob(os.path.join(ROOT, "tests", "corpus", "bad", "*.yaml")))
# Loaded once, for every test: a plugin stays loaded in a process, and the
# command line is given it too wherever its registered types show.
kleg.list(plugins=[JUMP_PLUGIN])


def plugins_of(path):
    return [JUMP_PLUGIN]


def cli(*arguments):
    return subprocess.run([KLEG, *arguments], capture_output=True, text=True, cwd=ROOT)


def cli_plan(path, out, *extra):
    options = [item for plugin in plugins_of(path) for item in ("--plugin", plugin)]
    return cli("plan", path, "--out", str(out), "--no-plots", "--quiet", *options, *extra)


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: os.path.basename(p)[:-5])
def test_plan_equals_the_command_line(path, tmp_path):
    run = cli_plan(path, tmp_path / "cli")
    assert run.returncode in (0, 1), run.stderr
    expected = json.load(open(tmp_path / "cli" / "solution.json"))

    solution = kleg.plan(kleg.Scenario.load(path, plugins=plugins_of(path)))
    assert solution.status == expected["status"]
    assert solution.iterations == expected["iterations"]
    assert solution.objective == pytest.approx(expected["objective"], rel=0, abs=1e-12)
    for term, value in expected["objective_terms"].items():
        assert solution.objective_terms[term] == pytest.approx(value, rel=0, abs=1e-12)
    assert solution.max_violation == pytest.approx(expected["max_violation"], rel=1e-9, abs=1e-15)
    np.testing.assert_allclose(solution.time, expected["time"], rtol=0, atol=1e-12)
    for name in ("com", "lin_mom", "ang_mom", "force", "foot"):
        np.testing.assert_allclose(getattr(solution, name), np.array(expected[name], dtype=float), rtol=0,
                                   atol=1e-9, err_msg=name)
    np.testing.assert_array_equal(solution.contact, np.array(expected["contact"], dtype=bool))
    # swing: the file's null (a leg in contact) is nan.
    swing = np.array([[[np.nan] * 3 if p is None else p for p in row] for row in expected["swing"]], dtype=float)
    np.testing.assert_allclose(solution.swing, swing, rtol=0, atol=1e-9, equal_nan=True)
    if "orientation" in expected:
        np.testing.assert_allclose(solution.orientation, expected["orientation"], rtol=0, atol=1e-9)
    else:
        assert solution.orientation is None


def test_save_writes_the_files_of_kleg_plan(tmp_path):
    path = os.path.join(EXAMPLES, "quadruped_trot.yaml")
    cli_plan(path, tmp_path / "cli")
    written = kleg.plan(kleg.Scenario.load(path)).save(str(tmp_path / "py"))
    assert sorted(os.path.basename(p) for p in written) == sorted(os.listdir(tmp_path / "cli"))
    ours, theirs = (json.load(open(tmp_path / d / "solution.json")) for d in ("py", "cli"))
    for key in ("solve_seconds", "setup_seconds"):  # timings alone differ
        ours.pop(key), theirs.pop(key)
    ours.get("warm_start", {}).pop("seconds", None), theirs.get("warm_start", {}).pop("seconds", None)
    assert ours == theirs
    assert open(tmp_path / "py" / "trajectory.csv").read() == open(tmp_path / "cli" / "trajectory.csv").read()


@pytest.mark.parametrize("path", BAD_FILES, ids=lambda p: os.path.basename(p)[:-5])
def test_bad_input_raises_the_command_lines_error(path, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)  # the file named as the command line is given it, relative
    run = cli_plan(os.path.relpath(path, ROOT), tmp_path / "out")
    assert run.returncode == 2
    with pytest.raises(kleg.InputError) as raised:
        kleg.plan(kleg.Scenario.load(os.path.relpath(path, ROOT)))
    # The command line's clock starts before it loads the file: a time left may differ.
    left = re.compile(r"[0-9.]+ s left")
    assert left.sub("T s left", "kleg: " + str(raised.value)) == left.sub("T s left", run.stderr.strip().splitlines()[-1])
    error = raised.value
    if error.line:
        assert str(error).startswith(f"{error.file}:{error.line}: ")
    assert error.key and f" {error.key}" in str(error) or error.key in str(error)


def test_overrides_are_the_command_lines_set(tmp_path):
    path = os.path.join(EXAMPLES, "quadruped_trot.yaml")
    run = cli_plan(path, tmp_path / "cli", "--set", "robot.mass=13.5", "--set", "gait.dt=0.025")
    expected = json.load(open(tmp_path / "cli" / "solution.json"))
    scenario = kleg.Scenario.load(path, overrides={"robot.mass": 13.5, "gait.dt": 0.025})
    assert run.returncode == 0 and scenario.dt == 0.025
    assert kleg.plan(scenario).objective == pytest.approx(expected["objective"], rel=0, abs=1e-12)
    bad = cli("check", path, "--set", "gait.dt=-0.02")
    with pytest.raises(kleg.InputError) as raised:
        kleg.Scenario.load(path, overrides=["gait.dt=-0.02"])
    assert "kleg: " + str(raised.value) == bad.stderr.strip()
    assert (raised.value.file, raised.value.key) == ("--set gait.dt", "gait.dt")


def test_a_scenario_round_trips_through_a_dict_and_pickle():
    path = os.path.join(EXAMPLES, "quadruped_trot.yaml")
    scenario = kleg.Scenario.load(path, overrides={"robot.mass": 11.0})
    document = scenario.to_dict()
    assert document["robot"]["mass"] == 11.0 and document["solver"]["name"] == "kleg-ipm"
    again = kleg.Scenario.from_dict(document, file=path)
    assert again.to_dict() == document
    assert kleg.plan(again).objective == kleg.plan(scenario).objective
    copied = pickle.loads(pickle.dumps(scenario))
    assert copied.to_dict() == document and copied.overrides == ["robot.mass=11.0"]
    document["gait"]["dt"] = 0.0
    with pytest.raises(kleg.InputError) as raised:
        kleg.Scenario.from_dict(document, file="mine.yaml")
    assert raised.value.file == "mine.yaml" and raised.value.key == "gait.dt" and raised.value.line > 0


def test_solver_choice_and_list():
    catalogue = kleg.list()
    assert "ipopt" in catalogue["solvers"] and "trot" in catalogue["gait_patterns"]
    assert {"phase_types", "terrains", "planners"} <= catalogue.keys()
    with pytest.raises(kleg.InputError) as raised:
        kleg.plan(os.path.join(EXAMPLES, "quadruped_trot.yaml"), solver="no-such-solver")
    assert raised.value.key == "solver.name" and "unknown solver 'no-such-solver'" in str(raised.value)


def test_compare_plans_each_solver_as_plan_does():
    path = os.path.join(EXAMPLES, "hopper_hop.yaml")
    table = kleg.compare(path, solvers=["ipopt"], models=None)
    assert table.loc["ipopt", "objective"] == kleg.plan(path, solver="ipopt").objective
    models = kleg.compare(path, models=["point_mass", "centroidal"])
    assert list(models.index) == ["point_mass", "centroidal"]
    assert list(models["model"]) == ["point_mass", "centroidal"]


def test_replanner_tracks_the_plan_from_its_own_start():
    scenario = kleg.Scenario.load(os.path.join(EXAMPLES, "quadruped_mpc.yaml"))
    whole = kleg.plan(scenario)
    replanner = kleg.Replanner(scenario, horizon=0.4)
    state = kleg.BodyState(com=whole.com[0].tolist(), lin_mom=whole.lin_mom[0].tolist())
    stance = {leg: whole.foot[0][leg].tolist() for leg in range(scenario.leg_count) if whole.contact[0][leg]}
    window = replanner.solve(0, state, stance)
    assert window.status == "converged" and not window.warm
    # From the plan's own start the window plans the whole plan's first knots.
    np.testing.assert_allclose(window.com_at(1), whole.com[1], atol=2e-2)
    second = replanner.solve(1, state, stance)
    assert second.warm and second.first == 1


MPC = os.path.join(EXAMPLES, "quadruped_mpc.yaml")  # 180 intervals of 0.02 s, 4 legs


def test_a_window_refuses_a_knot_or_interval_outside_it(mpc_start):
    scenario, _, state, stance = mpc_start
    window = kleg.Replanner(scenario, horizon=0.4).solve(0, state, stance)  # 20 intervals, knots 0..20
    assert len(window.com_at(20)) == 3 and len(window.input_on(19)["contact"]) == 4
    for knot in (21, -1, 10**6, -(10**6)):
        with pytest.raises(IndexError, match=rf"^knot {knot} is outside the window: its knots are 0\.\.20$"):
            window.com_at(knot)
    for interval in (20, -5, 10**6):
        with pytest.raises(IndexError, match=rf"^interval {interval} is outside the window: its intervals are 0\.\.19$"):
            window.input_on(interval)
    with pytest.raises(IndexError, match=r"knot 10000000000 is outside the window"):
        window.com_at(10**10)  # beyond a C int too


def test_a_solve_refuses_a_start_outside_the_plan(mpc_start):
    scenario, _, state, stance = mpc_start
    replanner = kleg.Replanner(scenario, horizon=0.4)
    for first in (-1, -5, 180, 10000, 10**6):
        with pytest.raises(IndexError, match=rf"^first {first}: the window must start on an interval of the plan, 0\.\.179$"):
            replanner.solve(first, state, stance)
    with pytest.raises(IndexError, match=r"^first 10000000000: "):
        replanner.solve(10**10, state, stance)
    # The last window of one interval is solved (its status is the solver's).
    assert replanner.solve(179, state, {}).first == 179


def test_a_solve_refuses_stance_feet_of_no_leg_or_a_leg_in_the_air(mpc_start):
    scenario, whole, state, stance = mpc_start
    replanner = kleg.Replanner(scenario, horizon=0.4)
    for leg in (7, 99, 4, -1):
        with pytest.raises(ValueError, match=rf"^stance foot of leg {leg}: the robot's legs are 0\.\.3$"):
            replanner.solve(0, state, {leg: [0.0, 0.0, 0.0]})
    # On interval 10 the first trot pair is in the air.
    up = [leg for leg in range(scenario.leg_count) if not whole.contact[10][leg]]
    down = [leg for leg in range(scenario.leg_count) if whole.contact[10][leg]]
    assert up and down
    with pytest.raises(ValueError, match=rf"^stance foot of leg {up[0]} \([LR][FH]\): the leg is not in contact on interval 10$"):
        replanner.solve(10, state, {up[0]: whole.foot[10][up[0]].tolist()})
    with pytest.raises(ValueError, match=r"stance foot of leg 0 must have 3 entries, not 2"):
        replanner.solve(0, state, {0: [0.0, 0.0]})
    with pytest.raises(ValueError, match=r"stance foot of leg 0 \[nan, 0, 0\] must be finite"):
        replanner.solve(0, state, {0: [float("nan"), 0.0, 0.0]})
    # A leg that is down is taken.
    assert replanner.solve(10, state, {down[0]: whole.foot[10][down[0]].tolist()}).first == 10


def test_a_body_state_refuses_a_wrong_length_or_not_finite_value():
    state = kleg.BodyState(com=[0.0, 0.0, 0.4], lin_mom=[0.0, 0.0, 0.0])
    for key in ("com", "lin_mom", "ang_mom", "orientation"):
        with pytest.raises(ValueError, match=rf"^{key} \[nan, 0, 0\] must be finite$"):
            setattr(state, key, [float("nan"), 0.0, 0.0])
        with pytest.raises(ValueError, match=rf"^{key} \[0, inf, 0\] must be finite$"):
            setattr(state, key, [0.0, float("inf"), 0.0])
        with pytest.raises(ValueError, match=rf"^{key} must have 3 entries, not 2$"):
            setattr(state, key, [0.0, 0.0])
    state.com = [0.0, 0.0, 0.45]
    assert state.com == [0.0, 0.0, 0.45]


def test_a_replanner_refuses_a_horizon_outside_one_interval_to_the_plan():
    scenario = kleg.Scenario.load(MPC)  # 3.6 s at dt 0.02
    refusals = {
        float("inf"): "the window must be a finite number of seconds",
        float("nan"): "the window must be a finite number of seconds",
        1e10: r"the window must be at most the plan's length, T - t_0 = 3\.6 s",
        3.61: "the window must be at most the plan's length",
        1e-6: r"the window must be at least one interval, gait\.dt = 0\.02 s",
        0.0: "the window must be at least one interval",
        -0.6: "the window must be at least one interval",
    }
    for horizon, why in refusals.items():
        with pytest.raises(ValueError, match=rf"^horizon \S+: {why}"):
            kleg.Replanner(scenario, horizon=horizon)
    assert kleg.Replanner(scenario, horizon=0.02).window_intervals == 1
    assert kleg.Replanner(scenario, horizon=3.6).window_intervals == 180
    assert kleg.Replanner(scenario).window_intervals == 30  # 0.6 s when left out


def cpu_overlap(work, threads=2):
    """Runs ``work`` in ``threads`` threads at once; returns the sum of the
    threads' CPU times (time.thread_time in each) over the wall time of the
    section. Threads that take turns on one core, as under the GIL, stay at
    or below 1; threads running at once on two cores approach 2."""
    start = threading.Barrier(threads + 1)
    cpu = []

    def run():
        start.wait()
        began = time.thread_time()
        work()
        cpu.append(time.thread_time() - began)

    pool = [threading.Thread(target=run) for _ in range(threads)]
    for thread in pool:
        thread.start()
    start.wait()
    began = time.perf_counter()
    for thread in pool:
        thread.join()
    return sum(cpu) / (time.perf_counter() - began)


def test_threads_plan_in_parallel():
    """The GIL is released while kleg-ipm solves, so two threads planning at
    once use two cores: their CPU times add up to more than the wall time of
    the section, which threads taking turns under the GIL cannot do.

    A loaded machine may not give this process two cores at a time, and
    the cores it gives come and go as other processes run. Each round
    therefore measures a control known to run in parallel (hashlib releases
    the GIL on large buffers) just before and just after the plans; a round
    counts against the plans only when the control overlapped on both sides
    of it. When no round had two cores on both sides, the test falls back
    to asserting that one thread spends CPU inside plans while the other is
    inside one (with the GIL held it could not run at all)."""
    import hashlib

    scenario = kleg.Scenario.load(os.path.join(EXAMPLES, "quadruped_trot.yaml"), overrides={"solver.name": "kleg-ipm"})
    expected = kleg.plan(scenario).objective
    objectives = []

    def plans():
        objectives.extend(kleg.plan(scenario).objective for _ in range(12))

    data = bytes(1 << 24)

    def control():
        return cpu_overlap(lambda: [hashlib.sha256(data).digest() for _ in range(4)])

    rounds = []
    for _ in range(8):
        before = control()
        overlap = cpu_overlap(plans)
        rounds.append((before, overlap, control()))
        if overlap > 1.25:
            break
    assert objectives and set(objectives) == {expected}
    if rounds[-1][1] > 1.25:
        return
    two_cores = [r for r in rounds if min(r[0], r[2]) > 1.25]
    assert not two_cores, f"(control before, plans, control after) CPU / wall per round: {rounds}"
    assert_plans_while_another_plans()


def assert_plans_while_another_plans():
    """While one thread is inside a long plan, another plans too and spends
    CPU doing so: with the GIL held it could not run until the first returned."""
    long = kleg.Scenario.load(os.path.join(EXAMPLES, "hexapod_wave.yaml"), overrides={"solver.name": "kleg-ipm"})
    short = kleg.Scenario.load(os.path.join(EXAMPLES, "quadruped_trot.yaml"), overrides={"solver.name": "kleg-ipm"})
    expected = kleg.plan(short).objective
    inside = threading.Event()
    done = threading.Event()
    during = {"plans": 0, "cpu": 0.0}

    def other():
        inside.wait()
        cpu = time.thread_time()
        while not done.is_set():
            assert kleg.plan(short).objective == expected
            if not done.is_set():
                during["plans"] += 1
                during["cpu"] = time.thread_time() - cpu

    thread = threading.Thread(target=other)
    thread.start()
    for _ in range(3):  # a few long plans, so the other thread surely gets a turn
        inside.set()
        solution = kleg.plan(long)
    done.set()
    thread.join()
    assert solution.status == "converged"
    assert during["plans"] >= 1 and during["cpu"] > 0.01, during


def test_ipopt_in_threads_solves_one_at_a_time_and_alike():
    scenario = kleg.Scenario.load(os.path.join(EXAMPLES, "quadruped_trot.yaml"))
    results = []
    threads = [threading.Thread(target=lambda: results.extend(kleg.plan(scenario).objective for _ in range(2)))
               for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4 and len(set(results)) == 1


def test_an_infeasible_plan_carries_the_diagnosis_of_the_command_line(tmp_path):
    path = os.path.join(EXAMPLES, "quadruped_trot.yaml")
    low = "environment.friction=0.05"
    solution = kleg.plan(kleg.Scenario.load(path, overrides=[low, "solver.name=kleg-ipm"]))
    assert solution.status == "infeasible"
    findings = solution.diagnosis
    assert findings and findings[0]["family"] == "friction pyramid"
    assert findings[0]["parameter"] == "environment.friction" and 0.05 < findings[0]["needed"] < 0.7
    assert findings[0]["legs"] == ["LF", "RF", "LH", "RH"]
    cli_plan(path, tmp_path / "cli", "--set", low, "--solver", "kleg-ipm")
    assert json.load(open(tmp_path / "cli" / "solution.json"))["diagnosis"] == findings


def test_a_converged_plan_has_no_diagnosis():
    solution = kleg.plan(kleg.Scenario.load(os.path.join(EXAMPLES, "quadruped_trot.yaml")))
    assert solution.converged and solution.diagnosis is None
