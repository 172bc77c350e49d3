"""The documentation cannot drift from the package: every example of
docs/python.md runs as a doctest, and the example script runs and writes its data."""

from __future__ import annotations

import doctest
import subprocess
import sys

import numpy as np

from conftest import REPO


def test_every_example_of_the_python_guide_runs_as_written():
    r = doctest.testfile(
        str(REPO / "docs" / "python.md"),
        module_relative=False,
        optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE,
    )
    assert r.attempted >= 50, r  # the page's examples were found
    assert r.failed == 0, r


def test_the_phase_diagram_example_writes_its_data(tmp_path):
    p = subprocess.run(
        [sys.executable, str(REPO / "examples" / "python" / "phase_diagram.py"), "--n", "11", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0, p.stderr
    d = np.load(tmp_path / "phase.npz", allow_pickle=False)
    assert d["codes"].shape == (11, 11)
    # Δθ = 0 is mirror-symmetric (Δx → −Δx maps every class to itself).
    np.testing.assert_array_equal(d["codes"], d["codes"][:, ::-1])
    assert (tmp_path / "boundary.csv").read_text().count("\n") > 10
    assert ("phase.png" in p.stdout) or ("matplotlib is not installed" in p.stdout + p.stderr)
