//! `--points` files: a CSV list of planar configurations for `cohesion phase`.
//!
//! ```text
//! dx,dy,dtheta
//! 0.5,1,0
//! 1,1,pi/4
//! ```
//!
//! The header names the columns; it must hold `dx`, `dy` and `dtheta` (in any
//! order, angles in radians or as multiples of `pi`) and may hold others, which are
//! ignored, but no name twice and none empty. Every row must have as many fields as
//! the header. Blank lines are skipped; a UTF-8 byte-order mark at the start and
//! `\r\n` line endings are accepted (as in every input file, [`crate::text_file`]).
//! Values must be finite. Lines longer than [`MAX_LINE`] bytes are refused, and the
//! file is read line by line, so no line is held whole beyond that. Every error
//! is one line naming the file, the line, the field and the value at fault.

use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::text_file::{BOM, excerpt};

/// The longest line of a points file, in bytes.
pub const MAX_LINE: usize = 1 << 16;

/// Reads a points file with a header naming the columns `dx,dy,dtheta`.
pub fn read_points(path: &Path) -> Result<Vec<[f64; 3]>> {
    let file =
        File::open(path).with_context(|| format!("cannot read points file {}", path.display()))?;
    let mut lines = Lines {
        path,
        reader: BufReader::new(file),
        buf: Vec::new(),
        number: 0,
    };
    let names: Vec<String> = loop {
        match lines.next_line()? {
            None => bail!("points file {} is empty", path.display()),
            Some((_, l)) if l.trim().is_empty() => {}
            Some((_, l)) => break l.split(',').map(|h| h.trim().to_string()).collect(),
        }
    };
    let columns = lines.columns(&names)?;
    let room = crate::limits::budget().bytes / std::mem::size_of::<[f64; 3]>() as u128;
    let mut pts = Vec::new();
    while let Some((number, line)) = lines.next_line()? {
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let at = format!("points file {}, line {number}", path.display());
        if fields.len() != names.len() {
            bail!(
                "{at}: {} fields, but the header names {} ({})",
                fields.len(),
                names.len(),
                excerpt(&names.join(","))
            );
        }
        let mut p = [0.0; 3];
        for (v, (&i, name)) in p.iter_mut().zip(columns.iter().zip(NAMES)) {
            *v = value(&at, i, name, fields[i])?;
        }
        if pts.len() == pts.capacity() && (2 * pts.len() as u128 + 4) > room {
            bail!("{at}: more points than fit in the memory allowed (--max-memory)");
        }
        pts.push(p);
    }
    if pts.is_empty() {
        bail!(
            "points file {} lists no points (only the header)",
            path.display()
        );
    }
    Ok(pts)
}

/// The three columns read, in the order of a point.
const NAMES: [&str; 3] = ["dx", "dy", "dtheta"];

/// The value of the field `i` (column `name`), finite.
fn value(at: &str, i: usize, name: &str, s: &str) -> Result<f64> {
    let field = format!("{at}, field {} ({name})", i + 1);
    let v = crate::angle::parse_angle(s)
        .map_err(|_| anyhow::anyhow!("{field}: {} is not a number", excerpt(s)))?;
    if !v.is_finite() {
        bail!("{field}: {} is not a finite number", excerpt(s));
    }
    Ok(v)
}

/// The lines of a points file, read one at a time.
struct Lines<'a, R> {
    /// The file's path (for messages).
    path: &'a Path,
    /// The reader.
    reader: R,
    /// The current line's bytes.
    buf: Vec<u8>,
    /// The current line's number (from 1).
    number: usize,
}

impl<R: BufRead> Lines<'_, R> {
    /// The next line, without its line ending (and, on line 1, a byte-order mark);
    /// `None` at the end of the file.
    fn next_line(&mut self) -> Result<Option<(usize, &str)>> {
        self.buf.clear();
        self.number += 1;
        let at = || format!("points file {}, line {}", self.path.display(), self.number);
        let mut any = false;
        loop {
            let chunk = self
                .reader
                .fill_buf()
                .with_context(|| format!("cannot read {}", at()))?;
            if chunk.is_empty() {
                break;
            }
            any = true;
            let end = chunk.iter().position(|&b| b == b'\n');
            let take = end.unwrap_or(chunk.len());
            self.buf.extend_from_slice(&chunk[..take.min(MAX_LINE + 1)]);
            self.reader.consume(end.map_or(take, |e| e + 1));
            if self.buf.len() > MAX_LINE {
                bail!("{}: the line is longer than {MAX_LINE} bytes", at());
            }
            if end.is_some() {
                break;
            }
        }
        if !any {
            return Ok(None);
        }
        if self.buf.last() == Some(&b'\r') {
            self.buf.pop();
        }
        let text = std::str::from_utf8(&self.buf).map_err(|e| {
            anyhow::anyhow!("{}, byte {}: not UTF-8 text", at(), e.valid_up_to() + 1)
        })?;
        let text = match self.number {
            1 => text.strip_prefix(BOM).unwrap_or(text),
            _ => text,
        };
        Ok(Some((self.number, text)))
    }

    /// The positions of `dx`, `dy`, `dtheta` in the header `names`, which must
    /// name no column twice and none empty.
    fn columns(&self, names: &[String]) -> Result<[usize; 3]> {
        let at = format!("points file {}, line {}", self.path.display(), self.number);
        for (i, h) in names.iter().enumerate() {
            if h.is_empty() {
                bail!("{at}: column {} of the header has no name", i + 1);
            }
            if names[..i].contains(h) {
                bail!("{at}: the header names the column {} twice", excerpt(h));
            }
        }
        let col = |name: &str| {
            names.iter().position(|h| h == name).with_context(|| {
                format!(
                    "{at}: no column {name:?} in the header {} (need dx, dy and dtheta)",
                    excerpt(&names.join(","))
                )
            })
        };
        Ok([col("dx")?, col("dy")?, col("dtheta")?])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `read_points` on a temporary file holding `bytes`: the points or the error.
    fn read(name: &str, bytes: &[u8]) -> Result<Vec<[f64; 3]>, String> {
        let path = std::env::temp_dir().join(format!("cohesion-{}-{name}", std::process::id()));
        std::fs::write(&path, bytes).unwrap();
        let result = read_points(&path).map_err(|e| format!("{e:#}"));
        std::fs::remove_file(&path).unwrap();
        result
    }

    #[test]
    fn lines_are_counted_as_in_the_file() {
        let e = read("blank.csv", b"dx,dy,dtheta\n\n1,1,0\n\n1,x,0\n").unwrap_err();
        assert!(e.contains("line 5, field 2 (dy): \"x\""), "{e}");
        let p = read("bom.csv", b"\xEF\xBB\xBFdtheta,dy,dx\r\n0.5,2,1\r\n").unwrap();
        assert_eq!(p, [[1.0, 2.0, 0.5]]);
    }

    #[test]
    fn a_huge_line_is_refused_and_not_quoted() {
        let mut bytes = b"dx,dy,dtheta\n1,1,".to_vec();
        bytes.extend(std::iter::repeat_n(b'9', 3 * MAX_LINE));
        let e = read("huge.csv", &bytes).unwrap_err();
        assert!(e.contains("line 2") && e.len() < 200, "{e}");
        let e = read("long.csv", &bytes[..MAX_LINE]).unwrap_err();
        assert!(e.contains("line 2, field 3") && e.len() < 200, "{e}");
    }
}
