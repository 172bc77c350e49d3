//! `--config FILE` for `cohesion school` and `cohesion ensemble`: a TOML file (or a
//! JSON object, if the name ends in `.json`) whose keys are the command's long
//! options (`snake_case` or `kebab-case`), e.g.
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
//! `true` stands for a switch (`resume = true`), `false` for its absence. Values
//! are strings, numbers (finite: TOML's `nan` and `inf` are refused) or booleans.
//! A UTF-8 byte-order mark and `\r\n` line endings are accepted
//! ([`crate::text_file`]); every error is one line naming the file, the line and
//! the key or value at fault.

use std::fmt;
use std::path::Path;

use anyhow::{Context, Result, bail};
use serde::de::{Deserializer, MapAccess, Visitor};

use crate::text_file::{excerpt, json_error, line_col, read_text, toml_error};

/// What the file's text may take in memory while it is parsed, per byte.
const PARSE_FACTOR: u128 = 8;
/// The longest config file, in bytes.
const MAX_BYTES: u64 = 1 << 20;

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
        out.extend(options(Path::new(f), &args[pos], &names)?);
    }
    out.extend(rest);
    Ok(out)
}

/// The options of the config file `path` for `cohesion command`, whose long options
/// are `names`.
pub fn options(path: &Path, command: &str, names: &[String]) -> Result<Vec<String>> {
    let kind = "config file";
    let text = read_text(kind, path, PARSE_FACTOR, MAX_BYTES)?;
    let json = path.extension().is_some_and(|e| e == "json");
    let entries = if json {
        let Entries(e) = serde_json::from_str::<Entries<serde_json::Value>>(&text)
            .map_err(|e| json_error(kind, path, &text, &e))?;
        e.into_iter()
            .map(|(k, v)| {
                let at = text.find(&format!("{k:?}")).unwrap_or(0);
                (k, json_value(v), at)
            })
            .collect::<Vec<_>>()
    } else {
        type Spanned<T> = toml::Spanned<T>;
        let Entries(e) = toml::from_str::<Entries<Spanned<toml::Value>>>(&text)
            .map_err(|e| toml_error(kind, path, &text, &e))?;
        e.into_iter()
            .map(|(k, v)| {
                let at = v.span().start;
                (k, toml_value(v.into_inner()), at)
            })
            .collect()
    };
    let mut out = Vec::new();
    for (key, value, at) in entries {
        let (line, _) = line_col(&text, at);
        let here = format!("config file {}, line {line}", path.display());
        let flag = key.replace('_', "-");
        if flag == "config" || !names.contains(&flag) {
            bail!(
                "{here}: unknown option {} for `cohesion {command}`",
                excerpt(&key)
            );
        }
        match value {
            Value::Switch(true) => out.push(format!("--{flag}")),
            Value::Switch(false) => {}
            Value::Text(s) => out.push(format!("--{flag}={s}")),
            Value::Bad(what) => {
                bail!("{here}: {key} must be a finite number, a string or a boolean, got {what}")
            }
        }
    }
    Ok(out)
}

/// A value of the file, as the command line will see it.
enum Value {
    /// A switch, given or not.
    Switch(bool),
    /// The text of an option's value.
    Text(String),
    /// A value that no option takes (described).
    Bad(String),
}

/// The command-line form of a TOML value.
fn toml_value(v: toml::Value) -> Value {
    match v {
        toml::Value::Boolean(b) => Value::Switch(b),
        toml::Value::String(s) => Value::Text(s),
        toml::Value::Integer(i) => Value::Text(i.to_string()),
        toml::Value::Float(x) if x.is_finite() => Value::Text(format!("{x:?}")),
        other => Value::Bad(excerpt(&other.to_string())),
    }
}

/// The command-line form of a JSON value.
fn json_value(v: serde_json::Value) -> Value {
    match v {
        serde_json::Value::Bool(b) => Value::Switch(b),
        serde_json::Value::String(s) => Value::Text(s),
        serde_json::Value::Number(n) => Value::Text(n.to_string()),
        other => Value::Bad(excerpt(&other.to_string())),
    }
}

/// The entries of a table, in the file's order, each key once.
struct Entries<V>(Vec<(String, V)>);

impl<'de, V: serde::Deserialize<'de>> serde::Deserialize<'de> for Entries<V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_map(EntriesVisitor(std::marker::PhantomData))
    }
}

/// Visits a table's entries.
struct EntriesVisitor<V>(std::marker::PhantomData<V>);

impl<'de, V: serde::Deserialize<'de>> Visitor<'de> for EntriesVisitor<V> {
    type Value = Entries<V>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a table of options")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let mut out: Vec<(String, V)> = Vec::new();
        let mut seen = std::collections::HashSet::new();
        while let Some(key) = map.next_key::<String>()? {
            if !seen.insert(key.clone()) {
                return Err(serde::de::Error::custom(format!(
                    "the option {key:?} is given twice"
                )));
            }
            let value = map.next_value()?;
            out.push((key, value));
        }
        Ok(Entries(out))
    }
}
