"""Continuation in a ratio of the unequal pair: a relative equilibrium or a relative
periodic orbit followed as swimmer 2's speed ratio u = U₂/U₁ or length ratio
λ = ℓ₂/ℓ₁ varies, with its special points located and labelled (the CLI's
``cohesion continue``; ``docs/cli.md``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import complex_array, flag, model_name, ratios, scalar, short_repr, whole

#: The ratios a branch may be continued in, as the keywords name them.
PARAMETERS = ("speed_ratio", "length_ratio")


@dataclass(frozen=True, eq=False)
class ParameterBranch:
    """A branch continued in a ratio, its points in order of arclength.

    Attributes:
        parameter: the ratio continued in, ``"speed_ratio"`` or ``"length_ratio"``.
        values: (m,) the ratio at each point.
        states: (m, 3) (Δx, Δy, Δθ): the equilibrium, or the orbit's point on the
            phase condition.
        arclength: (m,) from the start.
        unstable: (m,) int, eigenvalues with Re λ > 0 (orbits: multipliers outside
            the unit circle, the trivial one excluded).
        stability: (m,) list, ``"stable"`` or ``"unstable"``.
        labels: (m,) list, the special point's kind (``"fold"``,
            ``"branch_point"``, ``"hopf"``, ``"cycle_fold"``, ``"period_doubling"``,
            ``"neimark_sacker"``) or ``""`` on a regular point.
        special: the special points, dicts ``index`` (into the points), ``kind``,
            ``value``, ``state``, ``residual``, ``omega``, ``first_lyapunov``.
        eigenvalues: (m, 3) complex (equilibria; None for orbits).
        periods: (m,) and multipliers: (m, 3) complex (orbits; else None).
        stop: why it stopped (``"left the box"``, ``"contact"``, ...).
        model; other: the other ratio's value, held fixed.
        stability_changes, rejected: the engine's records; report: every field of
        the library's branch (``continue --json``).
    """

    parameter: str
    values: np.ndarray
    states: np.ndarray
    arclength: np.ndarray
    unstable: np.ndarray
    stability: list
    labels: list
    special: list
    eigenvalues: Optional[np.ndarray]
    periods: Optional[np.ndarray]
    multipliers: Optional[np.ndarray]
    stop: str
    model: str = "3d"
    other: float = 1.0
    stability_changes: list = field(repr=False, default_factory=list)
    rejected: list = field(repr=False, default_factory=list)
    report: dict = field(repr=False, default_factory=dict)

    def __len__(self) -> int:
        return len(self.values)

    def of_kind(self, kind: str) -> list:
        """The special points of one kind (``"branch_point"``, ``"hopf"``, ...)."""
        return [s for s in self.special if s["kind"] == kind]

    def __repr__(self) -> str:
        kinds = [f"{s['kind']} at {s['value']:.9g}" for s in self.special]
        return f"ParameterBranch(parameter={self.parameter!r}, points={len(self)}, special={kinds}, stop={self.stop!r})"


def _parameter(parameter: Any) -> str:
    """`parameter` as the keyword spells it (the CLI's ``speed-ratio`` accepted)."""
    p = parameter.replace("-", "_") if isinstance(parameter, str) else parameter
    if p not in PARAMETERS:
        raise ValueError(f'parameter must be "speed_ratio" or "length_ratio", got {parameter!r}')
    return p


def continue_pair(
    dx: float,
    dy: float,
    dtheta: float,
    *,
    parameter: str,
    at: float,
    to: float,
    model: str = "3d",
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
    orbit: bool = False,
    period: Optional[float] = None,
    max_points: int = 400,
    step: float = 0.005,
    max_step: float = 0.05,
) -> ParameterBranch:
    """Continues the relative equilibrium at (or near) (dx, dy, dtheta), or with
    `orbit` the relative periodic orbit through it, in swimmer 2's ratio
    `parameter` (``"speed_ratio"`` u = U₂/U₁ or ``"length_ratio"`` λ = ℓ₂/ℓ₁) from
    its value `at` at the start towards `to`, by pseudo-arclength continuation
    (``cohesion continue``), with the folds, branch points and Hopf points of
    equilibria (folds of cycles, period doublings and Neimark–Sacker points of
    orbits) located and labelled.

    Args:
        parameter: the ratio continued in; its own keyword (`speed_ratio` or
            `length_ratio`) must stay 1, the other ratio's is held fixed.
        at, to: the ratio at the start and the end (each 0.01 to 100, different).
        model: ``"3d"`` or ``"2d"``.
        speed_ratio, length_ratio: the other ratio (each 0.01 to 100).
        orbit: continue the orbit through the start (start it at a ratio ≠ 1,
            where orbits are isolated); period: its period guess (None: the first
            return of the motion near its start).
        max_points (default 400), step (the first arclength step, default 0.005),
            max_step (the largest, default 0.05).

    Returns:
        A :class:`ParameterBranch`. For identical swimmers the equilibria come in
        families, so a branch through 1 has a branch point there.
    """
    p = _parameter(parameter)
    u, lam = ratios(speed_ratio, length_ratio)
    mine, other = (u, lam) if p == "speed_ratio" else (lam, u)
    if mine != 1.0:
        raise ValueError(f"{p} = {mine!r} conflicts with parameter={p!r}: the continued ratio runs from at to to")
    o = {
        "parameter": p.replace("_", "-"),
        "start": [scalar("dx", dx), scalar("dy", dy), scalar("dtheta", dtheta)],
        "at": scalar("at", at),
        "to": scalar("to", to),
        "other": other,
        "orbit": flag("orbit", orbit),
        "period": None if period is None else scalar("period", period),
        "max_points": whole("max_points", max_points),
        "step": scalar("step", step),
        "max_step": scalar("max_step", max_step),
    }
    d = _core.continue_pair(model_name(model), o)
    return _branch(d, p, other)


def _branch(d: dict, parameter: str, other: float) -> ParameterBranch:
    b = d["branch"]
    ps = b["points"]
    m = len(ps)
    orbit = d["options"]["orbit"]
    special = []
    for i, x in enumerate(ps):
        s = x["special"]
        if s is not None:
            special.append(
                {
                    "index": i,
                    "kind": s["kind"],
                    "value": x["parameter"],
                    "state": np.asarray(x["x"], dtype=np.float64),
                    "residual": s["residual"],
                    "omega": s["omega"],
                    "first_lyapunov": s["first_lyapunov"],
                }
            )
    return ParameterBranch(
        parameter=parameter,
        values=np.array([x["parameter"] for x in ps], dtype=np.float64),
        states=np.array([x["x"] for x in ps], dtype=np.float64).reshape(m, 3),
        arclength=np.array([x["s"] for x in ps], dtype=np.float64),
        unstable=np.array([x["unstable"] for x in ps], dtype=np.int64),
        stability=["stable" if x["unstable"] == 0 else "unstable" for x in ps],
        labels=["" if x["special"] is None else x["special"]["kind"] for x in ps],
        special=special,
        eigenvalues=None if orbit else np.array([complex_array(x["eigenvalues"]) for x in ps]).reshape(m, -1),
        periods=np.array([x["period"] for x in ps], dtype=np.float64) if orbit else None,
        multipliers=np.array([complex_array(x["multipliers"]) for x in ps]).reshape(m, -1) if orbit else None,
        stop=d["stop"],
        model=d["model"],
        other=other,
        stability_changes=b["stability_changes"],
        rejected=b["rejected"],
        report=d,
    )
