"""Sweeps: every combination of a grid of overrides planned, on a process
pool or a Dask cluster, as one table plus each plan's files."""

from __future__ import annotations

import collections
import concurrent.futures
import itertools
import multiprocessing
import os
import re
import threading
from typing import Any, Callable, Mapping, Sequence, Union

from .errors import InputError

#: A point's status when its worker died on both tries.
WORKER_DIED = "worker_died"
#: A point's status when its scenario (with the point's overrides) is bad input.
INPUT_ERROR = "input_error"
#: A point's status when planning it raised anything else.
ERROR = "error"

RESULT_COLUMNS = ["status", "iterations", "seconds", "objective", "max_violation", "message", "folder"]


def grid_points(grid: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """Every combination of the grid's values, the last key varying fastest."""
    keys = [str(k) for k in grid]
    for key, values in grid.items():
        if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
            raise ValueError(f"grid: {key}: needs a list of values")
    return [dict(zip(keys, values)) for values in itertools.product(*(list(v) for v in grid.values()))]


def point_folder(index: int, point: Mapping[str, Any]) -> str:
    """``007_gait.dt=0.02_robot.mass=12``: the point's subfolder."""
    parts = [f"{index:03d}"] + [f"{key}={value}" for key, value in point.items()]
    return re.sub(r"[^A-Za-z0-9._=+-]", "_", "_".join(parts))[:200]


def plan_point(scenario, point: Mapping[str, Any], solver: str | None, folder: str | None) -> dict[str, Any]:
    """Plans one point of a sweep and writes its files; what went wrong is its row."""
    from . import plan

    try:
        solution = plan(scenario.with_overrides(dict(point)), solver=solver)
        if folder:
            solution.save(folder)
        return {"status": solution.status, "iterations": solution.iterations, "seconds": solution.seconds,
                "objective": solution.objective, "max_violation": solution.max_violation,
                "message": solution.message, "folder": folder or ""}
    except InputError as e:
        return failed_row(INPUT_ERROR, str(e))
    except Exception as e:  # a point never loses the sweep
        return failed_row(ERROR, f"{type(e).__name__}: {e}")


def failed_row(status: str, message: str) -> dict[str, Any]:
    nan = float("nan")
    return {"status": status, "iterations": 0, "seconds": nan, "objective": nan, "max_violation": nan,
            "message": message, "folder": ""}


def _is_worker_death(error: BaseException) -> bool:
    """The process that ran the point is gone: a broken pool, a killed Dask worker."""
    if isinstance(error, concurrent.futures.process.BrokenProcessPool):
        return True
    name = type(error).__name__
    return name in ("KilledWorker", "CommClosedError", "FutureCancelledError", "CancelledError")


def _dask_client(executor: Any, workers: int | None = None):
    """A distributed Client for "dask" (a LocalCluster), an address, or a Client."""
    import dask
    from distributed import Client, LocalCluster

    if isinstance(executor, Client):
        return executor, None
    if executor == "dask":
        # A worker runs one point at a time and a death is reported at once,
        # so that sweep retries the point that died, and only it, once itself.
        with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                              "distributed.scheduler.worker-saturation": 1.0}):
            cluster = LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        return Client(cluster), cluster
    return Client(str(executor)), None


def _is_dask(executor: Any) -> bool:
    if executor == "dask" or (isinstance(executor, str) and "://" in executor):
        return True
    return type(executor).__name__ == "Client" and type(executor).__module__.startswith("distributed")


def sweep(scenario, grid: Mapping[str, Sequence[Any]], executor: Any = "process", out: str | os.PathLike | None = None,
          solver: str | None = None, workers: int | None = None, progress: bool = False,
          task: Callable[..., dict[str, Any]] = plan_point):
    """Plans every combination of ``grid`` (override key → values) and returns
    a pandas DataFrame: one row per point, the grid's values, then status,
    iterations, seconds, objective, max_violation, message and folder.

    ``executor``: ``"process"`` (a process pool of ``workers``, default every
    core), ``"sequential"`` (this process), ``"dask"`` (a Dask LocalCluster of
    2 workers, or ``workers``), a scheduler address such as
    ``"tcp://host:8786"``, a ``distributed.Client``, or any
    ``concurrent.futures.Executor``. With ``out``, each point's files go to
    ``out/<NNN_key=value...>/`` (a folder every worker can reach) and the
    table to ``out/sweep.csv``.

    A point that fails is a row with its status (``input_error``, ``error``, or
    the solver's) and message. A point whose worker died is tried once more,
    in a new worker; if it dies again its row says ``worker_died``.
    ``task`` plans one point (the default, :func:`plan_point`).
    """
    import pandas

    from . import Scenario, _scenario

    scenario = _scenario(scenario)
    assert isinstance(scenario, Scenario)
    points = grid_points(grid)
    folders = [os.path.join(os.fspath(out), point_folder(i, p)) if out is not None else None
               for i, p in enumerate(points)]
    bar = _progress_bar(len(points)) if progress else None
    rows: list[dict[str, Any] | None] = [None] * len(points)

    def done(index: int, row: dict[str, Any]) -> None:
        rows[index] = row
        if bar is not None:
            bar.update(1)
            if row["status"] != "converged":
                bar.write(f"point {index} {points[index]}: {row['status']} {row['message'][:120]}")

    if executor == "sequential":
        for i, point in enumerate(points):
            done(i, task(scenario, point, solver, folders[i]))
    elif _is_dask(executor):
        _run_dask(executor, workers, task, scenario, points, solver, folders, done)
    else:
        _run_pool(executor, workers, task, scenario, points, solver, folders, done)
    if bar is not None:
        bar.close()

    table = pandas.DataFrame([{**point, **row} for point, row in zip(points, rows)])
    table.index.name = "point"
    if out is not None:
        os.makedirs(os.fspath(out), exist_ok=True)
        table.to_csv(os.path.join(os.fspath(out), "sweep.csv"))
    return table


def _progress_bar(total: int):
    from tqdm import tqdm

    return tqdm(total=total, unit="plan", desc="kleg sweep", dynamic_ncols=True)


def _run_pool(executor, workers, task, scenario, points, solver, folders, done) -> None:
    if executor not in (None, "process"):
        _run_executor(executor, task, scenario, points, solver, folders, done)
        return
    # One single-process pool per worker, each running one point at a time:
    # a worker that dies takes only its own point with it.
    context = multiprocessing.get_context("forkserver")
    queue = collections.deque(range(len(points)))
    tries = [0] * len(points)
    lock = threading.Lock()

    def feed() -> None:
        pool = concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=context)
        try:
            while True:
                with lock:
                    if not queue:
                        return
                    index = queue.popleft()
                    tries[index] += 1
                future = pool.submit(task, scenario, points[index], solver, folders[index])
                error = future.exception()
                if error is None:
                    row = future.result()
                elif _is_worker_death(error):
                    pool.shutdown(wait=True)
                    pool = concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=context)
                    if tries[index] < 2:
                        with lock:
                            queue.append(index)
                        continue
                    row = failed_row(WORKER_DIED, f"the worker planning it died twice ({error})")
                else:
                    row = failed_row(ERROR, f"{type(error).__name__}: {error}")
                with lock:
                    done(index, row)
        finally:
            pool.shutdown(wait=True)

    feeders = [threading.Thread(target=feed) for _ in range(min(workers or os.cpu_count() or 1, len(points)))]
    for feeder in feeders:
        feeder.start()
    for feeder in feeders:
        feeder.join()


def _run_executor(executor, task, scenario, points, solver, folders, done) -> None:
    """Any concurrent.futures.Executor; a point whose worker died is submitted once more."""
    pending = {executor.submit(task, scenario, p, solver, folders[i]): (i, 1) for i, p in enumerate(points)}
    while pending:
        finished, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
        for future in finished:
            index, attempt = pending.pop(future)
            error = future.exception()
            if error is None:
                done(index, future.result())
            elif _is_worker_death(error) and attempt == 1:
                pending[executor.submit(task, scenario, points[index], solver, folders[index])] = (index, 2)
            elif _is_worker_death(error):
                done(index, failed_row(WORKER_DIED, f"the worker planning it died twice ({error})"))
            else:
                done(index, failed_row(ERROR, f"{type(error).__name__}: {error}"))


def _run_dask(executor, workers, task, scenario, points, solver, folders, done) -> None:
    from distributed import as_completed

    if not points:
        return

    client, cluster = _dask_client(executor, workers)
    try:
        threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values()) or 1
        prefix = f"kleg-sweep-{os.getpid()}-{id(points)}"
        tries: dict[str, tuple[int, int]] = {}

        def submit(indices: Sequence[int], attempt: int) -> list:
            keys = [f"{prefix}-{i}-{attempt}" for i in indices]
            futures = client.map(task, [scenario] * len(indices), [points[i] for i in indices],
                                 [solver] * len(indices), [folders[i] for i in indices], key=keys, pure=False)
            tries.update((key, (i, attempt)) for key, i in zip(keys, indices))
            return futures

        # Every point at once, in one graph, when the scheduler holds back what
        # its workers' threads cannot start (a task group larger than twice the
        # threads): a worker then holds only the points it runs, and a death
        # takes only those with it. A smaller sweep is fed one point per thread.
        # The scenario goes with each point: it pickles as its text, about 1 kB.
        at_once = len(points) > 2 * threads
        first = len(points) if at_once else threads
        waiting = collections.deque((i, 1) for i in range(first, len(points)))
        running = as_completed(submit(range(min(first, len(points))), 1), with_results=True, raise_errors=False)
        for future, result in running:
            index, attempt = tries.pop(future.key)
            error = None if future.status == "finished" else future.exception()
            if error is None:
                done(index, result)
            elif _is_worker_death(error) and attempt == 1:
                waiting.appendleft((index, 2))
            elif _is_worker_death(error):
                done(index, failed_row(WORKER_DIED, f"the worker planning it died twice ({error})"))
            else:
                done(index, failed_row(ERROR, f"{type(error).__name__}: {error}"))
            if waiting:
                index, attempt = waiting.popleft()
                running.update(submit([index], attempt))
    finally:
        if cluster is not None:
            client.close()
            cluster.close()
