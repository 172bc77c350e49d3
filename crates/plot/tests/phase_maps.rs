//! The other maps: the non-planar slice, the cohesive volume, and the fallbacks for
//! points off a regular grid (rectangles per cell, discs for a scatter).

use cohesion_model::ModelKind;
use cohesion_plot::classes::style_of;
use cohesion_plot::phase::{plot_nonplanar_slice, plot_phase, plot_volume};
use cohesion_studies::MotionClass;
use cohesion_studies::classify::PaperParameters;
use cohesion_studies::sweep::{Axis, NonPlanarSlice, SliceParameter};

fn count(svg: &str, tag: &str) -> usize {
    svg.matches(&format!("<{tag} ")).count()
}

fn legend(svg: &str) -> &str {
    let l = &svg[svg.find("<g class=\"legend\"").unwrap()..];
    &l[..l.find("</g>").unwrap()]
}

fn slice_points(slice: &NonPlanarSlice) -> Vec<(PaperParameters, Option<MotionClass>)> {
    let p = slice.parameters();
    let mut out = Vec::new();
    for a in p[2].values() {
        for b in p[3].values() {
            let class = if a > b {
                MotionClass::RelativePeriodic
            } else {
                MotionClass::QuasiPeriodic
            };
            let q = [p[0].first(), p[1].first(), slice.dz, a, b];
            out.push((PaperParameters::from(q), Some(class)));
        }
    }
    out
}

#[test]
fn the_nonplanar_slice_is_an_image_with_its_fixed_values_in_words() {
    let slice = NonPlanarSlice {
        dx: SliceParameter::Value(0.5),
        dy: SliceParameter::Value(1.0),
        dz: 0.25,
        dalpha_deg: SliceParameter::Grid(Axis::new(-90.0, 90.0, 31)),
        dbeta_deg: SliceParameter::Grid(Axis::new(0.0, 60.0, 21)),
    };
    let svg = plot_nonplanar_slice(&slice, &slice_points(&slice)).unwrap();
    assert_eq!(count(&svg, "image"), 1);
    assert_eq!(count(&svg, "circle"), 0);
    assert!(svg.contains("Δz = 0.25 ℓ") && svg.contains("Δx = 0.5 ℓ"));
    assert!(svg.contains("Δα / °") && svg.contains("Δβ / °"));
    for c in [MotionClass::RelativePeriodic, MotionClass::QuasiPeriodic] {
        assert!(legend(&svg).contains(style_of(Some(c)).1));
    }
}

#[test]
fn the_cohesive_volume_is_an_image_with_a_key() {
    let mut points = Vec::new();
    for j in 0..11 {
        for i in 0..11 {
            for t in [-1.0, 0.0, 1.0] {
                let (x, y) = (i as f64 - 5.0, j as f64 - 5.0);
                let c = if x + t > 0.0 {
                    MotionClass::Orbit
                } else {
                    MotionClass::Divergence
                };
                points.push(([x, y, t], Some(c)));
            }
        }
    }
    let axis = Axis::new(-5.0, 5.0, 11);
    let svg = plot_volume(ModelKind::ThreeD, &axis, &axis, &points).unwrap();
    assert_eq!(count(&svg, "image"), 1);
    assert!(
        legend(&svg).contains("cohesive fraction") && legend(&svg).contains("class=\"colourbar\"")
    );
}

#[test]
fn a_non_uniform_grid_is_drawn_as_merged_cells() {
    let xs = [-4.0, -1.0, 0.0, 0.5, 3.0];
    let points: Vec<_> = xs
        .iter()
        .flat_map(|&x| {
            xs.iter()
                .map(move |&y| ([x, y, 0.0], Some(MotionClass::Braid)))
        })
        .collect();
    let svg = plot_phase(ModelKind::TwoD, &points, &[]).unwrap();
    assert_eq!(count(&svg, "image"), 0);
    let colour = cohesion_plot::svgtext::hex(style_of(Some(MotionClass::Braid)).0);
    // One rectangle per row (equal cells merged), plus the legend's swatch.
    assert_eq!(
        svg.matches(&format!("fill=\"{colour}\"")).count(),
        xs.len() + 1
    );
}

#[test]
fn scattered_points_are_drawn_as_discs() {
    let points: Vec<_> = (0..30)
        .map(|k| {
            let k = k as f64;
            (
                [(k * 0.7).sin() * 4.0, (k * 1.3).cos() * 4.0, 0.0],
                Some(MotionClass::Orbit),
            )
        })
        .collect();
    let svg = plot_phase(ModelKind::TwoD, &points, &[]).unwrap();
    assert_eq!(count(&svg, "image"), 0);
    assert_eq!(count(&svg, "circle"), 30);
}
