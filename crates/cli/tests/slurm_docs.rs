//! docs/cli.md, "Running on a Slurm cluster": the scripts shown are those that the
//! section's own `cohesion slurm phase` command writes, with the directory it ran
//! from shown as `/scratch/you` and the executable as `/opt/cohesion/bin/cohesion`.
//! `COHESION_BLESS=1 cargo test --test slurm_docs` rewrites the blocks.

use std::path::Path;

const SECTION: &str = "## Running on a Slurm cluster";
const SHOWN_DIR: &str = "/scratch/you";
const SHOWN_EXE: &str = "/opt/cohesion/bin/cohesion";

fn docs_path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/cli.md")
}

/// The arguments of the section's first `$ cohesion slurm phase` line.
fn command(docs: &str) -> Vec<String> {
    let section = &docs[docs.find(SECTION).expect("the Slurm section")..];
    let line = section
        .lines()
        .find_map(|l| l.strip_prefix("$ cohesion slurm phase "))
        .expect("a cohesion slurm phase example");
    ["slurm", "phase"]
        .into_iter()
        .map(String::from)
        .chain(line.split_whitespace().map(String::from))
        .collect()
}

/// The scripts that the command writes, with the shown paths.
fn scripts(args: &[String]) -> Vec<(&'static str, String)> {
    let dir = std::env::temp_dir().join(format!("cohesion-slurm-docs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .current_dir(&dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let exe = Path::new(env!("CARGO_BIN_EXE_cohesion"))
        .canonicalize()
        .unwrap();
    let real = dir.canonicalize().unwrap();
    let job = args
        .iter()
        .position(|a| a == "--out")
        .map(|i| &args[i + 1])
        .unwrap();
    let shown = ["array.sh", "merge.sh", "submit.sh"].map(|name| {
        let text = std::fs::read_to_string(real.join(job).join(name)).unwrap();
        let text = text
            .replace(exe.to_str().unwrap(), SHOWN_EXE)
            .replace(real.to_str().unwrap(), SHOWN_DIR);
        (name, text)
    });
    let _ = std::fs::remove_dir_all(&dir);
    shown.into()
}

/// `docs` with the block after `<!-- generated: NAME -->` replaced by `text`.
fn with_block(docs: &str, name: &str, text: &str) -> String {
    let marker = format!("<!-- generated: {name} -->\n```sh\n");
    let start = docs
        .find(&marker)
        .unwrap_or_else(|| panic!("no block for {name}"))
        + marker.len();
    let end = start + docs[start..].find("```\n").expect("the end of the block");
    format!("{}{}{}", &docs[..start], text, &docs[end..])
}

#[test]
fn the_slurm_section_shows_the_scripts_its_command_writes() {
    let docs = std::fs::read_to_string(docs_path()).unwrap();
    let mut want = docs.clone();
    for (name, text) in scripts(&command(&docs)) {
        assert!(
            !text.contains("/tmp/"),
            "{name} still holds a temporary path:\n{text}"
        );
        want = with_block(&want, name, &text);
    }
    if want != docs {
        if std::env::var_os("COHESION_BLESS").is_some() {
            std::fs::write(docs_path(), &want).unwrap();
        } else {
            panic!(
                "docs/cli.md does not show the scripts that its cohesion slurm command writes; rerun with COHESION_BLESS=1 to rewrite them"
            );
        }
    }
}
