"""cohesion: the dynamics of hydrodynamically interacting inertial swimmers
(the far-field model of Mabrouk & Floryan) from Python, NumPy in and out.

Each swimmer is a source–sink pair one body length apart (3D kernel r/|r|³, 2D
kernel r/|r|²); it moves at its self-propelled speed plus the mean velocity the
others induce at its source and sink, and turns with the crossflow gradient along
its body. The studies run in Rust (the ``cohesion-studies`` library), in parallel
where they can, with the GIL released.

Conventions: lengths in body lengths ℓ, velocities in the self-propelled speed U,
times in ℓ/U; planar angles in radians; the non-planar angles of the paper in
degrees (arguments ending in ``_deg``); swimmers numbered from 1. A planar pair is
(dx, dy, dtheta): swimmer 2's centre in swimmer 1's body frame (swimmer 1 at the
origin heading along +y) and its relative heading.

Errors: a bad value raises ValueError (the CLI's message, the option named as the
keyword argument); a computation that failed raises RuntimeError. Results are
plain dataclasses of NumPy arrays, lists and dicts: they pickle.

Unequal swimmers: the pair studies take ``speed_ratio`` (u = U₂/U₁) and
``length_ratio`` (λ = ℓ₂/ℓ₁) of swimmer 2 (default 1, identical swimmers;
``docs/model.md``, "Unequal swimmers"), and :func:`continue_pair` continues an
equilibrium or an orbit in one of them.

Studies: :func:`simulate`, :func:`simulate_swimmers`, :func:`classify`,
:func:`classify_nonplanar`, :func:`phase`, :func:`phase_nonplanar`,
:func:`equilibria`, :func:`boundary`, :func:`heteroclinic`, :func:`speed`,
:func:`refine_orbit`, :func:`refine_orbit_nonplanar`, :func:`orbit_family`,
:func:`school`, :func:`milling`, :func:`continue_pair`; :func:`defaults` gives the library's default options of each, and
:class:`ClassifyOptions`, :class:`SimulateOptions`, :class:`SchoolOptions` type
their keyword options (every argument is annotated; ``_core.pyi`` is the stub of
the extension module).
"""

from __future__ import annotations

import inspect

from . import _core
from .classification import Classification, classify, classify_nonplanar
from .continuation import ParameterBranch, continue_pair
from ._options import ClassifyOptions, SchoolOptions, SimulateOptions
from .inline import SpeedCurve, speed
from .orbits import NonPlanarOrbit, Orbit, OrbitFamily, orbit_family, refine_orbit, refine_orbit_nonplanar
from .connections import Connection, Heteroclinic, heteroclinic
from .pair import Boundary, Branch, Equilibrium, boundary, equilibria
from .sweeps import CLASS_NAMES, NonPlanarDiagram, PhaseDiagram, axis, phase, phase_nonplanar
from .schools import MillingTable, School, milling, school
from .simulation import Simulation, simulate, simulate_swimmers
from .unequal import CohesionEdge, Cycle

__version__: str = _core.__version__


def defaults(study: str) -> dict:
    """The default options of `study` (``"classify"``, ``"simulate"``,
    ``"refine_orbit"``, ``"orbit_family"``, ``"boundary"``, ``"heteroclinic"``,
    ``"school"``, ``"milling"``, ``"speed"``), as a dict: the library's, with those
    that are explicit arguments of the Python function at that function's default
    (``simulate``'s ``t_end`` is 60, the CLI's 100)."""
    if not isinstance(study, str):
        raise ValueError(f"study must be the name of a study, got {study!r}")
    d = dict(_core.defaults(study))
    function = _FUNCTIONS.get(study)
    if function is not None:
        for name, p in inspect.signature(function).parameters.items():
            if name in d and p.default is not inspect.Parameter.empty:
                d[name] = p.default
    return d


_FUNCTIONS = {
    "classify": classify,
    "simulate": simulate,
    "refine_orbit": refine_orbit,
    "orbit_family": orbit_family,
    "boundary": boundary,
    "heteroclinic": heteroclinic,
    "school": school,
    "speed": speed,
}


__all__ = [
    "CLASS_NAMES",
    "Boundary",
    "Branch",
    "Classification",
    "ClassifyOptions",
    "CohesionEdge",
    "Connection",
    "Cycle",
    "Equilibrium",
    "Heteroclinic",
    "MillingTable",
    "NonPlanarDiagram",
    "NonPlanarOrbit",
    "Orbit",
    "OrbitFamily",
    "ParameterBranch",
    "PhaseDiagram",
    "School",
    "SchoolOptions",
    "Simulation",
    "SimulateOptions",
    "SpeedCurve",
    "__version__",
    "axis",
    "boundary",
    "classify",
    "classify_nonplanar",
    "continue_pair",
    "defaults",
    "equilibria",
    "heteroclinic",
    "milling",
    "orbit_family",
    "phase",
    "phase_nonplanar",
    "refine_orbit",
    "refine_orbit_nonplanar",
    "school",
    "simulate",
    "simulate_swimmers",
    "speed",
]
