//! Bad inputs of the group commands: `school`, `ensemble`, `ensemble-merge`,
//! `milling`, `bench`, `figure`, `report`, `demo`.

use crate::run::{Case, bad};

/// The cases.
pub const CASES: &[Case] = &[
    bad(
        &["school", "--arrangement", "sphere", "--n", "100000000000"],
        &["--n"],
    ),
    bad(
        &[
            "school",
            "--arrangement",
            "sphere",
            "--n",
            "100000000",
            "--summation",
            "fmm",
        ],
        &["--n"],
    ),
    bad(
        &["school", "--arrangement", "triangle", "--rows", "10000000"],
        &["--rows"],
    ),
    bad(
        &["school", "--arrangement", "octahedron", "--rows", "100000"],
        &["--rows"],
    ),
    bad(
        &["school", "--metrics-dt", "1e-9", "--snapshot-dt", "1e-9"],
        &["--metrics-dt|--snapshot-dt"],
    ),
    bad(
        &["school", "--snapshot-dt", "1.5", "--metrics-dt", "1"],
        &["--snapshot-dt"],
    ),
    bad(&["school", "--arrangement", "foo"], &["foo"]),
    bad(&["school", "--arrangement", "file"], &["--file"]),
    bad(&["school", "--t-end", "-1"], &["--t-end"]),
    bad(&["school", "--t-end", "nan"], &["--t-end"]),
    bad(
        &["school", "--summation", "fmm", "--accuracy", "0"],
        &["--accuracy"],
    ),
    bad(&["school", "--summation", "foo"], &["foo"]),
    bad(&["school", "--arrangement", "ring", "--n", "1"], &["--n"]),
    bad(&["school", "--on-collision", "foo"], &["foo"]),
    bad(&["school", "--spacing", "0"], &["--spacing"]),
    bad(&["school", "--integrator", "rk4", "--dt", "0"], &["--dt"]),
    bad(&["school", "--config"], &["--config"]),
    bad(&["school", "--config", "missing.toml"], &["missing.toml"]),
    bad(&["ensemble", "--seeds", "1:100000000000"], &["--seeds"]),
    bad(&["ensemble", "--seeds", "5:1"], &["--seeds"]),
    bad(&["ensemble", "--sizes", "abc"], &["abc"]),
    bad(&["ensemble", "--shard", "0/2"], &["0/2"]),
    bad(&["ensemble-merge", "missing_dir"], &["missing_dir"]),
    bad(&["milling", "--n", "3:100000000"], &["--n"]),
    bad(&["milling", "--n", "5:3"], &["--n"]),
    bad(&["milling", "--n", "1"], &["--n"]),
    bad(
        &["milling", "--n", "3:100000", "--stability"],
        &["--n|--stability"],
    ),
    bad(
        &["bench", "school", "--max-swimmers", "10000000000"],
        &["--max-swimmers"],
    ),
    bad(&["bench", "phase", "--n", "100000000"], &["--n"]),
    bad(&["bench", "volume", "--m", "100000000"], &["--m"]),
    bad(&["bench", "nosuch"], &["nosuch"]),
    bad(&["figure", "99"], &["99"]),
    // A figure's grid is no flag of `figure`: the message names the budget's flags.
    bad(
        &["figure", "9", "--max-memory", "1K"],
        &["figure 9", "--max-memory", "--quick"],
    ),
    bad(&["report", "--model", "foo"], &["foo"]),
];
