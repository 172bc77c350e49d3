//! The rows of sweep files: one CSV line per point, `index` first, the class in its
//! own column (`error` for a point whose classification failed, with no evidence),
//! optional evidence empty where it does not apply. Numbers are written in the
//! shortest round-trip form ([`crate::num`]), so that the same point always gives
//! the same bytes.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use anyhow::Result;
use cohesion_studies::classify::{Classification, NonPlanarClassification, PaperParameters};
use cohesion_studies::sweep::ClassCounts;
use cohesion_studies::{MotionClass, StudyError};

/// Column names of sweep files.
pub const HEADER: &str = "index,dx,dy,dtheta,class,t_event,period,rotation,winding1,winding2,self_intersections1,self_intersections2,heading_reversals1,heading_reversals2,translation_x,translation_y,mutual_crossings";

/// Column names of non-planar sweep files (paper §III.D parameters, angles in degrees).
pub const NONPLANAR_HEADER: &str = "index,dx,dy,dz,dalpha_deg,dbeta_deg,class,t_event,period,returns,omega1,omega2,rotation_number,lab_rotation_per_return";

/// The class column's entry of a point whose classification failed.
pub const FAILED: &str = "error";

use crate::num::{N, opt};

fn pair<T: ToString>(v: Option<[T; 2]>) -> (String, String) {
    v.map_or((String::new(), String::new()), |[a, b]| {
        (a.to_string(), b.to_string())
    })
}

/// One row of [`HEADER`] (without newline).
pub fn planar_row(index: usize, q: &[f64; 3], c: &Result<Classification, StudyError>) -> String {
    let mut s = format!("{index},{},{},{}", N(q[0]), N(q[1]), N(q[2]));
    let Ok(c) = c else {
        s.push_str(",error,,,,,,,,,,,,");
        return s;
    };
    let (w, si, hr, tr) = (
        pair(c.windings.map(|w| w.map(N))),
        pair(c.self_intersections),
        pair(c.heading_reversals),
        pair(c.translation.map(|t| t.map(N))),
    );
    write!(
        s,
        ",{},{},{},{},{},{},{},{},{},{},{},{},{}",
        c.class,
        opt(c.t_event),
        opt(c.period),
        opt(c.rotation),
        w.0,
        w.1,
        si.0,
        si.1,
        hr.0,
        hr.1,
        tr.0,
        tr.1,
        c.mutual_crossings.map_or(String::new(), |m| m.to_string())
    )
    .expect("writing to a string");
    s
}

/// One row of [`NONPLANAR_HEADER`] (without newline).
pub fn nonplanar_row(
    index: usize,
    p: &PaperParameters,
    c: &Result<NonPlanarClassification, StudyError>,
) -> String {
    let mut s = format!(
        "{index},{},{},{},{},{}",
        N(p.dx),
        N(p.dy),
        N(p.dz),
        N(p.dalpha_deg),
        N(p.dbeta_deg)
    );
    let Ok(c) = c else {
        s.push_str(",error,,,,,,,");
        return s;
    };
    write!(
        s,
        ",{},{},{},{},{},{},{},{}",
        c.class,
        opt(c.t_event),
        opt(c.period),
        c.returns.map_or(String::new(), |k| k.to_string()),
        opt(c.frequencies.first().copied()),
        opt(c.frequencies.get(1).copied()),
        opt(c.rotation_number),
        opt(c.lab_rotation_per_return)
    )
    .expect("writing to a string");
    s
}

/// A row with every number rewritten in the canonical shortest form ([`crate::num`]):
/// the same point gives the same bytes whichever version of the tool wrote the row
/// (older ones wrote `0.0000000000012` for `1.2e-12`). Text fields (the class) and
/// empty fields are kept.
pub fn canonical(row: &str) -> String {
    row.split(',')
        .map(|f| match f.parse::<f64>() {
            Ok(v) if !f.is_empty() => N(v).to_string(),
            _ => f.to_string(),
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// The column of the class in rows with this header.
pub fn class_column(header: &str) -> usize {
    header.split(',').position(|c| c == "class").unwrap_or(4)
}

/// The class of a row (`Some(None)` for a failed point; `None` if the column is not
/// a class).
pub fn class_of(row: &str, column: usize) -> Option<Option<MotionClass>> {
    match row.split(',').nth(column)? {
        FAILED => Some(None),
        name => name.parse().ok().map(Some),
    }
}

/// The counts keyed by the names written in the class column, in name order.
pub fn by_name(counts: &ClassCounts) -> BTreeMap<&'static str, usize> {
    let mut m: BTreeMap<&'static str, usize> = counts
        .classes
        .iter()
        .map(|(c, &n)| (c.as_str(), n))
        .collect();
    if counts.failed > 0 {
        m.insert(FAILED, counts.failed);
    }
    m
}
