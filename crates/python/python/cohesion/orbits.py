"""Relative periodic orbits of the planar pair: refinement with Floquet multipliers
and drift, and families by pseudo-arclength continuation."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import complex_array, flag, identical, model_name, paper, ratios, scalar, short_repr
from .unequal import Cycle, cycle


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


def refine_orbit(
    dx: float,
    dy: float,
    dtheta: float,
    *,
    model: str = "3d",
    rtol: float = 1e-12,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
    period: Optional[float] = None,
) -> Any:
    """Refines the relative periodic orbit through (or near) (dx, dy, dtheta) by
    half-period shooting on its reversor's fixed set (Newton), with the Floquet
    multipliers from the variational equations (Muñoz-Almaraz et al. 2003), the
    period shear and the drift per period: an :class:`Orbit`. `model`: ``"3d"``,
    ``"2d"`` or ``"ring"``; `rtol`: integration tolerance (absolute: 1e-2 of it).
    Raises RuntimeError if the motion there is not periodic.

    Unequal swimmers (swimmer 2's `speed_ratio` u = U₂/U₁ or `length_ratio`
    λ = ℓ₂/ℓ₁ other than 1, each 0.01 to 100; the 3d or 2d model): the isolated
    cycle by full-period shooting (``cohesion orbit --speed-ratio``), a
    :class:`Cycle`, from the guess with `period` as the period guess (None: the
    classifier's cycle through the guess, or the motion's first return)."""
    model = model_name(model)
    u, lam = ratios(speed_ratio, length_ratio)
    q = _q(dx, dy, dtheta)
    if not identical(u, lam):
        return cycle(model, q, u, lam, period, rtol)
    if period is not None:
        raise ValueError(
            f"period = {period!r}: a period guess is for the cycles of unequal swimmers (speed_ratio, length_ratio); the symmetric refinement finds its own"
        )
    return _orbit(_core.refine_orbit(model, q, {"rtol": scalar("rtol", rtol)}))


#: Why `orbit_family` refuses unequal swimmers (the CLI's `orbit-family` says it too).
_UNEQUAL = (
    "families of orbits (the cycles of unequal swimmers are isolated: refine_orbit(..., speed_ratio=) "
    "refines one, continue_pair(..., orbit=True) continues it in a ratio)"
)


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
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
) -> OrbitFamily:
    """Continues the family of the orbit through (dx, dy, dtheta) by pseudo-arclength
    continuation (Keller) in both directions: `points` members (at most 100000),
    `step` along the family, until the half period exceeds `max_half_period` (ℓ/U)
    or the start reaches contact; `multipliers`: also each member's Floquet
    multipliers. `model`: ``"3d"``, ``"2d"`` or ``"ring"``; `rtol`: integration
    tolerance of the start's refinement and of the members. `speed_ratio` and
    `length_ratio` must be 1: the cycles of unequal swimmers are isolated."""
    for name, v in zip(("speed_ratio", "length_ratio"), ratios(speed_ratio, length_ratio)):
        if v != 1.0:
            raise ValueError(f"{name} = {v!r}: {_UNEQUAL} take identical swimmers only (1)")
    o = {"points": points, "step": step, "max_half_period": max_half_period, "rtol": rtol, "multipliers": flag("multipliers", multipliers)}
    d = _core.orbit_family(model_name(model), _q(dx, dy, dtheta), o)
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


@dataclass(frozen=True, eq=False)
class NonPlanarOrbit:
    """A refined non-planar relative periodic orbit (paper §III.D, Fig. 15).

    Attributes:
        period: the period T of the reduced motion (ℓ/U).
        shift: φ (radians) with φ_T(x₀) = R_y(φ) x₀ in the body-frame lift.
        state: (6,) the orbit's point, body-frame lift (d, n₂).
        multipliers: (6,) complex Floquet multipliers of the co-moving return map
            (three are 1: the flow, the S¹ symmetry and |n|).
        residual: ‖φ_T(x₀) − R_y(φ) x₀‖.
        screw: the screw drift per period: ``screw_angle`` (radians), ``axis``,
            ``pitch``, ``helix_radius``, ``periods_per_turn``, ``translation``.
        guess_class: the classifier's class of the guess; returns: section returns
            per period.
        report: every field of the library's report.
    """

    period: float
    shift: float
    state: np.ndarray
    multipliers: np.ndarray
    residual: float
    screw: dict
    guess_class: str
    returns: int
    report: dict = field(repr=False, default_factory=dict)

    def __repr__(self) -> str:
        return short_repr(self, ["guess_class", "period", "shift", "residual"])


_SCREW = ("screw_angle", "screw_angle_deg", "axis", "pitch", "helix_radius", "periods_per_turn", "translation")


def refine_orbit_nonplanar(
    dx: float, dy: float, dz: float, dalpha_deg: float, dbeta_deg: float, *, model: str = "3d", rtol: float = 1e-12
) -> NonPlanarOrbit:
    """Refines the non-planar relative periodic orbit near the paper configuration
    (dx, dy, dz, dalpha_deg, dbeta_deg) (body lengths, degrees; the 3d model) by
    Newton's method on the co-moving return with its S¹ shift, with its Floquet
    multipliers and screw drift. `rtol`: integration tolerance; `model` must be
    ``"3d"``. Raises RuntimeError if the motion there is not a relative periodic
    orbit."""
    p = paper(dx, dy, dz, dalpha_deg, dbeta_deg)
    r = _core.refine_orbit_nonplanar(model_name(model), p, {"rtol": scalar("rtol", rtol)})
    return NonPlanarOrbit(
        period=r["period"],
        shift=r["shift"],
        state=np.asarray(r["body_state"], dtype=np.float64),
        multipliers=complex_array(r["multipliers"]),
        residual=r["residual"],
        screw={k: r.get(k) for k in _SCREW},
        guess_class=r["guess_class"],
        returns=r["returns"],
        report=r,
    )
