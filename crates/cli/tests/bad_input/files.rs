//! Bad (and awkward but valid) input files: `--points`, `--swimmers` / `--file`,
//! `--config`.

use crate::run::{Case, good, with};

/// Two points, the file as `cohesion phase --points` reads it.
const POINTS: &[u8] = b"dx,dy,dtheta\n1,1,0\n2,1,0\n";
/// The same with a byte-order mark and CRLF line endings.
const POINTS_BOM_CRLF: &[u8] = b"\xEF\xBB\xBFdx,dy,dtheta\r\n1,1,0\r\n2,1,pi/4\r\n";
/// Two swimmers (TOML) with a byte-order mark and CRLF line endings.
const SWIMMERS_BOM_CRLF: &[u8] = b"\xEF\xBB\xBF[[swimmer]]\r\ncentre = [0, 0, 0]\r\norientation = [0, 1, 0]\r\n[[swimmer]]\r\ncentre = [1.5, 0, 0]\r\norientation = [0, 1, 0]\r\n";
/// Two swimmers (JSON) with a byte-order mark and CRLF line endings.
const SWIMMERS_JSON_BOM: &[u8] = b"\xEF\xBB\xBF{\"swimmers\": [\r\n{\"centre\": [0, 0, 0], \"orientation\": [0, 1, 0]},\r\n{\"centre\": [1.5, 0, 0], \"orientation\": [0, 1, 0]}]}\r\n";
/// A phase run on the points file `p.csv`.
const PHASE: &[&str] = &[
    "phase", "--points", "p.csv", "--t-max", "1", "--out", "o.csv",
];
/// A short simulation of the swimmer file `s.toml`.
const SIM_TOML: &[&str] = &[
    "simulate",
    "--swimmers",
    "s.toml",
    "--t-end",
    "0.1",
    "--out",
    "o.csv",
];
/// A short simulation of the swimmer file `s.json`.
const SIM_JSON: &[&str] = &[
    "simulate",
    "--swimmers",
    "s.json",
    "--t-end",
    "0.1",
    "--out",
    "o.csv",
];
/// A short school run with the config file `c.toml`.
const SCHOOL_TOML: &[&str] = &["school", "--config", "c.toml", "--out", "out"];
/// A short school run with the config file `c.json`.
const SCHOOL_JSON: &[&str] = &["school", "--config", "c.json", "--out", "out"];

/// The cases.
pub const CASES: &[Case] = &[
    good(PHASE, &[("p.csv", POINTS_BOM_CRLF)]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n1,1,0\n2,1,0,7\n")], &["p.csv", "line 3", "4"]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n1,1,0\n2,NaN,0\n")], &["p.csv", "line 3", "NaN"]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n1,inf,0\n")], &["p.csv", "line 2", "inf"]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n1,abc,0\n")], &["p.csv", "line 2", "abc"]),
    with(PHASE, &[("p.csv", b"dx,dy\n1,1\n")], &["p.csv", "dtheta"]),
    with(PHASE, &[("p.csv", b"dx,dy,dx,dtheta\n1,1,1,0\n")], &["p.csv", "dx"]),
    with(PHASE, &[("p.csv", b"")], &["p.csv", "empty"]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n")], &["p.csv"]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n1,1\n")], &["p.csv", "line 2"]),
    with(PHASE, &[("p.csv", b"dx,dy,dtheta\n1,\xFF,0\n")], &["p.csv", "line 2"]),
    with(&["phase", "--points", "p.csv", "--dx=0:1:3", "--out", "o.csv"], &[("p.csv", POINTS)], &["--points|--dx"]),
    with(&["phase", "--points", "/dev/zero", "--out", "o.csv"], &[], &["/dev/zero", "line 1"]),
    with(&["school", "--config", "/dev/zero", "--out", "out"], &[], &["/dev/zero"]),
    with(&["simulate", "--swimmers", "d.toml", "--out", "o.csv"], &[("d.toml", b"\x00\x01\xFF")], &["d.toml"]),
    with(&["phase", "--points", "missing.csv", "--out", "o.csv"], &[], &["missing.csv"]),
    good(SIM_TOML, &[("s.toml", SWIMMERS_BOM_CRLF)]),
    good(SIM_JSON, &[("s.json", SWIMMERS_JSON_BOM)]),
    with(SIM_JSON, &[("s.json", b"{\"swimmers\": [{\"centre\": [0, NaN, 0], \"orientation\": [0, 1, 0]}]}")], &["s.json", "line 1", "NaN"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, nan, 0]\norientation = [0, 1, 0]\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\n")], &["s.toml", "line 2", "nan"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\ncolour = 2\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\n")], &["s.toml", "line 4", "colour"]),
    good(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\nspeed = 2\nlength = 0.5\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\n")]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\nspeed = -1.5\n")], &["s.toml", "line 7", "speed of swimmer 2", "-1.5"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\nlength = 0\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\n")], &["s.toml", "line 4", "length of swimmer 1", "got 0"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\nlength = nan\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\n")], &["s.toml", "length of swimmer 1", "NaN"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\n[[swimmer]]\ncentre = [1.5, 0, 0]\norientation = [0, 1, 0]\nspeed = 1e3\n")], &["s.toml", "speed of swimmer 2", "1000"]),
    with(SIM_JSON, &[("s.json", b"{\"swimmers\": [{\"centre\": [0, 0, 0], \"orientation\": [0, 1, 0]},\n{\"centre\": [3, 0, 0], \"orientation\": [0, 1, 0], \"length\": 1e999}]}")], &["s.json", "line 2", "1e999"]),
    with(SIM_JSON, &[("s.json", b"{\"swimmers\": [{\"centre\": [0, 0, 0], \"orientation\": [0, 1, 0], \"speed\": 0.001},\n{\"centre\": [3, 0, 0], \"orientation\": [0, 1, 0]}]}")], &["s.json", "speed of swimmer 1", "0.001"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\nlength = 3\n[[swimmer]]\ncentre = [0, 1.8, 0]\norientation = [0, 1, 0]\n")], &["overlap"]),
    with(&["school", "--arrangement", "file", "--file", "s.toml"], &[("s.toml", b"[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\n[[swimmer]]\ncentre = [3, 0, 0]\norientation = [0, 1, 0]\nspeed = 2\n")], &["s.toml", "swimmer 2", "identical swimmers only"]),
    with(SIM_JSON, &[("s.json", b"{\"swimmers\": [\n{\"centre\": [0, 0, 0], \"orientation\": [0, 0, 0]},\n{\"centre\": [1.5, 0, 0], \"orientation\": [0, 1, 0]}]}")], &["s.json", "line 2", "orientation"]),
    with(SIM_JSON, &[("s.json", b"{\"swimmers\": [{\"centre\": [0, 0, 0], \"orientation\": [0, 1, 0]}]}")], &["s.json", "1"]),
    with(SIM_TOML, &[("s.toml", b"")], &["s.toml", "empty"]),
    with(SIM_TOML, &[("s.toml", b"[[swimmer]\n")], &["s.toml", "line 1"]),
    with(SIM_JSON, &[("s.json", b"{\"swimmers\": [1e999, 0]}")], &["s.json", "line 1", "1e999"]),
    with(&["simulate", "--swimmers", "s.yaml", "--out", "o.csv"], &[("s.yaml", b"x")], &["s.yaml"]),
    with(&["school", "--arrangement", "file", "--file", "s.toml"], &[("s.toml", b"[[swimmer]]\ncentre = [0, 0]\norientation = [0, 1, 0]\n")], &["s.toml", "line 3"]),
    good(SCHOOL_TOML, &[("c.toml", b"\xEF\xBB\xBFarrangement = \"ring\"\r\nn = 3\r\nt_end = 0.5\r\n")]),
    good(SCHOOL_JSON, &[("c.json", b"\xEF\xBB\xBF{\"arrangement\": \"ring\",\r\n\"n\": 3, \"t_end\": 0.5}\r\n")]),
    with(SCHOOL_TOML, &[("c.toml", b"arrangement = \"ring\"\nbogus = 1\n")], &["c.toml", "line 2", "bogus"]),
    with(SCHOOL_TOML, &[("c.toml", b"arrangement = \"ring\"\nt_end = nan\n")], &["c.toml", "line 2", "nan"]),
    with(SCHOOL_TOML, &[("c.toml", b"n = [3, 4]\n")], &["c.toml", "line 1", "n"]),
    with(SCHOOL_TOML, &[("c.toml", b"n = 3\nn = 4\n")], &["c.toml", "line 2"]),
    with(SCHOOL_JSON, &[("c.json", b"{\"n\": 3,\n \"n\": 4}")], &["c.json", "line 2", "n"]),
    with(SCHOOL_JSON, &[("c.json", b"[1, 2]")], &["c.json", "line 1"]),
    with(SCHOOL_TOML, &[("c.toml", b"config = \"c.toml\"\n")], &["c.toml", "config"]),
];
