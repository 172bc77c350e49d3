//! Angles on the command line: a plain number of radians, a multiple of π
//! written as `pi`, `-pi/4`, `2pi/3`, `0.5pi`, `pi*3/4` (case-insensitive), or
//! degrees with the suffix `deg` (`45deg`). An angle in radians beyond 2π in
//! magnitude is most likely degrees: [`warn_radians`] says so on stderr.

use std::f64::consts::PI;

/// Parses an angle in radians (see the module documentation for the forms).
pub fn parse_angle(s: &str) -> Result<f64, String> {
    let t = s.trim().to_ascii_lowercase().replace([' ', '*'], "");
    if let Ok(v) = t.parse::<f64>() {
        return Ok(v);
    }
    if let Some(d) = t.strip_suffix("deg") {
        return d.parse::<f64>().map(f64::to_radians).map_err(|_| {
            format!("invalid angle {s:?}: expected a number of degrees before `deg`")
        });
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

/// The warning for an angle `value` in radians given to `flag`, if it exceeds 2π in
/// magnitude (a number of degrees taken as radians, most likely).
pub fn radians_warning(flag: &str, value: f64) -> Option<String> {
    (value.is_finite() && value.abs() > 2.0 * PI).then(|| {
        format!(
            "warning: {flag} {value} is taken in radians ({:.2} turns); did you mean degrees? write {value}deg",
            value / (2.0 * PI)
        )
    })
}

/// Prints [`radians_warning`] on stderr, if any.
pub fn warn_radians(flag: &str, value: f64) {
    if let Some(w) = radians_warning(flag, value) {
        eprintln!("{w}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degrees_and_the_radians_warning() {
        assert!((parse_angle("45deg").unwrap() - PI / 4.0).abs() < 1e-15);
        assert!((parse_angle("-180 deg").unwrap() + PI).abs() < 1e-15);
        assert!(parse_angle("xdeg").is_err());
        assert!(radians_warning("--dtheta", 45.0).unwrap().contains("45deg"));
        assert!(radians_warning("--dtheta", 2.0 * PI).is_none());
        assert!(radians_warning("--dtheta", -6.3).is_some());
    }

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
