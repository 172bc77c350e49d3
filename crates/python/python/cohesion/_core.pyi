# Stubs of the extension module cohesion._core (crates/python/src): the engine of the
# public API, not meant to be called directly. Options are dicts of the fields of the
# studies' options structs; results are dicts (and NumPy arrays for the bulk data).
from typing import Any, Callable, Optional

import numpy as np

__version__: str

def defaults(study: str) -> dict[str, Any]: ...
def class_names() -> list[str]: ...
def cohesive_classes() -> list[str]: ...
def max_threads() -> int: ...
def axis(start: float, stop: float, count: int) -> np.ndarray: ...
def simulate(
    model_name: str,
    options: Optional[dict[str, Any]] = None,
    planar: Optional[list[float]] = None,
    nonplanar: Optional[list[float]] = None,
    centres: Optional[np.ndarray] = None,
    orientations: Optional[np.ndarray] = None,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
) -> dict[str, Any]: ...
def classify(
    model_name: str,
    q: list[float],
    options: Optional[dict[str, Any]] = None,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
) -> dict[str, Any]: ...
def classify_nonplanar(model_name: str, p: list[float], options: Optional[dict[str, Any]] = None) -> dict[str, Any]: ...
def phase(
    model_name: str,
    dx: np.ndarray,
    dy: np.ndarray,
    dtheta: np.ndarray,
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int], Any]] = None,
    options: Optional[dict[str, Any]] = None,
    symmetry: bool = True,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
) -> dict[str, Any]: ...
def phase_nonplanar(
    dx: np.ndarray,
    dy: np.ndarray,
    dz: np.ndarray,
    dalpha_deg: np.ndarray,
    dbeta_deg: np.ndarray,
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int], Any]] = None,
    options: Optional[dict[str, Any]] = None,
) -> dict[str, Any]: ...
def speed(
    model_name: str,
    options: Optional[dict[str, Any]] = None,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
) -> dict[str, Any]: ...
def refine_orbit_nonplanar(
    model_name: str, p: list[float], options: Optional[dict[str, Any]] = None
) -> dict[str, Any]: ...
def equilibria(model_name: str) -> list[dict[str, Any]]: ...
def boundary(model_name: str, options: Optional[dict[str, Any]] = None) -> dict[str, Any]: ...
def heteroclinic(model_name: str, options: Optional[dict[str, Any]] = None) -> dict[str, Any]: ...
def refine_orbit(model_name: str, q: list[float], options: Optional[dict[str, Any]] = None) -> dict[str, Any]: ...
def orbit_family(model_name: str, q: list[float], options: Optional[dict[str, Any]] = None) -> dict[str, Any]: ...
def equilibria_search(
    model_name: str, speed_ratio: float, length_ratio: float, options: Optional[dict[str, Any]] = None
) -> dict[str, Any]: ...
def boundary_edge(
    model_name: str,
    speed_ratio: float,
    length_ratio: float,
    dy: list[float],
    max_dx: float,
    tol: float,
    options: Optional[dict[str, Any]] = None,
) -> list[dict[str, Any]]: ...
def refine_cycle(
    model_name: str,
    q: list[float],
    speed_ratio: float,
    length_ratio: float,
    period: Optional[float] = None,
    options: Optional[dict[str, Any]] = None,
) -> dict[str, Any]: ...
def continue_pair(model_name: str, options: Optional[dict[str, Any]] = None) -> dict[str, Any]: ...
def school(
    arrangement: dict[str, Any],
    options: Optional[dict[str, Any]] = None,
    snapshots: bool = False,
    progress: Optional[Callable[[int, int], Any]] = None,
) -> dict[str, Any]: ...
def milling(
    options: Optional[dict[str, Any]] = None, progress: Optional[Callable[[int, int], Any]] = None
) -> dict[str, Any]: ...
