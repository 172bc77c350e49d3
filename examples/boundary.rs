//! Continue the cohesion boundary of the 3D model (the Δθ = 0 locus of relative
//! equilibria, paper Fig. 9) and print its point at Δy = 1.5.
//!
//! Run: `cargo run --release --example boundary`

use cohesion::model::ModelKind;
use cohesion::studies::StudyError;
use cohesion::studies::pair::BoundaryOptions;
use cohesion::studies::pair::boundary::boundary;

fn main() -> Result<(), StudyError> {
    let options = BoundaryOptions {
        max_separation: 5.0,
    };
    let b = boundary(ModelKind::ThreeD, &options)?;
    let target = 1.5;
    for branch in &b.branches {
        // Linear interpolation between the two continuation points that bracket Δy = 1.5.
        for w in branch.points.windows(2) {
            let (p, q) = (&w[0], &w[1]);
            if (p.dy - target) * (q.dy - target) <= 0.0 && p.dy != q.dy {
                let s = (target - p.dy) / (q.dy - p.dy);
                let dx = p.dx + s * (q.dx - p.dx);
                println!(
                    "branch {}: (Δx, Δy) = ({dx:.6}, {target}) ({} there)",
                    branch.name, p.stability
                );
            }
        }
    }
    println!(
        "{} branches; far-field slope |Δy|/|Δx| → {:.6}",
        b.branches.len(),
        b.paper_slope
    );
    Ok(())
}
