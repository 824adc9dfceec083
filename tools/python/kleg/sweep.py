"""Sweeps: every combination of a grid of overrides planned, on a thread
pool, a process pool or a Dask cluster, as one table plus each plan's files.

Everything a sweep is given is checked before its first point: the grid
(each value loaded once with its override), the executor and workers, the
output folder; refusals name the command line's option and value.
"""

from __future__ import annotations

import ast
import collections
import concurrent.futures
import csv
import fcntl
import itertools
import math
import multiprocessing
import os
import re
import shutil
import sys
import threading
import time
from typing import Any, Callable, Iterator, Mapping, Sequence

from .errors import InputError, OutputError

#: A point's status when its worker died on both tries.
WORKER_DIED = "worker_died"
#: A point's status when its scenario (with the point's overrides) is bad input.
INPUT_ERROR = "input_error"
#: A point's status when planning it raised anything else.
ERROR = "error"

RESULT_COLUMNS = ["status", "iterations", "seconds", "objective", "max_violation", "message", "folder"]

#: The most points a sweep plans; a larger grid is refused with its count.
MAX_POINTS = 10_000
#: Seconds a Dask scheduler has to answer before the sweep is refused.
DASK_CONNECT_TIMEOUT = 5.0
#: Seconds a Dask sweep waits for a free worker to retry a point whose worker died.
RETRY_WAIT = 60.0
#: The table's file in the output folder.
TABLE_FILE = "sweep.csv"
#: What a point's folder holds: the files Solution.save writes (kleg plan --no-plots).
PLAN_FILES = frozenset({"solution.json", "trajectory.csv", "summary.txt", "layout.json"})
#: Executors named by a string; any other string is a Dask scheduler's address.
NAMED_EXECUTORS = ("thread", "process", "sequential", "dask")
#: The executors whose workers kleg starts as processes that import the main script again.
PROCESS_EXECUTORS = ("process", "dask")

# [SCHEME://]HOST:PORT, the address of a Dask scheduler.
_ADDRESS = re.compile(r"(?:(?:tcp|tls|ws|wss|ucx)://)?(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):(\d{1,5})")
# What a point's OutputFolder leaves beside the point when it is killed.
_POINT_STAGING = re.compile(r"\..+\.kleg-(?:new|old)-\d+")
_POINT_LOCK = re.compile(r"\..+\.kleg-lock")


class Grid:
    """A sweep's grid: its keys, each key's values, and its points, made one
    at a time (the last key varying fastest), never held all at once."""

    def __init__(self, grid: Mapping[str, Sequence[Any]]) -> None:
        self.keys = [str(key) for key in grid]
        self.values: list[list[Any]] = []
        if not self.keys:
            raise ValueError("--grid: a sweep needs at least one key and its values")
        for key, values in grid.items():
            if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
                raise ValueError(f"--grid {key}: needs a list of values")
            # A long iterator stops one past the limit: the count below refuses it.
            values = list(itertools.islice(values, MAX_POINTS + 1))
            if not values:
                raise ValueError(f"--grid {key}: has no values")
            if len(values) > MAX_POINTS:
                raise ValueError(f"--grid {key}: more than {MAX_POINTS} values, the most points a sweep plans")
            self.values.append(values)
        if len(self) > MAX_POINTS:
            sizes = " × ".join(str(len(v)) for v in self.values)
            raise ValueError(f"--grid: {len(self)} points ({sizes} values) is more than the {MAX_POINTS} "
                             "a sweep plans")

    def __len__(self) -> int:
        return math.prod(len(values) for values in self.values)

    def __iter__(self) -> Iterator[dict[str, Any]]:
        for values in itertools.product(*self.values):
            yield dict(zip(self.keys, values))


def grid_points(grid: Mapping[str, Sequence[Any]]) -> Grid:
    """Every combination of the grid's values, the last key varying fastest."""
    return Grid(grid)


def check_grid(scenario, grid: Grid) -> list[str]:
    """Loads the scenario once per value of each key, with that override after
    its own, and raises the loader's InputError, naming the grid's key and
    value, for the first value that fails beside every value of the other
    keys too (a swing that is no multiple of the scenario's dt may be one of a
    dt in the grid: that is the points' business). Returns the files the
    scenarios loaded read."""
    from . import override_items

    files = _input_files(scenario)
    for k, (key, values) in enumerate(zip(grid.keys, grid.values)):
        others = [(other, v) for j, other in enumerate(grid.keys) if j != k for v in grid.values[j]]
        for value in values:
            item = override_items({key: value})[0]
            try:
                files += _input_files(_with_overrides(scenario, {key: value}, f"--grid {item}", key))
            except InputError:
                for other, v in others:
                    try:
                        files += _input_files(scenario.with_overrides({other: v, key: value}))
                        break
                    except InputError:
                        pass
                else:
                    raise
    return [f for f in dict.fromkeys(files) if os.path.exists(f)]


def _with_overrides(scenario, overrides: Mapping[str, Any], option: str, key: str):
    """The scenario with more overrides, or the loader's InputError blamed on
    `option` ("--grid KEY=VALUE") in place of the "--set KEY" it names."""
    try:
        return scenario.with_overrides(overrides)
    except InputError as e:
        text, blamed = str(e), f"--set {key}"
        text = text[len(blamed):] if e.file == blamed and text.startswith(blamed) else f": {text}"
        raise InputError(option + text, e.file, e.line, e.key) from None


def point_folder(index: int, point: Mapping[str, Any], width: int = 3) -> str:
    """``007_gait.dt=0.02_robot.mass=12``: the point's subfolder."""
    parts = [f"{index:0{width}d}"] + [f"{key}={value}" for key, value in point.items()]
    return re.sub(r"[^A-Za-z0-9._=+-]", "_", "_".join(parts))[:200]


def plan_point(scenario, point: Mapping[str, Any], solver: str | None, folder: str | None) -> dict[str, Any]:
    """Plans one point of a sweep and writes its files; what went wrong is its row."""
    from . import plan

    try:
        solution = plan(scenario.with_overrides(dict(point)), solver=solver)
        if folder:
            solution.save(folder)
        return {"status": solution.status, "iterations": solution.iterations, "seconds": solution.solve_seconds,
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


def check_workers(workers: Any) -> None:
    """None (every core; 2 on a local Dask cluster) or a positive whole number."""
    if workers is None:
        return
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"--workers {workers}: must be a positive whole number "
                         "(leave the option out for every core)")


def scheduler_address(text: str) -> str:
    """``tcp://HOST:PORT`` (or ``HOST:PORT``, or another of Dask's schemes), else ValueError."""
    match = _ADDRESS.fullmatch(text)
    if match is None or not 0 < int(match.group(1)) < 65536:
        raise ValueError(f"--dask {text}: not a scheduler address (expected [tcp://]HOST:PORT, "
                         "e.g. tcp://10.0.0.5:8786)")
    return text


def _is_worker_death(error: BaseException) -> bool:
    """The process that ran the point is gone: a broken pool, a killed Dask worker."""
    if isinstance(error, concurrent.futures.process.BrokenProcessPool):
        return True
    name = type(error).__name__
    return name in ("KilledWorker", "CommClosedError", "FutureCancelledError", "CancelledError")


def _is_client(executor: Any) -> bool:
    return type(executor).__name__ == "Client" and type(executor).__module__.startswith("distributed")


def _is_dask(executor: Any) -> bool:
    return _is_client(executor) or (isinstance(executor, str) and executor not in ("thread", "process", "sequential"))


def _unguarded(executor: str, why: str) -> RuntimeError:
    return RuntimeError(f"kleg.sweep with executor={executor!r} {why}: a script that calls it must do so under "
                        "`if __name__ == \"__main__\":` (or use the default thread executor)")


def _guarded_lines(path: str) -> list[range] | None:
    """The lines of a script's `if __name__ == "__main__":` blocks, or None
    when its source cannot be read or parsed."""
    try:
        with open(path, encoding="utf-8") as file:
            tree = ast.parse(file.read(), path)
    except (OSError, SyntaxError, ValueError):
        return None
    blocks = []
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Compare) and len(node.test.ops) == 1 \
                and isinstance(node.test.ops[0], ast.Eq):
            sides = [node.test.left, *node.test.comparators]
            names = {side.id for side in sides if isinstance(side, ast.Name)}
            texts = {side.value for side in sides if isinstance(side, ast.Constant)}
            if names == {"__name__"} and texts == {"__main__"}:
                blocks.append(range(node.body[0].lineno, node.body[-1].end_lineno + 1))
    return blocks


def _check_not_rerun(executor: Any) -> None:
    """Refuses a sweep whose worker processes would run the main script again
    and sweep again in each (multiprocessing's spawn and forkserver start, and
    Dask's nannies, import the script as ``__mp_main__``): the call in a child
    doing so, and, before any worker starts, a call from the top level of the
    script outside ``if __name__ == "__main__":``."""
    name = executor if isinstance(executor, str) else type(executor).__name__
    main = sys.modules.get("__main__")
    main_file = getattr(main, "__file__", None)
    frame = sys._getframe(1)
    while frame is not None:
        names = frame.f_globals.get("__name__")
        if names == "__mp_main__":
            raise _unguarded(name, "started again in a child process")
        if (main_file and executor in PROCESS_EXECUTORS and frame.f_code.co_name == "<module>"
                and frame.f_globals is getattr(main, "__dict__", None)):
            blocks = _guarded_lines(main_file)
            if blocks is not None and not any(frame.f_lineno in block for block in blocks):
                raise _unguarded(name, f"called at line {frame.f_lineno} of {main_file}, which each of its "
                                       "worker processes runs again")
        frame = frame.f_back


def _check_executor(executor: Any) -> None:
    if isinstance(executor, str):
        if executor not in NAMED_EXECUTORS:
            scheduler_address(executor)
    elif executor is not None and not _is_client(executor) and not hasattr(executor, "submit"):
        raise ValueError(f"executor {executor!r}: expected one of {', '.join(NAMED_EXECUTORS)}, a scheduler "
                         "address, a distributed.Client or a concurrent.futures.Executor")


def _dask_client(executor: Any, workers: int | None = None):
    """A distributed Client for "dask" (a LocalCluster), an address, or a Client."""
    import dask
    from distributed import Client, LocalCluster

    if _is_client(executor):
        return executor, None
    if executor == "dask":
        # A worker runs one point at a time and a death is reported at once,
        # so that sweep retries the point that died, and only it, once itself.
        with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                              "distributed.scheduler.worker-saturation": 1.0}):
            cluster = LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        return Client(cluster), cluster
    try:
        return Client(executor, timeout=DASK_CONNECT_TIMEOUT), None
    except (OSError, TimeoutError) as e:
        raise ValueError(f"--dask {executor}: no Dask scheduler answered within {DASK_CONNECT_TIMEOUT:g} s") from e


def _inside(outer: str, inner: str) -> bool:
    """Whether real path `inner` is `outer` or lies in it."""
    return inner == outer or inner.startswith(outer.rstrip(os.sep) + os.sep)


def _input_files(scenario) -> list[str]:
    """The files a scenario reads: its own, its heightmap's, its plugins'."""
    folder = os.path.dirname(scenario.file)
    document = scenario.to_dict()
    files = [scenario.file]
    terrain = (document.get("environment") or {}).get("terrain")
    if isinstance(terrain, dict) and isinstance(terrain.get("file"), str):
        files.append(os.path.join(folder, terrain["file"]))
    files += [os.path.join(folder, p) for p in document.get("plugins") or [] if isinstance(p, str)]
    files += scenario._plugins  # --plugin: relative to the current folder
    return [os.path.normpath(f) for f in files]


def _foreign_entry(entry: os.DirEntry) -> str:
    """"" when a sweep writes an entry like this one into its folder: the
    table, a point's folder, or what a point killed while it was written left
    beside it; otherwise the name to blame."""
    name = entry.name
    if entry.is_symlink():
        return name
    if entry.is_file():
        return "" if name == TABLE_FILE or _POINT_LOCK.fullmatch(name) else name
    if not entry.is_dir():
        return name
    inner = list(os.scandir(entry.path))
    if not inner and not _POINT_STAGING.fullmatch(name):
        return name
    for item in inner:
        if item.is_symlink() or not item.is_file() or item.name not in PLAN_FILES:
            return f"{name}/{item.name}"
    return ""


def _check_out(out: str, inputs: Sequence[str]) -> None:
    """Refuses, before any point, an `out` a sweep may not replace: one of its
    inputs or holding one, the root or current folder or one holding it, not
    a folder, holding what a sweep did not write, or not writable."""
    target = os.path.realpath(out)

    def fail(why: str):
        raise OutputError(f"--out {out}: {why}")

    for path in inputs:
        if _inside(target, os.path.realpath(path)):
            fail(f"{'it is' if os.path.realpath(path) == target else 'it holds'} {path}, which the sweep reads "
                 "(an output is never one of its inputs)")
    if target == os.path.dirname(target):
        fail("the root folder cannot be replaced")
    if _inside(target, os.path.realpath(os.getcwd())):
        fail("it is the current folder or holds it")
    if os.path.lexists(target):
        if not os.path.isdir(target):
            fail("it is not a folder")
        for entry in os.scandir(target):
            foreign = _foreign_entry(entry)
            if foreign:
                fail(f"it holds {foreign}, which kleg sweep did not write (a sweep replaces the whole folder)")
        if not os.access(target, os.W_OK | os.X_OK):
            fail("it is not writable")
    above = os.path.dirname(target)
    while not os.path.lexists(above):
        above = os.path.dirname(above)
    if not os.path.isdir(above):
        fail(f"{above} is not a folder")
    if not os.access(above, os.W_OK | os.X_OK):
        fail(f"{above} is not writable")


class _FolderLock:
    """The lock `kleg plan` takes on an output folder (core/output/output_folder.h),
    the sibling `.NAME.kleg-lock`, held while the sweep writes: two sweeps
    into one folder would mix. A lock another kleg holds is refused, not waited for."""

    def __init__(self, out: str) -> None:
        target = os.path.realpath(out)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        self._path = os.path.join(os.path.dirname(target), f".{os.path.basename(target)}.kleg-lock")
        while True:
            self._fd = os.open(self._path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
            try:
                fcntl.flock(self._fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(self._fd)
                raise OutputError(f"--out {out}: another kleg is still writing into it") from None
            # The holder before us removes the file when done: ours counts only while the path names it.
            try:
                if os.path.samestat(os.fstat(self._fd), os.stat(self._path)):
                    return
            except FileNotFoundError:
                pass
            os.close(self._fd)

    def release(self) -> None:
        os.unlink(self._path)  # while still holding it: see __init__
        os.close(self._fd)


def _empty_folder(folder: str) -> None:
    """An empty `folder`: made, or emptied of an earlier sweep (checked by _check_out)."""
    os.makedirs(folder, exist_ok=True)
    for entry in os.scandir(folder):
        if entry.is_dir(follow_symlinks=False):
            shutil.rmtree(entry.path)
        else:
            os.unlink(entry.path)


class _TableFile:
    """sweep.csv: the header, then a row appended and flushed as each point
    finishes, so a sweep stopped midway leaves the table of its points done."""

    def __init__(self, path: str, columns: Sequence[str]) -> None:
        self._file = open(path, "w", newline="", encoding="utf-8")
        self._writer = csv.writer(self._file)
        self._writer.writerow(columns)
        self._file.flush()

    def append(self, values: Sequence[Any]) -> None:
        self._writer.writerow(["" if isinstance(v, float) and math.isnan(v) else v for v in values])
        self._file.flush()

    def close(self) -> None:
        self._file.close()


def sweep(scenario, grid: Mapping[str, Sequence[Any]], executor: Any = "thread", out: str | os.PathLike | None = None,
          solver: str | None = None, workers: int | None = None, progress: bool = False,
          task: Callable[..., dict[str, Any]] = plan_point):
    """Plans every combination of ``grid`` (override key → values) and returns
    a pandas DataFrame: one row per point, the grid's values, then status,
    iterations, seconds, objective, max_violation, message and folder.

    ``executor``: ``"thread"`` (the default: a thread pool of ``workers``,
    default every core, in this process; an Ipopt solve waits for another to
    end), ``"process"`` (a process pool of ``workers``, default every core),
    ``"sequential"`` (this process), ``"dask"`` (a Dask LocalCluster of
    2 workers, or ``workers``), a scheduler address such as
    ``"tcp://host:8786"``, a ``distributed.Client``, or any
    ``concurrent.futures.Executor``. With ``out``, each point's files go to
    ``out/<NNN_key=value...>/`` (a folder every worker can reach) and the
    table to ``out/sweep.csv``, a row appended as each point finishes; ``out``
    is replaced whole: an earlier sweep's points are removed first.

    Before any point, the grid (at most MAX_POINTS points; each value loaded
    once with its override), ``workers``, ``executor`` and ``out`` are checked:
    InputError, ValueError or OutputError, naming the command line's option.
    A sweep on processes kleg starts (``"process"``, ``"dask"``) called from
    a script outside ``if __name__ == "__main__":`` raises RuntimeError.

    A point that fails is a row with its status (``input_error``, ``error``, or
    the solver's) and message. A point whose worker died is tried once more,
    in a new worker; if it dies again its row says ``worker_died``.
    ``task`` plans one point (the default, :func:`plan_point`).
    """
    from . import Scenario, _scenario

    scenario = _scenario(scenario)
    assert isinstance(scenario, Scenario)
    points = Grid(grid)
    check_workers(workers)
    executor = "thread" if executor is None else executor
    _check_executor(executor)
    _check_not_rerun(executor)
    inputs = check_grid(scenario, points)
    if solver is not None:
        _with_overrides(scenario, {"solver.name": solver}, f"--solver {solver}", "solver.name")
    if out is not None:
        out = os.fspath(out)
        _check_out(out, inputs)
    if workers is not None:
        workers = min(workers, len(points))  # more would idle
    width = max(3, len(str(len(points) - 1)))
    columns = [*points.keys, *RESULT_COLUMNS]
    rows: dict[int, dict[str, Any]] = {}
    bar = table_file = lock = None
    client = cluster = None
    try:
        if _is_dask(executor):
            client, cluster = _dask_client(executor, workers)
        if out is not None:
            lock = _FolderLock(out)
            _check_out(out, inputs)  # again, now that no other kleg can write into it
            _empty_folder(out)
            table_file = _TableFile(os.path.join(out, TABLE_FILE), ["point", *columns])
        bar = _progress_bar(len(points)) if progress else None

        def folder(index: int, point: Mapping[str, Any]) -> str | None:
            return None if out is None else os.path.join(out, point_folder(index, point, width))

        def done(index: int, point: Mapping[str, Any], row: dict[str, Any]) -> None:
            rows[index] = {**point, **row}
            if table_file is not None:
                table_file.append([index, *(rows[index][c] for c in columns)])
            if bar is not None:
                bar.update(1)
                if row["status"] != "converged":
                    bar.write(f"point {index} {dict(point)}: {row['status']} {row['message']}")

        work = (_Work(index, point, folder(index, point)) for index, point in enumerate(points))
        run = (_run_sequential if executor == "sequential" else _run_dask if client is not None else _run_pool)
        run(executor if client is None else client, workers, task, scenario, solver, work, done)
    finally:
        if bar is not None:
            bar.close()
        if table_file is not None:
            table_file.close()
        if lock is not None:
            lock.release()
        if cluster is not None:
            client.close()
            cluster.close()

    import pandas  # here: a refusal above need not wait for it

    table = pandas.DataFrame([rows[i] for i in sorted(rows)], columns=columns, index=sorted(rows))
    table.index.name = "point"
    return table


class _Work(collections.namedtuple("_Work", "index point folder")):
    """One point to plan: its number, its overrides, its folder (or None)."""


def _progress_bar(total: int):
    from tqdm import tqdm

    return tqdm(total=total, unit="plan", desc="kleg sweep", dynamic_ncols=True)


def _died_twice(error: BaseException) -> dict[str, Any]:
    return failed_row(WORKER_DIED, f"the worker planning it died twice ({error})")


def _run_sequential(executor, workers, task, scenario, solver, work, done) -> None:
    for w in work:
        done(w.index, w.point, task(scenario, w.point, solver, w.folder))


def _run_pool(executor, workers, task, scenario, solver, work, done) -> None:
    if executor == "thread":
        # The GIL is released while a point plans; Ipopt solves take turns in C++.
        with concurrent.futures.ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1) as threads:
            _run_executor(threads, task, scenario, solver, work, done)
        return
    if executor not in (None, "process"):
        _run_executor(executor, task, scenario, solver, work, done)
        return
    # One single-process pool per worker, each running one point at a time:
    # a worker that dies takes only its own point with it. The feeders draw
    # points from `work` as they go, and a point to retry before them.
    context = multiprocessing.get_context("forkserver")
    retries: collections.deque = collections.deque()
    lock = threading.Lock()

    def next_point():  # a retry first: the feeder whose point died is still feeding
        with lock:
            if retries:
                return retries.popleft(), 2
            w = next(work, None)
            return w, 1

    def feed() -> None:
        pool = concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=context)
        try:
            while True:
                w, attempt = next_point()
                if w is None:
                    return
                future = pool.submit(task, scenario, w.point, solver, w.folder)
                error = future.exception()
                if error is None:
                    row = future.result()
                elif _is_worker_death(error):
                    pool.shutdown(wait=True)
                    pool = concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=context)
                    if attempt < 2:
                        with lock:
                            retries.append(w)
                        continue
                    row = _died_twice(error)
                else:
                    row = failed_row(ERROR, f"{type(error).__name__}: {error}")
                with lock:
                    done(w.index, w.point, row)
        finally:
            pool.shutdown(wait=True)

    feeders = [threading.Thread(target=feed) for _ in range(workers or os.cpu_count() or 1)]
    for feeder in feeders:
        feeder.start()
    for feeder in feeders:
        feeder.join()


def _run_executor(executor, task, scenario, solver, work, done) -> None:
    """Any concurrent.futures.Executor, fed a bounded number of points at a
    time; a point whose worker died is submitted once more."""
    window = 2 * (getattr(executor, "_max_workers", None) or os.cpu_count() or 1)
    pending: dict = {}

    def submit(w, attempt: int) -> None:
        pending[executor.submit(task, scenario, w.point, solver, w.folder)] = (w, attempt)

    for w in itertools.islice(work, window):
        submit(w, 1)
    while pending:
        finished, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
        for future in finished:
            w, attempt = pending.pop(future)
            error = future.exception()
            if error is None:
                done(w.index, w.point, future.result())
            elif _is_worker_death(error) and attempt == 1:
                submit(w, 2)
                continue
            elif _is_worker_death(error):
                done(w.index, w.point, _died_twice(error))
            else:
                done(w.index, w.point, failed_row(ERROR, f"{type(error).__name__}: {error}"))
            for more in itertools.islice(work, 1):
                submit(more, 1)


def _run_dask(client, workers, task, scenario, solver, work, done) -> None:
    from distributed import as_completed

    work = list(work)  # at most MAX_POINTS, the points of one graph
    if not work:
        return
    threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values()) or 1
    prefix = f"kleg-sweep-{os.getpid()}-{id(work)}"
    tries: dict[str, tuple[Any, int]] = {}

    def submit(items: Sequence, attempt: int, worker: str | None = None) -> list:
        keys = [f"{prefix}-{w.index}-{attempt}" for w in items]
        placed = {"workers": [worker], "allow_other_workers": True} if worker else {}
        futures = client.map(task, [scenario] * len(items), [w.point for w in items], [solver] * len(items),
                             [w.folder for w in items], key=keys, pure=False, **placed)
        tries.update((key, (w, attempt)) for key, w in zip(keys, items))
        return futures

    def send_retries(wait: bool) -> None:
        # A retry goes to a worker with nothing to run: sent to a busy one,
        # it would die with that one if its point kills it. `wait` polls
        # for one (a dead worker is restarting) when nothing else is out.
        start = time.monotonic()
        while retries:
            idle = [address for address, keys in client.processing().items() if not keys]
            for address, w in zip(idle, list(retries)):
                retries.remove(w)
                running.update(submit([w], 2, address))
            if idle or not wait:
                return
            if time.monotonic() - start > RETRY_WAIT:
                for w in retries:
                    done(w.index, w.point, failed_row(WORKER_DIED, f"its worker died and no worker was free "
                                                                   f"to plan it again within {RETRY_WAIT:g} s"))
                retries.clear()
            time.sleep(0.05)

    # Every point at once, in one graph, when the scheduler holds back what
    # its workers' threads cannot start (a task group larger than twice the
    # threads): a worker then holds only the points it runs, and a death
    # takes only those with it. A smaller sweep is fed one point per thread.
    # The scenario goes with each point: it pickles as its text, about 1 kB.
    at_once = len(work) > 2 * threads
    first = len(work) if at_once else threads
    waiting = collections.deque(work[first:])
    retries: collections.deque = collections.deque()
    running = as_completed(submit(work[:first], 1), with_results=True, raise_errors=False)
    while True:
        for future, result in running:
            w, attempt = tries.pop(future.key)
            error = None if future.status == "finished" else future.exception()
            if error is None:
                done(w.index, w.point, result)
            elif _is_worker_death(error) and attempt == 1:
                retries.append(w)
            elif _is_worker_death(error):
                done(w.index, w.point, _died_twice(error))
            else:
                done(w.index, w.point, failed_row(ERROR, f"{type(error).__name__}: {error}"))
            send_retries(wait=False)
            if waiting:
                running.update(submit([waiting.popleft()], 1))
        if not retries:
            return
        send_retries(wait=True)
