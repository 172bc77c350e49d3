"""The in-line speed of a co-linear pair (paper Figs. 7 and 12)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from . import _core
from ._common import model_name, scalar


@dataclass(frozen=True, eq=False)
class SpeedCurve:
    """The speed v of two swimmers in line, one behind the other, against their
    separation: (k,) arrays ``dy`` (body lengths), ``speed`` (units of U; swimmer 1's,
    behind), and the paper's asymptotes of v − 1: ``near`` (near contact; NaN for
    rings) and ``far`` (far field). Unequal swimmers: ``speed_2`` is swimmer 2's
    speed (ahead), and the separation grows at ``speed_2 - speed``; ``None`` for
    identical swimmers."""

    dy: np.ndarray
    speed: np.ndarray
    near: np.ndarray
    far: np.ndarray
    model: str = "3d"
    speed_2: Optional[np.ndarray] = None


def speed(
    *,
    model: str = "3d",
    min_separation: Optional[float] = None,
    max_separation: float = 100.0,
    points: int = 200,
    speed_ratio: float = 1.0,
    length_ratio: float = 1.0,
) -> SpeedCurve:
    """The in-line speed at `points` separations from `min_separation` (above contact,
    (1 + λ)/2; default 1.001, or 0.001 beyond contact for a longer swimmer 2) to
    `max_separation` (body lengths), with the paper's asymptotes; `model`: ``"3d"``,
    ``"2d"`` or ``"ring"``; swimmer 2 (ahead) has `speed_ratio` and `length_ratio`."""
    lr = scalar("length_ratio", length_ratio)
    if min_separation is None:
        min_separation = max(1.001, 0.5 * (1.0 + lr) + 0.001)
    o = {"min_separation": scalar("min_separation", min_separation), "max_separation": scalar("max_separation", max_separation), "points": points}
    model = model_name(model)
    s = _core.speed(model, o, scalar("speed_ratio", speed_ratio), lr)["samples"]

    def col(key: str) -> np.ndarray:
        return np.array([np.nan if x.get(key) is None else x[key] for x in s], dtype=np.float64)

    unequal = bool(s) and s[0].get("speed_2") is not None
    return SpeedCurve(
        dy=col("dy"),
        speed=col("speed"),
        near=col("near"),
        far=col("far"),
        model=model,
        speed_2=col("speed_2") if unequal else None,
    )
