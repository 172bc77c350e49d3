//! The layout rules of `docs/ARCHITECTURE.md` that a reader can check mechanically:
//! no import cycle between the files of a crate, and no function longer than 100
//! lines unless a comment just above it says why (`// Long: …`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const CRATES: [&str; 6] = ["model", "analysis", "studies", "plot", "cli", "python"];
const MAX_FUNCTION_LINES: usize = 100;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a source file (`a/b/mod.rs` and `a/b.rs` are `a::b`).
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().into_owned())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

/// The modules a file refers to through `crate::…` and `super::…` paths, resolved to
/// the longest module path that is a file of the crate. The file's unit tests (from
/// its `#[cfg(test)]` line on) are a child module of their own, which may use its
/// siblings: they are left out.
fn references(text: &str, me: &[String], modules: &BTreeSet<Vec<String>>) -> BTreeSet<Vec<String>> {
    let mut out = BTreeSet::new();
    let code: String = text
        .lines()
        .take_while(|l| l.trim() != "#[cfg(test)]")
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n");
    let is_mod_file = modules
        .iter()
        .any(|m| m.len() > me.len() && m.starts_with(me));
    for (start, prefix) in code
        .match_indices("crate::")
        .map(|(i, _)| (i, "crate"))
        .chain(code.match_indices("super::").map(|(i, _)| (i, "super")))
    {
        if start > 0
            && code[..start].ends_with(|c: char| c.is_alphanumeric() || c == '_' || c == '$')
        {
            continue;
        }
        let rest = &code[start..];
        let path: Vec<&str> = rest
            .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
            .next()
            .unwrap()
            .split("::")
            .filter(|s| !s.is_empty())
            .collect();
        let mut base: Vec<String> = if prefix == "crate" {
            Vec::new()
        } else {
            // `super` of a mod.rs-style module file is its parent; of a leaf file, its folder.
            let mut b = me.to_vec();
            if !is_mod_file || !b.is_empty() {
                b.pop();
            }
            b
        };
        for seg in &path[1..] {
            if *seg == "super" {
                base.pop();
            } else {
                base.push(seg.to_string());
            }
        }
        while !base.is_empty() && !modules.contains(&base) {
            base.pop();
        }
        if !base.is_empty() && base != me {
            out.insert(base);
        }
    }
    // A module file's own children, used by a relative path (`child::item`).
    if is_mod_file || me.is_empty() {
        for m in modules
            .iter()
            .filter(|m| m.len() == me.len() + 1 && m.starts_with(me))
        {
            let name = m.last().unwrap();
            let used = code.match_indices(&format!("{name}::")).any(|(i, _)| {
                !code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_' || c == ':')
            });
            if used {
                out.insert(m.clone());
            }
        }
    }
    out
}

fn find_cycle(graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Option<Vec<String>> {
    // Depth-first search with colours; a grey node reached again closes a cycle.
    fn visit(
        n: &Vec<String>,
        g: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        colour: &mut BTreeMap<Vec<String>, u8>,
        stack: &mut Vec<Vec<String>>,
    ) -> Option<Vec<String>> {
        colour.insert(n.clone(), 1);
        stack.push(n.clone());
        for m in g.get(n).into_iter().flatten() {
            match colour.get(m).copied().unwrap_or(0) {
                1 => {
                    let from = stack.iter().position(|s| s == m).unwrap();
                    return Some(stack[from..].iter().map(|p| p.join("::")).collect());
                }
                0 => {
                    if let Some(c) = visit(m, g, colour, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        colour.insert(n.clone(), 2);
        None
    }
    let mut colour = BTreeMap::new();
    for n in graph.keys() {
        if colour.get(n).copied().unwrap_or(0) == 0
            && let Some(c) = visit(n, graph, &mut colour, &mut Vec::new())
        {
            return Some(c);
        }
    }
    None
}

fn crate_src(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("crates")
        .join(name)
        .join("src")
}

#[test]
fn no_import_cycle_between_the_files_of_a_crate() {
    let mut cycles = Vec::new();
    for c in CRATES {
        let src = crate_src(c);
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(&src, f)).collect();
        let mut graph = BTreeMap::new();
        for f in &files {
            let me = module_of(&src, f);
            let text = std::fs::read_to_string(f).unwrap();
            graph.insert(me.clone(), references(&text, &me, &modules));
        }
        if let Some(cycle) = find_cycle(&graph) {
            cycles.push(format!("{c}: {}", cycle.join(" → ")));
        }
    }
    assert!(cycles.is_empty(), "import cycles: {cycles:#?}");
}

#[test]
fn the_cycle_finder_finds_a_cycle() {
    let modules: BTreeSet<Vec<String>> = [vec!["a".to_string()], vec!["b".to_string()]]
        .into_iter()
        .collect();
    let mut g = BTreeMap::new();
    g.insert(
        vec!["a".to_string()],
        references("use crate::b::X;", &["a".into()], &modules),
    );
    g.insert(
        vec!["b".to_string()],
        references("fn f() { crate::a::g() }", &["b".into()], &modules),
    );
    assert!(find_cycle(&g).is_some());
    g.insert(vec!["b".to_string()], BTreeSet::new());
    assert!(find_cycle(&g).is_none());
}

/// Functions (`fn` items) of a file longer than the limit, without a `// Long:` reason
/// in the three lines above them: (name, first line, length).
fn long_functions(text: &str) -> Vec<(String, usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (k, l) in lines.iter().enumerate() {
        let t = l.trim_start();
        let is_fn = [
            "fn ",
            "pub fn ",
            "pub(crate) fn ",
            "pub(super) fn ",
            "const fn ",
            "pub const fn ",
        ]
        .iter()
        .any(|p| t.starts_with(p));
        if !is_fn || t.ends_with(';') {
            continue;
        }
        let indent = l.len() - t.len();
        // The body ends at the first later line with a closing brace at this indent.
        let end = lines[k + 1..]
            .iter()
            .position(|m| {
                m.len() > indent && m[..indent].trim().is_empty() && m[indent..].starts_with('}')
            })
            .map_or(lines.len(), |p| k + 1 + p);
        let len = end - k + 1;
        let excused = lines[k.saturating_sub(3)..k]
            .iter()
            .any(|m| m.contains("// Long:"));
        if len > MAX_FUNCTION_LINES && !excused {
            let name = t.split('(').next().unwrap_or(t).to_string();
            out.push((name, k + 1, len));
        }
    }
    out
}

#[test]
fn no_function_is_longer_than_a_hundred_lines_without_a_reason() {
    let mut long = Vec::new();
    for c in CRATES {
        let src = crate_src(c);
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            for (name, line, len) in long_functions(&text) {
                long.push(format!("{}:{line}: {name} is {len} lines", f.display()));
            }
        }
    }
    assert!(long.is_empty(), "{long:#?}");
}

#[test]
fn the_length_check_counts_lines() {
    let body = "    let x = 1;\n".repeat(120);
    let text = format!("fn long() {{\n{body}}}\n\nfn short() {{\n}}\n");
    assert_eq!(long_functions(&text), vec![("fn long".to_string(), 1, 122)]);
    let excused = format!("// Long: a table.\n{text}");
    assert!(long_functions(&excused).is_empty());
}
