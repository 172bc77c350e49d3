"""Schools of N swimmers with their group metrics, and milling rings."""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import flag, model_name, ProgressArg, reporter, rows, scalar, whole
from ._options import SchoolOptions, Unpack


@dataclass(frozen=True, eq=False)
class School:
    """A school run.

    Attributes:
        metrics: dict of (m,) arrays, one row per `metrics_dt`: ``t``, ``alive``,
            ``subgroups`` (connected components at the cohesion distance),
            ``largest``, ``diverged_fraction`` (1 − largest/N), ``polarisation``
            (|Σ n|/N), ``milling`` (|Σ r̂ × n|/N).
        sizes: per row, the subgroup sizes, largest first.
        collisions: the collisions (t, swimmers numbered from 1, contact, distance).
        summary: the CLI's summary.json (swimmers, alive, t_final, why it stopped,
            final metrics).
        state: (N, 2d) final state, a row per swimmer still in the run: centre then
            orientation; swimmers: (N,) their numbers (from 1); subgroups: (N,)
            subgroup of each (0 = the largest).
        snapshots: with ``snapshots=True``, a list of dicts ``t``, ``state``,
            ``swimmers``, ``subgroups`` (every `snapshot_dt`), else None.
    """

    metrics: dict
    sizes: list
    collisions: list
    summary: dict
    state: np.ndarray
    swimmers: np.ndarray
    subgroups: np.ndarray
    dim: int
    snapshots: Optional[list] = field(repr=False, default=None)

    @property
    def t(self) -> np.ndarray:
        """The times of the metric rows."""
        return self.metrics["t"]




#: The parameters of each arrangement (the others must keep their defaults).
_PARAMETERS = {
    "triangle": ("rows", "spacing"),
    "diamond": ("rows", "spacing"),
    "octahedron": ("rows", "spacing"),
    "ring": ("n", "radius"),
    "sphere": ("n", "density", "noise", "seed"),
    "swimmers": ("centres", "orientations"),
}


def _arrangement(kind: str, given: dict) -> dict:
    """The library's arrangement of `kind` from the keyword arguments `given` (name →
    value, all of them): a parameter of another arrangement that is not at its
    default is refused rather than ignored."""
    if kind not in _PARAMETERS:
        raise ValueError(f"arrangement must be one of {', '.join(_PARAMETERS)}, got {kind!r}")
    defaults = {k: p.default for k, p in inspect.signature(school).parameters.items()}
    for k, v in given.items():
        if k not in _PARAMETERS[kind] and not (v is defaults[k] or (v is not None and v == defaults[k])):
            raise ValueError(
                f"{k} is not a parameter of the {kind} arrangement (it takes {', '.join(_PARAMETERS[kind])}), got {k}={v!r}"
            )
    g = given
    if kind in ("triangle", "diamond", "octahedron"):
        size = "layers" if kind == "octahedron" else "rows"
        return {"kind": kind, size: whole("rows", g["rows"]), "spacing": scalar("spacing", g["spacing"])}
    if kind == "ring":
        return {"kind": kind, "n": whole("n", g["n"]), "radius": scalar("radius", g["radius"])}
    if kind == "sphere":
        return {
            "kind": kind,
            "n": whole("n", g["n"]),
            "density": scalar("density", g["density"]),
            "noise": scalar("noise", g["noise"]),
            "seed": whole("seed", g["seed"]),
        }
    if g["centres"] is None or g["orientations"] is None:
        raise ValueError('arrangement="swimmers" needs centres and orientations')
    c, o = rows("centres", g["centres"]), rows("orientations", g["orientations"])
    if c.shape != o.shape:
        raise ValueError(f"centres and orientations must have one shape, got {c.shape} and {o.shape}")
    return {"kind": kind, "swimmers": [{"centre": a.tolist(), "orientation": b.tolist()} for a, b in zip(c, o)]}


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
    centres: Any = None,
    orientations: Any = None,
    snapshots: bool = False,
    progress: ProgressArg = False,
    **options: Unpack[SchoolOptions],
) -> School:
    """Runs a school of swimmers and records its group metrics.

    Args:
        arrangement: ``"triangle"`` (`rows` rows, pointing along +y),
            ``"diamond"`` (widest row `rows`), ``"ring"`` (`n` swimmers tangent to
            the circle of `radius`), ``"octahedron"`` (3D lattice of `rows` layers),
            ``"sphere"`` (`n` swimmers in a ball of number `density`, headings +y
            with `noise` radians, `seed`), or ``"swimmers"`` (`centres` and
            `orientations`, (N, d) arrays). `spacing`: lattice spacing (ℓ).
        model: ``"3d"`` or ``"2d"``.
        snapshots: also keep the state every `snapshot_dt`.
        progress: True for a progress line on stderr, or ``callable(done, total)``.
        **options: t_end (default 100), integrator (``"rk4"``, default, or
            ``"dop853"``), dt (default 0.01), rtol (default 1e-8), metrics_dt
            (default 1), snapshot_dt (default 10, a multiple of metrics_dt),
            summation (``"direct"``, default, ``"fmm"`` or ``"tree"``: 3d), accuracy
            (FMM, default 1e-6), theta (tree, default 0.3), on_collision (``"stop"``,
            default, or ``"remove"``), cohesion_distance (ℓ, default 3).

    Ctrl-C stops the run between metric rows and raises KeyboardInterrupt.
    """
    given = {"rows": rows, "spacing": spacing, "n": n, "radius": radius, "density": density, "noise": noise, "seed": seed}
    a = _arrangement(arrangement, dict(given, centres=centres, orientations=orientations))
    o = dict(options, model=model_name(model))
    d = _core.school(a, o, flag("snapshots", snapshots), reporter("school", progress))
    return School(
        metrics=d["metrics"],
        sizes=d["sizes"],
        collisions=d["collisions"],
        summary=d["summary"],
        state=d["state"],
        swimmers=d["swimmers"],
        subgroups=d["subgroups"],
        dim=d["dim"],
        snapshots=d["snapshots"],
    )


@dataclass(frozen=True, eq=False)
class MillingTable:
    """Milling rings by size: (k,) arrays ``n``, ``radius`` (ℓ), ``tilt`` (radians,
    the headings' tilt towards the centre), ``omega`` (rotation rate), ``period``
    (2π/Ω), ``residual``, and with stability ``growth_symmetric``,
    ``growth_asymmetric`` (largest real parts; NaN without) and ``fastest_mode``
    (Bloch index, −1 without); `failed`: the sizes without a state and why."""

    n: np.ndarray
    radius: np.ndarray
    tilt: np.ndarray
    omega: np.ndarray
    period: np.ndarray
    residual: np.ndarray
    growth_symmetric: np.ndarray
    growth_asymmetric: np.ndarray
    fastest_mode: np.ndarray
    failed: list
    model: str = "3d"

    def __len__(self) -> int:
        return len(self.n)


def milling(n: Any, *, model: str = "3d", stability: bool = False, progress: ProgressArg = False) -> MillingTable:
    """The milling state (a rotating ring of swimmers) of each size: `n` is a size or
    a range ``(lo, hi)`` (both included, 3 ≤ lo ≤ hi); `stability`: also the growth
    rates of the ring-symmetric and symmetry-breaking modes (up to N = 200); `model`:
    ``"3d"`` or ``"2d"``; `progress`: True for a progress line on stderr, or
    ``callable(done, total)`` (one item per ring size). Ctrl-C stops between sizes."""
    lo, hi = _range(n)
    model = model_name(model)
    o = {"model": model, "n_min": lo, "n_max": hi, "stability": flag("stability", stability)}
    t = _core.milling(o, reporter("milling", progress))
    r = t["rows"]

    def col(key: str, missing: float = np.nan) -> np.ndarray:
        return np.array([missing if x[key] is None else x[key] for x in r], dtype=np.float64)

    return MillingTable(
        n=np.array([x["n"] for x in r], dtype=np.int64),
        radius=col("radius"),
        tilt=col("tilt"),
        omega=col("omega"),
        period=col("period"),
        residual=col("residual"),
        growth_symmetric=col("growth_symmetric"),
        growth_asymmetric=col("growth_asymmetric"),
        fastest_mode=col("fastest_mode", -1).astype(np.int64),
        failed=t["failed"],
        model=model,
    )


def _range(n: Any) -> tuple:
    """`n` as (lo, hi): a size, or a pair of sizes."""
    if np.ndim(n) == 0:
        return whole("n", n), whole("n", n)
    pair = tuple(n)
    if len(pair) != 2:
        raise ValueError(f"n must be a ring size or a range (lo, hi), got {n!r}")
    return whole("n", pair[0]), whole("n", pair[1])
