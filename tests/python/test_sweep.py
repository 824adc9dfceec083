"""kleg.sweep: the same table sequentially, on a process pool and on Dask;
failures as rows; a worker that dies retried once, then reported."""

import functools
import os

import pandas
import pytest

import kleg
from kleg.sweep import WORKER_DIED, plan_point

HERE = os.path.dirname(os.path.abspath(__file__))
TROT = os.path.join(HERE, "..", "..", "examples", "quadruped_trot.yaml")
# 16 points: 4 of them bad input (a swing of 0.15 s is a whole number of
# steps of 0.025 s, not of 0.02 s: each value is good beside another) and 6
# more stopped after 1 iteration.
GRID = {"gait.dt": [0.02, 0.025], "gait.pattern.swing": [0.15, 0.2], "robot.mass": [10.0, 12.0],
        "solver.max_iterations": [1, 500]}
SAME = [*GRID, "status", "iterations", "objective", "max_violation", "message"]


@pytest.fixture(scope="module")
def sequential(tmp_path_factory):
    out = tmp_path_factory.mktemp("sequential")
    return kleg.sweep(TROT, GRID, executor="sequential", out=out), out


def test_the_sequential_table(sequential):
    table, out = sequential
    assert len(table) == 16
    assert list(table.columns[:4]) == list(GRID)
    bad = (table["gait.dt"] == 0.02) & (table["gait.pattern.swing"] == 0.15)
    assert (table[bad]["status"] == "input_error").all() and bad.sum() == 4
    assert table[bad]["message"].str.contains("gait.pattern.swing").all()
    good = table[~bad]
    assert set(good[good["solver.max_iterations"] == 500]["status"]) == {"converged"}
    assert set(good[good["solver.max_iterations"] == 1]["status"]) == {"max_iterations"}
    # Heavier robots need more force: the objective grows with the mass.
    converged = good[good["status"] == "converged"].set_index(["gait.dt", "gait.pattern.swing", "robot.mass"])
    objective = converged["objective"]
    assert (objective.xs(12.0, level="robot.mass") > objective.xs(10.0, level="robot.mass")).all()
    for folder in good["folder"]:
        assert sorted(os.listdir(folder)) == ["layout.json", "solution.json", "summary.txt", "trajectory.csv"]
    written = pandas.read_csv(out / "sweep.csv", index_col="point")
    assert written["status"].tolist() == table["status"].tolist()
    assert sorted(os.listdir(out)) == sorted(["sweep.csv", *(os.path.basename(f) for f in good["folder"])])


def test_dask_local_cluster_gives_the_sequential_table(sequential):
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            table = kleg.sweep(TROT, GRID, executor=client)
    pandas.testing.assert_frame_equal(table[SAME], sequential[0][SAME])


def test_process_pool_gives_the_sequential_table(sequential):
    table = kleg.sweep(TROT, GRID, executor="process", workers=2)
    pandas.testing.assert_frame_equal(table[SAME], sequential[0][SAME])


def dies_once(scenario, point, solver, folder, markers):
    """Kills its own process every time it plans mass 10, and the first time
    it plans a point of mass 12 (a marker file per point remembers)."""
    marker = os.path.join(markers, "_".join(f"{value}" for value in point.values()))
    if point["robot.mass"] == 10.0:
        os._exit(3)
    if point["robot.mass"] == 12.0 and not os.path.exists(marker):
        open(marker, "w").close()
        os._exit(3)
    return plan_point(scenario, point, solver, folder)


# 3 points are fed to Dask one per worker thread; 6 (more than twice the
# threads) are submitted at once for its scheduler to queue.
@pytest.mark.parametrize("executor, iterations", [("process", [500]), ("dask", [500]), ("dask", [400, 500])])
def test_a_dead_worker_is_retried_once_then_reported(executor, iterations, tmp_path):
    import sys

    import cloudpickle

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # Dask workers cannot import this file
    grid = {"robot.mass": [10.0, 11.0, 12.0], "solver.max_iterations": iterations}
    task = functools.partial(dies_once, markers=str(tmp_path))
    table = kleg.sweep(TROT, grid, executor=executor, workers=2, task=task)
    assert len(table) == 3 * len(iterations)
    for _, row in table.iterrows():
        marker = os.path.join(str(tmp_path), f"{row['robot.mass']}_{row['solver.max_iterations']}")
        if row["robot.mass"] == 10.0:
            assert row["status"] == WORKER_DIED and "died twice" in row["message"], row["message"]
        else:  # 12 died once and was planned on its second try; 11 never died
            assert row["status"] == "converged", row["message"]
            assert os.path.exists(marker) == (row["robot.mass"] == 12.0)


def test_kleg_sweep_on_the_command_line(tmp_path):
    import subprocess

    kleg_binary = os.environ.get("KLEG_BINARY", os.path.join(HERE, "..", "..", "build", "bin", "kleg"))
    out = tmp_path / "sweep"
    run = subprocess.run([kleg_binary, "sweep", TROT, "--grid", "gait.dt=0.025,0.02", "--grid", "robot.mass=11",
                          "--grid", "gait.pattern.swing=0.15", "--workers", "2", "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 1, run.stderr  # one of the two points is bad input
    table = pandas.read_csv(out / "sweep.csv", index_col="point").sort_index()  # rows as points finish
    assert table["status"].tolist() == ["converged", "input_error"]
    assert table["robot.mass"].tolist() == [11, 11]
    assert "kleg sweep" in run.stderr and "100%" in run.stderr  # the progress bar
    assert "1 of 2 plans converged" in run.stdout
    # The message the printed table leaves out, whole, on a line of its own.
    assert f"point 1: input_error: {table.loc[1, 'message']}\n" in run.stdout
    overrides = {"gait.dt": 0.025, "robot.mass": 11, "gait.pattern.swing": 0.15}
    assert table.loc[0, "objective"] == kleg.plan(kleg.Scenario.load(TROT, overrides=overrides)).objective
    bad = subprocess.run([kleg_binary, "sweep", TROT, "--grid", "gait.dt", "--out", str(out)],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and bad.stderr.strip() == "kleg: sweep: --grid gait.dt: expected KEY=V1,V2,..."
