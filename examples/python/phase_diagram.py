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
    python examples/python/phase_diagram.py --model ring     # vortex rings: about 10 minutes

It writes to ``--out`` (default ``phase-diagram-output``): ``phase.npz`` (codes,
names, dx, dy, periods), ``boundary.csv`` and, with matplotlib, ``phase.png``.
Each step below is one notebook cell.
"""

import argparse
import csv
from pathlib import Path

import numpy as np

import cohesion

args = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
args.add_argument("--n", type=int, default=101, help="grid points per axis on [-5, 5] (default 101)")
args.add_argument("--model", default="3d", choices=["3d", "2d", "ring"])
args.add_argument("--out", default="phase-diagram-output", help="output directory")
args = args.parse_args()
out = Path(args.out)
out.mkdir(parents=True, exist_ok=True)

# 1. Classify every start of the grid (in parallel, in Rust; a progress line on stderr).
axis = cohesion.axis(-5.0, 5.0, args.n)  # the CLI's grid -5:5:N, bit for bit
diagram = cohesion.phase(axis, axis, 0.0, model=args.model, progress=True)

# 2. The cohesion boundary: four branches of relative equilibria, out to |Δy| = 5.
edge = cohesion.boundary(model=args.model, max_separation=5.0)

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
print(f"{diagram.codes.size} starts of the {args.model} model at Δθ = 0:")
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
    h = (axis[-1] - axis[0]) / (len(axis) - 1) / 2  # half a cell: pixels centred on the grid
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.imshow(
        image,
        origin="lower",  # row j is dy[j], upwards
        extent=(axis[0] - h, axis[-1] + h, axis[0] - h, axis[-1] + h),
        cmap=ListedColormap([COLOURS.get(n, "#bcbd22") for n in names]),
        vmin=-0.5,
        vmax=len(names) - 0.5,
        interpolation="nearest",
    )
    for branch in edge:
        ax.plot(branch.points[:, 0], branch.points[:, 1], color="white", lw=2.5)
        ax.plot(branch.points[:, 0], branch.points[:, 1], color="black", lw=1.2)
    handles = [Patch(facecolor=COLOURS.get(n, "#bcbd22"), edgecolor="k", label=n) for n in names]
    handles.append(plt.Line2D([], [], color="black", label="cohesion boundary"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1), frameon=False)
    ax.set(xlim=(axis[0], axis[-1]), ylim=(axis[0], axis[-1]), aspect="equal",
           xlabel="Δx (body lengths)", ylabel="Δy (body lengths)",
           title=f"{args.model} model, Δθ = 0, {len(axis)} × {len(axis)}")
    fig.savefig(out / "phase.png", dpi=150, bbox_inches="tight")
    print(f"wrote {out}/phase.png")
print(f"wrote {out}/phase.npz and {out}/boundary.csv")
