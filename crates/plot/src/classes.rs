//! The colours and legend labels of the motion classes, shared by every figure.
//!
//! One colour-blind-safe palette, fixed across all figures and models: the eight
//! colours of Okabe & Ito (2008) for the planar classes, Paul Tol's muted colours for
//! the non-planar ones (which rarely share a figure with the braid and orbit
//! families), and greys for the points without a motion (overlap, error). Each class
//! has its own hue; the "complex" classes are a lighter variant of their simple class
//! only where no further hue is left.
//!
//! | class | colour | RGB | source |
//! | --- | --- | --- | --- |
//! | collision | black | 0, 0, 0 | Okabe–Ito |
//! | divergence | vermillion | 213, 94, 0 | Okabe–Ito |
//! | following | orange | 230, 159, 0 | Okabe–Ito |
//! | braid | blue | 0, 114, 178 | Okabe–Ito |
//! | complex braid | sky blue | 86, 180, 233 | Okabe–Ito |
//! | oscillatory | yellow | 240, 228, 66 | Okabe–Ito |
//! | orbit | bluish green | 0, 158, 115 | Okabe–Ito |
//! | complex orbit | light yellow-green | 170, 220, 130 | lighter green |
//! | undetermined | reddish purple | 204, 121, 167 | Okabe–Ito |
//! | overlap (excluded) | light grey | 221, 221, 221 | |
//! | relative periodic | indigo | 51, 34, 136 | Tol muted |
//! | complex relative periodic | pale violet | 190, 170, 220 | lighter indigo |
//! | quasi-periodic | olive | 153, 153, 51 | Tol muted |
//! | bounded, irregular | wine | 136, 34, 85 | Tol muted |
//! | error (no class) | mid grey | 119, 119, 119 | |

use cohesion_studies::MotionClass;
use plotters::style::RGBColor;

/// Colour and legend label of a class (the palette of the module doc: Okabe–Ito
/// based, colour-blind safe, the same in every figure).
pub fn class_style(class: MotionClass) -> (RGBColor, &'static str) {
    use MotionClass::*;
    match class {
        Collision => (RGBColor(0, 0, 0), "collision"),
        Divergence => (RGBColor(213, 94, 0), "divergence"),
        Following => (RGBColor(230, 159, 0), "following"),
        Braid => (RGBColor(0, 114, 178), "braid"),
        ComplexBraid => (RGBColor(86, 180, 233), "complex braid"),
        Oscillatory => (RGBColor(240, 228, 66), "oscillatory"),
        Orbit => (RGBColor(0, 158, 115), "orbit"),
        ComplexOrbit => (RGBColor(170, 220, 130), "complex orbit"),
        Overlap => (RGBColor(221, 221, 221), "overlap (excluded)"),
        Undetermined => (RGBColor(204, 121, 167), "undetermined"),
        RelativePeriodic => (RGBColor(51, 34, 136), "relative periodic (3D braid)"),
        ComplexRelativePeriodic => (RGBColor(190, 170, 220), "complex relative periodic"),
        QuasiPeriodic => (RGBColor(153, 153, 51), "quasi-periodic (torus)"),
        Bounded => (RGBColor(136, 34, 85), "bounded, irregular"),
    }
}

/// Colour and label of a point whose classification failed.
pub const ERROR_STYLE: (RGBColor, &str) = (RGBColor(119, 119, 119), "error");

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
