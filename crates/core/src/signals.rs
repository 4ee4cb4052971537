//! Running a guard's signal plan on a backend: the one loop that applies a plan.
//!
//! Every controller turns its choice into a [`SignalPlan`] through the phase guard
//! ([`crate::guard::PhaseGuard`]); [`run_plan`] then holds each interval's signals on
//! the backend for its duration, one 1 s step at a time.

use crate::backend::{Backend, BackendError, Observation};
use crate::guard::SignalPlan;
use crate::junction::lane_signals;

/// Whole 1 s steps an interval of `duration_s` takes (at least one).
pub fn steps_of(duration_s: f64) -> usize {
    (duration_s.round() as usize).max(1)
}

/// Runs `plan` on `backend`, calling `on_step` after every step. Stops early (returning
/// `Ok(false)`) when `until_s` is reached; `Ok(true)` when the plan ran to its end.
pub fn run_plan<B: Backend + ?Sized>(
    backend: &mut B,
    plan: &SignalPlan,
    until_s: f64,
    mut on_step: impl FnMut(&Observation),
) -> Result<bool, BackendError> {
    for iv in &plan.intervals {
        backend.set_signals(&lane_signals(&iv.signals))?;
        for _ in 0..steps_of(iv.duration_s) {
            if backend.time_s() >= until_s {
                return Ok(false);
            }
            let obs = backend.step()?;
            on_step(obs);
        }
    }
    Ok(true)
}
