"""Helpers shared by the modules of the package: argument checks, progress lines,
complex arrays, short reprs. Not part of the public API."""

from __future__ import annotations

import sys
import time
from typing import Any, Callable, Optional, Union

import numpy as np

from . import _core

ProgressArg = Union[bool, Callable[[int, int], Any], None]


def model_name(model: Any) -> str:
    """`model` as the library spells it (``"3d"``, ``"2d"``, ``"ring"``; the parse is
    case-blind, as the CLI's)."""
    if not isinstance(model, str):
        raise ValueError(f'model must be "3d", "2d" or "ring", got {model!r}')
    return model.lower()


def flag(name: str, value: Any) -> bool:
    """`value` if it is True or False."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def whole(name: str, value: Any, least: int = 0) -> int:
    """`value` if it is a whole number (an int, or anything with ``__index__``) of at
    least `least` and at most 2⁶³ − 1."""
    if isinstance(value, (bool, np.bool_)) or not hasattr(value, "__index__"):
        raise ValueError(f"{name} must be a whole number, got {value!r}")
    v = int(value.__index__())
    if not least <= v < 2**63:
        raise ValueError(f"{name} must be a whole number, at least {least}, got {v}")
    return v


def paper(dx: Any, dy: Any, dz: Any, dalpha_deg: Any, dbeta_deg: Any) -> list:
    """The paper's five non-planar parameters as floats (body lengths, degrees)."""
    names = ("dx", "dy", "dz", "dalpha_deg", "dbeta_deg")
    return [scalar(n, v) for n, v in zip(names, (dx, dy, dz, dalpha_deg, dbeta_deg))]


def scalar(name: str, value: Any) -> float:
    """`value` as a float (a real number, not a bool or a string), or a ValueError
    naming `name`."""
    if isinstance(value, (bool, np.bool_, str, bytes)) or np.iscomplexobj(value):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    return x


def _real(name: str, values: Any) -> np.ndarray:
    """`values` as a float64 array, refusing what is not real numbers (strings,
    None, complex, objects) rather than converting it."""
    a = np.asarray(values)
    if a.dtype.kind not in "biuf" or a.dtype.kind == "b":
        raise ValueError(f"{name} must be real numbers, got {values!r}")
    return np.ascontiguousarray(a, dtype=np.float64)


def vector(name: str, values: Any) -> np.ndarray:
    """A 1-D float64 array of `values` (a scalar counts as one value)."""
    a = np.atleast_1d(_real(name, values))
    if a.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got an array of shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"{name} must have at least one value")
    return a


def rows(name: str, values: Any) -> np.ndarray:
    """An (N, d) float64 array with d = 2 or 3."""
    a = _real(name, values)
    if a.ndim != 2 or a.shape[1] not in (2, 3) or a.shape[0] == 0:
        raise ValueError(f"{name} must be an (N, 2) or (N, 3) array, got shape {a.shape}")
    return a


def complex_array(pairs: Any) -> np.ndarray:
    """[[re, im], ...] as a complex128 array."""
    a = np.asarray(pairs, dtype=np.float64).reshape(-1, 2)
    return a[:, 0] + 1j * a[:, 1]



def threads_arg(threads: Any) -> Optional[int]:
    """`threads` checked: None (one per core) or a whole number from 1 to 64 per core."""
    if threads is None:
        return None
    if isinstance(threads, (bool, np.bool_)) or not hasattr(threads, "__index__"):
        raise ValueError(f"threads must be a whole number or None, got {threads!r}")
    threads = int(threads.__index__())
    # The library's limit and messages (cohesion_studies::sweep::SweepOptions::validate).
    if threads < 1:
        raise ValueError(f"threads must be at least 1, got {threads}")
    if threads > _core.max_threads():
        raise ValueError(f"threads must be at most {_core.max_threads()} (64 per core), got {threads}")
    return threads


def reporter(what: str, progress: ProgressArg) -> Optional[Callable[[int, int], None]]:
    """The callback of `progress`: None (quiet), a line on sys.stderr that is
    rewritten in place (True), or the caller's own `callable(done, total)`."""
    if progress is None or progress is False:
        return None
    if callable(progress):
        return progress
    if progress is not True:
        raise ValueError(f"progress must be True, False or a callable(done, total), got {progress!r}")
    start = time.monotonic()
    ended = []

    def line(done: int, total: int) -> None:
        if ended:
            return
        elapsed = time.monotonic() - start
        left = ""
        if 0 < done < total:
            left = f", about {_clock(elapsed * (total - done) / done)} left"
        pct = 100.0 * done / total if total else 100.0
        end = "\n" if total and done >= total else ""
        if end:
            ended.append(True)
        sys.stderr.write(
            f"\r{what}: {done}/{total} ({pct:.0f} %), {_clock(elapsed)} elapsed{left}   {end}"
        )
        sys.stderr.flush()

    return line


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


def short_repr(obj: Any, fields: list[str]) -> str:
    """`Name(a=..., b=...)` with arrays shown by shape."""
    parts = []
    for f in fields:
        v = getattr(obj, f)
        if isinstance(v, np.ndarray) and v.size <= 6:
            parts.append(f"{f}={np.array2string(v, precision=10, separator=', ')}")
        elif isinstance(v, np.ndarray):
            parts.append(f"{f}=<array {v.dtype} {v.shape}>")
        elif isinstance(v, float):
            parts.append(f"{f}={v:.10g}")
        else:
            parts.append(f"{f}={v!r}")
    return f"{type(obj).__name__}({', '.join(parts)})"


def ratios(speed_ratio: Any, length_ratio: Any) -> tuple:
    """Swimmer 2's speed ratio u = U₂/U₁ and length ratio λ = ℓ₂/ℓ₁ as floats (the
    range, 0.01 to 100, is the library's check, which names the keyword)."""
    return scalar("speed_ratio", speed_ratio), scalar("length_ratio", length_ratio)


def identical(u: float, lam: float) -> bool:
    """Whether the ratios are those of identical swimmers (both exactly 1)."""
    return u == 1.0 and lam == 1.0
