//! Stability along a branch in the AUTO convention (E. Doedel et al., *AUTO-07P*
//! manual, 2007): stable parts solid, unstable parts dashed, one curve unbroken
//! where the stability changes.

use plotters::style::RGBColor;

use crate::chart::{Series, Stroke};

/// The runs of consecutive points of equal stability (a point where it changes
/// belongs to both runs, so the curve is unbroken), with whether each is stable.
pub fn runs(stable: &[bool]) -> Vec<(bool, Vec<usize>)> {
    let mut out: Vec<(bool, Vec<usize>)> = Vec::new();
    for (k, &s) in stable.iter().enumerate() {
        match out.last_mut() {
            Some((r, run)) if *r == s => run.push(k),
            Some((_, run)) => {
                let last = *run.last().unwrap_or(&k);
                out.push((s, vec![last, k]));
            }
            None => out.push((s, vec![k])),
        }
    }
    out
}

/// The curve through `points` in `colour`, solid where `stable[k]` and dashed
/// elsewhere; the first solid and the first dashed run carry the legend names
/// `names.0` and `names.1`.
pub fn by_stability(
    points: &[(f64, f64)],
    stable: &[bool],
    colour: RGBColor,
    names: (&str, &str),
) -> Vec<Series> {
    let (mut named_stable, mut named_unstable) = (false, false);
    let mut out = Vec::new();
    // Points without a stability (a shorter `stable`) are left out.
    let n = points.len().min(stable.len());
    for (s, run) in runs(&stable[..n]) {
        let named = if s {
            &mut named_stable
        } else {
            &mut named_unstable
        };
        let name = match *named {
            true => String::new(),
            false => (if s { names.0 } else { names.1 }).to_string(),
        };
        *named = true;
        out.push(Series {
            name,
            points: run.iter().map(|&k| points[k]).collect(),
            colour,
            stroke: Stroke::dashed_if(!s),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_of_stability_is_shared_by_both_runs() {
        let r = runs(&[true, true, false, false, true]);
        assert_eq!(
            r,
            vec![
                (true, vec![0, 1]),
                (false, vec![1, 2, 3]),
                (true, vec![3, 4])
            ]
        );
        let pts: Vec<(f64, f64)> = (0..5).map(|k| (k as f64, 0.0)).collect();
        let s = by_stability(
            &pts,
            &[true, true, false, false, true],
            RGBColor(0, 0, 0),
            ("s", "u"),
        );
        let names: Vec<&str> = s.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["s", "u", ""]);
        assert_eq!(s[1].stroke, Stroke::Dashed);
    }
}
