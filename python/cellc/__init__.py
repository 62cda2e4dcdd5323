"""cellc: energy-optimal schedules and trajectories of robot cells.

Python bindings of the ``cellc`` compiler. A ``.cell`` file describes robots, the operations
each performs, the zones they share, precedences and a cycle-time bound; cellc computes every
motion's energy function E*(t_f) from the robot's rigid-body dynamics and motor model, then
schedules the whole cell for least energy per cycle as one mixed-integer program (HiGHS).

The package calls the same library functions as the ``cellc`` command line, with the options
built the same way, so it gives the command line's numbers bit for bit:

>>> import cellc
>>> cell = cellc.load("examples/two-robots.cell")          # doctest: +SKIP
>>> cell.solve().energy_J                                   # doctest: +SKIP
>>> f = cell.energy("loader.pick")                          # doctest: +SKIP
>>> f.durations, f.dynamic                                  # NumPy arrays  # doctest: +SKIP

Functions
---------
load
    Read a ``.cell`` file into a :class:`Cell`.
solve_dataset
    Solve one instance of a benchmark dataset (``.xml``) or a cyclic ``.cell`` file.

Classes
-------
Cell, EnergyFunction, Trajectory, SolveResult, ScheduledOperation, Check, BenchmarkRow

Exceptions
----------
CellError
    A cell or dataset that does not load (or cannot be scheduled), with the position of its
    first error.
SolveInterrupted
    A ``KeyboardInterrupt`` (Ctrl-C during a solve) that keeps the best result found.
"""

from __future__ import annotations

import json as _json
import os
import warnings as _warnings
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

__all__ = [
    "BenchmarkRow",
    "Cell",
    "CellError",
    "CellWarning",
    "Check",
    "EnergyFunction",
    "ScheduledOperation",
    "SolveInterrupted",
    "SolveResult",
    "Trajectory",
    "json_round",
    "load",
    "solve_dataset",
]


class CellError(Exception):
    """A cell (or dataset) that does not load, or that cannot be scheduled.

    Parameters
    ----------
    message : str
        The diagnostics, rendered as the command line prints them (``error: …`` with the
        offending source lines).
    file, line, column : str, int, int, optional
        Where the first error points (1-based line and column), or ``None`` when it has no
        place in the sources.

    Attributes
    ----------
    message : str
        The rendered diagnostics.
    file : str or None
        The file of the first error, as it was named.
    line : int or None
        Its line, from 1.
    column : int or None
        Its column in characters, from 1.
    """

    def __init__(
        self,
        message: str,
        file: Optional[str] = None,
        line: Optional[int] = None,
        column: Optional[int] = None,
    ) -> None:
        super().__init__(message, file, line, column)
        self.message = message
        self.file = file
        self.line = line
        self.column = column

    def __str__(self) -> str:
        return self.message


class CellWarning(UserWarning):
    """A warning of loading a cell (the diagnostic as the command line prints it)."""


# The compiled core raises CellError, so it is imported after the exception is defined.
from . import _cellc  # noqa: E402

__version__: str = _cellc.__version__


def json_round(x: float) -> Optional[float]:
    """Round a float as the JSON documents write it.

    Parameters
    ----------
    x : float

    Returns
    -------
    float or None
        ``x`` to 12 significant digits (``-0`` as ``0``), or ``None`` when it is not finite:
        the one rounding policy of ``results.json`` and the other documents.
    """
    return _cellc.json_round(float(x))


class SolveInterrupted(KeyboardInterrupt):
    """Ctrl-C during a solve: the solver was stopped and the best result kept.

    A subclass of ``KeyboardInterrupt``, so ``except KeyboardInterrupt`` catches it.

    Attributes
    ----------
    result : SolveResult, BenchmarkRow or None
        The best schedule found before the interrupt (status ``"interrupted"``), or ``None``
        when none was found yet.
    """

    def __init__(self, result: Any = None) -> None:
        msg = (
            "interrupted; the best schedule found is kept in .result"
            if result is not None
            else "interrupted before any schedule was found"
        )
        super().__init__(msg)
        self.result = result


@dataclass(frozen=True)
class EnergyFunction:
    """One motion's energy functions E(t_f) on the cell's grid of durations (paper Fig. 4).

    Attributes
    ----------
    op : str
        The operation, ``robot.op``.
    t0 : float
        Its time-optimal duration T0, s.
    durations : numpy.ndarray
        Durations t_f, s, increasing from T0 to ``stretch * T0``.
    dynamic : numpy.ndarray
        Dynamic time scaling E*(t_f), J (``inf`` where infeasible).
    linear : numpy.ndarray
        Linear scaling (the time-optimal motion stretched uniformly), J.
    none : numpy.ndarray
        No scaling: E(T0) plus holding at the end pose for ``t_f - T0``, J.
    hold_power_start, hold_power_end : float
        Holding power at the start and end pose, W.
    method : str
        How ``dynamic`` was computed: ``"exact"`` or ``"dp"``.
    regeneration : str
        How regenerated power is counted: ``"full"``, ``"bus"`` or ``"none"``.
    json : str
        The document ``cellc energy FILE --op OP --json`` prints for it (schema
        ``cellc-energy/1``; it names the cell's regeneration model nowhere, so it matches the
        command line for the cell's own).

    Notes
    -----
    Also readable as a mapping: ``f["durations"]``.
    """

    op: str
    t0: float
    durations: np.ndarray
    dynamic: np.ndarray
    linear: np.ndarray
    none: np.ndarray
    hold_power_start: float
    hold_power_end: float
    method: str
    regeneration: str
    json: str = field(repr=False)

    def __getitem__(self, key: str) -> Any:
        try:
            return getattr(self, key)
        except AttributeError:
            raise KeyError(key) from None

    def keys(self) -> List[str]:
        """The field names, as for a dict."""
        return [
            "op", "t0", "durations", "dynamic", "linear", "none", "hold_power_start",
            "hold_power_end", "method", "regeneration", "json",
        ]


@dataclass(frozen=True)
class Trajectory:
    """A motion sampled at a fixed rate, with joint torques and motor power.

    Attributes
    ----------
    op : str
        The operation, ``robot.op``.
    t : numpy.ndarray
        Sample times, s, shape ``(n,)``, from 0 every sampling period.
    q, qd, qdd : numpy.ndarray
        Joint positions, velocities and accelerations, shape ``(n, dof)``.
    tau : numpy.ndarray
        Joint torques (rigid-body dynamics, friction and rotor inertia), N·m or N, shape
        ``(n, dof)``.
    power : numpy.ndarray
        Total motor power under the cell's regeneration model, W, shape ``(n,)``.
    energy : float
        The energy of the samples under the cell's regeneration model (trapezoidal rule), J.
    energy_full, energy_bus, energy_none : float
        The same under each regeneration model, J.
    regeneration : str
        The cell's regeneration model, which ``power`` and ``energy`` use.
    duration : float
        The trajectory's duration, s.
    t0 : float
        The time-optimal duration T0, s.
    predicted : float or None
        The energy the method predicts for this duration, J (``None`` for the time-optimal
        trajectory).
    rel_diff : float
        ``(energy - predicted) / predicted`` (0 for the time-optimal trajectory).
    label : str
        What was sampled: ``"time-optimal, T0"``, ``"dynamic scaling, 1.2000 s"``, …
    exact : tuple of float or None
        With ``scaling="exact"``: the motion's own duration (s), the certified lower bound on
        the energy (J) and dE/dt_f (J/s).
    """

    op: str
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    power: np.ndarray
    energy: float
    energy_full: float
    energy_bus: float
    energy_none: float
    regeneration: str
    duration: float
    t0: float
    predicted: Optional[float]
    rel_diff: float
    label: str
    exact: Optional[Tuple[float, float, float]]

    @property
    def dof(self) -> int:
        """The robot's degrees of freedom (columns of ``q``)."""
        return int(self.q.shape[1])

    def __getitem__(self, key: str) -> Any:
        try:
            return getattr(self, key)
        except AttributeError:
            raise KeyError(key) from None


@dataclass(frozen=True)
class Check:
    """The independent checker's verdict on a schedule.

    Attributes
    ----------
    ok : bool
        True when no constraint is violated.
    violations : list of str
        Every violated constraint, readably, with the amount.
    """

    ok: bool
    violations: List[str]

    def __bool__(self) -> bool:
        return self.ok


@dataclass(frozen=True)
class ScheduledOperation:
    """One operation of a schedule (values as ``results.json`` writes them).

    Attributes
    ----------
    name : str
        ``robot.op``.
    robot : str
        Its robot.
    kind : str
        ``"move"``, ``"hold"`` or ``"given"``.
    start, duration, end : float
        Start, duration and end, s.
    energy : float
        From the true energy function at ``duration``, J.
    energy_milp : float
        As the MILP counts it (piecewise linear), J.
    t0 : float
        The shortest allowed duration, s.
    task : str or None
        ``robot.task``.
    zones : list of str
        The zones it occupies.
    """

    name: str
    robot: str
    kind: str
    start: float
    duration: float
    end: float
    energy: float
    energy_milp: float
    t0: float
    task: Optional[str]
    zones: List[str]


def _num(x: Any) -> float:
    """A number of a JSON document (``null``: NaN)."""
    return float("nan") if x is None else float(x)


@dataclass(frozen=True)
class SolveResult:
    """The least-energy schedule of a cell: what ``cellc solve FILE --json`` prints.

    Every number is the one ``results.json`` writes (12 significant digits).

    Attributes
    ----------
    energy_J : float
        Energy per cycle, recomputed by the checker from the true energy functions, J
        (``results.json``: ``energy.total_J``).
    status : str
        How the energy solve ended: ``"optimal"``, or the limit that stopped it
        (``"time_limit"``, ``"node_limit"``, ``"interrupted"``, …).
    gap : float
        The MILP's relative gap.
    check : Check
        The checker's verdict.
    schedule : list of ScheduledOperation
        Every operation, in declaration order.
    cycle_s : float
        The schedule's cycle time, s.
    cycle_bound_s : float
        The bound it was optimised under, s.
    minimum_cycle_s : float
        The minimum cycle time found (every duration at T0), s.
    scaling : str
        The time scaling: ``"dynamic"``, ``"linear"`` or ``"none"``.
    energy_method : str
        How the energy functions were computed: ``"exact"`` or ``"dp"``.
    objective_J : float
        The MILP's objective (piecewise-linear energies), J.
    best_bound_J : float
        Its best proven lower bound, J.
    baseline_J : float or None
        The energy without scaling at the same bound, J (``None`` for scaling ``none``, or
        when it was not solved).
    savings_J : float or None
        ``baseline_J - energy_J``.
    robots : dict of str to float
        Energy per cycle of each robot, J.
    doc : dict
        The whole document, parsed.
    json : str
        The document's text, exactly as ``cellc solve FILE --json`` prints it.
    """

    energy_J: float
    status: str
    gap: float
    check: Check
    schedule: List[ScheduledOperation]
    cycle_s: float
    cycle_bound_s: float
    minimum_cycle_s: float
    scaling: str
    energy_method: str
    objective_J: float
    best_bound_J: float
    baseline_J: Optional[float]
    savings_J: Optional[float]
    robots: Dict[str, float]
    doc: Dict[str, Any] = field(repr=False)
    json: str = field(repr=False)

    @classmethod
    def from_json(cls, text: str) -> "SolveResult":
        """Read a ``results.json`` document (schema ``cellc-results/1``).

        Parameters
        ----------
        text : str
            The document, as ``cellc solve FILE --json`` prints it.

        Returns
        -------
        SolveResult
        """
        d = _json.loads(text)
        base = d.get("baseline")
        ops = [
            ScheduledOperation(
                name=o["name"],
                robot=o["robot"],
                kind=o["kind"],
                start=_num(o["start_s"]),
                duration=_num(o["duration_s"]),
                end=_num(o["end_s"]),
                energy=_num(o["energy_J"]),
                energy_milp=_num(o["energy_milp_J"]),
                t0=_num(o["t0_s"]),
                task=o.get("task"),
                zones=list(o["zones"]),
            )
            for o in d["operations"]
        ]
        return cls(
            energy_J=_num(d["energy"]["total_J"]),
            status=d["solver"]["status"],
            gap=_num(d["solver"]["gap"]),
            check=Check(ok=bool(d["check"]["ok"]), violations=list(d["check"]["violations"])),
            schedule=ops,
            cycle_s=_num(d["cycle"]["time_s"]),
            cycle_bound_s=_num(d["cycle"]["bound_s"]),
            minimum_cycle_s=_num(d["cycle"]["minimum_s"]),
            scaling=d["scaling"],
            energy_method=d["energy_method"],
            objective_J=_num(d["solver"]["objective_J"]),
            best_bound_J=_num(d["solver"]["best_bound_J"]),
            baseline_J=None if base is None else _num(base["total_J"]),
            savings_J=None if base is None else _num(base["savings_J"]),
            robots={r["name"]: _num(r["total_J"]) for r in d["robots"]},
            doc=d,
            json=text,
        )


@dataclass(frozen=True)
class BenchmarkRow:
    """One solved instance of a benchmark dataset: a row of ``cellc solve FILE.xml --json``.

    Numbers are as the benchmark document writes them (12 significant digits); ``None``
    where it writes ``null`` (no schedule).

    Attributes
    ----------
    instance : int
        Index of the instance in the file.
    name : str
        Its name.
    robots, activities : int
        Counts of robots and activities.
    cycle_s : float
        The period, s.
    status : str
        How the solve ended (``"optimal"``, ``"node_limit"``, ``"time_limit"``, …).
    energy_J : float or None
        Energy per cycle from the exact energy functions, J (``None`` without a schedule).
    objective_J : float or None
        The MILP objective (piecewise-linear energies), J.
    bound_J : float or None
        Its best proven bound, J.
    gap : float or None
        Relative gap.
    pwl_error : float or None
        Worst relative error of a movement's piecewise-linear energy function.
    nodes : int
        Branch-and-bound nodes.
    size : tuple of int
        Columns, integer columns and rows of the MILP.
    violations : list of str
        The checker's findings (empty: valid).
    anytime : bool
        Whether the anytime solver for large cells ran.
    trace : list of dict
        The incumbent and bound over the run (``nodes``, ``objective_J``, ``bound_J``).
    robot_names : list of str
        The robots' names.
    modes : list of list of str
        Per robot, its power modes' names.
    schedule : list of dict
        The schedule activity by activity (``robot``, ``aid``, ``name``, ``kind``,
        ``start_s``, ``duration_s``, ``lid``, ``mode``, ``mid``, ``energy_J``).
    seconds : float
        Wall-clock time of the solve, s (not in the document: it depends on the machine).
    first_schedule_s : float or None
        When the first schedule was found, s since the call (machine-dependent too).
    json : str
        The row's JSON text, as in the ``instances`` list of the command line's document.
    """

    instance: int
    name: str
    robots: int
    activities: int
    cycle_s: Optional[float]
    status: str
    energy_J: Optional[float]
    objective_J: Optional[float]
    bound_J: Optional[float]
    gap: Optional[float]
    pwl_error: Optional[float]
    nodes: int
    size: Tuple[int, int, int]
    violations: List[str]
    anytime: bool
    trace: List[Dict[str, Any]] = field(repr=False)
    robot_names: List[str] = field(repr=False)
    modes: List[List[str]] = field(repr=False)
    schedule: List[Dict[str, Any]] = field(repr=False)
    seconds: float = field(repr=False)
    first_schedule_s: Optional[float] = field(repr=False)
    json: str = field(repr=False)

    @property
    def ok(self) -> bool:
        """True when there is a schedule and the checker found nothing wrong with it."""
        return self.energy_J is not None and not self.violations


def _row(text: str, seconds: float, first: Optional[float]) -> BenchmarkRow:
    d = _json.loads(text)
    return BenchmarkRow(
        instance=d["instance"],
        name=d["name"],
        robots=d["robots"],
        activities=d["activities"],
        cycle_s=d["cycle_s"],
        status=d["status"],
        energy_J=d["energy_J"],
        objective_J=d["objective_J"],
        bound_J=d["bound_J"],
        gap=d["gap"],
        pwl_error=d["pwl_error"],
        nodes=d["nodes"],
        size=tuple(d["size"]),  # type: ignore[arg-type]
        violations=list(d["violations"]),
        anytime=d["anytime"],
        trace=d["trace"],
        robot_names=d["robot_names"],
        modes=d["modes"],
        schedule=d["schedule"],
        seconds=seconds,
        first_schedule_s=first,
        json=text,
    )


Time = Union[float, str]


class Cell:
    """A robot cell loaded from a ``.cell`` file (use :func:`load`).

    Attributes
    ----------
    name : str
        The cell's name.
    path : str
        The file it was loaded from.
    robots : list of str
        The robots, in declaration order.
    operations : list of str
        Every operation's qualified name ``robot.op``.
    motions : list of str
        The motion operations' qualified names.
    warnings : list of str
        The warnings of loading, rendered.
    energy_method, regeneration, scaling : str
        The cell's settings (``"exact"``/``"dp"``, ``"full"``/``"bus"``/``"none"``,
        ``"dynamic"``/``"linear"``/``"none"``).

    Notes
    -----
    An operation is named ``robot.op``, or just ``op`` when only one robot has it (as the
    command line's ``--op``); an unknown name raises ``KeyError``.
    """

    def __init__(self, core: Any) -> None:
        if not isinstance(core, _cellc.Cell):
            raise TypeError("use cellc.load(path) to read a cell")
        self._core = core
        method, regeneration, scaling = core.settings
        self.energy_method: str = method
        self.regeneration: str = regeneration
        self.scaling: str = scaling

    @property
    def name(self) -> str:
        return self._core.name

    @property
    def path(self) -> str:
        return os.fspath(self._core.path)

    @property
    def robots(self) -> List[str]:
        return self._core.robots

    @property
    def operations(self) -> List[str]:
        return self._core.operations

    @property
    def motions(self) -> List[str]:
        return self._core.motions

    @property
    def warnings(self) -> List[str]:
        return self._core.warnings

    def __repr__(self) -> str:
        return repr(self._core)

    def energy(
        self,
        op: str,
        method: Optional[str] = None,
        regeneration: Optional[str] = None,
    ) -> EnergyFunction:
        """A motion's energy functions: dynamic, linear and no scaling (paper Fig. 4).

        The same numbers as ``cellc energy FILE --op OP --json`` (``cellc::energy_function``).

        Parameters
        ----------
        op : str
            The motion, ``robot.op`` (or ``op`` when unique).
        method : {None, "exact", "dp"}
            How the dynamic energy function is computed (default: the cell's
            ``energy_method``).
        regeneration : {None, "full", "bus", "none"}
            How regenerated motor power is counted (default: the cell's ``regeneration``).

        Returns
        -------
        EnergyFunction
            NumPy arrays ``durations``, ``dynamic``, ``linear`` and ``none``, and ``t0``.

        Raises
        ------
        KeyError
            No such operation.
        ValueError
            The operation is not a motion, or a bad ``method`` or ``regeneration``.
        CellError
            The energy functions cannot be computed (the diagnostic placed in the cell).
        """
        d = self._core.energy(op, method, regeneration)
        return EnergyFunction(**d)

    def trajectory(
        self,
        op: str,
        duration: Optional[Time] = None,
        rate: Optional[Time] = None,
        scaling: str = "dynamic",
        method: Optional[str] = None,
    ) -> Trajectory:
        """A motion's trajectory sampled at a fixed rate, with torques and power.

        The same samples as ``cellc trajectory FILE --op OP [--duration T] [--rate R]
        [--scaling S] -o out.csv`` (``cellc::motion``).

        Parameters
        ----------
        op : str
            The motion, ``robot.op`` (or ``op`` when unique).
        duration : float or str, optional
            Stretch the motion to this duration: seconds, or a string such as ``"2.5s"`` or
            ``"1500ms"``. ``None``: the time-optimal trajectory (duration T0). A duration
            beyond the motion's range is held at the end pose.
        rate : float or str, optional
            The sampling period: seconds (``0.004``) or a string with a unit (``"4ms"``,
            ``"250us"``), at least 0.1 ms. Default: the cell's ``controller_period``.
        scaling : {"dynamic", "linear", "exact"}
            How the path is timed to ``duration``: energy-optimal dynamic scaling by the
            cell's method, uniform stretching, or the exact optimum of the convex formulation
            at this one duration (Clarabel). Ignored without ``duration``.
        method : {None, "exact", "dp"}
            The energy method of dynamic scaling (default: the cell's).

        Returns
        -------
        Trajectory
            Arrays ``t``, ``q``, ``qd``, ``qdd``, ``tau`` (2-D: samples × joints) and
            ``power``, with the energy.

        Raises
        ------
        KeyError
            No such operation.
        ValueError
            Not a motion; a bad duration, rate or scaling; too many samples.
        CellError
            The trajectory cannot be computed (the diagnostic placed in the cell).
        """
        d = self._core.trajectory(op, duration, rate, scaling, method)
        return Trajectory(**d)

    def solve(
        self,
        cycle: Optional[Time] = None,
        time_limit: Optional[float] = None,
        node_limit: Optional[int] = None,
        scaling: Optional[str] = None,
        *,
        gap: Optional[float] = None,
        seed: Optional[int] = None,
    ) -> SolveResult:
        """The least-energy schedule of the cell, checked.

        Exactly what ``cellc solve FILE --json`` computes (``cellc::solve_cell``, the options
        from the cell's ``solver { … }`` settings overridden by the arguments given): the
        energy functions, the minimum cycle, the energy-optimal schedule at the bound, and
        the baseline without scaling at the same bound.

        The GIL is released while solving. Ctrl-C stops the solver: the best schedule found
        so far is kept on the :class:`SolveInterrupted` (a ``KeyboardInterrupt``) raised, as
        its ``result``.

        Parameters
        ----------
        cycle : float or str, optional
            The cycle bound: seconds, or a string such as ``"95s"``, ``"1500ms"``, ``"2min"``,
            or relative to the minimum cycle, ``"110%min"``. Default: the cell's ``cycle``,
            else the minimum cycle.
        time_limit : float, optional
            Solver time limit, s (> 0), for the whole call (the minimum-cycle, energy and
            baseline solves share it). The result then depends on the machine's speed.
        node_limit : int, optional
            Branch-and-bound nodes per MILP solve (1..2147483647): a work limit that gives the
            same result on any machine.
        scaling : {None, "dynamic", "linear", "none"}
            The time scaling (default: the cell's ``scaling``).
        gap : float, optional
            Relative MIP gap at which to stop (default: the cell's, else 0.0001).
        seed : int, optional
            Solver random seed, 0..4294967295.

        Returns
        -------
        SolveResult
            ``energy_J``, ``schedule``, ``status``, ``gap``, ``check`` and ``json``.

        Raises
        ------
        ValueError
            A bad argument (a cycle bound that does not parse or is too long, a time limit
            ≤ 0, …).
        CellError
            The cell cannot be scheduled (say, a bound below the minimum cycle, or no
            schedule within the limits); the diagnostic is placed in the cell.
        SolveInterrupted
            Ctrl-C; ``.result`` holds the best schedule found (or ``None``).
        """
        text, interrupted = self._core.solve(cycle, time_limit, node_limit, scaling, gap, seed)
        result = None if text is None else SolveResult.from_json(text)
        if interrupted:
            raise SolveInterrupted(result)
        assert result is not None
        return result


def load(path: Union[str, "os.PathLike[str]"]) -> Cell:
    """Read, parse and check a ``.cell`` file (and the files it includes).

    Parameters
    ----------
    path : str or os.PathLike
        The ``.cell`` file.

    Returns
    -------
    Cell
        The resolved cell. Its warnings are issued as :class:`CellWarning` and kept in
        ``cell.warnings``.

    Raises
    ------
    CellError
        The file does not load: ``.message`` holds every diagnostic as the command line
        renders it, and ``.file``, ``.line``, ``.column`` the position of the first error.
    ValueError
        The file is a cyclic cell (use :func:`solve_dataset`).
    """
    core = _cellc.load(os.fspath(path))
    for w in core.warnings:
        _warnings.warn(w, CellWarning, stacklevel=2)
    return Cell(core)


def solve_dataset(
    path: Union[str, "os.PathLike[str]"],
    instance: int = 0,
    time_limit: Optional[float] = None,
    node_limit: Optional[int] = None,
) -> BenchmarkRow:
    """Solve one instance of a benchmark dataset for least energy per cycle.

    The same row as ``cellc solve FILE --instance N --json`` (``cellc::solve_instance``, with
    the command line's options: one thread, seed 0, a 60-s time limit unless given).

    Parameters
    ----------
    path : str or os.PathLike
        A dataset of the public benchmark (``.xml``, format ``dataset.xsd``), or a cyclic
        ``.cell`` file (a dataset of one instance).
    instance : int
        The instance, from 0.
    time_limit : float, optional
        Time limit, s (> 0; default 60), counted from the call (reading the file included).
    node_limit : int, optional
        Branch-and-bound nodes (1..2147483647): a work limit that, unlike a time limit,
        gives the same row on any machine.

    Returns
    -------
    BenchmarkRow

    Raises
    ------
    CellError
        The dataset does not load (position of the first error in ``.file``, ``.line``,
        ``.column``).
    ValueError
        No such instance, a bad limit, or an ordinary ``.cell`` file.
    RuntimeError
        The instance cannot be scheduled (no power mode, a movement that is not convex, a
        solver failure).
    SolveInterrupted
        Ctrl-C; ``.result`` holds the row with the best schedule found.
    """
    text, seconds, first, _count, interrupted = _cellc.solve_dataset(
        os.fspath(path), instance, time_limit, node_limit
    )
    row = _row(text, seconds, first)
    if interrupted:
        raise SolveInterrupted(row)
    return row
