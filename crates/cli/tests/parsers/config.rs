//! Properties of `--config` files ([`cohesion_cli::config::options`]), TOML and JSON.

use cohesion_cli::config::options;
use proptest::prelude::*;

use crate::util::{config, file_like, finite, layout, ok_or_names, temp};

/// Pieces of config files, for text that parses part of the way.
const TOKENS: &str = "(n|t_end|arrangement|bogus|config|=|:|\"|\\[|\\]|\\{|\\}|,|\n|\r\n|\u{feff}| |0|1.5|nan|inf|true|\"ring\")*";

/// The options the files may set.
const NAMES: [&str; 6] = ["n", "t-end", "arrangement", "resume", "seed", "accuracy"];

/// A value of a config file.
#[derive(Clone, Debug)]
enum Value {
    /// A switch.
    Switch(bool),
    /// An integer.
    Int(i64),
    /// A finite number.
    Float(f64),
    /// A string.
    Text(String),
}

impl Value {
    /// The value as written in TOML (`toml`) or JSON.
    fn written(&self, toml: bool) -> String {
        match self {
            Value::Switch(b) => b.to_string(),
            Value::Int(i) => i.to_string(),
            Value::Float(x) if toml => format!("{x:?}"),
            Value::Float(x) => format!("{x}"),
            Value::Text(s) => format!("\"{s}\""),
        }
    }

    /// Whether the command-line option `arg` for `--flag` reads back as this value.
    fn matches(&self, flag: &str, arg: Option<&String>) -> bool {
        let value = arg.and_then(|a| a.strip_prefix(&format!("--{flag}=")));
        match self {
            Value::Switch(b) => arg.is_some_and(|a| *a == format!("--{flag}")) == *b,
            Value::Int(i) => value == Some(i.to_string().as_str()),
            Value::Float(x) => {
                value.and_then(|v| v.parse::<f64>().ok()).map(f64::to_bits) == Some(x.to_bits())
            }
            Value::Text(s) => value == Some(s.as_str()),
        }
    }
}

/// Distinct options with values.
fn entries() -> impl Strategy<Value = Vec<(&'static str, Value)>> {
    let value = prop_oneof![
        any::<bool>().prop_map(Value::Switch),
        any::<i64>().prop_map(Value::Int),
        finite().prop_map(Value::Float),
        "[a-z0-9:._-]{0,12}".prop_map(Value::Text),
    ];
    (
        prop::sample::subsequence(NAMES.to_vec(), 1..=6),
        prop::collection::vec(value, 6),
    )
        .prop_map(|(names, values)| names.into_iter().zip(values).collect())
}

/// The lines of a config file in TOML (`toml`) or JSON, one entry a line.
fn lines(entries: &[(&str, Value)], toml: bool) -> Vec<String> {
    let key = |k: &str| k.replace('-', "_");
    if toml {
        return entries
            .iter()
            .map(|(k, v)| format!("{} = {}", key(k), v.written(true)))
            .collect();
    }
    let mut out = vec!["{".to_string()];
    for (i, (k, v)) in entries.iter().enumerate() {
        let comma = if i + 1 < entries.len() { "," } else { "" };
        out.push(format!("\"{}\": {}{comma}", key(k), v.written(false)));
    }
    out.push("}".into());
    out
}

/// The option names as `expand` gets them.
fn names() -> Vec<String> {
    NAMES.iter().map(|s| s.to_string()).collect()
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in file_like(TOKENS), toml: bool) {
        let path = temp(if toml { "c.toml" } else { "c.json" }, &bytes);
        ok_or_names(options(&path, "school", &names()), &path).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn valid_files_read_back_bit_exact(e in entries(), toml: bool, bom: bool, crlf: bool) {
        let path = temp(if toml { "c.toml" } else { "c.json" }, &layout(&lines(&e, toml), bom, crlf));
        let args = options(&path, "school", &names()).map_err(|e| TestCaseError::fail(format!("{e:#}")))?;
        for (flag, v) in &e {
            let arg = args.iter().find(|a| *a == &format!("--{flag}") || a.starts_with(&format!("--{flag}=")));
            prop_assert!(v.matches(flag, arg), "{flag} = {v:?} became {arg:?}");
        }
    }

    #[test]
    fn one_bad_value_names_its_line(
        e in entries(),
        i in 0..6usize,
        bad in prop::sample::select(vec!["nan", "inf", "[1]", "{}", "\"a", "="]),
        toml: bool,
    ) {
        let i = i % e.len();
        let mut text = lines(&e, toml);
        let line = if toml { i + 1 } else { i + 2 };
        let (k, rest) = text[line - 1].split_once([':', '=']).unwrap();
        let comma = if rest.ends_with(',') { "," } else { "" };
        text[line - 1] = format!("{k}{} {bad}{comma}", if toml { " =" } else { ":" });
        let path = temp(if toml { "c.toml" } else { "c.json" }, &layout(&text, false, false));
        let err = options(&path, "school", &names()).err().map(|e| format!("{e:#}"));
        let at = format!("line {line}");
        prop_assert!(err.as_ref().is_some_and(|m| m.contains(&at) && !m.contains('\n')), "{err:?}, expected {at}");
    }
}
