//! Properties of `--points` files ([`cohesion_cli::points_file::read_points`]).

use cohesion_cli::points_file::read_points;
use proptest::prelude::*;

use crate::util::{config, file_like, finite, layout, ok_or_names, same, temp};

/// Pieces of points files, for text that parses part of the way.
const TOKENS: &str =
    "(dx|dy|dtheta|x|,|,,|\n|\r\n|\r|\u{feff}| |0|1.5|-2e3|nan|inf|pi/4|pi/0|\u{e9})*";

/// The text of a points file with `extra` (an ignored column) after the three.
fn lines(points: &[[f64; 3]], extra: bool) -> Vec<String> {
    let tail = if extra { ",note" } else { "" };
    let mut out = vec![format!("dx,dy,dtheta{tail}")];
    for p in points {
        let tail = if extra { ",x" } else { "" };
        out.push(format!("{},{},{}{tail}", p[0], p[1], p[2]));
    }
    out
}

/// Points of finite coordinates.
fn points() -> impl Strategy<Value = Vec<[f64; 3]>> {
    prop::collection::vec([finite(), finite(), finite()], 1..12)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in file_like(TOKENS)) {
        let path = temp("p.csv", &bytes);
        ok_or_names(read_points(&path), &path).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn valid_files_read_back_bit_exact(
        pts in points(), bom: bool, crlf: bool, extra: bool
    ) {
        let path = temp("p.csv", &layout(&lines(&pts, extra), bom, crlf));
        let back = read_points(&path).map_err(|e| TestCaseError::fail(format!("{e:#}")))?;
        prop_assert!(same(pts.as_flattened(), back.as_flattened()), "{pts:?} read back as {back:?}");
    }

    #[test]
    fn one_bad_field_names_its_line(
        pts in points(),
        (row, col) in (0..12usize, 0..3usize),
        bad in prop::sample::select(vec!["abc", "nan", "-inf", "1..2", "", "pi/0", "1,2"]),
        crlf: bool,
    ) {
        let row = row % pts.len();
        let mut text = lines(&pts, false);
        let mut fields: Vec<String> = text[row + 1].split(',').map(String::from).collect();
        fields[col] = bad.to_string();
        text[row + 1] = fields.join(",");
        let path = temp("p.csv", &layout(&text, false, crlf));
        let e = read_points(&path).err().map(|e| format!("{e:#}"));
        let line = format!("line {}", row + 2);
        prop_assert!(e.as_ref().is_some_and(|m| m.contains(&line) && !m.contains('\n')), "{e:?}, expected {line}");
    }
}
