//! The linear stability of a zero of F: the eigenvalues of ∂F/∂q
//! (`cohesion_analysis::stability`, faer's QR algorithm), the type of the non-neutral
//! ones, the neutral count, and the invariants of the characteristic polynomial
//! λ³ − τλ² + c₂λ − det, τ = tr J, c₂ the sum of the principal 2 × 2 minors.
//!
//! On a family of equilibria one eigenvalue is zero (det = 0) and the other two solve
//! μ² − τμ + c₂ = 0, so along a family the type changes only where
//! * c₂ = μ₁μ₂ changes sign: a second eigenvalue passes through zero (saddle ↔ node
//!   or focus; where another family crosses, a branch point);
//! * τ = μ₁ + μ₂ changes sign with c₂ > 0: a complex pair crosses the imaginary axis
//!   (Hopf-like);
//! * τ² − 4c₂ changes sign with c₂ > 0: node ↔ focus (no change of stability).

use cohesion_analysis::stability;

use crate::error::Result;

use super::field::Jac3;

/// The eigen-analysis of one Jacobian.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Spectrum {
    /// Eigenvalues as `[re, im]`, by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// `saddle`, `stable node`, `stable focus`, `unstable node`, `unstable focus`,
    /// `centre` (only imaginary non-zero ones), `degenerate` (all neutral), of the
    /// non-neutral eigenvalues.
    pub kind: String,
    /// Eigenvalues with neutral real part (zero or imaginary).
    pub neutral: usize,
}

/// The test functions of the module: τ, c₂, τ² − 4c₂.
pub fn invariants(j: &Jac3) -> [f64; 3] {
    let tr = j[0][0] + j[1][1] + j[2][2];
    let c2 = j[0][0] * j[1][1] - j[0][1] * j[1][0] + j[0][0] * j[2][2] - j[0][2] * j[2][0]
        + j[1][1] * j[2][2]
        - j[1][2] * j[2][1];
    [tr, c2, tr * tr - 4.0 * c2]
}

/// The spectrum of `j`, neutral where |Re λ| ≤ `tol` · max(1, max |λ|).
pub fn spectrum(j: &Jac3, tol: f64) -> Result<Spectrum> {
    let flat: Vec<f64> = (0..9).map(|k| j[k % 3][k / 3]).collect();
    let st = stability(&flat, 3, tol)?;
    Ok(Spectrum {
        eigenvalues: st.eigenvalues,
        kind: st.class,
        neutral: st.zero + st.imaginary,
    })
}

impl Spectrum {
    /// The type as one label, `saddle` or `stable node (1 neutral)`.
    pub fn label(&self) -> String {
        if self.neutral == 0 {
            self.kind.clone()
        } else {
            format!("{} ({} neutral)", self.kind, self.neutral)
        }
    }
}
