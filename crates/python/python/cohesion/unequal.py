"""What only unequal pairs have (swimmer 2's speed ratio u = U₂/U₁ and length
ratio λ = ℓ₂/ℓ₁ other than 1; ``docs/model.md``, "Unequal swimmers"): isolated
limit cycles, the edge of the cohesive set of the Δθ = 0 diagram, and the complete
search for relative equilibria. The public functions are those of the pair
studies (:func:`cohesion.refine_orbit`, :func:`cohesion.boundary`,
:func:`cohesion.equilibria`) with ``speed_ratio`` or ``length_ratio`` given."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import complex_array, scalar, short_repr, vector


@dataclass(frozen=True, eq=False)
class Cycle:
    """An isolated relative periodic orbit (limit cycle) of an unequal pair, refined
    by full-period shooting (there is no reversor left).

    Attributes:
        kind: the class of its lab-frame motion (``"braid"``, ``"orbit"``, ...).
        period: the period T (ℓ/U).
        state: (3,) the refined point of the cycle (Δx, Δy, Δθ), on the phase
            condition through `start`.
        multipliers: (3,) complex Floquet multipliers by decreasing modulus.
        trivial: the index in `multipliers` of the trivial one (the flow direction).
        stability: ``"attracting"``, ``"repelling"``, ``"saddle"`` or ``"neutral"``
            (from the two others).
        monodromy: (3, 3) the monodromy matrix.
        residual: ‖φ_T(x₀) − x₀‖.
        drift: the rigid motion per period (``rotation``, ``translation``, ``centre``).
        min_gap: the smallest gap between the bodies over a period.
        pair: swimmer 2's ``speed_ratio`` and ``length_ratio``.
        start, period_guess, newton_iterations, residual_history.
        report: every field of the library's report (``orbit --json``).
    """

    kind: str
    period: float
    state: np.ndarray
    multipliers: np.ndarray
    trivial: int
    stability: str
    monodromy: np.ndarray
    residual: float
    drift: dict
    min_gap: float
    pair: dict
    start: np.ndarray = field(repr=False, default=None)
    period_guess: float = field(repr=False, default=float("nan"))
    newton_iterations: int = field(repr=False, default=0)
    residual_history: list = field(repr=False, default_factory=list)
    report: dict = field(repr=False, default_factory=dict)

    def __repr__(self) -> str:
        return short_repr(self, ["kind", "period", "state", "stability", "residual"])


def cycle(model: str, q: list, u: float, lam: float, period: Any, rtol: float) -> Cycle:
    """The cycle of `refine_orbit` for the ratios (u, λ)."""
    t = None if period is None else scalar("period", period)
    r = _core.refine_cycle(model, q, u, lam, t, {"rtol": scalar("rtol", rtol)})
    return Cycle(
        kind=r["kind"],
        period=r["period"],
        state=np.asarray(r["state"], dtype=np.float64),
        multipliers=complex_array(r["multipliers"]),
        trivial=r["trivial"],
        stability=r["stability"],
        monodromy=np.asarray(r["monodromy"], dtype=np.float64).reshape(3, 3, order="F"),
        residual=r["residual"],
        drift=r["drift"],
        min_gap=r["min_gap"],
        pair=r["pair"],
        start=np.asarray(r["start"], dtype=np.float64),
        period_guess=r["period_guess"],
        newton_iterations=r["newton_iterations"],
        residual_history=r["residual_history"],
        report=r,
    )


@dataclass(frozen=True, eq=False)
class CohesionEdge:
    """The edge of the cohesive set of the Δθ = 0 diagram of an unequal pair, by
    bisection on the classifier (``docs/classifier.md``, "Unequal swimmers"): one
    point per Δy and side that has a cohesive point followed by a divergence.

    Attributes:
        dy: (n,) the Δy of each point; side: (n,) +1 (Δx > 0) or −1.
        dx: (n,) the edge, the middle of the final bracket.
        bracket: (n, 2) the final bracket [cohesive end, diverging end].
        inner: (n,) list of the classes at the cohesive end.
        note: (n,) list: empty, or why the bisection stopped early.
        pair: swimmer 2's ``speed_ratio`` and ``length_ratio``; tol: the bracket
            width asked for; model.
    """

    dy: np.ndarray
    side: np.ndarray
    dx: np.ndarray
    bracket: np.ndarray
    inner: list
    note: list
    pair: dict
    tol: float
    model: str = "3d"

    def __len__(self) -> int:
        return len(self.dx)

    def __repr__(self) -> str:
        return short_repr(self, ["dy", "side", "dx", "pair"])


def edge(model: str, u: float, lam: float, max_separation: Any, edge_dy: Any, edge_tol: Any) -> CohesionEdge:
    """The edge of `boundary` for the ratios (u, λ)."""
    dy = vector("edge_dy", _core.axis(0.5, 3.0, 6) if edge_dy is None else edge_dy)
    tol = scalar("edge_tol", edge_tol)
    ps = _core.boundary_edge(model, u, lam, list(dy), scalar("max_separation", max_separation), tol)
    return CohesionEdge(
        dy=np.array([p["dy"] for p in ps], dtype=np.float64),
        side=np.array([p["side"] for p in ps], dtype=np.int8),
        dx=np.array([p["dx"] for p in ps], dtype=np.float64),
        bracket=np.array([p["bracket"] for p in ps], dtype=np.float64).reshape(-1, 2),
        inner=[p["inner"] for p in ps],
        note=[p["note"] for p in ps],
        pair={"speed_ratio": u, "length_ratio": lam},
        tol=tol,
        model=model,
    )


def search(model: str, u: float, lam: float, options: dict) -> tuple:
    """The isolated roots of the complete search (as `Equilibrium` dicts) and the
    search's record, for the ratios (u, λ)."""
    d = _core.equilibria_search(model, u, lam, options)
    return d["equilibria"], d["search"]
