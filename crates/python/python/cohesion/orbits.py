"""Relative periodic orbits of the planar pair: refinement with Floquet multipliers
and drift, and families by pseudo-arclength continuation."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import complex_array, scalar, short_repr


@dataclass(frozen=True, eq=False)
class Orbit:
    """A refined relative periodic orbit.

    Attributes:
        kind: the classifier's class (``"braid"``, ``"orbit"``, ``"complex-orbit"``, ...).
        period: the period T (ℓ/U).
        state: (3,) the orbit's point on the fixed set of its reversor (Δx, Δy, Δθ).
        multipliers: (3,) complex Floquet multipliers (of the monodromy matrix).
        monodromy: (3, 3) the monodromy matrix Dφ_T.
        residual: ‖φ_T(x₀) − x₀‖.
        drift: the rigid motion per period: ``rotation`` (radians), ``translation``
            (swimmer 1's displacement in its initial body frame) and ``centre`` of a
            rotating orbit.
        stability: ``"neutral (family)"`` or ``"unstable"``; symmetry: ``"R"`` or ``"MR"``.
        period_shear: dT/du along the fixed set; newton_iterations; residual_history.
        report: every field of the library's report (Floquet analysis, cross-check).
    """

    kind: str
    period: float
    state: np.ndarray
    multipliers: np.ndarray
    monodromy: np.ndarray
    residual: float
    drift: dict
    stability: str
    symmetry: str
    period_shear: float
    newton_iterations: int
    residual_history: list = field(repr=False, default_factory=list)
    report: dict = field(repr=False, default_factory=dict)

    def __repr__(self) -> str:
        return short_repr(self, ["kind", "period", "state", "multipliers", "residual", "stability"])


def _orbit(r: dict) -> Orbit:
    return Orbit(
        kind=r["kind"],
        period=r["period"],
        state=np.asarray(r["state"], dtype=np.float64),
        multipliers=complex_array(r["multipliers"]),
        monodromy=np.asarray(r["monodromy"], dtype=np.float64).reshape(3, 3, order="F"),
        residual=r["residual"],
        drift=r["drift"],
        stability=r["stability"],
        symmetry=r["symmetry"],
        period_shear=r["period_shear"],
        newton_iterations=r["newton_iterations"],
        residual_history=r["residual_history"],
        report=r,
    )


def _q(dx: float, dy: float, dtheta: float) -> list:
    return [scalar("dx", dx), scalar("dy", dy), scalar("dtheta", dtheta)]


def refine_orbit(dx: float, dy: float, dtheta: float, *, model: str = "3d", rtol: float = 1e-12) -> Orbit:
    """Refines the relative periodic orbit through (or near) (dx, dy, dtheta) by
    half-period shooting on its reversor's fixed set (Newton), with the Floquet
    multipliers from the variational equations (Muñoz-Almaraz et al. 2003), the
    period shear and the drift per period. `rtol`: integration tolerance. Raises
    RuntimeError if the motion there is not periodic."""
    return _orbit(_core.refine_orbit(model, _q(dx, dy, dtheta), {"rtol": scalar("rtol", rtol)}))


@dataclass(frozen=True, eq=False)
class OrbitFamily:
    """A family of symmetric relative periodic orbits.

    Attributes:
        base: the refined start (:class:`Orbit`, u = 0).
        u: (m,) family coordinate along the fixed set; states: (m, 3); periods: (m,).
        kinds: (m,) list of classes.
        multipliers: (m, 3) complex, if asked for (else None).
        summary: members, symmetry, start, period and u ranges.
    """

    base: Orbit
    u: np.ndarray
    states: np.ndarray
    periods: np.ndarray
    kinds: list
    multipliers: Optional[np.ndarray]
    summary: dict = field(repr=False, default_factory=dict)

    def __len__(self) -> int:
        return len(self.u)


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
) -> OrbitFamily:
    """Continues the family of the orbit through (dx, dy, dtheta) by pseudo-arclength
    continuation (Keller) in both directions: `points` members (at most 100000),
    `step` along the family, until the half period exceeds `max_half_period` (ℓ/U)
    or the start reaches contact; `multipliers`: also each member's Floquet
    multipliers."""
    o = {"points": points, "step": step, "max_half_period": max_half_period, "rtol": rtol, "multipliers": multipliers}
    d = _core.orbit_family(model, _q(dx, dy, dtheta), o)
    ms = d["members"]
    mult = None
    if multipliers:
        mult = np.array([complex_array(m["multipliers"]) for m in ms]).reshape(len(ms), -1)
    return OrbitFamily(
        base=_orbit(d["base"]),
        u=np.array([m["u"] for m in ms], dtype=np.float64),
        states=np.array([m["state"] for m in ms], dtype=np.float64).reshape(-1, 3),
        periods=np.array([m["period"] for m in ms], dtype=np.float64),
        kinds=[m["kind"] for m in ms],
        multipliers=mult,
        summary=d["summary"],
    )
