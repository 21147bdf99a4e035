from typing import List, Optional, Sequence, Tuple

class FoldPlanError(Exception): ...
class NoPlanError(Exception): ...

def plan_fold(
    robot: str,
    problem: Optional[str] = ...,
    x_f: Optional[float] = ...,
    path: Optional[str] = ...,
    eta: Optional[float] = ...,
    seed: Optional[int] = ...,
    time_limit: Optional[float] = ...,
    rate: Optional[float] = ...,
    srdf: Optional[str] = ...,
    joint_limits: Optional[str] = ...,
    package_paths: Sequence[str] = ...,
) -> str: ...
def verify(
    plan: str,
    robot: str,
    problem: Optional[str] = ...,
    resolution: Optional[float] = ...,
    srdf: Optional[str] = ...,
    joint_limits: Optional[str] = ...,
    package_paths: Sequence[str] = ...,
) -> str: ...
def fold_path(
    model: str,
    eta: Optional[float] = ...,
    length: float = ...,
    states: int = ...,
    thickness: float = ...,
    width: float = ...,
    x_f: float = ...,
) -> List[Tuple[float, float, float]]: ...
def sweep(
    robot: str,
    x_f: Tuple[float, float, float],
    cases: Sequence[int] = ...,
    problem: Optional[str] = ...,
    jobs: Optional[int] = ...,
    batches: int = ...,
    time_limit: float = ...,
    seed: Optional[int] = ...,
    shard: Optional[Tuple[int, int]] = ...,
    srdf: Optional[str] = ...,
    joint_limits: Optional[str] = ...,
    package_paths: Sequence[str] = ...,
    yaw: Optional[Tuple[float, float, float]] = ...,
    near_side: Optional[Tuple[float, float, float]] = ...,
) -> str: ...
def hm(eta: float, length: float = ..., thickness: float = ..., width: float = ...) -> float: ...
def estimate_eta(
    h_m: float, length: float = ..., thickness: float = ..., width: float = ...
) -> float: ...
