"""
The kleg C++ library: loading, planning and replanning (the kleg package wraps it).
"""

from collections.abc import Mapping, Sequence

import numpy
from numpy.typing import NDArray


class LoadedScenario:
    """A validated scenario."""

    @property
    def name(self) -> str: ...

    @property
    def model(self) -> str: ...

    @property
    def solver(self) -> str: ...

    @property
    def dt(self) -> float: ...

    @property
    def legs(self) -> list[str]:
        """The leg names, in index order."""

    @property
    def leg_count(self) -> int:
        """The number of legs."""

    def to_dict(self) -> object:
        """The scenario document, overrides applied, as dicts, lists and scalars."""

def load_file(path: str, overrides: Sequence[str], plugins: Sequence[str]) -> LoadedScenario:
    """
    Reads and validates a scenario file as kleg plan does, with key=value overrides.
    """

def load_text(text: str, file: str, overrides: Sequence[str]) -> LoadedScenario:
    """Validates scenario YAML (or JSON) text as if read from `file`."""

class Solution:
    """
    A solved plan: the keys of solution.json as properties, arrays as NumPy arrays.
    """

    @property
    def scenario(self) -> str:
        """The scenario's name."""

    @property
    def status(self) -> str:
        """How the solve ended: one of the status values."""

    @property
    def converged(self) -> bool:
        """True exactly when status is converged."""

    @property
    def message(self) -> str:
        """The solver's own account of how it ended."""

    @property
    def solver(self) -> str:
        """The solver that ran: ipopt, kleg-ipm, nlopt-slsqp or ceres."""

    @property
    def model(self) -> str:
        """The dynamics the plan obeys (docs/model.md)."""

    @property
    def iterations(self) -> int:
        """The solver's iterations."""

    @property
    def solve_seconds(self) -> float:
        """Wall time of the solver call alone [s]."""

    @property
    def setup_seconds(self) -> float:
        """
        Wall time of reading the scenario, the terrain pass and assembling the problem [s].
        """

    @property
    def objective(self) -> float:
        """The cost J at the returned point; null when it is not finite."""

    @property
    def objective_terms(self) -> dict[str, float]:
        """J split by term; the terms sum to objective."""

    @property
    def max_violation(self) -> float:
        """
        The largest violation of any constraint row or variable bound, unscaled, in the row's unit; null when it is not finite.
        """

    @property
    def violations(self) -> list:
        """
        For each constraint block, phase and leg, its worst row beyond solver.tolerance, worst first; empty when every row and bound holds.
        """

    @property
    def diagnosis(self) -> list | None:
        """
        What the elastic problem says of a solve that ended infeasible (or not converged with a row beyond solver.tolerance): each constraint family that needed slack, the costliest first; empty when none did; null when no diagnosis ran.
        """

    @property
    def diagnosis_solve(self) -> dict | None:
        """The solve of the elastic problem behind diagnosis; null when none ran."""

    @property
    def resimulation_error(self) -> float:
        """
        The largest difference between the solved state and the dynamics integrated forward, in the state's units; null when it is not finite.
        """

    @property
    def warm_start(self) -> dict | None:
        """
        Only with solver.warm_start (point_mass, or drawn with optimized swings): the solve that gave the starting point.
        """

    @property
    def problem(self) -> dict:
        """The size of the problem."""

    @property
    def dt(self) -> float:
        """The time step Δt [s]."""

    @property
    def mass(self) -> float:
        """The robot's mass m [kg]."""

    @property
    def gravity(self) -> NDArray[numpy.float64]:
        """The gravity vector (0, 0, −g₀) [m/s²]."""

    @property
    def friction(self) -> float:
        """The friction coefficient μ."""

    @property
    def max_normal_force(self) -> float | None:
        """The per-foot normal force limit; null when the scenario sets none [N]."""

    @property
    def legs(self) -> list[str]:
        """The K leg names, in index order."""

    @property
    def reach(self) -> list:
        """
        Per leg, in index order: the reach box r_λ ± b_λ about the CoM in the body frame, as planned (overrides applied); kleg writes it for every plan.
        """

    @property
    def time(self) -> NDArray[numpy.float64]:
        """The time t_i of each of the N + 1 knots [s]."""

    @property
    def durations(self) -> NDArray[numpy.float64] | None:
        """
        gait.optimize_durations only: the optimized duration of each phase, in gait order [s].
        """

    @property
    def written_durations(self) -> NDArray[numpy.float64] | None:
        """
        gait.optimize_durations only: the duration each phase has in the scenario [s].
        """

    @property
    def com(self) -> NDArray[numpy.float64]:
        """The CoM c_i at each of the N + 1 knots [m]."""

    @property
    def lin_mom(self) -> NDArray[numpy.float64]:
        """The linear momentum l_i at each knot [kg·m/s]."""

    @property
    def ang_mom(self) -> NDArray[numpy.float64]:
        """The angular momentum k_i about the CoM at each knot [kg·m²/s]."""

    @property
    def orientation(self) -> NDArray[numpy.float64] | None:
        """
        rigid_body only: the base orientation (roll, pitch, yaw) at each knot [rad].
        """

    @property
    def contact(self) -> NDArray[numpy.bool_]:
        """[N][K]: whether each leg is on the ground on each interval."""

    @property
    def force(self) -> NDArray[numpy.float64]:
        """
        [N][K][3]: the contact force of each leg on each interval, zero off the ground [N].
        """

    @property
    def foot(self) -> NDArray[numpy.float64]:
        """
        [N][K][3]: where each foot is on each interval: its foothold, or a point of the swing arc [m].
        """

    @property
    def swing(self) -> NDArray[numpy.float64]:
        """
        [N+1][K][3]: each foot at each knot where its leg is in the air (on the interval the knot starts; at knot N on the last), null where it is in contact: P with robot.swing optimized, else the drawn arc; the same points as foot, and at knot N the foot there [m].
        """

    @property
    def external_force(self) -> NDArray[numpy.float64]:
        """[N][3]: the external force at the CoM on each interval [N]."""

    @property
    def footholds(self) -> list[dict]:
        """One entry per contact run, ordered by leg and time [m]."""

    @property
    def reference(self) -> dict:
        """The reference the momenta and footholds are tracked against, per knot."""

    @property
    def terrain(self) -> dict:
        """The ground around the plan, for the figures [m]."""

    @property
    def robot(self) -> dict | None:
        """
        What was derived from robot.urdf (docs/robots.md); only for a robot read from its URDF.
        """

    @property
    def joints(self) -> dict | None:
        """
        Only for a robot read from its URDF (robot.urdf): the plan in joint space, found after the solve (docs/outputs.md#the-plan-in-joint-space-a-robot-from-its-urdf-only). nj is the number of the URDF's joints after the floating base, in Pinocchio's velocity order.
        """

    def to_pandas(self) -> object:
        """
        The plan as a pandas DataFrame, one row per knot (index `knot`), with the columns of trajectory.csv.
        """

    def __repr__(self) -> str: ...

    def save(self, folder: str) -> list[str]:
        """Writes solution.json, trajectory.csv, summary.txt and layout.json."""

def plan(scenario: LoadedScenario, verbose: bool = False) -> Solution:
    """Prepares and solves a scenario as kleg plan does."""

def catalogue() -> dict:
    """What this build knows by name."""

def load_plugin(path: str) -> None:
    """Loads a phase-type plugin library."""

class BodyState:
    """The centroidal state c, l, k (and θ for rigid_body)."""

    def __init__(self, com: Sequence[float] | None = None, lin_mom: Sequence[float] | None = None, ang_mom: Sequence[float] = [0.0, 0.0, 0.0], orientation: Sequence[float] = [0.0, 0.0, 0.0]) -> None:
        """
        c [m] and l [kg m/s], required; k [kg m²/s] and θ = (roll, pitch, yaw) [rad], 0 unless given.
        """

    @property
    def com(self) -> list[float]: ...

    @com.setter
    def com(self, arg: Sequence[float], /) -> None: ...

    @property
    def lin_mom(self) -> list[float]: ...

    @lin_mom.setter
    def lin_mom(self, arg: Sequence[float], /) -> None: ...

    @property
    def ang_mom(self) -> list[float]: ...

    @ang_mom.setter
    def ang_mom(self, arg: Sequence[float], /) -> None: ...

    @property
    def orientation(self) -> list[float]: ...

    @orientation.setter
    def orientation(self, arg: Sequence[float], /) -> None: ...

    def __repr__(self) -> str: ...

class WindowSolve:
    """One solve of a receding window."""

    @property
    def first(self) -> int: ...

    @property
    def setup_seconds(self) -> float: ...

    @property
    def warm(self) -> bool: ...

    @property
    def status(self) -> str: ...

    @property
    def message(self) -> str: ...

    @property
    def iterations(self) -> int: ...

    @property
    def seconds(self) -> float: ...

    @property
    def objective(self) -> float: ...

    @property
    def max_violation(self) -> float: ...

    def com_at(self, knot: int) -> list[float]:
        """The CoM at knot `knot` of the window (IndexError outside it)."""

    def input_on(self, interval: int) -> dict:
        """
        Contacts, forces and footholds the window applies on its interval `interval` (IndexError outside it).
        """

class Replanner:
    """Receding-horizon replanning of a scenario's plan."""

    def __init__(self, plan: LoadedScenario, horizon: float | None = None, warm_start: bool = True, solver: str = '') -> None: ...

    def solve(self, first: int, state: BodyState, stance_feet: Mapping[int, Sequence[float]]) -> WindowSolve:
        """Solves the window from interval `first` on."""

    def reset(self) -> None:
        """The next solve starts cold."""

    @property
    def window_intervals(self) -> int: ...

class Tick:
    """
    One tick of the closed loop: what was solved, what the plant got, where it was.
    """

    @property
    def time(self) -> float: ...

    @property
    def solve_seconds(self) -> float: ...

    @property
    def setup_seconds(self) -> float: ...

    @property
    def iterations(self) -> int: ...

    @property
    def status(self) -> str: ...

    @property
    def warm(self) -> bool: ...

    @property
    def assembled(self) -> bool: ...

    @property
    def missed_deadline(self) -> bool: ...

    @property
    def held(self) -> bool: ...

    @property
    def state(self) -> BodyState: ...

    @property
    def planned_com(self) -> list[float]: ...

    @property
    def input(self) -> dict: ...

    @property
    def push(self) -> list[float]: ...

class ClosedLoopRun:
    """A run of the closed loop."""

    @property
    def first_plan_status(self) -> str: ...

    @property
    def first_plan_message(self) -> str: ...

    @property
    def ticks(self) -> list[Tick]: ...

    @property
    def final_state(self) -> BodyState: ...

    @property
    def open_loop(self) -> list[BodyState]: ...

    @property
    def tick_seconds(self) -> float: ...

    @property
    def missed_deadlines(self) -> int: ...

    @property
    def assembled_windows(self) -> int: ...

    @property
    def failed_solves(self) -> int: ...

class ClosedLoop:
    """The closed loop of kleg mpc over a scenario's plan."""

    def __init__(self, plan: LoadedScenario, horizon: float | None = None, rate: float | None = None, solver: str = '', warm_start: bool = True, deadline: float = 0.0, plant_step: float = 0.001) -> None: ...

    @property
    def tick_intervals(self) -> int: ...

    def run(self, progress: object | None = None) -> ClosedLoopRun:
        """Runs the loop; progress(tick, tick_count) after every tick."""
