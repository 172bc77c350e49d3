"""Heteroclinic connections between the pair's relative equilibria (paper §III.B,
Fig. 11b): the source's unstable manifold shot onto the target's stable one."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from . import _core
from ._common import model_name, scalar, short_repr


@dataclass(frozen=True, eq=False)
class Connection:
    """One branch of the source's unstable manifold.

    Attributes:
        outcome: ``"connection"``, ``"collision"``, ``"divergence"`` or ``"undetermined"``.
        source: (3,) the source equilibrium; target: (3,) the refined target or None.
        side: +1 or −1, the side of the unstable eigenvector.
        path: (k, 3) the path (Δx, Δy, Δθ).
        time, residual, error_estimate, length, end_distance: of a connection (else None).
        details: every field of the library's record.
    """

    outcome: str
    source: np.ndarray
    target: Optional[np.ndarray]
    side: float
    path: np.ndarray
    time: Optional[float]
    residual: Optional[float]
    error_estimate: Optional[float]
    details: dict = field(repr=False, default_factory=dict)

    def __repr__(self) -> str:
        return short_repr(self, ["outcome", "side", "path", "time", "residual"])


@dataclass(frozen=True, eq=False)
class Heteroclinic:
    """The connections from a source equilibrium: :attr:`branches` (sides +1 and −1),
    the `curve` the source lies on (``"boundary"`` or ``"in-line"``), and with
    ``family=n`` the `family` of connections as the source moves (a list of
    ``{"source_dy", "sides"}``) and where it ends (`family_ends_at_source_dy`)."""

    branches: list
    curve: str
    family: Optional[list]
    family_ends_at_source_dy: Optional[float]
    model: str = "3d"


def heteroclinic(dy: float, *, model: str = "3d", curve: Optional[str] = None, family: Optional[int] = None) -> Heteroclinic:
    """The heteroclinic connections from the saddle equilibrium at Δy = `dy` on
    branch I of the boundary (or on the in-line line, ``curve="in-line"``: the
    rings), along both branches of its unstable manifold, refined by shooting onto
    the target's stable manifold (Beyn 1990). With `family` (steps), also the
    family of connections as the source moves down its curve. `model`: ``"3d"``,
    ``"2d"`` or ``"ring"``; `curve`: ``"boundary"``, ``"in-line"`` or None (the
    one with a saddle at `dy`, the boundary first)."""
    o = {"dy": scalar("dy", dy), "curve": curve, "family": family}
    model = model_name(model)
    d = _core.heteroclinic(model, o)
    conns = []
    for c in d["branches"]:
        conns.append(
            Connection(
                outcome=c["outcome"],
                source=np.asarray(c["from"], dtype=np.float64),
                target=None if c["to"] is None else np.asarray(c["to"], dtype=np.float64),
                side=c["side"],
                path=np.asarray(c["path"], dtype=np.float64).reshape(-1, 3),
                time=c["time"],
                residual=c["residual"],
                error_estimate=c["error_estimate"],
                details=c,
            )
        )
    return Heteroclinic(
        branches=conns,
        curve=d["curve"],
        family=d["family"],
        family_ends_at_source_dy=d["family_ends_at_source_dy"],
        model=model,
    )
