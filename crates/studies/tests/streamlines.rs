//! Streamlines that close (paper Fig. 2): the in-plane streamlines of the vortex ring
//! round each core are closed loops. An exactly closed flow with a known period is
//! not at hand, so the checks are on the ring model itself: every line ends for a
//! reason (it leaves the window, comes near a core, reaches a stagnation point) or
//! is closed, once round (last point = first point, arclength under 4 window widths;
//! before closing was detected such a line went round to `MAX_STEPS`, 40 widths), and
//! a closed loop is drawn once per seed (not again by the seed's backward trace).

use cohesion_model::ModelKind;
use cohesion_model::nalgebra::Vector3;
use cohesion_model::ring::RingModel;
use cohesion_studies::flow::streamlines::{MAX_STEPS, MIN_CLOSING_STEPS, streamlines};
use cohesion_studies::flow::{Plane, StreamlineOptions, Streamlines};

fn arclength(line: &[[f64; 2]]) -> f64 {
    line.windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}

fn ring(seeds: usize) -> Streamlines {
    let o = StreamlineOptions {
        plane: Plane::Side,
        extent: 1.5,
        seeds,
    };
    streamlines(ModelKind::Ring, &o).unwrap()
}

/// Why an open line of `s` stopped, if it stopped for a reason: its next step would
/// have left the window or come within 0.02 of the window of a singularity, or the
/// flow at its last point is (numerically) still.
fn stop_reason(s: &Streamlines, last: [f64; 2]) -> Option<&'static str> {
    let l = s.extent;
    let h = 0.01 * l;
    let slack = 1.0 + 1e-9;
    if last[0].abs().max(last[1].abs()) > l - h * slack {
        return Some("window edge");
    }
    let near = s
        .singularities
        .iter()
        .any(|q| (last[0] - q.point[0]).hypot(last[1] - q.point[1]) < 0.02 * l + h * slack);
    if near {
        return Some("singularity");
    }
    let ring = RingModel::standard();
    let p = Vector3::new(last[0], 0.0, last[1]);
    let u = ring.velocity(&Vector3::zeros(), &Vector3::z(), &p);
    (u.x.hypot(u.z) < 1e-9).then_some("stagnation point")
}

fn check_lines_end(s: &Streamlines) -> usize {
    let width = 2.0 * s.extent;
    let mut closed = 0;
    for (k, line) in s.lines.iter().enumerate() {
        let (first, last) = (line[0], *line.last().unwrap());
        assert!(
            line.len() <= MAX_STEPS + 1,
            "line {k} has {} points",
            line.len()
        );
        if first == last {
            closed += 1;
            assert!(
                line.len() >= MIN_CLOSING_STEPS + 2,
                "line {k} closes after {} points",
                line.len()
            );
            let length = arclength(line);
            assert!(
                length < 4.0 * width,
                "closed line {k} is {length} long ({} window widths): it went round more than once",
                length / width
            );
        } else {
            assert!(
                stop_reason(s, last).is_some(),
                "line {k} from {first:?} stops at {last:?} for no reason ({} points)",
                line.len()
            );
        }
    }
    closed
}

#[test]
fn ring_streamlines_close_or_end_for_a_reason() {
    for seeds in [14, 8] {
        let s = ring(seeds);
        let closed = check_lines_end(&s);
        assert!(
            closed > 0,
            "{seeds} seeds: no closed line round the ring's cores"
        );
    }
}

#[test]
fn a_closed_loop_is_drawn_once_per_seed() {
    let s = ring(14);
    for line in s.lines.iter().filter(|l| l[0] == *l.last().unwrap()) {
        let from_seed = s.lines.iter().filter(|m| m[0] == line[0]).count();
        assert_eq!(
            from_seed, 1,
            "the closed loop from {:?} is drawn {from_seed} times",
            line[0]
        );
    }
}

#[test]
fn source_sink_lines_never_close() {
    // The swimmer's lines run from the source to the sink or out of the window
    // (Figs. 1a–c): none is closed, so closing changes none of them.
    for plane in [
        Plane::Side,
        Plane::Cross { z: 0.5 },
        Plane::Cross { z: -0.5 },
    ] {
        let o = StreamlineOptions {
            plane,
            ..StreamlineOptions::default()
        };
        let s = streamlines(ModelKind::ThreeD, &o).unwrap();
        assert!(!s.lines.is_empty());
        for line in &s.lines {
            assert_ne!(line[0], *line.last().unwrap(), "{plane}: a closed line");
        }
    }
}
