"""Shared fixtures and helpers of the pytest suite of `cohesion`.

The expected values of the tests come from outside the code under test: the paper
(Mabrouk & Floryan, /work/shared/paper), closed forms written here, symmetries, the
CLI on the same inputs, or independent computations (finite differences, the
reduced field written here from docs/model.md). Helpers that compute such values
live here so that every test file uses the same, separately checked, formulas.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

#: The workspace root (crates/python/tests/conftest.py → the repository).
REPO = Path(__file__).resolve().parents[3]


# --------------------------------------------------------------------------- CLI


def _cli_path() -> Path:
    env = os.environ.get("COHESION_CLI")
    return Path(env) if env else REPO / "target" / "release" / "cohesion"


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `cohesion` binary ($COHESION_CLI, default <repo>/target/release/cohesion)."""
    p = _cli_path()
    if not (p.is_file() and os.access(p, os.X_OK)):
        if os.environ.get("COHESION_CLI") or os.environ.get("CI"):
            pytest.fail(f"COHESION_CLI or CI is set but the cohesion CLI is not at {p}")
        pytest.skip(
            f"the cohesion CLI is not at {p} (build it with `cargo build --release -p cohesion-cli` "
            "or set COHESION_CLI)"
        )
    return p


def run_cli(cli: Path, *args: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    """Runs `cohesion args...`; returns the completed process (text mode)."""
    return subprocess.run(
        [str(cli), *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=dict(os.environ, COHESION_PROGRESS_SECONDS="0"),
    )


def cli_json(cli: Path, *args: str):
    """The JSON document `cohesion args... --json` prints (the command must succeed)."""
    p = run_cli(cli, *args, "--json")
    assert p.returncode == 0, f"cohesion {' '.join(args)} failed: {p.stderr}"
    return json.loads(p.stdout)


def cli_error(cli: Path, *args: str) -> str:
    """The one error line of a refused command (exit code 2), without `error: `."""
    p = run_cli(cli, *args)
    assert p.returncode == 2, f"cohesion {' '.join(args)}: exit {p.returncode}, {p.stderr}"
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert lines[0].startswith("error: "), lines[0]
    return lines[0][len("error: ") :]


# ------------------------------------------------------------------- subprocesses


def run_python(code: str, timeout: float = 60.0, **popen) -> subprocess.CompletedProcess:
    """Runs `code` in a fresh interpreter (so that a crash of the extension cannot
    take the test process with it)."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", PYTHONFAULTHANDLER="1")
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, env=env, **popen
    )


# ------------------------------------------------------- formulas from the paper


def bisect(f, a: float, b: float, n: int = 200) -> float:
    """A root of f on [a, b] (f(a), f(b) of opposite signs) by bisection."""
    fa = f(a)
    assert fa * f(b) < 0, (a, b)
    for _ in range(n):
        m = 0.5 * (a + b)
        if (f(m) > 0) == (fa > 0):
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def paper_boundary_residual(p: int, dx: float, dy: float) -> tuple:
    """The paper's boundary equation (13) (p = 3) or (14) (p = 2):
    2Δx/ρ₀ᵖ − Δx/ρ₋ᵖ − Δx/ρ₊ᵖ, and the sum of the magnitudes of its terms."""
    r0 = math.hypot(dx, dy) ** p
    rm = math.hypot(dx, dy - 1.0) ** p
    rp = math.hypot(dx, dy + 1.0) ** p
    t = (2.0 * dx / r0, dx / rm, dx / rp)
    return t[0] - t[1] - t[2], sum(abs(x) for x in t)


def paper_boundary_dx(p: int, dy: float) -> float:
    """The root Δx > 0 of the boundary equation at |Δy| > 1 (bisection)."""

    def g(dx: float) -> float:
        r0 = math.hypot(dx, dy) ** p
        rm = math.hypot(dx, dy - 1.0) ** p
        rp = math.hypot(dx, dy + 1.0) ** p
        return 2.0 / r0 - 1.0 / rm - 1.0 / rp

    return bisect(g, 1e-6, 10.0 * abs(dy) + 10.0)


def facing_root_3d() -> float:
    """The 3D facing equilibrium: the root of 2y = (y² − 1)² on (1, 2) (paper §III.B)."""
    return bisect(lambda y: 2.0 * y - (y * y - 1.0) ** 2, 1.0 + 1e-9, 2.0)


# -------------------------------------------- the reduced field, from docs/model.md


def reduced_field(q, p: int = 3) -> np.ndarray:
    """F(Δx, Δy, Δθ) of the planar pair, written here from the formulas of
    docs/model.md (kernel r/|r|^p): swimmer 1 at the origin along +y, swimmer 2 at
    (Δx, Δy) with n₂ = (−sin Δθ, cos Δθ)."""
    dx, dy, th = (float(v) for v in q)

    def u(r):
        return r / np.linalg.norm(r) ** p

    n1 = np.array([0.0, 1.0])
    n2 = np.array([-math.sin(th), math.cos(th)])
    d = np.array([dx, dy])
    f1, b1 = 0.5 * n1, -0.5 * n1
    f2, b2 = d + 0.5 * n2, d - 0.5 * n2
    kff, kfb, kbf, kbb = u(f1 - f2), u(f1 - b2), u(b1 - f2), u(b1 - b2)
    dv = n2 - n1 - kff + kbb
    delta1 = kff - kfb - kbf + kbb

    def jturn(v):
        return np.array([-v[1], v[0]])

    w1 = delta1 @ jturn(n1)
    w2 = (-delta1) @ jturn(n2)
    return np.array([dv[0] + w1 * dy, dv[1] - w1 * dx, w2 - w1])


def jacobian_fd(q, p: int = 3, h: float = 1e-6) -> np.ndarray:
    """∂F/∂q by central differences of :func:`reduced_field`."""
    q = np.asarray(q, dtype=float)
    cols = []
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        cols.append((reduced_field(q + e, p) - reduced_field(q - e, p)) / (2 * h))
    return np.column_stack(cols)


def deep_equal(a, b) -> bool:
    """Structural equality with NumPy arrays compared by value (NaN equal to NaN)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape or a.dtype != b.dtype:
            return False
        if a.dtype.kind in "fc":
            return bool(np.array_equal(a, b, equal_nan=True))
        return bool(np.array_equal(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(deep_equal(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(deep_equal(x, y) for x, y in zip(a, b))
    if hasattr(a, "__dataclass_fields__") and type(a) is type(b):
        return all(deep_equal(getattr(a, f), getattr(b, f)) for f in a.__dataclass_fields__)
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return type(a) is type(b) and a == b
