//! The studies name options by their field names; the command line spells them as
//! flags. This is the one map between the two, used for every error message. A
//! field is `--` + its name in kebab case unless [`RENAMED`] says otherwise; the
//! classifier's options, which share commands with others, have their own renames
//! ([`CLASSIFIER`]).

use cohesion_studies::StudyError;

/// Field names whose flag is not `--` + the name in kebab case.
pub const RENAMED: [(&str, &str); 9] = [
    ("grid", "the grid"),
    ("n_min", "--n"),
    ("n_max", "--n"),
    ("dalpha_deg", "--dalpha"),
    ("dbeta_deg", "--dbeta"),
    ("max_separation", "--max-separation"),
    ("state", "the configuration"),
    ("class", "the class column"),
    ("slice", "the non-planar slice"),
];

/// The fields of `ClassifyOptions` whose flag differs from the other commands'.
pub const CLASSIFIER: [(&str, &str); 1] = [("rtol", "--classify-rtol")];

/// The flag of an option field (`equilibrium_tol` → `--equilibrium-tol`).
pub fn flag(option: &str) -> String {
    flag_with(option, &[])
}

/// The flag of an option field, with the renames `extra` before [`RENAMED`].
pub fn flag_with(option: &str, extra: &[(&str, &str)]) -> String {
    extra
        .iter()
        .chain(RENAMED.iter())
        .find(|(name, _)| *name == option)
        .map_or_else(
            || format!("--{}", option.replace('_', "-")),
            |(_, f)| f.to_string(),
        )
}

/// A study error as a CLI error: the option named by its flag.
pub fn to_cli(e: StudyError) -> anyhow::Error {
    to_cli_with(e, &[])
}

/// [`to_cli`] with the renames `extra` (e.g. [`CLASSIFIER`]).
pub fn to_cli_with(e: StudyError, extra: &[(&str, &str)]) -> anyhow::Error {
    if let StudyError::Conflict {
        option,
        other,
        reason,
    } = &e
    {
        let (a, b) = (flag_with(option, extra), flag_with(other, extra));
        return anyhow::anyhow!("{a} conflicts with {b}: {reason}");
    }
    if let StudyError::TooLarge {
        option,
        value,
        requested,
        unit: "bytes of memory",
        limit,
    } = &e
    {
        return anyhow::anyhow!(
            "{} = {value} needs about {} of memory, above this command's budget of {} \
             (80 % of the available memory, or of --max-memory)",
            flag_with(option, extra),
            crate::limits::human(*requested),
            crate::limits::human(*limit),
        );
    }
    let msg = e.to_string();
    match e.option() {
        Some(option) if msg.starts_with(option) => {
            anyhow::anyhow!("{}{}", flag_with(option, extra), &msg[option.len()..])
        }
        _ => anyhow::anyhow!(msg),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_become_flags() {
        assert_eq!(flag("equilibrium_tol"), "--equilibrium-tol");
        assert_eq!(flag("rtol"), "--rtol");
        assert_eq!(flag_with("rtol", &CLASSIFIER), "--classify-rtol");
        let e = StudyError::invalid("t_max", -1.0, "positive and finite");
        assert_eq!(
            to_cli(e).to_string(),
            "--t-max must be positive and finite, got -1"
        );
        let c = StudyError::Conflict {
            option: "dtheta_slices",
            other: "dtheta",
            reason: "give one".into(),
        };
        assert_eq!(
            to_cli(c).to_string(),
            "--dtheta-slices conflicts with --dtheta: give one"
        );
        let m = StudyError::TooLarge {
            option: "n",
            value: "100".into(),
            requested: 3 << 30,
            unit: "bytes of memory",
            limit: 1 << 30,
        };
        let text = to_cli(m).to_string();
        assert!(
            text.starts_with("--n = 100 needs about 3.0 GiB of memory"),
            "{text}"
        );
        assert!(text.contains("budget of 1.0 GiB"), "{text}");
    }
}
