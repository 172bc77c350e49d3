"""The pair studies: relative equilibria and the cohesion boundary (the Δθ = 0 locus,
paper eqs. 13–14); the heteroclinic connections (paper §III.B, Fig. 11b) are in
:mod:`cohesion.connections`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import complex_array, identical, model_name, ratios, scalar, short_repr
from .connections import Connection, Heteroclinic, heteroclinic
from .unequal import CohesionEdge, edge, search

__all__ = [
    "Boundary",
    "Branch",
    "CohesionEdge",
    "Connection",
    "Equilibrium",
    "Heteroclinic",
    "boundary",
    "equilibria",
    "heteroclinic",
]


@dataclass(frozen=True, eq=False)
class Equilibrium:
    """A relative equilibrium F(q) = 0 of the reduced pair.

    Attributes:
        kind: ``"facing"``, ``"facing_away"``, ``"inline"``, ``"boundary"``,
            ``"boundary_branch_point"``, ``"boundary_axis_crossing"`` or ``"other"``.
        state: (3,) array (Δx, Δy, Δθ).
        eigenvalues: (3,) complex array of ∂F/∂q, by decreasing real part.
        stability: the stability class of the non-zero eigenvalues.
        zero_eigenvalues, isolated, overlapping, residual (|F|), note.
    """

    kind: str
    state: np.ndarray
    eigenvalues: np.ndarray
    stability: str
    zero_eigenvalues: int
    isolated: bool
    overlapping: bool
    residual: float
    note: str = field(repr=False, default="")

    def __repr__(self) -> str:
        return short_repr(self, ["kind", "state", "eigenvalues", "stability"])


def equilibria(*, model: str = "3d", speed_ratio: float = 1.0, length_ratio: float = 1.0, **search_options: Any) -> list:
    """Every relative equilibrium found for `model`: the isolated ones (Newton from a
    grid of starts) and representatives of the continua (the in-line family and the
    Δθ = 0 locus with its branch points), each with its eigenvalues.

    Unequal swimmers (swimmer 2's `speed_ratio` u = U₂/U₁ or `length_ratio`
    λ = ℓ₂/ℓ₁ other than 1, each 0.01 to 100; the 3d or 2d model): the isolated
    roots of the complete search in the box (``cohesion equilibria
    --speed-ratio``), kinds ``facing``, ``facing_away``, ``inline`` or ``other``.
    **search_options are that search's (unequal swimmers only): dx_max and dy_max
    (the box, defaults 5 and 5), seeds (starts in Δx, Δy, Δθ, default
    ``[21, 21, 12]``), tol (default 1e-12), max_iter (default 60), refine (the check
    on the grid refined by 2, default True), and the rest of
    ``SearchOptions``."""
    model = model_name(model)
    u, lam = ratios(speed_ratio, length_ratio)
    if identical(u, lam):
        if search_options:
            name = sorted(search_options)[0]
            raise ValueError(
                f"{name}: the search options are for unequal swimmers (speed_ratio or length_ratio other than 1); identical swimmers get the symmetric sets"
            )
        found = _core.equilibria(model)
    else:
        found, _ = search(model, u, lam, search_options)
    out = []
    for e in found:
        out.append(
            Equilibrium(
                kind=e["kind"],
                state=np.asarray(e["state"], dtype=np.float64),
                eigenvalues=complex_array(e["eigenvalues"]),
                stability=e["stability"],
                zero_eigenvalues=e["zero_eigenvalues"],
                isolated=e["isolated"],
                overlapping=e["overlapping"],
                residual=e["residual"],
                note=e["note"],
            )
        )
    return out


@dataclass(frozen=True, eq=False)
class Branch:
    """One branch of the cohesion boundary.

    Attributes:
        name: the quadrant it ends in, ``"I"`` (Δx > 0, Δy > 0) to ``"IV"``.
        points: (m, 3) array of states (Δx, Δy, Δθ = 0) along the branch, from its start.
        arclength: (m,) arclength from the start.
        eigenvalues: (m, 3) complex eigenvalues of ∂F/∂q at each point.
        stability: (m,) list of stability classes.
        start: (Δx, Δy) it starts from; start_kind: ``"branch_point"`` or ``"axis_crossing"``.
        end_slope: |Δy|/|Δx| at the last point; end_separation: its distance.
        special: folds and branch points met, (Δx, Δy); stop: why it ended.
    """

    name: str
    points: np.ndarray
    arclength: np.ndarray
    eigenvalues: np.ndarray
    stability: list
    start: tuple
    start_kind: str
    end_slope: float
    end_separation: float
    special: list
    stop: Any

    def __repr__(self) -> str:
        return short_repr(self, ["name", "points", "start", "start_kind", "end_slope"])


@dataclass(frozen=True, eq=False)
class Boundary:
    """The cohesion boundary: a sequence of :class:`Branch` (iterate, index, len)
    with the branch points on the co-linear line, (0, ±y*), the crossings of the
    side-by-side axis, (±x*, 0), and the paper's far-field slope (1/2 in 3D, 1/√3
    in 2D)."""

    branches: list
    branch_points: list
    axis_crossings: list
    paper_slope: float
    model: str = "3d"

    def __iter__(self):
        return iter(self.branches)

    def __len__(self) -> int:
        return len(self.branches)

    def __getitem__(self, k):
        if isinstance(k, str):
            for b in self.branches:
                if b.name == k:
                    return b
            raise KeyError(k)
        return self.branches[k]


def _branch(b: dict) -> Branch:
    p = b["points"]
    return Branch(
        name=b["name"],
        points=np.array([[x["dx"], x["dy"], 0.0] for x in p], dtype=np.float64).reshape(-1, 3),
        arclength=np.array([x["arclength"] for x in p], dtype=np.float64),
        eigenvalues=np.array([complex_array(x["eigenvalues"]) for x in p]).reshape(len(p), -1),
        stability=[x["stability"] for x in p],
        start=tuple(b["start"]),
        start_kind=b["start_kind"],
        end_slope=b["end_slope"],
        end_separation=b["end_separation"],
        special=[tuple(s) for s in b["special"]],
        stop=b["stop"],
    )


def boundary(
    *,
    model: str = "3d",
    max_separation: float = 50.0,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
    edge_dy: Optional[Any] = None,
    edge_tol: float = 1e-6,
) -> Any:
    """The locus of relative equilibria at Δθ = 0 (the cohesion boundary, paper eqs.
    13–14) by pseudo-arclength continuation from its branch points, each branch
    continued until |Δy| reaches `max_separation` (body lengths, above 1).
    `model`: ``"3d"``, ``"2d"`` or ``"ring"`` (the rings' locus starts from its
    crossings of the side-by-side axis). Returns a :class:`Boundary`.

    Unequal swimmers (swimmer 2's `speed_ratio` u = U₂/U₁ or `length_ratio`
    λ = ℓ₂/ℓ₁ other than 1, each 0.01 to 100; the 3d or 2d model), whose Δθ = 0
    curve is no set of equilibria: the edge of the cohesive set of the Δθ = 0
    diagram by bisection on the classifier (``cohesion boundary --speed-ratio``),
    a :class:`CohesionEdge`, at the Δy values `edge_dy` (an array-like; None: the
    CLI's ``0.5:3:6``), scanned in Δx out to `max_separation`, to a bracket of
    width `edge_tol`."""
    model = model_name(model)
    u, lam = ratios(speed_ratio, length_ratio)
    if not identical(u, lam):
        return edge(model, u, lam, max_separation, edge_dy, edge_tol)
    if edge_dy is not None:
        raise ValueError("edge_dy is for unequal swimmers (speed_ratio or length_ratio other than 1)")
    d = _core.boundary(model, {"max_separation": scalar("max_separation", max_separation)})
    return Boundary(
        branches=[_branch(b) for b in d["branches"]],
        branch_points=[tuple(p) for p in d["branch_points"]],
        axis_crossings=[tuple(p) for p in d["axis_crossings"]],
        paper_slope=d["paper_slope"],
        model=model,
    )
