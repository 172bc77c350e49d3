"""The documentation cannot drift from the package: docstrings name every argument
and state the library's defaults, the TypedDicts of the options and the stub of the
extension module match it, and the version is the workspace's."""

from __future__ import annotations

import ast
import inspect
import re
import sys
from pathlib import Path

import numpy as np
import pytest

import cohesion
from conftest import REPO

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    tomllib = None

PKG = Path(cohesion.__file__).resolve().parent
FUNCTIONS = sorted(n for n in cohesion.__all__ if inspect.isfunction(getattr(cohesion, n)))

@pytest.mark.parametrize("name", FUNCTIONS)
def test_docstring_mentions_every_argument(name):
    f = getattr(cohesion, name)
    doc = inspect.getdoc(f) or ""
    assert name in pydoc_text(f)
    missing = []
    for p in inspect.signature(f).parameters.values():
        flags = re.IGNORECASE if p.kind is p.VAR_KEYWORD else 0
        if not re.search(rf"(?<![\w]){re.escape(p.name)}(?![\w])", doc, flags):
            missing.append(p.name)
    assert not missing, f"{name}'s docstring does not mention {missing}"


def pydoc_text(f) -> str:
    import pydoc

    return pydoc.render_doc(f, renderer=pydoc.plaintext)


STUDIES = {
    "classify": cohesion.classify,
    "simulate": cohesion.simulate,
    "refine_orbit": cohesion.refine_orbit,
    "orbit_family": cohesion.orbit_family,
    "boundary": cohesion.boundary,
    "heteroclinic": cohesion.heteroclinic,
    "school": cohesion.school,
    "milling": cohesion.milling,
    "speed": cohesion.speed,
}


#: A cheap call of each study taking options through **options.
PASS_THROUGH = {
    "classify": lambda **o: cohesion.classify(1.0, 1.0, 0.0, **o),
    "simulate": lambda **o: cohesion.simulate(1.0, 1.0, 0.0, **o),
    "school": lambda **o: cohesion.school("triangle", **o),
}


@pytest.mark.parametrize("study", sorted(STUDIES))
def test_defaults_are_the_options_the_function_accepts(study):
    f, dflt = STUDIES[study], cohesion.defaults(study)
    params = inspect.signature(f).parameters
    named = {k for k, p in params.items() if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)}
    if study == "milling":
        assert {"n_min", "n_max"} <= set(dflt) and "n" in named  # n = (n_min, n_max)
        dflt = {k: v for k, v in dflt.items() if k not in ("n_min", "n_max")}
    if any(p.kind is p.VAR_KEYWORD for p in params.values()):
        call = PASS_THROUGH[study]
        call(**dflt)  # every default is accepted back by name ...
        with pytest.raises(ValueError, match="unknown option"):
            call(**dict(dflt, not_an_option=1))  # ... and an unknown name is not
    else:
        assert set(dflt) <= named, set(dflt) - named
        # Besides the configuration: swimmer 2's ratios, and what unequal swimmers take
        # instead of the identical pair's study (a cycle's period guess, the edge's Δy).
        unequal = {"speed_ratio", "length_ratio", "period", "edge_dy", "edge_tol"}
        assert named - set(dflt) <= {"model", "progress", "n", "dx", "dy", "dtheta"} | unequal, named - set(dflt)


#: The defaults of a Python signature that differ from the library's (the issue
#: fixes `simulate(..., t_end=60.0)`; the library's and the CLI's is 100).
#: `speed(min_separation=None)`: 1.001, or 0.001 beyond contact (1 + λ)/2 for a
#: longer swimmer 2.
PYTHON_DEFAULTS = {("simulate", "t_end"): 60.0, ("speed", "min_separation"): None}


@pytest.mark.parametrize("study", sorted(set(STUDIES) - {"classify"}))
def test_signature_defaults_equal_the_librarys(study):
    # Against the library's own defaults (cohesion._core), not cohesion.defaults,
    # which reads the signatures.
    params = inspect.signature(STUDIES[study]).parameters
    for k, v in cohesion._core.defaults(study).items():
        if k in params and params[k].default is not inspect.Parameter.empty:
            want = PYTHON_DEFAULTS.get((study, k), v)
            assert params[k].default == want, (study, k, params[k].default, want)


def test_defaults_report_the_python_defaults():
    assert cohesion._core.defaults("simulate")["t_end"] == 100.0  # the library's
    d = cohesion.defaults("simulate")["t_end"]
    assert d == 60.0
    for f in (cohesion.simulate, cohesion.simulate_swimmers):
        assert inspect.signature(f).parameters["t_end"].default == d
    assert cohesion.simulate(1, 1, 0).t[-1] == cohesion.simulate(1, 1, 0, t_end=d).t[-1] == 60.0


def test_passing_the_classify_defaults_back_changes_nothing():
    base = cohesion.classify(1.0, 1.0, 0.0).to_dict()
    dflt = cohesion.defaults("classify")
    for k, v in dflt.items():
        assert cohesion.classify(1.0, 1.0, 0.0, **{k: v}).to_dict() == base, k
    assert cohesion.classify(1.0, 1.0, 0.0, **dflt).to_dict() == base
    # ... and a non-default value does change it (the comparison can fail).
    assert cohesion.classify(1.0, 1.0, 0.0, samples_per_period=64).to_dict() != base
    d = cohesion.phase([1.0, 2.0], [1.0, 3.0], **dflt)
    np.testing.assert_array_equal(d.codes, cohesion.phase([1.0, 2.0], [1.0, 3.0]).codes)


def _value(text: str):
    text = text.strip().strip("`").strip()
    if text.startswith('"') and text.endswith('"'):
        return text[1:-1]
    return {"True": True, "False": False, "None": None}.get(text, None) if text in ("True", "False", "None") else float(text)


def documented_defaults(doc: str) -> dict:
    """`name (…, default X)`, `a and b (…, defaults X and Y)` and
    `name (``"v"``, default, …)` in a docstring."""
    out = {}
    for m in re.finditer(r"(\w+)(?: and (\w+))? \(", doc):
        depth, i = 1, m.end()
        while depth and i < len(doc):
            depth += {"(": 1, ")": -1}.get(doc[i], 0)
            i += 1
        inner = " ".join(doc[m.end() : i - 1].split())
        names = [n for n in m.groups() if n]
        two = re.search(r"defaults ([^ ,;:]+) and ([^ ,;:)]+)", inner)
        one = re.search(r"default ([^ ,;:)]+)", inner)
        first = re.match(r'``("[^"]+")``, default', inner)
        if len(names) == 2 and two:
            out[names[0]], out[names[1]] = _value(two.group(1)), _value(two.group(2))
        elif first:
            out[names[-1]] = _value(first.group(1))
        elif one:
            out[names[-1]] = _value(one.group(1))
    return out


@pytest.mark.parametrize("study, skip", [("classify", set()), ("simulate", {"t_end", "integrator"}), ("school", {"model"})])
def test_docstring_defaults_match_the_librarys(study, skip):
    doc = " ".join(inspect.getdoc(STUDIES[study]).split())
    stated = documented_defaults(doc.split("**options:", 1)[1])
    dflt = {k: v for k, v in cohesion.defaults(study).items() if k not in skip}
    if study == "simulate":
        assert dflt.pop("output_dt") is None and stated.pop("output_dt") == 0.05  # None: 0.05, refined
    assert set(stated) == set(dflt), (set(stated) ^ set(dflt))
    for k, v in dflt.items():
        assert stated[k] == v, (study, k, stated[k], v)


def test_options_typeddicts_match_the_defaults():
    text = (PKG / "_options.py").read_text()
    for cls, study, skip in (
        (cohesion.ClassifyOptions, "classify", set()),
        (cohesion.SimulateOptions, "simulate", {"t_end", "integrator"}),
        (cohesion.SchoolOptions, "school", {"model"}),
    ):
        dflt = {k: v for k, v in cohesion.defaults(study).items() if k not in skip}
        assert set(cls.__annotations__) == set(dflt), (cls.__name__, set(cls.__annotations__) ^ set(dflt))
        body = text.split(f"class {cls.__name__}(", 1)[1].split("\nclass ", 1)[0]
        for k, v in dflt.items():
            line = re.search(rf"^\s+{k}: .*#.*\(([^()]*)\)\s*$", body, re.M)
            assert line, (cls.__name__, k)
            stated = _value(line.group(1).split(":")[0])
            assert stated == v, (cls.__name__, k, stated, v)


def test_version_is_the_workspace_version():
    text = (REPO / "Cargo.toml").read_text()
    if tomllib is not None:
        ws = tomllib.loads(text)["workspace"]["package"]["version"]
    else:  # Python < 3.11: the [workspace.package] table's version line
        table = text.split("[workspace.package]", 1)[1].split("\n[", 1)[0]
        ws = re.search(r'^version = "([^"]+)"', table, re.M).group(1)
    assert cohesion.__version__ == ws


def _stub_names(path: Path) -> dict:
    tree = ast.parse(path.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = node
        elif isinstance(node, ast.ImportFrom):
            for a in node.names:
                names[a.asname or a.name] = node
        elif isinstance(node, ast.ClassDef):
            names[node.name] = node
    return names


def test_extension_stub_names_every_function_of_core():
    stub = PKG / "_core.pyi"
    names = _stub_names(stub)
    core = {n for n in dir(cohesion._core) if not n.startswith("_") and callable(getattr(cohesion._core, n))}
    assert core and core <= set(names), core - set(names)
    for n in core:
        assert isinstance(names[n], ast.FunctionDef), n
