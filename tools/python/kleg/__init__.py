"""kleg from Python: load a scenario, plan it, compare solvers, replan, sweep.

A plan made here is the plan ``kleg plan`` makes: the same C++ functions load
the scenario, prepare and solve it, and write its files. See docs/python.md.

    >>> import kleg
    >>> scenario = kleg.Scenario.load("examples/quadruped_trot.yaml", overrides={"gait.dt": 0.05})
    >>> solution = kleg.plan(scenario)
    >>> solution.status, solution.com.shape
"""

from __future__ import annotations

import builtins
import json
import os
from typing import Any, Iterable, Mapping, Sequence, Union

from . import _core
from .errors import InputError, OutputError

Solution = _core.Solution
BodyState = _core.BodyState
WindowSolve = _core.WindowSolve

Overrides = Union[Mapping[str, Any], Sequence[str], None]

__all__ = [
    "BodyState", "ClosedLoop", "InputError", "OutputError", "Replanner", "Scenario", "Solution", "WindowSolve",
    "compare", "list", "plan", "sweep",
]


def override_value(value: Any) -> str:
    """A Python value as the YAML text of a ``key=value`` override."""
    if isinstance(value, str):
        return value
    return json.dumps(value)  # numbers, flags, lists and mappings: JSON is YAML


def override_items(overrides: Overrides) -> list[str]:
    """``{"gait.dt": 0.02}`` or ``["gait.dt=0.02"]`` as the command line's ``--set`` items."""
    if not overrides:
        return []
    if isinstance(overrides, Mapping):
        return [f"{key}={override_value(value)}" for key, value in overrides.items()]
    return [str(item) for item in overrides]


class Scenario:
    """A validated scenario: what ``kleg plan`` would plan.

    Made by :meth:`load` (a file) or :meth:`from_dict`; validation and its
    errors are the command line's (:class:`InputError`). A scenario pickles as
    its text, file name and overrides, so it can be sent to other processes.
    """

    def __init__(self, loaded: _core.LoadedScenario, text: str, file: str, overrides: list[str],
                 plugins: Sequence[str] = ()) -> None:
        self._loaded = loaded
        self._text = text
        self._file = file
        self._overrides = builtins.list(overrides)
        self._plugins = [str(p) for p in plugins]

    @classmethod
    def load(cls, path: Union[str, os.PathLike], overrides: Overrides = None,
             plugins: Iterable[Union[str, os.PathLike]] = ()) -> "Scenario":
        """Reads a scenario file, applying overrides (``--set``) in order.

        ``plugins`` are phase-type libraries, as ``--plugin`` loads them.
        """
        path = os.fspath(path)
        items = override_items(overrides)
        plugin_paths = [os.fspath(p) for p in plugins]
        loaded = _core.load_file(path, items, plugin_paths)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        return cls(loaded, text, path, items, plugin_paths)

    @classmethod
    def from_dict(cls, document: Mapping[str, Any], file: str = "<dict>", overrides: Overrides = None) -> "Scenario":
        """Validates a scenario given as a dict (as :meth:`to_dict` returns).

        ``file`` names it in error messages and is where relative file names
        (a heightmap) are resolved from.
        """
        text = json.dumps(document, indent=1)
        items = override_items(overrides)
        return cls(_core.load_text(text, file, items), text, file, items)

    def to_dict(self) -> dict[str, Any]:
        """The scenario document, overrides applied: dicts, lists, numbers, text."""
        return self._loaded.to_dict()

    def with_overrides(self, overrides: Overrides) -> "Scenario":
        """This scenario with more overrides, applied after its own."""
        items = self._overrides + override_items(overrides)
        return Scenario(_core.load_text(self._text, self._file, items), self._text, self._file, items, self._plugins)

    @property
    def name(self) -> str:
        return self._loaded.name

    @property
    def model(self) -> str:
        return self._loaded.model

    @property
    def solver(self) -> str:
        return self._loaded.solver

    @property
    def dt(self) -> float:
        return self._loaded.dt

    @property
    def legs(self) -> list[str]:
        """The leg names, in index order (as ``Solution.legs``)."""
        return self._loaded.legs

    @property
    def leg_count(self) -> int:
        """The number of legs."""
        return self._loaded.leg_count

    @property
    def file(self) -> str:
        return self._file

    @property
    def overrides(self) -> list[str]:
        return builtins.list(self._overrides)

    def __getstate__(self) -> dict[str, Any]:
        return {"text": self._text, "file": self._file, "overrides": self._overrides, "plugins": self._plugins}

    def __setstate__(self, state: dict[str, Any]) -> None:
        for plugin in state["plugins"]:
            _core.load_plugin(plugin)
        self.__init__(_core.load_text(state["text"], state["file"], state["overrides"]), state["text"],
                      state["file"], state["overrides"], state["plugins"])

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, file={self._file!r}, model={self.model!r}, solver={self.solver!r})"


def _scenario(scenario: Union[Scenario, str, os.PathLike]) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else Scenario.load(scenario)


def plan(scenario: Union[Scenario, str, os.PathLike], solver: str | None = None, verbose: bool = False) -> Solution:
    """Plans a scenario as ``kleg plan`` does (``--solver``; ``--quiet`` unless ``verbose``).

    The GIL is released while it solves, so threads plan in parallel. The
    returned :class:`Solution` has a property for each key of solution.json,
    of the same name (docs/schema/solution.schema.json), arrays as NumPy
    arrays; ``solution.to_pandas()`` is trajectory.csv as a DataFrame and
    ``solution.save(folder)`` writes the files of ``kleg plan --no-plots``.
    """
    scenario = _scenario(scenario)
    if solver is not None and solver != scenario.solver:
        scenario = scenario.with_overrides({"solver.name": solver})
    return _core.plan(scenario._loaded, verbose)


def compare(scenario: Union[Scenario, str, os.PathLike], solvers: Sequence[str] | None = None,
            models: Sequence[str] | None = None, out: str | os.PathLike | None = None):
    """One scenario through several solvers, or under several models with one solver.

    Returns a pandas DataFrame, one row per solve (``label``: the solver's or
    the model's name), like compare.csv of ``kleg compare``; with ``out``, each
    solution's files go to ``out/<label>/``. ``solvers`` defaults, as in
    ``kleg compare``, to every solver of this build that takes the problem:
    one that refuses the scenario's solver settings, or the problem itself
    (status ``error`` after no iteration, as SLSQP refuses a large problem),
    has no row, and ``table.attrs["left_out"]`` maps its name to why (empty
    when none was; named solvers are all run). With several models the
    solver is the scenario's.
    """
    import pandas

    scenario = _scenario(scenario)
    if solvers and models and len(solvers) > 1 and len(models) > 1:
        raise ValueError("solvers and models both name several; one of them must name a single one")
    entries: list[tuple[str, str, str | None]] = []
    if models and len(models) > 1:
        solver = solvers[0] if solvers else scenario.solver
        entries = [(model, solver, model) for model in models]
    else:
        model = models[0] if models else None
        entries = [(name, name, model) for name in (solvers or _core.catalogue()["solvers"])]
    every_solver = not solvers and not (models and len(models) > 1)
    rows, left_out = [], {}
    for label, solver, model in entries:
        point = scenario.with_overrides({"model": model}) if model else scenario
        if every_solver:
            try:
                point = point.with_overrides({"solver.name": solver})
            except InputError as e:  # the scenario's settings of another solver
                left_out[label] = _without_place(e)
                continue
        solution = plan(point, solver=solver)
        if every_solver and solution.status == "error" and solution.iterations == 0:
            left_out[label] = solution.message.replace("\r", " ").replace("\n", " ")  # kleg compare's line
            continue
        if out is not None:
            solution.save(os.path.join(os.fspath(out), label))
        rows.append({"label": label, "solver": solver, "model": solution.model, "status": solution.status,
                     "iterations": solution.iterations, "seconds": solution.solve_seconds,
                     "objective": solution.objective, "max_violation": solution.max_violation,
                     "resimulation_error": solution.resimulation_error})
    columns = ["label", "solver", "model", "status", "iterations", "seconds", "objective", "max_violation",
               "resimulation_error"]
    table = pandas.DataFrame(rows, columns=columns).set_index("label")
    table.attrs["left_out"] = left_out
    return table


def _without_place(error: InputError) -> str:
    """An InputError's message without the file (and line) it starts with:
    ``solver.ipm.max_soc: the solver is ceres, which reads no solver.ipm settings``."""
    text = str(error)
    place = f"{error.file}:{error.line}: " if error.line else f"{error.file}: "
    return text[len(place):] if error.file and text.startswith(place) else text


def list(plugins: Iterable[Union[str, os.PathLike]] = ()) -> dict[str, Any]:  # noqa: A001 (kleg list)
    """What this build knows by name, as ``kleg list``: phase types, gait
    patterns, terrains, terrain-pass planners and solvers."""
    for plugin in plugins:
        _core.load_plugin(os.fspath(plugin))
    return _core.catalogue()


class Replanner:
    """Receding-horizon replanning (``kleg mpc``): the plan of a scenario
    re-solved over [t_k, min(t_k + horizon, T)] from a measured state, each
    solve warm-started from the previous one shifted. ``horizon`` [s] runs
    from one ``gait.dt`` to the plan's length T - t_0 (ValueError outside);
    None is 0.6 s, or the plan's length if shorter."""

    def __init__(self, scenario: Union[Scenario, str, os.PathLike], horizon: float | None = None,
                 warm_start: bool = True, solver: str | None = None) -> None:
        self.scenario = _scenario(scenario)
        self._replanner = _core.Replanner(self.scenario._loaded, horizon, warm_start, solver or "")

    def solve(self, first: int, state: BodyState, stance_feet: Mapping[int, Sequence[float]]) -> WindowSolve:
        """Solves the window from interval ``first``, from ``state`` with
        ``stance_feet`` (leg index → foothold) on the ground; checked before
        anything is solved. IndexError for a ``first`` outside the plan's
        intervals (naming them); ValueError for a state or foothold that is
        not finite, or a stance foot of a leg the robot lacks or that is not
        in contact on interval ``first`` (naming the leg and why). A solve
        that fails says why in ``WindowSolve.message``."""
        return self._replanner.solve(first, state, dict(stance_feet))

    def reset(self) -> None:
        """Forgets the previous solution: the next solve starts cold."""
        self._replanner.reset()

    @property
    def window_intervals(self) -> int:
        return self._replanner.window_intervals


class ClosedLoop:
    """The closed loop of ``kleg mpc``: a plant integrating the centroidal
    dynamics (RK4 steps of ``plant_step`` [s]) under the pushes of
    ``simulation.pushes``, which the planner is not told of, driven by a
    :class:`Replanner` that solves a window of ``horizon`` [s] every tick of
    1/``rate`` [s] (default one ``gait.dt``) from the plant's state, beside
    the first plan replayed open loop under the same pushes. A tick whose
    setup and solve take longer than ``deadline`` [s] (0: the tick) counts as
    missed; one whose solve fails holds the last good plan.

    Every setting is checked here, before anything is solved (ValueError
    naming it): the horizon as :class:`Replanner` checks it, a tick that is
    no whole number of ``gait.dt`` or longer than the plan, a deadline below
    0, a plant step not above 0, and a scenario with the terrain pass on or
    durations to optimize."""

    def __init__(self, scenario: Union[Scenario, str, os.PathLike], horizon: float | None = None,
                 rate: float | None = None, solver: str | None = None, warm_start: bool = True,
                 deadline: float = 0.0, plant_step: float = 1e-3) -> None:
        self.scenario = _scenario(scenario)
        self._loop = _core.ClosedLoop(self.scenario._loaded, horizon, rate, solver or "", warm_start, deadline,
                                      plant_step)

    def run(self, progress=None) -> "_core.ClosedLoopRun":
        """Runs the loop over the whole plan and returns its record: ``ticks``
        (each a ``Tick``: time, status, iterations, solve and setup seconds,
        warm, held, missed_deadline, the plant's ``state`` at its start, the
        first plan's ``planned_com``, the ``input`` held over it and the
        ``push``), ``final_state``, ``open_loop`` (the replay's states at
        every tick and the end) and the counts. ``progress(tick, tick_count)``,
        if given, is called after every tick. The GIL is released while it runs."""
        return self._loop.run(progress)

    @property
    def tick_intervals(self) -> int:
        """The plan's intervals a tick spans: 1/(rate · gait.dt)."""
        return self._loop.tick_intervals


from .sweep import sweep  # noqa: E402  (sweep uses plan)
