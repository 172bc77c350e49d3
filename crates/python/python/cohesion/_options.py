"""The keyword options of the studies as TypedDicts, so that an editor completes
them (``**options: Unpack[ClassifyOptions]``) and a type checker checks them. The
defaults (in parentheses) are the library's: ``cohesion.defaults(study)``; the
docstrings and these comments are checked against it by the test suite. Units:
lengths in body lengths ℓ, times in ℓ/U, angles in radians."""

from __future__ import annotations

from typing import Optional, TypedDict

try:  # Python 3.11+
    from typing import Unpack
except ImportError:  # pragma: no cover - Python 3.9, 3.10
    try:
        from typing_extensions import Unpack
    except ImportError:  # the annotations stay strings; get_type_hints needs typing_extensions
        Unpack = None  # type: ignore[assignment]


class ClassifyOptions(TypedDict, total=False):
    """The classifier's thresholds (``docs/classifier.md``)."""

    equilibrium_tol: float  # |F(q0)| at most this: a relative equilibrium (1e-9)
    divergence_radius: float  # ℓ: divergence beyond max(this, factor·|d0|) (10)
    divergence_factor: float  # on the initial separation (3)
    rotation_tol: float  # radians per period: a braid within this of 2πℤ (1e-6)
    t_max: float  # ℓ/U: undetermined after this (1000)
    rtol: float  # integration tolerance, absolute 1e-2 of it (1e-10)
    charge_contact: float  # ℓ: collision of charges (0.05)
    body_contact: float  # ℓ: collision of bodies (0.01)
    samples_per_period: int  # lab-frame evidence (256)


class SimulateOptions(TypedDict, total=False):
    """The options of a simulation besides `t_end` and `integrator`."""

    dt: float  # ℓ/U: the RK4 step (0.01)
    rtol: float  # DOP853 relative tolerance (1e-10)
    atol: float  # DOP853 absolute tolerance (1e-12)
    output_dt: Optional[float]  # ℓ/U: sample interval (None: 0.05, refined for short runs)
    charge_contact: float  # ℓ: collision of charges (0.05)
    body_contact: float  # ℓ: collision of bodies (0.01)
    divergence_radius: float  # ℓ: stop when the group's diameter exceeds this (20)
    no_divergence: bool  # integrate to t_end regardless (False)
    max_steps: int  # integrator steps at most (10000000)


class SchoolOptions(TypedDict, total=False):
    """The options of a school run besides the arrangement and the model."""

    t_end: float  # ℓ/U (100)
    integrator: str  # "rk4" or "dop853" ("rk4")
    dt: float  # ℓ/U: the RK4 step (0.01)
    rtol: float  # DOP853 relative tolerance (1e-8)
    metrics_dt: float  # ℓ/U: interval of the metric rows (1)
    snapshot_dt: float  # ℓ/U: a multiple of metrics_dt (10)
    summation: str  # "direct", "fmm" or "tree" (the last two: 3d) ("direct")
    accuracy: float  # FMM relative accuracy (1e-6)
    theta: float  # Barnes–Hut opening angle (0.3)
    on_collision: str  # "stop" or "remove" ("stop")
    cohesion_distance: float  # ℓ: one subgroup within this distance (3)
