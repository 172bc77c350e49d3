//! The colours and legend labels of the motion classes, shared by every figure.

use cohesion_studies::MotionClass;
use plotters::style::RGBColor;

/// Colour and legend label of a class (Okabe–Ito based, colour-blind safe).
pub fn class_style(class: MotionClass) -> (RGBColor, &'static str) {
    use MotionClass::*;
    match class {
        Collision => (RGBColor(0, 0, 0), "collision"),
        Divergence => (RGBColor(213, 60, 60), "divergence"),
        Following => (RGBColor(240, 180, 0), "following"),
        Braid => (RGBColor(0, 114, 178), "braid"),
        ComplexBraid => (RGBColor(86, 180, 233), "complex braid"),
        Oscillatory => (RGBColor(0, 80, 140), "oscillatory"),
        Orbit => (RGBColor(0, 158, 115), "orbit"),
        ComplexOrbit => (RGBColor(150, 210, 120), "complex orbit"),
        Overlap => (RGBColor(200, 200, 200), "overlap (excluded)"),
        Undetermined => (RGBColor(204, 121, 167), "undetermined"),
        RelativePeriodic => (RGBColor(117, 112, 179), "relative periodic (3D braid)"),
        ComplexRelativePeriodic => (RGBColor(188, 150, 220), "complex relative periodic"),
        QuasiPeriodic => (RGBColor(102, 166, 30), "quasi-periodic (torus)"),
        Bounded => (RGBColor(166, 86, 40), "bounded, irregular"),
    }
}

/// Colour and label of a point whose classification failed.
pub const ERROR_STYLE: (RGBColor, &str) = (RGBColor(120, 0, 120), "error");

/// [`class_style`] of a class, or [`ERROR_STYLE`] for a failed point (`None`).
pub fn style_of(class: Option<MotionClass>) -> (RGBColor, &'static str) {
    class.map_or(ERROR_STYLE, class_style)
}

/// The classes present, in the order of their names (the legend's order).
pub fn present<'a>(
    classes: impl Iterator<Item = &'a Option<MotionClass>>,
) -> Vec<Option<MotionClass>> {
    let mut v: Vec<Option<MotionClass>> = classes.copied().collect();
    v.sort_by_key(|c| c.map_or("error", MotionClass::as_str));
    v.dedup();
    v
}
