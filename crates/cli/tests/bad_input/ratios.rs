//! Bad speed and length ratios of the pair commands (`--speed-ratio`,
//! `--length-ratio`): out of range, not a number, with the rings, with the
//! non-planar pair.

use crate::run::{Case, bad};

/// The cases.
pub const CASES: &[Case] = &[
    bad(
        &["heteroclinic", "--speed-ratio", "1.1"],
        &["--speed-ratio", "1.1", "identical"],
    ),
    bad(
        &["state-space", "--length-ratio", "0.9"],
        &["--length-ratio", "0.9", "identical"],
    ),
    bad(
        &["speed", "--length-ratio", "3", "--min-separation", "1.5"],
        &["--min-separation", "1.5", "contact"],
    ),
    bad(
        &["speed", "--model", "ring", "--speed-ratio", "2"],
        &["--speed-ratio", "2", "ring"],
    ),
    bad(
        &["simulate", "--dx", "1", "--dy", "1", "--speed-ratio", "0"],
        &["--speed-ratio", "0"],
    ),
    bad(
        &[
            "simulate",
            "--model",
            "ring",
            "--dx",
            "1",
            "--dy",
            "1",
            "--length-ratio",
            "1.5",
        ],
        &["--length-ratio", "1.5", "ring"],
    ),
    bad(
        &["classify", "--dx", "1", "--dy", "1", "--speed-ratio", "0"],
        &["--speed-ratio", "0"],
    ),
    bad(
        &["classify", "--dx", "1", "--dy", "1", "--length-ratio", "-2"],
        &["--length-ratio", "-2"],
    ),
    bad(
        &["classify", "--dx", "1", "--dy", "1", "--speed-ratio", "nan"],
        &["--speed-ratio", "NaN"],
    ),
    bad(
        &[
            "classify",
            "--dx",
            "1",
            "--dy",
            "1",
            "--length-ratio",
            "1e3",
        ],
        &["--length-ratio", "1000"],
    ),
    bad(
        &[
            "classify",
            "--model",
            "ring",
            "--dx",
            "1",
            "--dy",
            "1",
            "--speed-ratio",
            "1.5",
        ],
        &["--speed-ratio", "1.5", "ring"],
    ),
    bad(
        &[
            "classify",
            "--dx",
            "1.5",
            "--dy",
            "1",
            "--dalpha=-15",
            "--speed-ratio",
            "1.1",
        ],
        &["--speed-ratio", "1.1", "non-planar"],
    ),
    bad(
        &[
            "phase",
            "--dx=-1:1:3",
            "--dy=-1:1:3",
            "--out",
            "p.csv",
            "--speed-ratio",
            "200",
        ],
        &["--speed-ratio", "200"],
    ),
    bad(
        &[
            "phase",
            "--model",
            "ring",
            "--dx=-1:1:3",
            "--dy=-1:1:3",
            "--out",
            "p.csv",
            "--length-ratio",
            "0.5",
        ],
        &["--length-ratio", "0.5"],
    ),
    bad(
        &[
            "phase",
            "--nonplanar",
            "--dx=-1:1:3",
            "--dy=-1:1:3",
            "--out",
            "p.csv",
            "--length-ratio",
            "2",
        ],
        &["--length-ratio", "2", "non-planar"],
    ),
    bad(
        &[
            "volume",
            "--dx=-1:1:3",
            "--dy=-1:1:3",
            "--dtheta=0:1:2",
            "--out",
            "v.csv",
            "--speed-ratio",
            "0.001",
        ],
        &["--speed-ratio", "0.001"],
    ),
    bad(
        &["orbit", "--dx", "1", "--dy", "1", "--speed-ratio", "1.1"],
        &["collision", "--period"],
    ),
    bad(
        &["orbit-family", "--from", "1,1,0", "--length-ratio", "2"],
        &["--length-ratio", "2"],
    ),
    bad(
        &["boundary", "--speed-ratio", "-1"],
        &["--speed-ratio", "-1"],
    ),
    bad(
        &["boundary", "--model", "ring", "--speed-ratio", "2"],
        &["--speed-ratio", "2"],
    ),
    bad(
        &["boundary", "--speed-ratio", "1.1", "--plot", "b.svg"],
        &["--plot"],
    ),
    bad(
        &["boundary", "--speed-ratio", "1.1", "--edge-dy", "1:2"],
        &["--edge-dy"],
    ),
];
