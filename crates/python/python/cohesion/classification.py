"""The motion classifier of one configuration (paper §III; `docs/classifier.md`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from . import _core
from ._common import model_name, paper, ratios, scalar, short_repr
from ._options import ClassifyOptions, Unpack

_EVIDENCE = (
    "crossings",
    "windings",
    "rotation",
    "translation",
    "self_intersections",
    "heading_reversals",
    "mutual_crossings",
    "residual",
    "evaluations",
)
_NONPLANAR_EVIDENCE = (
    "planar",
    "returns",
    "frequencies",
    "rotation_number",
    "roughness",
    "lab_rotation_per_return",
    "lab_rotation_rate",
    "section_points",
    "separation_range",
    "evaluations",
)


@dataclass(frozen=True)
class Classification:
    """The class of a motion with its evidence.

    Attributes:
        motion: the class name, as the CLI writes it (``"braid"``,
            ``"complex-orbit"``, ``"collision"``, ... ; ``cohesion.CLASS_NAMES``).
        period: period of the relative periodic orbit (units of ℓ/U), or None.
        t_event: time of the deciding event (collision, divergence, the second
            crossing of the reversor's fixed set, convergence), or None.
        reason: a one-line explanation.
        evidence: the rest of the classifier's evidence (crossing times, winding
            numbers, heading change per period in radians, translation per period in
            body lengths, self-intersections, heading reversals, mutual crossings,
            |F(q0)|, field evaluations; non-planar: returns, frequencies, rotation
            number, ...).
        model: the model (``"3d"``, ``"2d"``, ``"ring"``).
        state: the planar configuration (dx, dy, dtheta) classified; empty for a
            non-planar one, whose ``configuration`` has the paper's parameters
            (``paper_parameters``, degrees) and the body-frame lift (``body_state``).
        configuration: the fields that say what was classified, as the CLI writes
            them (``state``; or ``paper_parameters`` and ``body_state``).
    """

    motion: str
    period: Optional[float]
    t_event: Optional[float]
    reason: str
    evidence: dict = field(repr=False)
    model: str = "3d"
    state: tuple = ()
    configuration: dict = field(repr=False, default_factory=dict)

    @property
    def cohesive(self) -> bool:
        """Whether the pair stays together (the library's cohesive classes)."""
        return self.motion in _COHESIVE

    def to_dict(self) -> dict:
        """Everything as a plain dict: the fields of the CLI's ``classify --json``."""
        d = {"class": self.motion, "t_event": self.t_event, "period": self.period}
        d.update(self.evidence)
        d.update(reason=self.reason, model=self.model)
        d.update(self.configuration)
        return d

    def __repr__(self) -> str:
        return short_repr(self, ["motion", "period", "t_event", "reason"])


_COHESIVE = frozenset(_core.cohesive_classes())


def _evidence(d: dict, keys: tuple) -> dict:
    """The evidence fields of `d`, with the ``cycle`` of an unequal pair's periodic
    class where there is one."""
    e = {k: d.get(k) for k in keys}
    if d.get("cycle") is not None:
        e["cycle"] = d["cycle"]
    return e


def _of(d: dict, keys: tuple, model: str, state: tuple, configuration: dict) -> Classification:
    return Classification(
        motion=d["class"],
        period=d.get("period"),
        t_event=d.get("t_event"),
        reason=d["reason"],
        evidence=_evidence(d, keys),
        model=model,
        state=state,
        configuration=configuration,
    )


def classify(
    dx: float,
    dy: float,
    dtheta: float,
    *,
    model: str = "3d",
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
    **options: Unpack[ClassifyOptions],
) -> Classification:
    """Classifies the motion of a planar pair (paper §III).

    Args:
        dx, dy: swimmer 2's centre in swimmer 1's body frame (swimmer 1 at the
            origin heading along +y), in body lengths ℓ.
        dtheta: swimmer 2's heading relative to swimmer 1's, radians.
        model: ``"3d"`` (kernel r/|r|³), ``"2d"`` (r/|r|²) or ``"ring"`` (vortex rings).
        speed_ratio, length_ratio: swimmer 2's speed u = U₂/U₁ and length
            λ = ℓ₂/ℓ₁ relative to swimmer 1's, each 0.01 to 100 (1: identical
            swimmers; other than 1: the 3d or 2d model, the section method of
            ``docs/classifier.md``, "Unequal swimmers").
        **options: the classifier's thresholds (``cohesion.defaults("classify")``):
            equilibrium_tol (|F| of a relative equilibrium, default 1e-9),
            divergence_radius (ℓ, default 10), divergence_factor (on the initial
            separation, default 3), rotation_tol (radians per period, default 1e-6),
            t_max (ℓ/U, default 1000), rtol (integration, default 1e-10),
            charge_contact and body_contact (ℓ, defaults 0.05 and 0.01:
            collision), samples_per_period (lab-frame evidence, default 256).

    Returns:
        A :class:`Classification`.

    Raises:
        ValueError: a bad value (with the CLI's message), or a start in contact.
        RuntimeError: the integration failed.
    """
    q = (scalar("dx", dx), scalar("dy", dy), scalar("dtheta", dtheta))
    model = model_name(model)
    u, lam = ratios(speed_ratio, length_ratio)
    d = _core.classify(model, list(q), options, u, lam)
    configuration = {"state": list(q)}
    if not (u == 1.0 and lam == 1.0):
        configuration["pair"] = {"speed_ratio": u, "length_ratio": lam}
    return _of(d, _EVIDENCE, model, q, configuration)


def classify_nonplanar(
    dx: float, dy: float, dz: float, dalpha_deg: float, dbeta_deg: float, *, model: str = "3d", **options: Unpack[ClassifyOptions]
) -> Classification:
    """Classifies the motion of a non-planar pair in the paper's convention (§III.D):
    swimmer 1 at the origin along +x, swimmer 2's centre at (dx, dy, dz) in body
    lengths, its orientation n₂ = R_z(Δα) R_y(Δβ) n₁ with the angles `dalpha_deg`
    and `dbeta_deg` in degrees.
    Classes: relative-periodic, complex-relative-periodic, quasi-periodic, bounded,
    collision, divergence, undetermined (or a planar class for a planar start).
    Options as for :func:`classify`; the model must be ``"3d"``."""
    p = paper(dx, dy, dz, dalpha_deg, dbeta_deg)
    model = model_name(model)
    d = _core.classify_nonplanar(model, p, options)
    configuration = {"paper_parameters": d["paper_parameters"], "body_state": list(d["body_state"])}
    return _of(d, _NONPLANAR_EVIDENCE, model, (), configuration)
