# Type stubs of the public API of `cohesion` (the implementation: the modules of this
# package). The keyword options of each study are TypedDicts, so that an editor
# completes them; their defaults are the library's (`cohesion.defaults(study)`).
# Units: lengths in body lengths ℓ, times in ℓ/U, planar angles in radians, the
# non-planar angles of the paper in degrees (`*_deg`).
from typing import Any, Callable, Optional, Sequence, TypedDict, Union

import numpy as np
from typing_extensions import Unpack

from .classification import Classification as Classification
from .orbits import Orbit as Orbit, OrbitFamily as OrbitFamily
from .pair import (
    Boundary as Boundary,
    Branch as Branch,
    Connection as Connection,
    Equilibrium as Equilibrium,
    Heteroclinic as Heteroclinic,
)
from .sweeps import PhaseDiagram as PhaseDiagram
from .schools import MillingTable as MillingTable, School as School
from .simulation import Simulation as Simulation

__version__: str
CLASS_NAMES: list[str]

ArrayLike = Union[float, Sequence[float], np.ndarray]
Progress = Union[bool, Callable[[int, int], Any], None]

class ClassifyOptions(TypedDict, total=False):
    equilibrium_tol: float  # |F| at most this: a relative equilibrium (1e-9)
    divergence_radius: float  # ℓ (10)
    divergence_factor: float  # on the initial separation (3)
    rotation_tol: float  # radians per period: braid (1e-6)
    t_max: float  # ℓ/U: undetermined after (1000)
    rtol: float  # integration tolerance (1e-10)
    charge_contact: float  # ℓ, collision (0.05)
    body_contact: float  # ℓ, collision (0.01)
    samples_per_period: int  # lab-frame evidence (256)

class SimulateOptions(TypedDict, total=False):
    dt: float  # RK4 step, ℓ/U (0.01)
    rtol: float  # DOP853 (1e-10)
    atol: float  # DOP853 (1e-12)
    output_dt: Optional[float]  # sample interval, ℓ/U (None: 0.05, refined)
    charge_contact: float  # ℓ (0.05)
    body_contact: float  # ℓ (0.01)
    divergence_radius: float  # ℓ (20)
    no_divergence: bool  # (False)
    max_steps: int  # (10000000)

class SchoolOptions(TypedDict, total=False):
    t_end: float  # ℓ/U (100)
    integrator: str  # "rk4" or "dop853" ("rk4")
    dt: float  # RK4 step (0.01)
    rtol: float  # DOP853 (1e-8)
    metrics_dt: float  # interval of the metric rows (1)
    snapshot_dt: float  # a multiple of metrics_dt (10)
    summation: str  # "direct", "fmm" or "tree" ("direct")
    accuracy: float  # FMM relative accuracy (1e-6)
    theta: float  # tree opening angle (0.3)
    on_collision: str  # "stop" or "remove" ("stop")
    cohesion_distance: float  # ℓ (3)

def defaults(study: str) -> dict[str, Any]: ...
def axis(start: float, stop: float, count: int) -> np.ndarray: ...
def classify(
    dx: float, dy: float, dtheta: float, *, model: str = "3d", **options: Unpack[ClassifyOptions]
) -> Classification: ...
def classify_nonplanar(
    dx: float,
    dy: float,
    dz: float,
    dalpha_deg: float,
    dbeta_deg: float,
    *,
    model: str = "3d",
    **options: Unpack[ClassifyOptions],
) -> Classification: ...
def phase(
    dx: ArrayLike,
    dy: ArrayLike,
    dtheta: ArrayLike = 0.0,
    *,
    model: str = "3d",
    threads: Optional[int] = None,
    progress: Progress = False,
    **options: Unpack[ClassifyOptions],
) -> PhaseDiagram: ...
def simulate(
    dx: float,
    dy: float,
    dtheta: Optional[float] = None,
    *,
    dz: Optional[float] = None,
    dalpha_deg: Optional[float] = None,
    dbeta_deg: Optional[float] = None,
    model: str = "3d",
    t_end: float = 60.0,
    integrator: str = "dop853",
    **options: Unpack[SimulateOptions],
) -> Simulation: ...
def simulate_swimmers(
    centres: np.ndarray,
    orientations: np.ndarray,
    *,
    model: str = "3d",
    t_end: float = 60.0,
    integrator: str = "dop853",
    **options: Unpack[SimulateOptions],
) -> Simulation: ...
def equilibria(*, model: str = "3d") -> list[Equilibrium]: ...
def boundary(*, model: str = "3d", max_separation: float = 50.0) -> Boundary: ...
def heteroclinic(
    dy: float, *, model: str = "3d", curve: Optional[str] = None, family: Optional[int] = None
) -> Heteroclinic: ...
def refine_orbit(dx: float, dy: float, dtheta: float, *, model: str = "3d", rtol: float = 1e-12) -> Orbit: ...
def orbit_family(
    dx: float,
    dy: float,
    dtheta: float,
    *,
    model: str = "3d",
    points: int = 100,
    step: float = 0.02,
    max_half_period: float = 500.0,
    rtol: float = 1e-11,
    multipliers: bool = False,
) -> OrbitFamily: ...
def school(
    arrangement: str = "triangle",
    *,
    model: str = "3d",
    rows: int = 3,
    spacing: float = 1.5,
    n: int = 12,
    radius: float = 3.0,
    density: float = 0.05,
    noise: float = 0.0,
    seed: int = 1,
    centres: Optional[np.ndarray] = None,
    orientations: Optional[np.ndarray] = None,
    snapshots: bool = False,
    progress: Progress = False,
    **options: Unpack[SchoolOptions],
) -> School: ...
def milling(
    n: Union[int, tuple[int, int]], *, model: str = "3d", stability: bool = False, progress: Progress = False
) -> MillingTable: ...
