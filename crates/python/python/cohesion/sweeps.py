"""Phase diagrams of the planar pair: the classifier over a grid (paper Figs. 9, 13,
16, 17), in parallel in Rust with the GIL released."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from . import _core
from ._common import flag, model_name, ProgressArg, ratios, reporter, scalar, threads_arg, vector, whole
from ._options import ClassifyOptions, Unpack

#: The class names in code order: ``PhaseDiagram.codes == k`` is class
#: ``CLASS_NAMES[k]``; the last, ``"error"``, marks a point whose classification failed.
CLASS_NAMES: list = list(_core.class_names())


def axis(start: float, stop: float, count: int) -> np.ndarray:
    """The CLI's grid axis ``start:stop:count``, computed by the library with the
    same bits: x_k = start + (stop − start)·k/(count − 1) in the lower half and
    x_k = stop − (stop − start)·(count − 1 − k)/(count − 1) in the upper half, so
    that an axis symmetric about 0 is exactly symmetric (``numpy.linspace`` may
    differ in the last bit, which can move a point across a class boundary). As in
    the CLI, the bounds are finite, not reversed, the values distinct, and one value
    needs start = stop."""
    return _core.axis(scalar("start", start), scalar("stop", stop), whole("count", count))


class _Classes:
    """What a classified grid answers: masks, fractions and counts of its classes."""

    codes: np.ndarray
    names: list

    def mask(self, name: str) -> np.ndarray:
        """Boolean array: where the class is `name`."""
        if name not in self.names:
            raise ValueError(f"name must be a class name ({', '.join(self.names)}), got {name!r}")
        return self.codes == self.names.index(name)

    def fraction(self, name: str) -> float:
        """The fraction of the grid's points of class `name`."""
        return float(np.count_nonzero(self.mask(name))) / self.codes.size

    def counts(self) -> dict:
        """Class name → number of points, for the classes present."""
        values, n = np.unique(self.codes, return_counts=True)
        return {self.names[v]: int(c) for v, c in zip(values, n)}

    def classes(self) -> np.ndarray:
        """The class names as an array of str of the codes' shape."""
        return np.asarray(self.names, dtype=object)[self.codes]


@dataclass(frozen=True, eq=False)
class PhaseDiagram(_Classes):
    """A classified grid.

    Attributes:
        codes: int16 array of shape (len(dtheta), len(dy), len(dx)), squeezed to
            (len(dy), len(dx)) for one Δθ: index into :attr:`names`.
        names: code → class name (``cohesion.CLASS_NAMES``).
        periods: float array of the codes' shape, the period (ℓ/U) of periodic
            motions, NaN elsewhere.
        t_event: float array, the time of the deciding event, NaN where none.
        dx, dy, dtheta: the axes (body lengths, radians).
        errors: flat index → message, for points whose classification failed
            (code ``names.index("error")``).
        model: the model.
    """

    codes: np.ndarray
    names: list
    periods: np.ndarray
    t_event: np.ndarray
    dx: np.ndarray
    dy: np.ndarray
    dtheta: np.ndarray
    errors: dict = field(default_factory=dict)
    model: str = "3d"

    def __repr__(self) -> str:
        return f"PhaseDiagram(model={self.model!r}, shape={self.codes.shape}, counts={self.counts()})"


def phase(
    dx: Any,
    dy: Any,
    dtheta: Any = 0.0,
    *,
    model: str = "3d",
    threads: Optional[int] = None,
    progress: ProgressArg = False,
    symmetry: bool = True,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
    **options: Unpack[ClassifyOptions],
) -> PhaseDiagram:
    """Classifies every configuration of the grid dx × dy × dtheta (a phase diagram).

    Args:
        dx, dy: 1-D array-likes of Δx and Δy values (body lengths); any values, not
            only evenly spaced (:func:`cohesion.axis` gives the CLI's grid exactly).
        dtheta: one Δθ or a 1-D array-like of them (radians).
        model: ``"3d"``, ``"2d"`` or ``"ring"``.
        threads: worker threads (None: one per core).
        progress: True for a progress line on stderr, or a callable
            ``progress(done, total)`` called every half second.
        symmetry: classify one configuration of each symmetry orbit of the grid
            (the mirror (Δx, Δy, Δθ) → (−Δx, Δy, −Δθ) and, at Δθ = 0, Δy → −Δy) and
            fill the others from it, exactly; False classifies every point. Images
            are found by exact equality, as :func:`cohesion.axis` gives them.
            Unequal swimmers keep the mirror only (the exchange of the swimmers is
            no symmetry of theirs).
        speed_ratio, length_ratio: swimmer 2's speed u = U₂/U₁ and length
            λ = ℓ₂/ℓ₁, each 0.01 to 100, as for :func:`cohesion.classify`.
        **options: the classifier's thresholds, as for :func:`cohesion.classify`.

    Returns:
        A :class:`PhaseDiagram` whose ``codes[i, j, k]`` is the class at
        (dtheta[i], dy[j], dx[k]) (rows are Δy, columns Δx, as an image).

    Ctrl-C stops the sweep between points and raises KeyboardInterrupt.
    """
    xs, ys, ts = vector("dx", dx), vector("dy", dy), vector("dtheta", dtheta)
    model = model_name(model)
    u, lam = ratios(speed_ratio, length_ratio)
    d = _core.phase(
        model, xs, ys, ts, threads_arg(threads), reporter("phase", progress), options,
        flag("symmetry", symmetry), u, lam,
    )
    shape = (ts.size, ys.size, xs.size)

    def grid(a: np.ndarray) -> np.ndarray:
        a = a.reshape(shape)
        return a[0] if ts.size == 1 else a

    return PhaseDiagram(
        codes=grid(d["codes"]),
        names=list(CLASS_NAMES),
        periods=grid(d["periods"]),
        t_event=grid(d["t_event"]),
        dx=xs,
        dy=ys,
        dtheta=ts,
        errors=dict(d["errors"]),
        model=model,
    )


@dataclass(frozen=True, eq=False)
class NonPlanarDiagram(_Classes):
    """A classified grid of non-planar configurations (paper §III.D).

    Attributes:
        codes: int16 array over the axes given as arrays, in the order of
            :attr:`axes` (a subset of ``("dbeta_deg", "dalpha_deg", "dz", "dy",
            "dx")``: an argument given as one number is not an axis).
        names, periods, t_event, errors: as for :class:`PhaseDiagram`.
        dx, dy, dz, dalpha_deg, dbeta_deg: the values (body lengths, degrees).
    """

    codes: np.ndarray
    names: list
    periods: np.ndarray
    t_event: np.ndarray
    axes: tuple
    dx: np.ndarray
    dy: np.ndarray
    dz: np.ndarray
    dalpha_deg: np.ndarray
    dbeta_deg: np.ndarray
    errors: dict = field(default_factory=dict)

    def __repr__(self) -> str:
        return f"NonPlanarDiagram(axes={self.axes}, shape={self.codes.shape}, counts={self.counts()})"


def phase_nonplanar(
    dx: Any,
    dy: Any,
    dz: Any = 0.0,
    dalpha_deg: Any = 0.0,
    dbeta_deg: Any = 0.0,
    *,
    threads: Optional[int] = None,
    progress: ProgressArg = False,
    **options: Unpack[ClassifyOptions],
) -> NonPlanarDiagram:
    """Classifies every non-planar configuration of the product of the values (the
    3d model, paper §III.D: swimmer 1 along +x, swimmer 2's centre at (dx, dy, dz)
    in body lengths, n₂ = R_z(Δα) R_y(Δβ) n₁ with the angles in degrees). Each
    argument is one number or a 1-D array-like; the arrays are the axes of the
    result (:attr:`NonPlanarDiagram.axes`). Classes: relative-periodic,
    complex-relative-periodic, quasi-periodic, bounded, collision, divergence,
    undetermined, and the planar classes where the start is planar.

    Args:
        dx, dy, dz: swimmer 2's centre (body lengths), each a number or values.
        dalpha_deg, dbeta_deg: the rotations Δα about z and Δβ about y (degrees),
            each a number or values.
        threads, progress, **options: as for :func:`phase`.
    """
    given = {"dbeta_deg": dbeta_deg, "dalpha_deg": dalpha_deg, "dz": dz, "dy": dy, "dx": dx}
    v = {k: vector(k, a) for k, a in given.items()}
    d = _core.phase_nonplanar(
        v["dx"], v["dy"], v["dz"], v["dalpha_deg"], v["dbeta_deg"], threads_arg(threads), reporter("phase", progress), options
    )
    axes = tuple(k for k, a in given.items() if np.ndim(a) > 0)
    shape = tuple(v[k].size for k in given)
    keep = tuple(v[k].size for k in axes)

    def grid(a: np.ndarray) -> np.ndarray:
        return a.reshape(shape).reshape(keep)

    return NonPlanarDiagram(
        codes=grid(d["codes"]),
        names=list(CLASS_NAMES),
        periods=grid(d["periods"]),
        t_event=grid(d["t_event"]),
        axes=axes,
        errors=dict(d["errors"]),
        **v,
    )

