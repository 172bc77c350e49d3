"""The result objects and the API surface: pickling, dicts, shapes and dtypes of the
phase diagram, the grid axis against the CLI's bits, docstrings and stated defaults
against `cohesion.defaults` (so the docs cannot drift), the version against the
workspace's, and the stubs against the code.
"""

import ast
import csv
import inspect
import math
import pickle
import re
import sys
from pathlib import Path

import numpy as np
import pytest

import cohesion
from conftest import REPO, cli_error, deep_equal, run_cli

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    tomllib = None

PKG = Path(cohesion.__file__).resolve().parent
FUNCTIONS = sorted(n for n in cohesion.__all__ if inspect.isfunction(getattr(cohesion, n)))
#: Classes whose periods are those of a proven periodic orbit (docs/classifier.md).
PERIODIC = {"braid", "complex-braid", "oscillatory", "orbit", "complex-orbit"}


@pytest.fixture(scope="module")
def diagram():
    return cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-3, 3, 13), [0.0, math.pi / 6])


# ------------------------------------------------------------------- pickle


RESULTS = {
    "classify": lambda: cohesion.classify(1.0, 1.0, 0.0),
    "classify_nonplanar": lambda: cohesion.classify_nonplanar(1.5, 1.0, 0.0, -15, -15),
    "phase": lambda: cohesion.phase(cohesion.axis(-2, 2, 5), cohesion.axis(-2, 2, 5), [0.0, 0.3]),
    "simulate": lambda: cohesion.simulate(1.0, 1.0, 0.0, t_end=3.0),
    "refine_orbit": lambda: cohesion.refine_orbit(1.0, 1.0, 0.0),
    "orbit_family": lambda: cohesion.orbit_family(1.0, 1.0, 0.0, points=4, multipliers=True),
    "equilibria": lambda: cohesion.equilibria(model="2d"),
    "boundary": lambda: cohesion.boundary(max_separation=5.0),
    "heteroclinic": lambda: cohesion.heteroclinic(2.0),
    "school": lambda: cohesion.school("triangle", t_end=2, snapshots=True, snapshot_dt=1),
    "milling": lambda: cohesion.milling((3, 5), stability=True),
}
if hasattr(cohesion, "speed"):
    RESULTS["speed"] = lambda: cohesion.speed(points=5)
if hasattr(cohesion, "phase_nonplanar"):
    RESULTS["phase_nonplanar"] = lambda: cohesion.phase_nonplanar([1.0, 1.5], [0.5, 1.0], 0.0, -15, [-15, 0])
if hasattr(cohesion, "refine_orbit_nonplanar"):
    RESULTS["refine_orbit_nonplanar"] = lambda: cohesion.refine_orbit_nonplanar(1.5, 1.0, 0.0, -15, -15)


@pytest.mark.parametrize("name", sorted(RESULTS))
def test_results_pickle_and_unpickle_equal(name):
    r = RESULTS[name]()
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is type(r) and back is not r
    assert deep_equal(r, back)
    # The comparison can fail: a changed array is seen.
    if isinstance(r, list):
        r, back = r[0], back[0]
    arrays = [k for k, v in vars(r).items() if isinstance(v, np.ndarray) and v.size and v.dtype.kind == "f"]
    if arrays:
        changed = getattr(back, arrays[0]).copy()
        changed.flat[0] += 1.0
        object.__setattr__(back, arrays[0], changed)
        assert not deep_equal(r, back)


def test_classification_to_dict_and_equality():
    c = cohesion.classify(0.5, 1.0, 0.0)
    d = c.to_dict()
    assert d["class"] == c.motion == "complex-braid"
    assert (d["period"], d["t_event"], d["reason"], d["model"]) == (c.period, c.t_event, c.reason, "3d")
    assert d["state"] == [0.5, 1.0, 0.0]
    assert set(c.evidence) <= set(d) and all(d[k] == v for k, v in c.evidence.items())
    assert c == pickle.loads(pickle.dumps(c)) and c != cohesion.classify(1.0, 1.0, 0.0)


# -------------------------------------------------------------- PhaseDiagram


def test_phase_diagram_shapes_and_dtypes(diagram):
    assert diagram.codes.shape == (2, 13, 13)  # (len(dtheta), len(dy), len(dx))
    assert diagram.periods.shape == diagram.t_event.shape == diagram.codes.shape
    assert np.issubdtype(diagram.codes.dtype, np.integer) and diagram.codes.dtype == np.int16  # as documented
    one = cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-1, 1, 5), 0.0)
    assert one.codes.shape == (5, 13)  # squeezed for one Δθ
    # Rows are Δy, columns Δx: the point codes[j, k] is (dx[k], dy[j]).
    j, k = 4, 11
    assert one.names[one.codes[j, k]] == cohesion.classify(one.dx[k], one.dy[j], 0.0).motion
    np.testing.assert_array_equal(
        cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-3, 3, 13), 0.0).codes, diagram.codes[0]
    )


def test_names_fractions_and_periods(diagram):
    assert diagram.names == cohesion.CLASS_NAMES and diagram.names[-1] == "error"
    assert len(set(diagram.names)) == len(diagram.names)
    assert sum(diagram.fraction(n) for n in diagram.names) == pytest.approx(1.0, abs=1e-12)
    assert sum(diagram.counts().values()) == diagram.codes.size
    cls = diagram.classes()
    periodic = np.isin(cls, sorted(PERIODIC))
    assert periodic.any() and (~periodic).any()
    np.testing.assert_array_equal(np.isnan(diagram.periods), ~periodic)
    assert np.all(diagram.periods[periodic] > 0)
    assert np.all(np.isnan(diagram.t_event[diagram.mask("overlap")]))  # nothing integrated
    with pytest.raises(ValueError, match="class name"):
        diagram.mask("bread")


def test_names_and_axis_bits_are_the_clis(diagram, cli, tmp_path):
    # The names are those the CLI writes in its class column.
    out = tmp_path / "p.csv"
    assert run_cli(cli, "phase", "--dx=-3:3:13", "--dy=-3:3:13", "--out", str(out)).returncode == 0
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    written = [r["class"] for r in rows]
    assert set(written) <= set(cohesion.CLASS_NAMES)
    ix = {v: k for k, v in enumerate(diagram.dx)}
    iy = {v: k for k, v in enumerate(diagram.dy)}
    ours = [diagram.names[diagram.codes[0, iy[float(r["dy"])], ix[float(r["dx"])]]] for r in rows]
    assert ours == written
    # cohesion.axis has the CLI's bits (numpy.linspace need not).
    xs = sorted({float(r["dx"]) for r in rows})
    assert [v.hex() for v in xs] == [v.hex() for v in cohesion.axis(-3, 3, 13)]
    ys = sorted({float(r["dy"]) for r in rows})
    assert [v.hex() for v in ys] == [v.hex() for v in cohesion.axis(-3, 3, 13)]


def test_axis_formula():
    a = cohesion.axis(-5, 5, 101)
    k = np.arange(101)
    np.testing.assert_array_equal(a, -5.0 + 10.0 * k / 100.0)  # x_k = start + (stop − start)·k/(count − 1)
    assert a[0] == -5.0 and a[-1] == 5.0 and a[50] == 0.0
    np.testing.assert_array_equal(cohesion.axis(2.5, 2.5, 1), [2.5])


@pytest.mark.parametrize("spec, args", [("2.5:9:1", (2.5, 9, 1)), ("1:0:3", (1, 0, 3)), ("0:1:0", (0, 1, 0))])
def test_axis_refuses_what_the_cli_refuses(cli, spec, args):
    # The CLI's message for --dx with the axis named `axis` (the library validates both).
    want = cli_error(cli, "phase", f"--dx={spec}", "--dy=1:1:1", "--out", "-").replace("--dx", "axis")
    with pytest.raises(ValueError) as e:
        cohesion.axis(*args)
    assert str(e.value) == want


# ----------------------------------------------------------- docs and defaults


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
}
if hasattr(cohesion, "speed"):
    STUDIES["speed"] = cohesion.speed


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
        assert named - set(dflt) <= {"model", "progress", "n", "dx", "dy", "dtheta"}, named - set(dflt)


@pytest.mark.parametrize("study", sorted(set(STUDIES) - {"classify"}))
def test_signature_defaults_equal_the_librarys(study):
    params = inspect.signature(STUDIES[study]).parameters
    dflt = cohesion.defaults(study)
    for k, v in dflt.items():
        if k in params and params[k].default is not inspect.Parameter.empty:
            assert params[k].default == v, (study, k, params[k].default, v)


def test_simulate_t_end_default_is_the_librarys():
    d = cohesion.defaults("simulate")["t_end"]
    for f in (cohesion.simulate, cohesion.simulate_swimmers):
        assert inspect.signature(f).parameters["t_end"].default == d
    assert len(cohesion.simulate(1, 1, 0).t) == len(cohesion.simulate(1, 1, 0, t_end=d).t)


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
    text = (PKG / "_options.py").read_text() if (PKG / "_options.py").exists() else None
    if text is None or not hasattr(cohesion, "ClassifyOptions"):
        pytest.skip("no cohesion._options TypedDicts in this version")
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
    if tomllib is None:
        pytest.skip("tomllib needs Python 3.11")
    ws = tomllib.loads((REPO / "Cargo.toml").read_text())["workspace"]["package"]["version"]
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
    if not stub.exists():
        pytest.skip(f"{stub} is absent")
    names = _stub_names(stub)
    core = {n for n in dir(cohesion._core) if not n.startswith("_") and callable(getattr(cohesion._core, n))}
    assert core and core <= set(names), core - set(names)
    for n in core:
        assert isinstance(names[n], ast.FunctionDef), n
