"""kleg.compare's default solvers, the replanner's refusals, the closed loop
from Python, and kleg.sweep's grid keys checked before any point.

Run by ctest with the other tests of tests/python (PYTHONPATH=<build>/python,
KLEG_BINARY set).
"""

import math
import os
import subprocess

import pytest

import kleg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")
KLEG = os.environ.get("KLEG_BINARY", os.path.join(ROOT, "build", "bin", "kleg"))
TROT = os.path.join(EXAMPLES, "quadruped_trot.yaml")  # 2001 variables: too many for SLSQP
MPC = os.path.join(EXAMPLES, "quadruped_mpc.yaml")    # 180 intervals of 0.02 s, 4 legs
# solver.ipm is kleg-ipm's section: every other solver refuses it.
IPM_ONLY = ["solver.ipm.max_soc=2"]


def left_out_lines(stdout):
    """kleg compare's `left out NAME: WHY` lines, as a dict."""
    return dict(line[len("left out "):].split(": ", 1) for line in stdout.splitlines()
                if line.startswith("left out "))


def test_compare_leaves_out_the_solvers_that_refuse_the_problem_as_kleg_compare_does(tmp_path):
    table = kleg.compare(TROT)
    assert "nlopt-slsqp" not in table.index
    assert list(table.index) == [name for name in kleg.list()["solvers"] if name != "nlopt-slsqp"]
    assert (table["status"] == "converged").all()
    why = table.attrs["left_out"]
    assert list(why) == ["nlopt-slsqp"] and "too large for a dense solver" in why["nlopt-slsqp"]
    run = subprocess.run([KLEG, "compare", TROT, "--out", str(tmp_path / "cmp")], capture_output=True, text=True,
                         timeout=300)
    assert left_out_lines(run.stdout) == why, run.stdout


def test_compare_leaves_out_the_solvers_that_refuse_the_settings_saying_why(tmp_path):
    scenario = kleg.Scenario.load(TROT, overrides=IPM_ONLY)
    table = kleg.compare(scenario, out=tmp_path / "py")
    assert list(table.index) == ["kleg-ipm"]
    why = table.attrs["left_out"]
    assert sorted(why) == ["ceres", "ipopt", "nlopt-slsqp"]
    for solver, text in why.items():
        assert text == f"solver.ipm.max_soc: the solver is {solver}, which reads no solver.ipm settings"
    assert sorted(os.listdir(tmp_path / "py")) == ["kleg-ipm"]
    run = subprocess.run([KLEG, "compare", TROT, "--set", *IPM_ONLY, "--out", str(tmp_path / "cli")],
                         capture_output=True, text=True, timeout=300)
    assert left_out_lines(run.stdout) == why, run.stdout


def test_compare_runs_every_solver_it_is_named():
    table = kleg.compare(TROT, solvers=["nlopt-slsqp"])
    assert list(table.index) == ["nlopt-slsqp"] and table.loc["nlopt-slsqp", "status"] == "error"
    assert table.attrs["left_out"] == {}
    with pytest.raises(kleg.InputError, match="solver.ipm.max_soc: the solver is ipopt"):
        kleg.compare(kleg.Scenario.load(TROT, overrides=IPM_ONLY), solvers=["ipopt", "kleg-ipm"])


def test_a_body_state_needs_its_com_and_linear_momentum():
    with pytest.raises(TypeError, match=r"^BodyState needs com: BodyState\(com=\[x, y, z\] m, lin_mom="):
        kleg.BodyState()
    with pytest.raises(TypeError, match=r"^BodyState needs lin_mom: "):
        kleg.BodyState(com=[0.0, 0.0, 0.45])
    with pytest.raises(ValueError, match=r"^lin_mom \[0, nan, 0\] must be finite$"):
        kleg.BodyState(com=[0.0, 0.0, 0.45], lin_mom=[0.0, math.nan, 0.0])
    with pytest.raises(ValueError, match=r"^com must have 3 entries, not 2$"):
        kleg.BodyState([0.0, 0.45], [0.0, 0.0, 0.0])
    state = kleg.BodyState([0.1, 0.0, 0.45], [3.0, 0.0, 0.0])
    assert state.com == [0.1, 0.0, 0.45] and state.lin_mom == [3.0, 0.0, 0.0]
    assert state.ang_mom == [0.0, 0.0, 0.0] and state.orientation == [0.0, 0.0, 0.0]
    assert repr(state) == "BodyState(com=[0.1, 0, 0.45], lin_mom=[3, 0, 0], ang_mom=[0, 0, 0], orientation=[0, 0, 0])"


def test_a_window_that_fails_says_why(mpc_start):
    scenario, _, state, stance = mpc_start
    window = kleg.Replanner(scenario.with_overrides({"solver.max_iterations": 1}), horizon=0.4).solve(0, state, stance)
    assert window.status == "max_iterations"
    assert "maximum number of iterations" in window.message
    assert kleg.Replanner(scenario, horizon=0.4).solve(0, state, stance).message != ""


def test_the_closed_loop_runs_from_python_as_kleg_mpc_does(tmp_path):
    loop = kleg.ClosedLoop(MPC, horizon=0.4, rate=25)
    assert loop.tick_intervals == 2
    seen = []
    run = loop.run(progress=lambda tick, count: seen.append((tick.time, count)))
    assert run.first_plan_status == "converged"
    assert len(run.ticks) == 90 and len(seen) == 90 and seen[-1][1] == 90
    assert run.tick_seconds == pytest.approx(0.04)
    assert [tick.time for tick in run.ticks] == pytest.approx([0.04 * k for k in range(90)])
    assert len(run.open_loop) == 91  # every tick and the end
    assert run.ticks[0].state.com == pytest.approx(run.ticks[0].planned_com)
    assert run.failed_solves == sum(tick.status != "converged" for tick in run.ticks)
    first = run.ticks[0]
    assert len(first.input["contact"]) == 4 and len(first.input["force"][0]) == 3
    # The push of quadruped_mpc: the closed loop ends nearer the plan's end than the open loop.
    end = kleg.plan(MPC).com[-1]
    closed = math.dist(run.final_state.com, end)
    opened = math.dist(run.open_loop[-1].com, end)
    assert closed < opened, (closed, opened)
    mpc = subprocess.run([KLEG, "mpc", MPC, "--horizon", "0.4", "--rate", "25", "--no-plots", "--quiet", "--out",
                          str(tmp_path / "mpc")], capture_output=True, text=True, timeout=300)
    assert mpc.returncode in (0, 1), mpc.stderr
    rows = (tmp_path / "mpc" / "mpc.csv").read_text().splitlines()
    assert len(rows) - 1 == len(run.ticks)


def test_an_error_in_progress_stops_the_loop():
    def stop(tick, count):
        raise KeyboardInterrupt("stop")

    with pytest.raises(KeyboardInterrupt, match="stop"):
        kleg.ClosedLoop(MPC, horizon=0.4, rate=10).run(progress=stop)


@pytest.mark.parametrize("settings, message", [
    ({"rate": 30}, r"^rate 30: a tick \(1/rate = \S+ s\) must be a whole number of gait\.dt = 0\.02 s$"),
    ({"rate": 0}, r"^rate 0: the rate must be a finite number of ticks per second above 0$"),
    ({"rate": 0.1}, r"^rate 0\.1: a tick \(1/rate = 10 s\) must be at most the plan's length"),
    ({"horizon": 10.0}, r"^horizon 10: the window must be at most the plan's length, T - t_0 = 3\.6 s$"),
    ({"deadline": -1.0}, r"^deadline -1: must be a finite number of seconds, at least 0 \(0: the tick\)$"),
    ({"plant_step": 0.0}, r"^plant_step 0: must be a finite number of seconds above 0$"),
    ({"plant_step": math.inf}, r"^plant_step inf: "),
])
def test_the_closed_loop_refuses_a_setting_it_cannot_run_naming_it(settings, message):
    with pytest.raises(ValueError, match=message):
        kleg.ClosedLoop(MPC, **settings)


def test_the_closed_loop_refuses_a_scenario_with_the_terrain_pass():
    with pytest.raises(ValueError, match=r"^planner\.enabled: the closed loop replans without the terrain pass$"):
        kleg.ClosedLoop(kleg.Scenario.load(MPC, overrides={"planner.enabled": True}))


@pytest.mark.parametrize("key,meant", [("robot.mss", "mass"), ("gait.dtt", "dt"),
                                       ("solver.max_iteration", "max_iterations")])
def test_a_sweep_refuses_an_unknown_grid_key_before_any_point(key, meant, tmp_path):
    out = tmp_path / "sweep"
    with pytest.raises(kleg.InputError,
                       match=rf"^--grid {key}=1: {key}: unknown key, did you mean {meant}\? \(expected one of: "):
        kleg.sweep(TROT, {key: [1, 2]}, out=out, executor="sequential")
    assert not out.exists()
    run = subprocess.run([KLEG, "sweep", TROT, "--grid", f"{key}=1,2", "--out", str(out), "--quiet"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and run.stdout == "", run.stdout
    assert run.stderr.startswith(f"kleg: sweep: --grid {key}=1: {key}: unknown key"), run.stderr
    assert not out.exists()
