//! The command examples of `README.md`, `docs/cli.md` and `docs/unequal.md`, run and compared
//! with their shown output.
//!
//! Every ```` ```console ```` block of the two files is a [`trycmd`] case: each `$ cohesion …` line
//! (continued by `> ` lines) is run and its output (stdout and stderr together) compared with the
//! lines below it, where `...` on a line of its own skips any number of lines and `[..]` matches
//! any text within a line. A command must succeed unless a `? failed` line follows it. Blocks
//! marked ```` ```console,ignore ```` (minutes of work, shown with measured numbers and the
//! command that gives them) and ```` ```text ```` synopses are not run.
//!
//! Each file runs in a fresh temporary directory (`<stem>.in`, holding the input files of
//! `tests/doc_examples/`), its examples in order, so that an example can read what an earlier one
//! wrote and nothing is written into the repository. Progress lines are switched off
//! (`COHESION_PROGRESS_SECONDS=0`).
//!
//! To see the real output of a failing example, run the test; trycmd prints the expected and the
//! actual output side by side with the file and line of the command. The line numbers are those of
//! the copy in the temporary directory (left in place when the test fails): trycmd 1.2 with
//! snapbox 1.2.2 drops the last newline of the shown output but not of the real one, so the copy
//! gets an empty line after each example's shown output (see [`with_final_newlines`]).

use std::path::{Path, PathBuf};
use std::time::Duration;

/// The documents whose examples are run, as (path from the workspace root, stem of the copy).
const DOCUMENTS: [(&str, &str); 3] = [
    ("README.md", "README"),
    ("docs/cli.md", "cli"),
    ("docs/unequal.md", "unequal"),
];

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

/// The document with an empty line after the shown output of every example in a `console` block
/// that the harness runs, so that the output trycmd expects ends in a newline as the real one does.
fn with_final_newlines(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 1024);
    let mut fence: Option<bool> = None; // Some(run) inside a block
    let mut after_output = false;
    for line in text.lines() {
        match fence {
            None => {
                if let Some(info) = line.strip_prefix("```") {
                    let mut parts = info.trim().split(',');
                    let lang = parts.next().unwrap_or("");
                    let run = matches!(lang, "console" | "trycmd" | "")
                        && !parts.any(|p| p.trim() == "ignore");
                    fence = Some(run);
                    after_output = false;
                }
            }
            Some(run) => {
                let closing = line.starts_with("```");
                if run && after_output && (closing || line.starts_with("$ ")) {
                    out.push('\n');
                }
                after_output = run
                    && !closing
                    && !line.starts_with("$ ")
                    && !line.starts_with("> ")
                    && !line.starts_with("? ");
                if closing {
                    fence = None;
                }
            }
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

#[test]
fn documented_examples_give_their_shown_output() {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = manifest.join("../..");
    let fixtures = manifest.join("tests/doc_examples");
    let work = std::env::temp_dir().join(format!("cohesion-doc-examples-{}", std::process::id()));
    if work.exists() {
        std::fs::remove_dir_all(&work).unwrap();
    }
    std::fs::create_dir_all(&work).unwrap();
    for (document, stem) in DOCUMENTS {
        let text = std::fs::read_to_string(root.join(document))
            .unwrap_or_else(|e| panic!("cannot read {document}: {e}"));
        assert!(
            text.contains("```console\n"),
            "{document} has no ```console example left to run"
        );
        std::fs::write(work.join(format!("{stem}.md")), with_final_newlines(&text)).unwrap();
        copy_dir(&fixtures, &work.join(format!("{stem}.in")));
    }
    let cases = trycmd::TestCases::new();
    cases
        .register_bin("cohesion", PathBuf::from(env!("CARGO_BIN_EXE_cohesion")))
        .env("COHESION_PROGRESS_SECONDS", "0")
        .timeout(Duration::from_secs(300));
    for (_, stem) in DOCUMENTS {
        cases.case(work.join(format!("{stem}.md")));
    }
    cases.run();
    std::fs::remove_dir_all(&work).unwrap();
}
