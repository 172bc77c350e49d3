"""The Δθ = 0 phase diagram of a pair of swimmers with its cohesion boundary
(paper Fig. 9; Fig. 13 with ``--model 2d``, Fig. 14 with ``--model ring``).

Every start (Δx, Δy) of swimmer 2 in swimmer 1's body frame, both heading the same
way, is classified (collision, divergence, braid, complex braid, ...), and the locus
of relative equilibria at Δθ = 0, the boundary between cohesive and divergent
starts (paper eqs. 13–14, |Δy| ≈ |Δx|/2 far away), is drawn over it. In the 3d
model braids fill the region above and below its four branches, divergence the
wedges beside them, collisions and complex braids the middle.

Run (after ``pip install ./crates/python``; matplotlib is optional):

    python examples/python/phase_diagram.py                  # 101 × 101, 3d model, seconds
    python examples/python/phase_diagram.py --n 201 --model 2d --out fig13
    python examples/python/phase_diagram.py --model ring     # vortex rings: minutes

It writes to ``--out`` (default ``phase-diagram-output``): ``phase.npz`` (codes,
names, dx, dy, periods), ``boundary.csv`` and, with matplotlib, ``phase.png``.
Each step below is one notebook cell.
"""

import argparse
import csv
from pathlib import Path

import numpy as np

import cohesion

# 0. The parameters (in a notebook: n, model, out = 101, "3d", Path("phase-diagram-output")).
p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
p.add_argument("--n", type=int, default=101, help="grid points per axis on [-5, 5] (default 101)")
p.add_argument("--model", default="3d", choices=["3d", "2d", "ring"])
p.add_argument("--out", default="phase-diagram-output", help="output directory")
a = p.parse_args()
if a.n < 2:
    p.error(f"--n must be at least 2, got {a.n}")
n, model, out = a.n, a.model, Path(a.out)
out.mkdir(parents=True, exist_ok=True)

# 1. Classify every start of the grid (in parallel, in Rust; a progress line on stderr).
axis = cohesion.axis(-5.0, 5.0, n)  # the CLI's grid -5:5:N, bit for bit
diagram = cohesion.phase(axis, axis, 0.0, model=model, progress=True)

# 2. The cohesion boundary: four branches of relative equilibria, out to |Δy| = 5.
edge = cohesion.boundary(model=model, max_separation=5.0)

# 3. Save the data: codes[j, k] is the class of (dx[k], dy[j]), an index into names.
np.savez(
    out / "phase.npz",
    codes=diagram.codes,
    names=np.array(diagram.names),
    dx=diagram.dx,
    dy=diagram.dy,
    periods=diagram.periods,
)
with open(out / "boundary.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["branch", "dx", "dy", "stability"])
    for branch in edge:
        for (x, y, _), s in zip(branch.points, branch.stability):
            w.writerow([branch.name, repr(float(x)), repr(float(y)), s])

# 4. The class fractions.
print(f"{diagram.codes.size} starts of the {model} model at Δθ = 0:")
for name, count in diagram.counts().items():
    print(f"  {name:<14} {count / diagram.codes.size:.4f}")
starts = ", ".join(f"({x:.4f}, {y:.4f})" for x, y in sorted({b.start for b in edge}))
print(f"cohesion boundary: branches {', '.join(b.name for b in edge)} from {starts}; "
      f"|Δy|/|Δx| = {edge[0].end_slope:.3f} at |Δy| = 5 (far field {edge.paper_slope:.3f})")

# 5. Draw the classes as a categorical image and the boundary branches as lines.
COLOURS = {
    "collision": "#222222", "divergence": "#d62728", "following": "#2ca02c",
    "braid": "#1f77b4", "oscillatory": "#17becf", "complex-braid": "#9467bd",
    "orbit": "#ff7f0e", "complex-orbit": "#8c564b", "overlap": "#c7c7c7",
    "undetermined": "#ffffff", "error": "#e377c2",
}
try:
    import matplotlib

    matplotlib.use("Agg")  # a file, no window (drop this line in a notebook)
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch
except ImportError:
    print(f"matplotlib is not installed: wrote the data to {out}/ but no phase.png (pip install matplotlib)")
else:
    present = np.unique(diagram.codes)  # only the classes that occur, in code order
    image = np.searchsorted(present, diagram.codes)  # codes → 0 .. len(present) − 1
    names = [diagram.names[c] for c in present]
    colours = [COLOURS.get(name, "#bcbd22") for name in names]
    h = (axis[-1] - axis[0]) / (n - 1) / 2  # half a cell: pixels centred on the grid points
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.imshow(
        image,
        origin="lower",  # row j is dy[j], upwards
        extent=(axis[0] - h, axis[-1] + h, axis[0] - h, axis[-1] + h),
        cmap=ListedColormap(colours),
        vmin=-0.5,
        vmax=len(names) - 0.5,
        interpolation="nearest",
    )
    for branch in edge:
        ax.plot(branch.points[:, 0], branch.points[:, 1], color="white", lw=2.5)
        ax.plot(branch.points[:, 0], branch.points[:, 1], color="black", lw=1.2)
    handles = [Patch(facecolor=c, edgecolor="k", label=name) for c, name in zip(colours, names)]
    handles.append(plt.Line2D([], [], color="black", label="cohesion boundary"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1), frameon=False)
    ax.set(xlim=(axis[0], axis[-1]), ylim=(axis[0], axis[-1]), aspect="equal",
           xlabel="Δx (body lengths)", ylabel="Δy (body lengths)",
           title=f"{model} model, Δθ = 0, {n} × {n}")
    fig.savefig(out / "phase.png", dpi=150, bbox_inches="tight")
    print(f"wrote {out}/phase.png")
print(f"wrote {out}/phase.npz and {out}/boundary.csv")
