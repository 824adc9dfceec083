"""Benchmark of the Python package kleg, each figure beside its baseline:

1. the overhead of kleg.plan over the C++ work it runs, on the trot: the
   median wall time of the call beside the median of what the library itself
   times (setup_seconds + seconds, the relaxation's seconds too), over
   interleaved repeats;
2. a 48-plan sweep of the trot on 2 local workers (a process pool, and a Dask
   LocalCluster started beforehand) beside the same sweep run sequentially,
   the runs taking turns, medians of the wall times; for Dask also the time
   its workers stood idle between one point and the next (from the task
   stream), what dispatching costs whatever the machine's load.

Run: PYTHONPATH=build/python .venv/bin/python tools/bench/bench_python.py [--repeats R]
(or `cmake --build build --target bench_python`).
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import os
import statistics
import time

import kleg
from kleg.sweep import grid_points

HERE = os.path.dirname(os.path.abspath(__file__))
TROT = os.path.join(HERE, "..", "..", "examples", "quadruped_trot.yaml")
# 48 points: 12 masses × 2 time steps × 2 solvers. Fine steps, so that a plan
# takes tens of milliseconds and the sweep measures the workers, not their start.
GRID = {"robot.mass": [8.0 + k for k in range(12)], "gait.dt": [0.005, 0.01], "solver.name": ["kleg-ipm", "ipopt"]}


def overhead(repeats: int) -> None:
    scenario = kleg.Scenario.load(TROT)
    kleg.plan(scenario)  # libraries loaded, caches warm
    calls, library = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        solution = kleg.plan(scenario)
        calls.append(time.perf_counter() - start)
        relaxed = solution.warm_start["seconds"] if solution.warm_start else 0.0
        library.append(solution.setup_seconds + solution.solve_seconds + relaxed)
    call, inside = statistics.median(calls), statistics.median(library)
    differences = statistics.median(c - s for c, s in zip(calls, library))
    print(f"kleg.plan on the trot, {repeats} repeats (medians)")
    print(f"  {'C++ setup + solve':28s} {inside * 1e3:9.3f} ms")
    print(f"  {'Python kleg.plan':28s} {call * 1e3:9.3f} ms")
    print(f"  {'overhead (per call)':28s} {differences * 1e3:9.3f} ms   (budget 2 ms)")


def idle_between_points(stream) -> float:
    """The seconds the workers of a task stream stood idle between two points, summed."""
    computes = collections.defaultdict(list)
    for task in stream:
        computes[task["worker"]] += [(s["start"], s["stop"]) for s in task["startstops"] if s["action"] == "compute"]
    idle = 0.0
    for intervals in computes.values():
        intervals.sort()
        idle += sum(later[0] - earlier[1] for earlier, later in zip(intervals, intervals[1:]))
    return idle


def sweeps(repeats: int) -> None:
    from distributed import Client, LocalCluster, get_task_stream

    scenario = kleg.Scenario.load(TROT)
    points = len(grid_points(GRID))
    times: dict[str, list[float]] = {"sequential": [], "process pool, 2 workers": [], "Dask LocalCluster, 2 workers": []}
    idle: list[float] = []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        kleg.sweep(scenario, {"robot.mass": [10.0, 11.0]}, executor=client)  # workers warm
        for _ in range(repeats):
            for name, executor in (("sequential", "sequential"), ("process pool, 2 workers", "process"),
                                   ("Dask LocalCluster, 2 workers", client)):
                watched = executor is client
                with get_task_stream(client) if watched else contextlib.nullcontext() as stream:
                    start = time.perf_counter()
                    table = kleg.sweep(scenario, GRID, executor=executor, workers=2)
                    times[name].append(time.perf_counter() - start)
                if watched:
                    idle.append(idle_between_points(stream.data))
                assert (table["status"] == "converged").all(), table["status"].value_counts()
    base = statistics.median(times["sequential"])
    print(f"\na {points}-plan sweep of the trot, {repeats} repeats (medians of the wall time)")
    for name, values in times.items():
        median = statistics.median(values)
        print(f"  {name:30s} {median:7.2f} s   speed-up {base / median:4.2f}×")
    print(f"  {'Dask workers idle between points':30s} {statistics.median(idle) / points * 1e3:7.1f} ms a point")
    print("  (the process pool's time includes starting its 2 processes; the Dask cluster was started before)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20, help="repeats of the plan (the sweeps: a fifth)")
    arguments = parser.parse_args()
    print(f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    overhead(arguments.repeats)
    sweeps(max(1, arguments.repeats // 5))


if __name__ == "__main__":
    main()
