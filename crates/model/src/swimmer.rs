//! A single source–sink swimmer and the flat state layout of a group.
//!
//! A swimmer is its centre **x**_c and unit orientation **n** (from sink to
//! source). With the body length ℓ = 1 the source (the fore) is at
//! **x**_f = **x**_c + **n**/2 and the sink (the rear) at **x**_b = **x**_c − **n**/2
//! (paper eq. 5).
//!
//! A group of N swimmers in d dimensions (d = 2 or 3) is the flat phase-space
//! vector `[x_1 (d), n_1 (d), x_2 (d), n_2 (d), …]` of length 2dN.

use nalgebra::SVector;

use crate::error::{ModelError, finite};

/// Relative tolerance below which an orientation vector counts as zero.
const ZERO_LENGTH: f64 = 1e-12;

/// One swimmer in `D` dimensions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Swimmer<const D: usize> {
    /// Position of the centre, midway between source and sink.
    pub centre: SVector<f64, D>,
    /// Unit vector from the sink to the source.
    pub orientation: SVector<f64, D>,
}

impl<const D: usize> Swimmer<D> {
    /// Builds a swimmer, checking that every number is finite and normalising the
    /// orientation (which must not have zero length). `index` names the swimmer in
    /// error messages.
    pub fn new(
        index: usize,
        centre: SVector<f64, D>,
        orientation: SVector<f64, D>,
    ) -> Result<Self, ModelError> {
        for k in 0..D {
            // Swimmers are numbered from 1 in messages (docs/data.md).
            let number = index + 1;
            finite(&format!("centre[{k}] of swimmer {number}"), centre[k])?;
            finite(
                &format!("orientation[{k}] of swimmer {number}"),
                orientation[k],
            )?;
        }
        let len = orientation.norm();
        if len <= ZERO_LENGTH {
            return Err(ModelError::ZeroOrientation {
                index,
                vector: orientation.iter().copied().collect(),
            });
        }
        Ok(Swimmer {
            centre,
            orientation: orientation / len,
        })
    }

    /// Position of the source (the fore of the body).
    #[inline]
    pub fn source(&self) -> SVector<f64, D> {
        self.centre + self.orientation * 0.5
    }

    /// Position of the sink (the rear of the body).
    #[inline]
    pub fn sink(&self) -> SVector<f64, D> {
        self.centre - self.orientation * 0.5
    }

    /// dn/dt of this swimmer in an external flow `u` (paper eq. 10 with ℓ = 1): the
    /// difference Δ = u(source) − u(sink) of the flow sampled along the body, less
    /// its component along the body, Δ − (Δ·n)n. Self-propulsion moves both ends
    /// alike and does not turn the body.
    pub fn turning_in(&self, u: impl Fn(&SVector<f64, D>) -> SVector<f64, D>) -> SVector<f64, D> {
        let n = self.orientation.normalize();
        let delta = u(&self.source()) - u(&self.sink());
        delta - n * delta.dot(&n)
    }
}

/// Number of `f64` per swimmer in the flat layout.
pub const fn stride(d: usize) -> usize {
    2 * d
}

/// Packs swimmers into the flat phase-space layout.
pub fn pack<const D: usize>(swimmers: &[Swimmer<D>]) -> Vec<f64> {
    let mut x = Vec::with_capacity(2 * D * swimmers.len());
    for s in swimmers {
        x.extend(s.centre.iter());
        x.extend(s.orientation.iter());
    }
    x
}

/// Reads swimmer `i` from a flat state (the orientation is taken as stored).
#[inline]
pub fn swimmer_at<const D: usize>(x: &[f64], i: usize) -> Swimmer<D> {
    let o = 2 * D * i;
    Swimmer {
        centre: SVector::from_column_slice(&x[o..o + D]),
        orientation: SVector::from_column_slice(&x[o + D..o + 2 * D]),
    }
}

/// Unpacks a flat state into swimmers (orientations taken as stored).
pub fn unpack<const D: usize>(x: &[f64]) -> Vec<Swimmer<D>> {
    (0..x.len() / (2 * D)).map(|i| swimmer_at(x, i)).collect()
}

/// Largest deviation `| |n_i| − 1 |` over the swimmers of a flat state: zero for the
/// exact flow, a measure of integration error otherwise.
pub fn unit_norm_error<const D: usize>(x: &[f64]) -> f64 {
    unpack::<D>(x)
        .iter()
        .map(|s| (s.orientation.norm() - 1.0).abs())
        .fold(0.0, f64::max)
}
