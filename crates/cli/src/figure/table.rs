//! The figures of the paper: ids, titles and captions' claims; what a maker returns.

/// Figure ids, titles and the paper's claim.
pub const FIGURES: [(&str, &str, &str); 24] = [
    (
        "1a",
        "source–sink streamlines, plane of the swimmer",
        "dipole-like flow, source ahead",
    ),
    (
        "1b",
        "source–sink streamlines, cross-section z = +0.5",
        "outflow from the source",
    ),
    (
        "1c",
        "source–sink streamlines, cross-section z = −0.5",
        "inflow to the sink",
    ),
    (
        "2",
        "vortex-ring streamlines, plane of symmetry",
        "flow through the ring",
    ),
    (
        "4",
        "how a long, thin body samples the velocity gradient",
        "turns with the crossflow along the body",
    ),
    (
        "6",
        "how a short, fat body samples the velocity gradient",
        "turns with the body-parallel flow across the body",
    ),
    (
        "7",
        "in-line speed against separation, 3D",
        "faster than alone, → 1 as the separation grows",
    ),
    ("8a", "trajectory (0.5, 0, 0)", "collision"),
    ("8b", "trajectory (5, 0.5, 0)", "divergence"),
    ("8c", "trajectory (1, 1, 0)", "braid"),
    ("8d", "trajectory (0.5, 1, 0)", "complex-braid"),
    (
        "9",
        "Δθ = 0 phase diagram with the cohesion boundary, 3D",
        "large cohesive (braid) region bounded by the locus",
    ),
    ("10a", "trajectory (−0.5, 1.5, π/4)", "orbit"),
    ("10b", "trajectory (0.5, 1, π/3)", "complex-orbit"),
    (
        "11a",
        "cohesive volume over (Δx, Δy, Δθ), 3D",
        "a bounded cohesive volume",
    ),
    (
        "11b",
        "state space: orbit family, locus, heteroclinic connection",
        "orbits filling the volume between connections",
    ),
    (
        "12",
        "in-line speed against separation, 2D",
        "faster than alone, → 1 as the separation grows",
    ),
    (
        "13",
        "Δθ = 0 phase diagram with the cohesion boundary, 2D",
        "as in 3D",
    ),
    (
        "14",
        "Δθ = 0 phase diagram of two vortex rings",
        "small cohesive set at small Δy; collisions only at Δy ≈ 0",
    ),
    (
        "15a",
        "non-planar trajectory (2, 0, 0, −30°, −15°)",
        "divergence",
    ),
    (
        "15b",
        "non-planar trajectory (1.5, 1, 0, −15°, −15°)",
        "three-scale braid",
    ),
    (
        "15c",
        "non-planar trajectory (1, 0.5, 0, −18°, −18°)",
        "complex three-scale braid",
    ),
    (
        "16",
        "phase diagrams at Δθ = kπ/12, 3D",
        "cohesion shrinks as Δθ grows",
    ),
    (
        "17",
        "phase diagrams at Δθ = kπ/12, 2D",
        "cohesion shrinks as Δθ grows",
    ),
];

/// What a figure's maker returns: what the model gives, whether it agrees with the
/// paper (`None`: nothing to compare), the settings, and the files beyond `<stem>.svg`.
pub struct Made {
    /// What the model gives, in words.
    pub model: String,
    /// Whether it agrees with the paper's caption.
    pub agrees: Option<bool>,
    /// The settings (grid, times).
    pub settings: String,
    /// Data files written beside the SVG.
    pub data: Vec<String>,
}
