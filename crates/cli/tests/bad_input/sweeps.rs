//! Bad inputs of the sweeps (`phase`, `volume`, `merge`, `classify`) and of the
//! global options.

use crate::run::{Case, bad, validated};

/// A small grid, for the cases whose fault is elsewhere.
const OUT: &str = "--out=o.csv";

/// The cases.
pub const CASES: &[Case] = &[
    bad(
        &["phase", "--dx=0:1:100000000", "--dy=0:1:100000000", OUT],
        &["(--dx)"],
    ),
    bad(
        &["phase", "--dtheta-slices", "100000000", OUT],
        &["--dtheta-slices"],
    ),
    bad(
        &[
            "phase",
            "--dx=0:1:2",
            "--dy=0:1:2",
            "--threads",
            "100000",
            OUT,
        ],
        &["--threads"],
    ),
    bad(&["phase", "--dx=-1e308:1e308:3", OUT], &["--dx"]),
    bad(
        &[
            "phase",
            "--dtheta-slices",
            "3",
            "--dtheta",
            "0",
            "--dx=0:1:2",
            "--dy=0:1:2",
            OUT,
        ],
        &["--dtheta"],
    ),
    bad(
        &[
            "phase",
            "--dx=0:1:3",
            "--dy=0:1:3",
            OUT,
            "--max-memory",
            "1K",
        ],
        &["--max-memory"],
    ),
    bad(&["phase", "--dx=0:1:0", OUT], &["--dx"]),
    bad(&["phase", "--dx=a:b:3", OUT], &["--dx"]),
    bad(&["phase", "--dx=0:1", OUT], &["--dx"]),
    bad(&["phase", "--dy=0:1:1e3", OUT], &["--dy"]),
    bad(&["phase", "--dtheta", "nan", OUT], &["--dtheta"]),
    bad(&["phase", "--shard", "3/2", OUT], &["3/2"]),
    bad(&["phase", "--shard", "1/0", OUT], &["1/0"]),
    bad(
        &["phase", "--threads", "0", "--dx=0:1:2", "--dy=0:1:2", OUT],
        &["--threads"],
    ),
    bad(
        &["phase", "--t-max", "nan", "--dx=0:1:2", "--dy=0:1:2", OUT],
        &["--t-max"],
    ),
    bad(
        &["phase", "--dx=0:1:2", "--dy=0:1:2", "--plot", "x.png", OUT],
        &["x.png"],
    ),
    bad(
        &[
            "phase",
            "--nonplanar",
            "--dz=0:1:100000",
            "--dalpha=0:1:100000",
            OUT,
        ],
        &["--d"],
    ),
    bad(
        &[
            "phase",
            "--dx=0:1:2",
            "--dy=0:1:2",
            "--out",
            "no/such/dir/o.csv",
        ],
        &["no/such/dir"],
    ),
    bad(&["phase", "--nosuchflag", OUT], &["--nosuchflag"]),
    bad(&["phase", "--dx=0:1:2"], &["--out"]),
    bad(
        &[
            "volume",
            "--dx=0:1:100000",
            "--dy=0:1:100000",
            "--dtheta=0:1:100000",
            OUT,
        ],
        &["--d"],
    ),
    bad(&["volume", "--dtheta=0:1:-3", OUT], &["--dtheta"]),
    bad(
        &["merge", "missing.csv", "--out", "m.csv"],
        &["missing.csv"],
    ),
    bad(&["merge", "--out", "m.csv"], &["PARTS|parts"]),
    bad(
        &[
            "classify", "--dx", "1", "--dy", "1", "--dtheta", "1", "--dalpha", "1",
        ],
        &["--dalpha|--dtheta"],
    ),
    bad(
        &["classify", "--dx", "1", "--dy", "1", "--t-max", "0"],
        &["--t-max"],
    ),
    bad(&["classify", "--dx", "inf", "--dy", "1"], &["--dx"]),
    bad(
        &["classify", "--dx", "1", "--dy", "1", "--model", "4d"],
        &["4d"],
    ),
    bad(
        &[
            "classify",
            "--dx",
            "1",
            "--dy",
            "1",
            "--samples-per-period",
            "100000000000",
        ],
        &["--samples-per-period"],
    ),
    bad(&["classify", "--dx", "1"], &["--dy"]),
    bad(&["--max-memory", "0", "equilibria"], &["--max-memory"]),
    bad(&["--max-memory", "1Q", "equilibria"], &["1Q"]),
    bad(&["nosuchcommand"], &["nosuchcommand"]),
    validated(&["phase", "--dx=-1:1:2", "--dy=-1:1:2", "--t-max", "1", OUT]),
];
