"""fold-plan from Python: plan a robotic garment fold, verify a plan, sample a fold path.

The functions take what the ``fold-plan`` command line takes and run the same library
code. Bad input raises :class:`FoldPlanError` with the command's sentence (its exit 2);
a fold that cannot be planned raises :class:`NoPlanError` with the reason (its exit 1).
Units are SI: metres, radians, seconds.

>>> import fold_plan
>>> plan = fold_plan.plan_fold(robot="robots/clopema.urdf", x_f=0.4, seed=1)
>>> plan.joint_positions.shape          # (states, robot joints)
>>> fold_plan.verify(plan, robot="robots/clopema.urdf").valid
True
"""

import json
from os import PathLike, fspath
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import FoldPlanError, NoPlanError

__all__ = [
    "FoldPlanError",
    "NoPlanError",
    "Plan",
    "VerifyResult",
    "plan_fold",
    "verify",
    "fold_path",
    "sweep",
    "hm",
    "estimate_eta",
]

Path = Union[str, "PathLike[str]"]


def _opt(p: Optional[Path]) -> Optional[str]:
    return None if p is None else fspath(p)


class Plan:
    """A fold plan: the states of its four steps (approach, grasp, fold, release), timed.

    Attributes:
        joint_positions: (n, robot joints) array, rad (m for a prismatic joint).
        positions: (n, coordinates) array: the robot joints, then the task's virtual joints.
        times: (n,) array, s from the start.
        velocities, accelerations: (n, robot joints) arrays, or None for an untimed plan.
        steps: the step of each state ("approach", "grasp", "fold", "release").
        joint_names, coordinates: the names of the columns.
        summary: a dict of the plan's figures (states, duration, joint path length,
            planning time, verify's verdict and minimum clearance).
        document: the plan file (what ``fold-plan --out plan.json`` writes), as a dict.
    """

    def __init__(self, document: dict):
        self.document = document
        states = document["states"]
        self.coordinates: List[str] = list(document["coordinates"])
        self.joint_names: List[str] = list(document["robot_joints"])
        n = len(self.joint_names)
        self.positions = np.array([s["x"] for s in states], dtype=float)
        self.joint_positions = self.positions[:, :n]
        self.times = np.array([s["t"] for s in states], dtype=float)
        timed = bool(states) and all(len(s.get("v", [])) == n for s in states)
        self.velocities = np.array([s["v"] for s in states], dtype=float) if timed else None
        self.accelerations = np.array([s["a"] for s in states], dtype=float) if timed else None
        self.steps: List[str] = [s["step"] for s in states]
        diffs = np.diff(self.joint_positions, axis=0)
        report = document.get("verify", {})
        planner = document.get("planner", {})
        self.summary = {
            "states": len(states),
            "duration": float(self.times[-1]) if len(self.times) else 0.0,
            "joint_path_length": float(np.linalg.norm(diffs, axis=1).sum()),
            "planning_seconds": planner.get("planning_seconds"),
            "valid": report.get("valid"),
            "min_clearance": report.get("min_clearance"),
        }

    def to_json(self) -> str:
        """The plan file's JSON text (``fold-plan verify`` reads it)."""
        return json.dumps(self.document)

    @classmethod
    def from_json(cls, text: str) -> "Plan":
        """A plan from a plan file's JSON text."""
        return cls(json.loads(text))

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"Plan({s['states']} states, {s['duration']:.2f} s, "
            f"joint path {s['joint_path_length']:.2f} rad)"
        )


class VerifyResult:
    """verify's verdict on a plan.

    Attributes:
        valid: True when the plan passes every check.
        violations: list of dicts (state, what, detail, amount), empty when valid.
        report: the whole report (as ``fold-plan verify --json`` prints it).
    """

    def __init__(self, report: dict):
        self.report = report
        self.valid: bool = bool(report["valid"])
        self.violations: List[dict] = list(report.get("violations", []))

    def __bool__(self) -> bool:
        return self.valid

    def __repr__(self) -> str:
        return f"VerifyResult(valid={self.valid}, {len(self.violations)} violations)"


def plan_fold(
    robot: Path,
    problem: Optional[Path] = None,
    x_f: Optional[float] = None,
    path: Optional[str] = None,
    eta: Optional[float] = None,
    seed: Optional[int] = 1,
    time_limit: Optional[float] = None,
    rate: Optional[float] = None,
    srdf: Optional[Path] = None,
    joint_limits: Optional[Path] = None,
    package_paths: Sequence[Path] = (),
) -> Plan:
    """Plans, times and verifies a whole fold, as ``fold-plan --robot ROBOT`` does.

    Args:
        robot: the robot's URDF (its ``.srdf`` and ``.joint_limits.yaml`` beside it are
            used unless ``srdf`` / ``joint_limits`` name others).
        problem: a fold problem file (TOML); default the towel (problems/towel.toml).
        x_f: the folding line's position, m (overrides the problem's).
        path: "linear", "circular" or "physics" (overrides the problem's).
        eta: the garment's weight-to-stiffness ratio, m^-3 (physics path only).
        seed: the search's seed (the same seed gives the same plan).
        time_limit: seconds (default: the problem's).
        rate: sample the timed plan at this controller rate, Hz.
        package_paths: folders in which ``package://NAME/...`` mesh URIs find NAME.

    Raises:
        FoldPlanError: bad input, with the file, key or value at fault.
        NoPlanError: no plan within the budget, with the reason.
    """
    text = _native.plan_fold(
        fspath(robot),
        problem=_opt(problem),
        x_f=x_f,
        path=path,
        eta=eta,
        seed=seed,
        time_limit=time_limit,
        rate=rate,
        srdf=_opt(srdf),
        joint_limits=_opt(joint_limits),
        package_paths=[fspath(p) for p in package_paths],
    )
    return Plan(json.loads(text))


def verify(
    plan: Union[Plan, str, dict],
    robot: Path,
    problem: Optional[Path] = None,
    resolution: Optional[float] = None,
    srdf: Optional[Path] = None,
    joint_limits: Optional[Path] = None,
    package_paths: Sequence[Path] = (),
) -> VerifyResult:
    """Checks a plan independently, as ``fold-plan verify`` does: closure, ranges,
    locks, progress, collisions and the dynamics, against limits verify owns (the
    problem's, else the default problem's), never those the plan declares.

    Args:
        plan: a :class:`Plan`, a plan file's JSON text, or its dict. A fold sequence's
            plan file (``fold-plan --problem problems/towel-quarters.toml --out ...``)
            is checked fold by fold: the report has ``folds`` (each fold's report) and
            its ``violations`` carry their ``fold`` (1-based; the state index is within
            that fold's cut, a later fold's starting at the join).

    Raises:
        FoldPlanError: the plan file or an option is bad input (a looser declared limit,
            joint names that are not the robot's, ...).
    """
    if isinstance(plan, Plan):
        text = plan.to_json()
    elif isinstance(plan, dict):
        text = json.dumps(plan)
    else:
        text = plan
    report = _native.verify(
        text,
        fspath(robot),
        problem=_opt(problem),
        resolution=resolution,
        srdf=_opt(srdf),
        joint_limits=_opt(joint_limits),
        package_paths=[fspath(p) for p in package_paths],
    )
    return VerifyResult(json.loads(report))


def fold_path(
    model: str,
    eta: Optional[float] = None,
    length: float = 1.0,
    states: int = 60,
    thickness: float = 1e-3,
    width: float = 1.0,
    x_f: float = 0.0,
) -> np.ndarray:
    """A fold path at ``states`` equally spaced progress values: an (n, 3) array of
    (x, z, angle) in the fold plane (m, m, rad), the folding line at ``x_f``.

    Args:
        model: "linear", "circular" or "physics" (which needs ``eta``, m^-3).
        length: the whole garment's length along the folding direction, m (folded in
            the middle: the moving part is length / 2).
    """
    rows = _native.fold_path(
        model,
        eta=eta,
        length=length,
        states=states,
        thickness=thickness,
        width=width,
        x_f=x_f,
    )
    return np.array(rows, dtype=float).reshape(-1, 3)


def sweep(
    robot: Path,
    x_f: Tuple[float, float, float],
    cases: Sequence[int] = (0, 1, 2, 3),
    problem: Optional[Path] = None,
    jobs: Optional[int] = None,
    batches: int = 5,
    time_limit: float = 20.0,
    seed: Optional[int] = None,
    shard: Optional[Tuple[int, int]] = None,
    srdf: Optional[Path] = None,
    joint_limits: Optional[Path] = None,
    package_paths: Sequence[Path] = (),
    yaw: Optional[Tuple[float, float, float]] = None,
    near_side: Optional[Tuple[float, float, float]] = None,
) -> List[dict]:
    """A workspace sweep, as ``fold-plan sweep`` runs it: one dict per cell (``x_f``,
    ``case``, ``planner``, ``feasible``, ``reason``, ``seconds``, ``states``, and in a 2D
    sweep ``yaw_rad`` or ``near_side``), in grid order (x_f, then the second axis, then
    the case).

    Args:
        x_f: the folding-line positions, (start, stop, step) in m, inclusive.
        yaw: a 2D sweep over the folding line's yaw, (start, stop, step) in radians (the
            command's ``--yaw`` takes degrees).
        near_side: a 2D sweep over the garment's near side from the torso axis, (start,
            stop, step) in m. Give at most one of ``yaw`` and ``near_side``.
        cases: relaxation cases (0 none, 1 elevation + azimuth, 2 elevation + torso with
            the azimuth fixed, 3 all).
        batches: sample batches per cell (the budget: the same rows on any machine apart
            from ``seconds``); ``time_limit`` is only a safety cap per cell.
        shard: (i, n) runs the i-th of n deterministic slices of the grid.
    """
    text = _native.sweep(
        fspath(robot),
        tuple(float(v) for v in x_f),
        cases=[int(c) for c in cases],
        problem=_opt(problem),
        jobs=jobs,
        batches=batches,
        time_limit=time_limit,
        seed=seed,
        shard=shard,
        srdf=_opt(srdf),
        joint_limits=_opt(joint_limits),
        package_paths=[fspath(p) for p in package_paths],
        yaw=None if yaw is None else tuple(float(v) for v in yaw),
        near_side=None if near_side is None else tuple(float(v) for v in near_side),
    )
    return json.loads(text)


def hm(eta: float, length: float = 1.0, thickness: float = 1e-3, width: float = 1.0) -> float:
    """The loop height h_m (m) of the folded state of material ``eta`` (m^-3)."""
    return _native.hm(eta, length=length, thickness=thickness, width=width)


def estimate_eta(
    h_m: float, length: float = 1.0, thickness: float = 1e-3, width: float = 1.0
) -> float:
    """The free fold test: the material eta (m^-3) of a measured loop height h_m (m)."""
    return _native.estimate_eta(h_m, length=length, thickness=thickness, width=width)
