# Type stubs of the compiled module `incontact` (port/python/module.cpp; docs/python.md).
from typing import Any, Callable, Mapping, Optional, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

MAX_STATES: int
STATUS_LOST_TRACK: int
STATUS_BELIEF_HELD: int
STATUS_BAD_MEASUREMENT: int
STATUS_NOT_READY: int

ArrayLike = npt.ArrayLike
# One demonstration: an (T, 11|14) array t, x, y, z, qw, qx, qy, qz, fx, fy, fz[, tx, ty, tz],
# or a dict of t (T,), position (T, 3), quaternion (T, 4), force (T, 3)[, torque (T, 3)].
Demonstration = Union[ArrayLike, Mapping[str, ArrayLike]]
# Poses: an (T, 7) array x, y, z, qw, qx, qy, qz, or a dict with position and quaternion.
Poses = Union[ArrayLike, Mapping[str, ArrayLike]]
OptionValue = Union[str, float, int, bool, Sequence[float]]

class Model:
    """A skill model: HSMM, contact model, controller ranges (read-only numpy views)."""
    @staticmethod
    def from_text(name: str, text: str) -> Model: ...
    def save(self, path: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def text(self) -> str: ...
    @property
    def states(self) -> int: ...
    @property
    def force_dim(self) -> int: ...
    @property
    def obs_dim(self) -> int: ...
    @property
    def t_max(self) -> int: ...
    @property
    def period(self) -> float: ...
    @property
    def initial(self) -> npt.NDArray[np.float64]: ...  # (N,), eq. 1-5
    @property
    def transition(self) -> npt.NDArray[np.float64]: ...  # (N, N), [j, i] = a_ji
    @property
    def duration_mean(self) -> npt.NDArray[np.float64]: ...  # (N,), eq. 2
    @property
    def duration_variance(self) -> npt.NDArray[np.float64]: ...  # (N,)
    @property
    def mean(self) -> npt.NDArray[np.float64]: ...  # (N, D)
    @property
    def covariance(self) -> npt.NDArray[np.float64]: ...  # (N, D, D)
    @property
    def contact(self) -> npt.NDArray[np.float64]: ...  # (F, 4): phi, lambda, mu_F, sigma_F, eq. 15-17
    @property
    def contact_probability(self) -> npt.NDArray[np.float64]: ...  # (F, N), eta, eq. 19
    @property
    def stiffness_min(self) -> npt.NDArray[np.float64]: ...  # (6,), eq. 20
    @property
    def stiffness_max(self) -> npt.NDArray[np.float64]: ...  # (6,)
    @property
    def damping(self) -> npt.NDArray[np.float64]: ...  # (6,), eq. 14
    @property
    def training(self) -> Optional[dict[str, Any]]: ...

class Step:
    """One control step's output (eq. 8-14, 20)."""
    @property
    def belief(self) -> npt.NDArray[np.float64]: ...  # (N,)
    @property
    def position(self) -> npt.NDArray[np.float64]: ...  # (3,)
    @property
    def orientation(self) -> npt.NDArray[np.float64]: ...  # (4,), w first
    @property
    def wrench(self) -> npt.NDArray[np.float64]: ...  # (6,)
    @property
    def force(self) -> npt.NDArray[np.float64]: ...  # (6,): f*, the wrench without the injected damping
    @property
    def stiffness(self) -> npt.NDArray[np.float64]: ...  # (6,)
    @property
    def damping(self) -> npt.NDArray[np.float64]: ...  # (6,)
    @property
    def status(self) -> int: ...

class Skill:
    """A skill running a model step by step (options: skill_options())."""
    def __init__(self, model: Model, **options: OptionValue) -> None: ...
    def reset(self, pose: ArrayLike) -> None: ...
    def step(self, pose: ArrayLike, wrench: Optional[ArrayLike] = None) -> Step: ...
    @property
    def model(self) -> Model: ...
    @property
    def states(self) -> int: ...

class ReplayResult(TypedDict):
    belief: npt.NDArray[np.float64]  # (T, N)
    position: npt.NDArray[np.float64]  # (T, 3)
    orientation: npt.NDArray[np.float64]  # (T, 4)
    wrench: npt.NDArray[np.float64]  # (T, 6)
    stiffness: npt.NDArray[np.float64]  # (T, 6)
    damping: npt.NDArray[np.float64]  # (T, 6)
    force: npt.NDArray[np.float64]  # (T, 6)
    status: npt.NDArray[np.uint8]  # (T,)

class ExportResult(TypedDict):
    scalar: str
    states: int
    t_max: int
    capacity: int
    force_dim: int

def load_model(path: str) -> Model: ...
def replay(model: Model, poses: Poses, **options: OptionValue) -> ReplayResult: ...
def train(
    demos: Sequence[Demonstration],
    states: Union[int, str] = 10,
    progress: Optional[Callable[[str], object]] = None,
    **options: OptionValue,
) -> Model: ...
def evaluate(
    demos: Union[str, Sequence[str], Sequence[Demonstration]],
    states: Union[int, str] = 10,
    contact_force: float = 5.0,
    **options: OptionValue,
) -> dict[str, Any]: ...  # folds (list of dict), mean (dict), table, csv (str)
def export_header(
    model: Model, path: str, name: Optional[str] = None, scalar: str = "float", capacity: int = 0
) -> ExportResult: ...
def skill_options() -> dict[str, str]: ...
def train_options() -> dict[str, str]: ...
