//! Bad inputs of `cohesion slurm`: the job options, the command's options it
//! refuses, and the command's own bad options (checked before any script is
//! written).

use crate::run::{Case, bad};

/// The cases.
pub const CASES: &[Case] = &[
    bad(
        &[
            "slurm",
            "phase",
            "--dx=0:1:3",
            "--dy=0:1:3",
            "--tasks",
            "10",
            "--out",
            "j",
        ],
        &["--tasks = 10", "9 configurations"],
    ),
    bad(
        &["slurm", "phase", "--tasks", "0", "--out", "j"],
        &["--tasks"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--time", "1:00", "--out", "j",
        ],
        &["--time", "1:00"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--time", "2-25", "--out", "j",
        ],
        &["--time", "2-25"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--mem", "4GB", "--out", "j",
        ],
        &["--mem", "4GB"],
    ),
    bad(
        &[
            "slurm",
            "phase",
            "--tasks",
            "4",
            "--cpus-per-task",
            "0",
            "--out",
            "j",
        ],
        &["--cpus-per-task"],
    ),
    bad(
        &[
            "slurm",
            "phase",
            "--tasks",
            "4",
            "--partition",
            "a b",
            "--out",
            "j",
        ],
        &["--partition", "a b"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--only", "5", "--out", "j",
        ],
        &["--only", "5"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--only", "2,2", "--out", "j",
        ],
        &["--only", "twice"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--shard", "1/2", "--out", "j",
        ],
        &["--shard"],
    ),
    bad(
        &["slurm", "phase", "--tasks", "4", "--resume", "--out", "j"],
        &["--resume"],
    ),
    bad(
        &[
            "slurm", "phase", "--tasks", "4", "--plot", "p.svg", "--out", "j",
        ],
        &["--plot"],
    ),
    bad(
        &["slurm", "phase", "--tasks", "4", "--dx=0:1:0", "--out", "j"],
        &["--dx"],
    ),
    bad(
        &[
            "slurm",
            "phase",
            "--tasks",
            "4",
            "--nonplanar",
            "--dalpha=0:10:3",
            "--out",
            "j",
        ],
        &["two of dx, dy"],
    ),
    bad(
        &[
            "slurm",
            "volume",
            "--tasks",
            "4",
            "--dtheta=0:1:0",
            "--out",
            "j",
        ],
        &["--dtheta"],
    ),
    bad(
        &[
            "slurm", "ensemble", "--seeds", "1:8", "--tasks", "9", "--out", "j",
        ],
        &["--tasks = 9", "8 members"],
    ),
    bad(
        &["slurm", "ensemble", "--tasks", "2", "--force", "--out", "j"],
        &["--force"],
    ),
    bad(&["slurm", "ensemble", "--tasks", "2"], &["--out"]),
    bad(
        &[
            "slurm",
            "phase",
            "--tasks",
            "4",
            "--checkpoint-before",
            "30",
            "--out",
            "j",
        ],
        &["--checkpoint-before", "30"],
    ),
    bad(
        &[
            "slurm",
            "phase",
            "--tasks",
            "4",
            "--time",
            "00:10:00",
            "--checkpoint-before",
            "600",
            "--out",
            "j",
        ],
        &["--time", "00:10:00", "1200 s"],
    ),
    bad(
        &["slurm", "phase", "--tasks", "4", "--out", "j%a"],
        &["--out", "j%a"],
    ),
];
