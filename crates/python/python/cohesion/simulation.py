"""Simulations in the lab frame: a planar pair, a non-planar pair or N swimmers."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import model_name, ratios, rows, scalar, short_repr, whole
from ._options import SimulateOptions, Unpack


@dataclass(frozen=True, eq=False)
class Simulation:
    """A trajectory with its events.

    Attributes:
        t: (n,) sample times, ℓ/U.
        states: (n, k) flat states: per swimmer its centre then its unit orientation
            (sink to source), d = 2 or 3 components each, swimmer 1 first
            (k = 2·d·N).
        reduced: (n, 3) reduced coordinates (Δx, Δy, Δθ) of a planar pair (every
            model; a pair from `simulate_swimmers` or a non-planar one: None).
        events: [(kind, t)]: ``"collision"`` or ``"divergence"`` and its time.
        event_details: the events with the swimmers involved (numbered from 1),
            the contact (``"charge"``, ``"body"``, ``"core"``) and the distance.
        outcome: ``"end_time"``, ``"collision"`` or ``"divergence"``.
        dim: spatial dimension d; swimmers: N.
        summary: the CLI's ``simulate --json`` summary (initial and final states,
            work counters, options).
    """

    t: np.ndarray
    states: np.ndarray
    reduced: Optional[np.ndarray]
    events: list
    outcome: str
    dim: int
    swimmers: int
    event_details: list = field(default_factory=list, repr=False)
    summary: dict = field(default_factory=dict, repr=False)

    def positions(self, swimmer: int) -> np.ndarray:
        """(n, d) centre of swimmer `swimmer` (numbered from 1) at every sample."""
        k = self._column(swimmer)
        return self.states[:, k : k + self.dim]

    def orientations(self, swimmer: int) -> np.ndarray:
        """(n, d) unit orientation of swimmer `swimmer` (from 1) at every sample."""
        k = self._column(swimmer) + self.dim
        return self.states[:, k : k + self.dim]

    def _column(self, swimmer: int) -> int:
        swimmer = whole("swimmer", swimmer)
        if not 1 <= swimmer <= self.swimmers:
            raise ValueError(f"swimmer must be between 1 and {self.swimmers}, got {swimmer}")
        return 2 * self.dim * (swimmer - 1)

    def __repr__(self) -> str:
        return short_repr(self, ["t", "states", "outcome", "events"])


def _of(d: dict) -> Simulation:
    s = d["summary"]
    return Simulation(
        t=d["t"],
        states=d["states"],
        reduced=d["reduced"],
        events=[(e["kind"], e["t"]) for e in d["events"]],
        outcome=d["outcome"],
        dim=s["dimension"],
        swimmers=s["swimmers"],
        event_details=d["events"],
        summary=s,
    )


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
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
    **options: Unpack[SimulateOptions],
) -> Simulation:
    """Simulates a pair in the lab frame until `t_end`, a collision or a divergence.

    Planar (paper §III.A): swimmer 1 at the origin heading along +y, swimmer 2 at
    (dx, dy) in body lengths, its heading rotated by `dtheta` radians.
    Non-planar (paper §III.D): give `dz` and/or `dalpha_deg`, `dbeta_deg` (degrees)
    instead of `dtheta`: swimmer 1 along +x, swimmer 2's centre at (dx, dy, dz),
    n₂ = R_z(Δα) R_y(Δβ) n₁ (the 3d or ring model).

    Args:
        model: ``"3d"``, ``"2d"`` or ``"ring"``.
        t_end: end time, ℓ/U (default 60 here; the CLI's is 100).
        integrator: ``"dop853"`` (adaptive, dense output) or ``"rk4"`` (fixed step
            `dt`, the paper's scheme).
        speed_ratio, length_ratio: swimmer 2's speed u = U₂/U₁ and length
            λ = ℓ₂/ℓ₁ relative to swimmer 1's, each 0.01 to 100 (1: identical
            swimmers; other than 1: the 3d or 2d model).
        **options: dt (RK4 step, default 0.01), rtol and atol (DOP853, defaults
            1e-10 and 1e-12), output_dt (sample interval; default 0.05, refined so
            that a run ending early has at least 400 samples), charge_contact and
            body_contact (collision distances, ℓ, defaults 0.05 and 0.01),
            divergence_radius (ℓ, default 20), no_divergence (default False),
            max_steps (default 10000000).

    Returns:
        A :class:`Simulation`.
    """
    model = model_name(model)
    u, lam = ratios(speed_ratio, length_ratio)
    given = [v is not None for v in (dz, dalpha_deg, dbeta_deg)]
    o = dict(options, t_end=t_end, integrator=integrator)
    if any(given):
        if dtheta is not None:
            raise ValueError(
                "dtheta conflicts with dz, dalpha_deg, dbeta_deg: a non-planar pair is given by Δz, Δα and Δβ (paper §III.D)"
            )
        p = [scalar("dx", dx), scalar("dy", dy)] + [
            scalar(n, 0.0 if v is None else v) for n, v in (("dz", dz), ("dalpha_deg", dalpha_deg), ("dbeta_deg", dbeta_deg))
        ]
        return _of(_core.simulate(model, o, nonplanar=p, speed_ratio=u, length_ratio=lam))
    q = [scalar("dx", dx), scalar("dy", dy), scalar("dtheta", 0.0 if dtheta is None else dtheta)]
    return _of(_core.simulate(model, o, planar=q, speed_ratio=u, length_ratio=lam))


def simulate_swimmers(
    centres: Any,
    orientations: Any,
    *,
    model: str = "3d",
    t_end: float = 60.0,
    integrator: str = "dop853",
    **options: Unpack[SimulateOptions],
) -> Simulation:
    """Simulates N swimmers from their centres and orientations, (N, 2) or (N, 3)
    array-likes (orientations from sink to source; normalised). The 2d model takes
    planar swimmers, the ring model 3 components. `model`, `t_end`, `integrator`
    and the options as for :func:`simulate`."""
    c, n = rows("centres", centres), rows("orientations", orientations)
    o = dict(options, t_end=t_end, integrator=integrator)
    return _of(_core.simulate(model_name(model), o, centres=c, orientations=n))
