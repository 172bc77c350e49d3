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
    // A size names the fields it multiplies by their flags, and memory in bytes.
    let e = match e {
        StudyError::TooLarge {
            option,
            value,
            requested,
            unit,
            limit,
        } => StudyError::TooLarge {
            option,
            value: flags_in(&value, extra),
            requested,
            unit,
            limit,
        },
        e => e,
    };
    if let Some((option, value, requested, limit)) = e.memory_refusal() {
        let flag = flag_with(option, extra);
        return anyhow::anyhow!("{flag} = {value} {}", over_budget(requested, limit));
    }
    let msg = e.to_string();
    if let Some(name) = model_parameter(&e)
        && msg.starts_with(name)
    {
        return anyhow::anyhow!("{}{}", flag_with(name, extra), &msg[name.len()..]);
    }
    match e.option() {
        Some(option) if msg.starts_with(option) => {
            anyhow::anyhow!("{}{}", flag_with(option, extra), &msg[option.len()..])
        }
        _ => anyhow::anyhow!(msg),
    }
}

/// A memory request above the budget, in words: `needs about 3.0 GiB of memory,
/// above this command's budget of 1.0 GiB (…)`.
pub fn over_budget(requested: u128, limit: u128) -> String {
    format!(
        "needs about {} of memory, above this command's budget of {} \
         (80 % of the available memory, or of --max-memory)",
        crate::limits::human(requested),
        crate::limits::human(limit),
    )
}

/// `value` with every field named in parentheses spelled as its flag: the sizes of a
/// grid, `100 (dx) × 100 (dy)`, become `100 (--dx) × 100 (--dy)`.
fn flags_in(value: &str, extra: &[(&str, &str)]) -> String {
    let mut out = String::new();
    let mut rest = value;
    while let Some(open) = rest.find('(') {
        out.push_str(&rest[..=open]);
        rest = &rest[open + 1..];
        let close = rest.find(')').unwrap_or(0);
        let name = &rest[..close];
        if close > 0 && name.bytes().all(|b| b.is_ascii_lowercase() || b == b'_') {
            out.push_str(&flag_with(name, extra));
            rest = &rest[close..];
        }
    }
    out.push_str(rest);
    out
}

/// The parameter a model error names, when it is an option's field name
/// (`dx`, `spacing`), not a description (`swimmer 2's centre`).
fn model_parameter(e: &StudyError) -> Option<&str> {
    use cohesion_model::ModelError;
    let name = match e {
        StudyError::Model(ModelError::NonFinite { name, .. }) => name.as_str(),
        StudyError::Model(ModelError::BadParameter { name, .. }) => name,
        _ => return None,
    };
    let field = !name.is_empty() && name.bytes().all(|b| b.is_ascii_lowercase() || b == b'_');
    field.then_some(name)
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
        assert_eq!(
            flags_in("100 (dx) × 3 (dtheta_slices) (x)", &[]),
            "100 (--dx) × 3 (--dtheta-slices) (--x)"
        );
        assert_eq!(flags_in("[1, 2]", &[]), "[1, 2]");
        let nan = StudyError::Model(cohesion_model::ModelError::NonFinite {
            name: "dx".into(),
            value: f64::NAN,
        });
        assert_eq!(to_cli(nan).to_string(), "--dx must be finite, got NaN");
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
