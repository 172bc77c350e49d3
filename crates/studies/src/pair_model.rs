//! The run-time model choice ([`ModelKind`](cohesion_model::ModelKind)) made into a
//! pair model type.

use cohesion_model::{RingModel, RingPair};

/// Evaluates `$body` with `$pair` bound to the pair model of `$model` (a
/// `cohesion_model::ModelKind`): the source–sink `PlanarPair` with the 3D or 2D
/// kernel, or the vortex-ring pair; the one place where a run-time model choice
/// becomes a type.
///
/// `with_pair!(model, params, pair => body)` gives the source–sink pairs swimmer 2's
/// speed and length ratios `params` (a `cohesion_model::PairParameters`;
/// `PlanarPair::with_parameters`). The rings are always identical: a caller checks
/// the parameters first ([`crate::classify::check_pair_model`]).
#[macro_export]
macro_rules! with_pair {
    ($model:expr, $pair:ident => $body:expr) => {
        $crate::with_pair!($model, cohesion_model::PairParameters::IDENTICAL, $pair => $body)
    };
    ($model:expr, $params:expr, $pair:ident => $body:expr) => {
        match $model {
            cohesion_model::ModelKind::ThreeD => {
                let $pair =
                    cohesion_model::PlanarPair::<cohesion_model::Kernel3d>::with_parameters($params);
                $body
            }
            cohesion_model::ModelKind::TwoD => {
                let $pair =
                    cohesion_model::PlanarPair::<cohesion_model::Kernel2d>::with_parameters($params);
                $body
            }
            cohesion_model::ModelKind::Ring => {
                let $pair = $crate::ring_pair();
                $body
            }
        }
    };
}

/// The vortex-ring pair of `ModelKind::Ring` (closed-form rings, core 0.1, uniform;
/// [`RingModel::standard`]).
pub fn ring_pair() -> RingPair {
    RingPair {
        model: RingModel::standard(),
    }
}
