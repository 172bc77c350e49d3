//! Numbers in data files: the shortest text that reads back to the same `f64`
//! (`docs/data.md`), in positional notation for ordinary magnitudes and in
//! exponent notation for very small or very large ones (`1.2e-12`, not
//! `0.0000000000012`).

use std::fmt::Write as _;

/// Appends `x` to `s` in the shortest round-trip form (see the module doc).
pub fn push(s: &mut String, x: f64) {
    let a = x.abs();
    // Rust's Display and LowerExp both print the shortest digits that round-trip.
    if a == 0.0 || !a.is_finite() || (1e-5..1e16).contains(&a) {
        write!(s, "{x}").expect("writing to a String");
    } else {
        write!(s, "{x:e}").expect("writing to a String");
    }
}

/// A number that displays in the shortest round-trip form (for `format!`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct N(pub f64);

impl std::fmt::Display for N {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut s = String::new();
        push(&mut s, self.0);
        f.write_str(&s)
    }
}

/// `x` in the shortest round-trip form.
pub fn fmt(x: f64) -> String {
    let mut s = String::new();
    push(&mut s, x);
    s
}

/// An optional number: empty when absent.
pub fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), fmt)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_stays_short() {
        let mut x = 0.8f64;
        for k in 0..4000 {
            // A spread of magnitudes and digit patterns (a linear congruence in the bits).
            let v = x * 10f64.powi((k % 60) - 30) * if k % 3 == 0 { -1.0 } else { 1.0 };
            let t = fmt(v);
            assert_eq!(
                t.parse::<f64>().unwrap().to_bits(),
                v.to_bits(),
                "{v:?} -> {t}"
            );
            assert!(t.len() <= 24, "{v:?} -> {t} is long");
            x = (x * 7.3 + 0.137).fract().max(0.01);
        }
        assert_eq!(fmt(4.4e-18), "4.4e-18");
        assert_eq!(fmt(0.1), "0.1");
        assert_eq!(fmt(-2.5), "-2.5");
        assert_eq!(fmt(0.0), "0");
        assert_eq!(fmt(1e20), "1e20");
    }
}
