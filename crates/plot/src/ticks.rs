//! Tick labels formatted for their axis: as many decimals as the tick spacing needs
//! (no trailing `.0`), a true minus sign (−), powers of ten on logarithmic axes.

/// The spacing of about `n` round ticks ("1, 2, 5 × 10ᵏ") over `range`.
pub fn step(range: (f64, f64), n: usize) -> f64 {
    let raw = (range.1 - range.0).abs() / n.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    p * if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    }
}

/// `s` with `-` replaced by the minus sign and `-0` by `0`.
fn minus(s: &str) -> String {
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        return s.trim_start_matches('-').to_string();
    }
    s.replace('-', "−")
}

/// A number with `decimals` decimals, trailing zeros (and point) removed.
fn trimmed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    minus(&s)
}

/// Digits as Unicode superscripts (`-12` → `⁻¹²`).
pub fn superscript(k: i64) -> String {
    k.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// The label of tick `v` on a linear axis over `range` with about `n` ticks: the
/// decimals the spacing needs; scientific (`1.5×10⁻⁴`) for very large or small values.
pub fn linear(v: f64, range: (f64, f64), n: usize) -> String {
    let d = step(range, n);
    let big = range.0.abs().max(range.1.abs());
    if v.abs() < 1e-9 * d.max(f64::MIN_POSITIVE) || v == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&big) {
        let k = v.abs().log10().floor() as i64;
        let digits = ((k as f64 - d.log10()).ceil().max(0.0) as usize).min(6);
        let m = v / 10f64.powi(k as i32);
        return format!("{}×10{}", trimmed(m, digits), superscript(k));
    }
    // One decimal more than the spacing needs (trimmed if zero): ticks off the
    // estimated spacing (0.25 on a 0.2 grid) keep their digits.
    let decimals = (-d.log10()).ceil().max(0.0) as usize + 1;
    trimmed(v, decimals.min(12))
}

/// `v` for a title or legend: rounded to `sig` significant digits, trailing zeros
/// removed, a true minus sign (60 → `60`, 0.0221 → `0.0221`, π → `3.142` at 4).
pub fn number(v: f64, sig: usize) -> String {
    if !v.is_finite() || v == 0.0 {
        return if v == 0.0 { "0".into() } else { v.to_string() };
    }
    // The exponent of v once rounded to `sig` digits (9.99 → 10 at 2 digits).
    let rounded: f64 = format!("{:.*e}", sig.saturating_sub(1), v)
        .parse()
        .unwrap_or(v);
    let k = rounded.abs().log10().floor() as i64;
    if !(-4..6).contains(&k) {
        let m = rounded / 10f64.powi(k as i32);
        return format!("{}×10{}", trimmed(m, sig.saturating_sub(1)), superscript(k));
    }
    trimmed(v, (sig as i64 - 1 - k).max(0) as usize)
}

/// The label of tick `v` on a logarithmic axis: `10ᵏ` at a power of ten, otherwise
/// the plain number for moderate values (`0.02`, `300`) or `m×10ᵏ`.
pub fn log(v: f64) -> String {
    if !(v.is_finite() && v > 0.0) {
        return String::new();
    }
    let k = v.log10().round() as i64;
    if (v / 10f64.powi(k as i32) - 1.0).abs() < 1e-6 {
        return format!("10{}", superscript(k));
    }
    let e = v.log10().floor() as i64;
    let m = v / 10f64.powi(e as i32);
    if (-2..=3).contains(&e) {
        trimmed(v, (-e + 2).max(0) as usize)
    } else {
        format!("{}×10{}", trimmed(m, 2), superscript(e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_have_no_pointless_zeros_and_a_true_minus() {
        assert_eq!(linear(2.0, (0.0, 10.0), 10), "2");
        assert_eq!(linear(-0.5, (-1.0, 1.0), 10), "−0.5");
        assert_eq!(linear(0.25, (0.0, 1.0), 40), "0.25");
        assert_eq!(linear(-0.0, (-1.0, 1.0), 10), "0");
        assert_eq!(linear(2e-4, (0.0, 1e-3 / 2.0), 5), "2×10⁻⁴");
        assert_eq!(log(1e-3), "10⁻³");
        assert_eq!(log(100.0), "10²");
        assert_eq!(log(0.02), "0.02");
        assert_eq!(number(60.0, 4), "60");
        assert_eq!(number(0.022137, 3), "0.0221");
        assert_eq!(number(-std::f64::consts::PI, 4), "−3.142");
        assert_eq!(number(1.5e-7, 2), "1.5×10⁻⁷");
        assert_eq!(number(9.996e6, 3), "1×10⁷");
    }
}
