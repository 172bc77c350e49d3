//! `--config FILE` for `cohesion school` and `cohesion ensemble`: a TOML file whose
//! keys are the command's long options (`snake_case` or `kebab-case`), e.g.
//!
//! ```toml
//! arrangement = "sphere"
//! n = 10000
//! summation = "fmm"
//! accuracy = 1e-6
//! t_end = 30
//! on_collision = "remove"
//! ```
//!
//! The file's entries are read as options placed before the command line's own, and
//! a later option overrides an earlier one, so flags given on the command line win.
//! `true` stands for a switch (`resume = true`), `false` for its absence.

use anyhow::{Context, Result, bail};

/// The command line with every `--config FILE` (or `--config=FILE`) after a
/// subcommand in `commands` replaced by the options in the file, put right after the
/// subcommand. `known` lists the subcommand's long options (without dashes).
pub fn expand(
    args: Vec<String>,
    commands: &[&str],
    known: &dyn Fn(&str) -> Vec<String>,
) -> Result<Vec<String>> {
    let Some(pos) = args.iter().position(|a| commands.contains(&a.as_str())) else {
        return Ok(args);
    };
    let mut files = Vec::new();
    let mut rest = Vec::new();
    let mut it = args[pos + 1..].iter();
    while let Some(a) = it.next() {
        if a == "--config" {
            files.push(it.next().context("--config needs a file")?.clone());
        } else if let Some(f) = a.strip_prefix("--config=") {
            files.push(f.to_string());
        } else {
            rest.push(a.clone());
        }
    }
    if files.is_empty() {
        return Ok(args);
    }
    let names = known(&args[pos]);
    let mut out: Vec<String> = args[..=pos].to_vec();
    for f in &files {
        let text = std::fs::read_to_string(f)
            .with_context(|| format!("cannot read the config file {f}"))?;
        let table: toml::Table =
            toml::from_str(&text).with_context(|| format!("malformed config file {f}"))?;
        for (key, value) in table {
            let flag = key.replace('_', "-");
            if flag == "config" || !names.contains(&flag) {
                bail!("{f}: unknown option {key:?} for `cohesion {}`", args[pos]);
            }
            match value {
                toml::Value::Boolean(true) => out.push(format!("--{flag}")),
                toml::Value::Boolean(false) => {}
                toml::Value::String(s) => out.push(format!("--{flag}={s}")),
                toml::Value::Integer(i) => out.push(format!("--{flag}={i}")),
                toml::Value::Float(x) => out.push(format!("--{flag}={x:?}")),
                other => bail!("{f}: {key} must be a string, number or boolean, got {other}"),
            }
        }
    }
    out.extend(rest);
    Ok(out)
}
