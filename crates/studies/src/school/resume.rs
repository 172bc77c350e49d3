//! The checks of a state to resume from ([`SchoolState::check`]): a checkpoint read
//! back from a file may have been edited or damaged, and is refused unless it is a
//! state the run of the options could have written.

use cohesion_model::ModelKind;

use super::options::SchoolOptions;
use super::state::SchoolState;
use crate::error::{Result, StudyError};

fn bad(reason: String) -> StudyError {
    StudyError::failed("checkpoint", reason)
}

impl SchoolState {
    /// `Ok` if this state can resume the run of `options` whose arrangement has
    /// `initial` swimmers: 0 ≤ t ≤ `options.t_end`, t on the grid of `metrics_dt` or
    /// equal to `written_t_end` (the end of the run that wrote it); swimmers numbered in increasing order within 1..=`initial`; a finite state of
    /// the model's length.
    pub fn check(&self, options: &SchoolOptions, initial: usize, written_t_end: f64) -> Result<()> {
        let t = self.t;
        if !(t.is_finite() && t >= 0.0) {
            return Err(bad(format!("its time t = {t} is not a time of the run")));
        }
        if t > options.t_end * (1.0 + 1e-12) {
            return Err(StudyError::invalid(
                "t_end",
                options.t_end,
                format!("at least the checkpoint's time t = {t}"),
            ));
        }
        if !options.on_metrics_grid(t) && t != written_t_end {
            return Err(bad(format!(
                "its time t = {t} is neither a multiple of --metrics-dt nor its run's end"
            )));
        }
        if self.initial_count != initial {
            return Err(bad(format!(
                "it starts from {} swimmers, the arrangement has {initial}",
                self.initial_count
            )));
        }
        self.check_swimmers(options.model)
    }

    fn check_swimmers(&self, model: ModelKind) -> Result<()> {
        let d = if model == ModelKind::TwoD { 2 } else { 3 };
        let n = self.swimmers.len();
        if n == 0 || self.state.len() != 2 * d * n {
            return Err(bad(format!(
                "{} numbers for {n} swimmers (the {model} model needs {} each, and a swimmer)",
                self.state.len(),
                2 * d
            )));
        }
        let mut last = 0;
        for &i in &self.swimmers {
            if i <= last || i > self.initial_count {
                return Err(bad(format!(
                    "swimmer {i} is repeated, out of order or outside 1..={}",
                    self.initial_count
                )));
            }
            last = i;
        }
        if let Some(v) = self.state.iter().find(|v| !v.is_finite()) {
            return Err(bad(format!("its state holds {v}")));
        }
        Ok(())
    }
}
