"""The in-line speed of a co-linear pair (paper Figs. 7 and 12)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from ._common import model_name, scalar


@dataclass(frozen=True, eq=False)
class SpeedCurve:
    """The speed v of two swimmers in line, one behind the other, against their
    separation: (k,) arrays ``dy`` (body lengths), ``speed`` (units of U), and the
    paper's asymptotes of v − 1: ``near`` (near contact; NaN for rings) and ``far``
    (far field)."""

    dy: np.ndarray
    speed: np.ndarray
    near: np.ndarray
    far: np.ndarray
    model: str = "3d"


def speed(*, model: str = "3d", min_separation: float = 1.001, max_separation: float = 100.0, points: int = 200) -> SpeedCurve:
    """The in-line speed at `points` separations from `min_separation` (above 1) to
    `max_separation` (body lengths), with the paper's asymptotes; `model`: ``"3d"``,
    ``"2d"`` or ``"ring"``."""
    o = {"min_separation": scalar("min_separation", min_separation), "max_separation": scalar("max_separation", max_separation), "points": points}
    model = model_name(model)
    s = _core.speed(model, o)["samples"]

    def col(key: str) -> np.ndarray:
        return np.array([np.nan if x[key] is None else x[key] for x in s], dtype=np.float64)

    return SpeedCurve(dy=col("dy"), speed=col("speed"), near=col("near"), far=col("far"), model=model)
