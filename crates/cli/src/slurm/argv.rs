//! The options a user gave to the command inside `cohesion slurm`, written back as
//! arguments for the job script: those set on the command line (or from
//! `--config`), in the command's definition order, each as `--long=VALUE` or
//! `--switch`. Defaults are left out, so a task runs exactly what was asked.

use anyhow::{Result, bail};
use clap::ArgMatches;
use clap::parser::ValueSource;

/// The explicit options of `matches` (the matches of `command`), except the `skip`
/// ids; an id in `refuse` given by the user is an error naming its flag and `why`.
pub fn explicit(
    command: &clap::Command,
    matches: &ArgMatches,
    skip: &[&str],
    refuse: &[(&str, &str)],
) -> Result<Vec<String>> {
    let mut args = Vec::new();
    for arg in command.get_arguments() {
        let id = arg.get_id().as_str();
        if matches.value_source(id) != Some(ValueSource::CommandLine) || skip.contains(&id) {
            continue;
        }
        let Some(long) = arg.get_long() else {
            bail!("cohesion slurm cannot pass on the positional argument {id}");
        };
        if let Some((_, why)) = refuse.iter().find(|(r, _)| *r == id) {
            bail!("--{long} is not for cohesion slurm: {why}");
        }
        if !arg.get_action().takes_values() {
            args.push(format!("--{long}"));
            continue;
        }
        let Some(occurrences) = matches.get_raw_occurrences(id) else {
            continue;
        };
        for values in occurrences {
            let mut values = values
                .map(|v| match v.to_str() {
                    Some(v) => Ok(v.to_string()),
                    None => bail!("--{long}: the value {v:?} is not UTF-8"),
                })
                .collect::<Result<Vec<_>>>()?;
            // `--dx=-3:3:9`: one word that no parser can take for another flag.
            if values.len() == 1 {
                args.push(format!("--{long}={}", values.remove(0)));
            } else {
                args.push(format!("--{long}"));
                args.extend(values);
            }
        }
    }
    Ok(args)
}
