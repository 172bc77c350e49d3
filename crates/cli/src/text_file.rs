//! The text of the input files (swimmer files, `--points` files, `--config` files):
//! read within the memory budget, checked to be UTF-8, with a leading UTF-8
//! byte-order mark (`EF BB BF`) accepted and removed in every format (TOML, JSON
//! and CSV alike), and parse errors turned into one line that names the file, the
//! line and column, and the text at fault.
//!
//! Line endings may be `\n` or `\r\n`. Lines and columns count from 1; columns
//! count characters, not bytes.

use std::io::Read;
use std::path::Path;

use anyhow::{Context, Result, bail};

/// The UTF-8 byte-order mark, accepted (and removed) at the start of every file.
pub const BOM: char = '\u{feff}';

/// The longest excerpt of a file quoted in an error message, in characters.
const EXCERPT: usize = 40;

/// `text` without a leading byte-order mark.
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix(BOM).unwrap_or(text)
}

/// Reads the whole text of the `kind` file `path` (e.g. "swimmer file"), refusing
/// one longer than `cap` bytes or whose length times `factor` (the memory its parse
/// may need per byte) exceeds the memory budget, one that is not UTF-8, and one
/// that is empty. Pipes and devices are read up to the same limit.
pub fn read_text(kind: &str, path: &Path, factor: u128, cap: u64) -> Result<String> {
    let shown = path.display();
    let meta = std::fs::metadata(path).with_context(|| format!("cannot read {kind} {shown}"))?;
    if meta.is_dir() {
        bail!("cannot read {kind} {shown}: it is a directory");
    }
    let budget = crate::limits::budget().bytes;
    let limit = u64::try_from(budget / factor.max(1))
        .unwrap_or(u64::MAX)
        .min(cap);
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(limit + 1).read_to_end(&mut bytes))
        .with_context(|| format!("cannot read {kind} {shown}"))?;
    if bytes.len() as u64 > limit {
        let why = if limit == cap {
            format!("the most a {kind} may hold")
        } else {
            format!("as its parse may take {factor} times that in memory (--max-memory)")
        };
        bail!(
            "{kind} {shown} is too large: more than {}, {why}",
            crate::limits::human(limit.into())
        );
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let (line, col) = line_col(&String::from_utf8_lossy(&e.as_bytes()[..at]), at);
        anyhow::anyhow!("{kind} {shown}, line {line}, column {col}: not UTF-8 text")
    })?;
    let text = match text.strip_prefix(BOM) {
        Some(rest) => rest.to_string(),
        None => text,
    };
    if text.trim().is_empty() {
        bail!("{kind} {shown} is empty");
    }
    Ok(text)
}

/// The line and column (from 1, in characters) of the byte `offset` of `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = floor_boundary(text, offset.min(text.len()));
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

/// `s` quoted for an error message, cut to [`EXCERPT`] characters.
pub fn excerpt(s: &str) -> String {
    if s.chars().count() <= EXCERPT {
        format!("{s:?}")
    } else {
        let cut: String = s.chars().take(EXCERPT).collect();
        format!("{cut:?}…")
    }
}

/// The word of `text` around the byte `offset` (up to the nearest blank or
/// `,;:=[]{}`), quoted; `"the end of the file"` past the end.
pub fn near(text: &str, offset: usize) -> String {
    let stop = |c: char| c.is_whitespace() || ",;:=[]{}".contains(c);
    let offset = floor_boundary(text, offset.min(text.len()));
    let start = text[..offset].rfind(stop).map_or(0, |i| {
        i + text[i..].chars().next().map_or(1, char::len_utf8)
    });
    let end = text[offset..].find(stop).map_or(text.len(), |i| offset + i);
    match &text[start..end] {
        "" => match text[offset..].chars().next() {
            Some(c) => format!("at {:?}", c.to_string()),
            None => "at the end of the file".into(),
        },
        word => format!("at {}", excerpt(word)),
    }
}

/// A TOML parse error of the `kind` file `path` with the text `text`, on one line.
pub fn toml_error(kind: &str, path: &Path, text: &str, e: &toml::de::Error) -> anyhow::Error {
    let message = one_line(e.message());
    match e.span() {
        Some(span) => {
            let (line, col) = line_col(text, span.start);
            let bad = match text.get(span.clone()) {
                Some(s) if !s.trim().is_empty() && span.len() <= 200 => {
                    format!("at {}", excerpt(s.trim()))
                }
                _ => near(text, span.start),
            };
            anyhow::anyhow!(
                "malformed {kind} {}, line {line}, column {col}: {message} ({bad})",
                path.display()
            )
        }
        None => anyhow::anyhow!("malformed {kind} {}: {message}", path.display()),
    }
}

/// A JSON parse error of the `kind` file `path` with the text `text`, on one line.
pub fn json_error(kind: &str, path: &Path, text: &str, e: &serde_json::Error) -> anyhow::Error {
    let full = one_line(&e.to_string());
    let (line, col) = (e.line(), e.column());
    if line == 0 {
        return anyhow::anyhow!("malformed {kind} {}: {full}", path.display());
    }
    let suffix = format!(" at line {line} column {col}");
    let message = full.strip_suffix(&suffix).unwrap_or(&full);
    let start = text
        .split('\n')
        .take(line - 1)
        .map(|l| l.len() + 1)
        .sum::<usize>();
    // Column 0: the line ending that ends the line before.
    let offset = match col {
        0 => start.saturating_sub(1),
        c => start + c - 1,
    }
    .min(text.len());
    let (line, col) = line_col(text, offset);
    anyhow::anyhow!(
        "malformed {kind} {}, line {line}, column {col}: {message} ({})",
        path.display(),
        near(text, offset)
    )
}

/// `s` with its lines joined by spaces.
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The largest char boundary of `s` at or before `i`.
fn floor_boundary(s: &str, mut i: usize) -> usize {
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_and_excerpts() {
        let text = "a = 1\nbé = [1, nan]\n";
        assert_eq!(line_col(text, 0), (1, 1));
        assert_eq!(line_col(text, text.find('[').unwrap()), (2, 6));
        assert_eq!(near(text, text.find("nan").unwrap() + 1), "at \"nan\"");
        assert_eq!(near(text, text.len()), "at the end of the file");
        assert!(excerpt(&"x".repeat(1000)).len() < 50);
    }
}
