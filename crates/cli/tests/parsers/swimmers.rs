//! Properties of swimmer files ([`cohesion_cli::swimmer_file::read`]), TOML and JSON.

use cohesion_cli::swimmer_file::{SwimmerSpec, read};
use proptest::prelude::*;

use crate::util::{config, file_like, finite, layout, ok_or_names, same, temp};

/// Pieces of swimmer files, for text that parses part of the way.
const TOKENS: &str = "(\\[\\[swimmer\\]\\]|swimmers|centre|orientation|model|\"3d\"|=|:|\\[|\\]|\\{|\\}|,|\"|\n|\r\n|\u{feff}| |0|1.5|nan|inf|1e999)*";

/// The lines of a swimmer file in TOML (`toml`) or JSON, one vector a line.
fn lines(swimmers: &[SwimmerSpec], toml: bool) -> Vec<String> {
    let list = |v: &[f64]| {
        let t: Vec<String> = v
            .iter()
            .map(|x| {
                if toml {
                    format!("{x:?}")
                } else {
                    format!("{x}")
                }
            })
            .collect();
        format!("[{}]", t.join(", "))
    };
    let mut out = Vec::new();
    if toml {
        out.push("model = \"3d\"".into());
        for s in swimmers {
            out.push("[[swimmer]]".into());
            out.push(format!("centre = {}", list(&s.centre)));
            out.push(format!("orientation = {}", list(&s.orientation)));
        }
    } else {
        out.push("{\"model\": \"3d\", \"swimmers\": [".into());
        for (i, s) in swimmers.iter().enumerate() {
            let comma = if i + 1 < swimmers.len() { "," } else { "" };
            out.push(format!("{{\"centre\": {},", list(&s.centre)));
            out.push(format!(
                "\"orientation\": {}}}{comma}",
                list(&s.orientation)
            ));
        }
        out.push("]}".into());
    }
    out
}

/// Two to six swimmers of one dimension, with orientations that can be normalised.
fn swimmers() -> impl Strategy<Value = Vec<SwimmerSpec>> {
    (2..4usize).prop_flat_map(|d| {
        let unit = prop::collection::vec(-1e3..1e3f64, d)
            .prop_filter("a direction", |v| v.iter().any(|x| x.abs() > 1e-3));
        let one = (prop::collection::vec(finite(), d), unit).prop_map(|(centre, orientation)| {
            SwimmerSpec {
                centre,
                orientation,
                speed: None,
                length: None,
            }
        });
        prop::collection::vec(one, 2..6)
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in file_like(TOKENS), toml: bool) {
        let path = temp(if toml { "s.toml" } else { "s.json" }, &bytes);
        ok_or_names(read(&path), &path).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn valid_files_read_back_bit_exact(sw in swimmers(), toml: bool, bom: bool, crlf: bool) {
        let name = if toml { "s.toml" } else { "s.json" };
        let path = temp(name, &layout(&lines(&sw, toml), bom, crlf));
        let back = read(&path).map_err(|e| TestCaseError::fail(format!("{e:#}")))?.swimmers;
        prop_assert_eq!(back.len(), sw.len());
        for (a, b) in sw.iter().zip(&back) {
            prop_assert!(same(&a.centre, &b.centre) && same(&a.orientation, &b.orientation), "{a:?} read back as {b:?}");
        }
    }

    #[test]
    fn one_bad_component_names_its_line(
        sw in swimmers(),
        (i, which, k) in (0..6usize, 0..2usize, 0..3usize),
        bad in prop::sample::select(vec!["\"x\"", "nan", "inf", "1e999", "true", "[1]", "{}"]),
        toml: bool,
    ) {
        let i = i % sw.len();
        let k = k % sw[i].centre.len();
        let mut text = lines(&sw, toml);
        let line = if toml { 3 * i + 3 + which } else { 2 * i + 2 + which };
        let (head, list) = text[line - 1].split_once('[').unwrap();
        let (list, tail) = list.split_once(']').unwrap();
        let mut v: Vec<&str> = list.split(", ").collect();
        v[k] = bad;
        text[line - 1] = format!("{head}[{}]{tail}", v.join(", "));
        let name = if toml { "s.toml" } else { "s.json" };
        let path = temp(name, &layout(&text, false, false));
        let e = read(&path).err().map(|e| format!("{e:#}"));
        let at = format!("line {line},");
        prop_assert!(e.as_ref().is_some_and(|m| m.contains(&at) && !m.contains('\n')), "{e:?}, expected {at}");
    }
}
