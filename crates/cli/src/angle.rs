//! Angles on the command line: a plain number of radians, or a multiple of π
//! written as `pi`, `-pi/4`, `2pi/3`, `0.5pi`, `pi*3/4` (case-insensitive).

use std::f64::consts::PI;

/// Parses an angle in radians (see the module documentation for the forms).
pub fn parse_angle(s: &str) -> Result<f64, String> {
    let t = s.trim().to_ascii_lowercase().replace([' ', '*'], "");
    if let Ok(v) = t.parse::<f64>() {
        return Ok(v);
    }
    let bad = || {
        format!(
            "invalid angle {s:?}: expected radians (e.g. 0.785) or a multiple of pi (e.g. pi/4, -2pi/3)"
        )
    };
    let (num, den) = match t.split_once('/') {
        Some((a, b)) => (a.to_string(), b.parse::<f64>().map_err(|_| bad())?),
        None => (t.clone(), 1.0),
    };
    let pos = num.find("pi").ok_or_else(bad)?;
    let (coef, rest) = (&num[..pos], &num[pos + 2..]);
    let c = match coef {
        "" | "+" => 1.0,
        "-" => -1.0,
        c => c.parse::<f64>().map_err(|_| bad())?,
    };
    let c2 = if rest.is_empty() {
        1.0
    } else {
        rest.parse::<f64>().map_err(|_| bad())?
    };
    if den == 0.0 {
        return Err(bad());
    }
    Ok(c * c2 * PI / den)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms() {
        let cases = [
            ("0.5", 0.5),
            ("pi", PI),
            ("-pi/4", -PI / 4.0),
            ("2pi/3", 2.0 * PI / 3.0),
            ("0.5pi", PI / 2.0),
            ("pi*3/4", 3.0 * PI / 4.0),
            ("PI/12", PI / 12.0),
        ];
        for (s, v) in cases {
            assert!((parse_angle(s).unwrap() - v).abs() < 1e-15, "{s}");
        }
        assert!(parse_angle("pie").is_err());
        assert!(parse_angle("pi/0").is_err());
        assert!(parse_angle("x").is_err());
    }
}
