//! Property tests of the three input-file parsers (swimmer files, `--points`
//! files, `--config` files), on temporary files: arbitrary bytes never panic and
//! give `Ok` or a one-line error naming the file; a file written from valid data
//! reads back bit-exact, with or without a byte-order mark and CRLF line endings;
//! one corrupted field gives an error naming its line.

#[path = "parsers/config.rs"]
mod config;
#[path = "parsers/points.rs"]
mod points;
#[path = "parsers/swimmers.rs"]
mod swimmers;
#[path = "parsers/util.rs"]
mod util;
