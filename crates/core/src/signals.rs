//! Running a guard's signal plan on a backend: the one loop that applies a plan.
//!
//! Every controller turns its choice into a [`SignalPlan`] through the phase guard
//! ([`crate::guard::PhaseGuard`]); [`run_plan`] then holds each interval's signals on
//! the backend for its duration, one 1 s step at a time.

use crate::backend::{Backend, BackendError, Observation};
use crate::guard::{SignalInterval, SignalPlan};
use crate::junction::{lane_signals, SignalState, N_INCOMING_LANES};

/// Whole 1 s steps an interval of `duration_s` takes (at least one).
pub fn steps_of(duration_s: f64) -> usize {
    (duration_s.round() as usize).max(1)
}

/// What a signal plan is shown on, one 1 s step at a time: any [`Backend`], and the
/// native engine itself (so its tests and benchmarks need no controller of their own).
pub trait SignalTarget {
    /// The error of a failed step.
    type Error;
    /// Simulation time (s).
    fn now_s(&self) -> f64;
    /// Shows per-lane signals from the next step on.
    fn show(&mut self, lanes: &[SignalState; N_INCOMING_LANES]) -> Result<(), Self::Error>;
    /// Advances one step.
    fn tick(&mut self) -> Result<(), Self::Error>;
}

impl<B: Backend + ?Sized> SignalTarget for B {
    type Error = BackendError;
    fn now_s(&self) -> f64 {
        self.time_s()
    }
    fn show(&mut self, lanes: &[SignalState; N_INCOMING_LANES]) -> Result<(), BackendError> {
        self.set_signals(lanes)
    }
    fn tick(&mut self) -> Result<(), BackendError> {
        self.step().map(|_| ())
    }
}

/// The one loop that applies a plan: holds each interval's signals on `target` for its
/// whole steps, calling `after_step` after every step and `after_interval` (with the
/// interval and the time it started) after each interval — also after the one cut
/// short when `until_s` is reached. `Ok(true)` when the plan ran to its end.
pub fn apply_plan<T: SignalTarget + ?Sized>(
    target: &mut T,
    plan: &SignalPlan,
    until_s: f64,
    mut after_step: impl FnMut(&mut T),
    mut after_interval: impl FnMut(&mut T, &SignalInterval, f64),
) -> Result<bool, T::Error> {
    for iv in &plan.intervals {
        target.show(&lane_signals(&iv.signals))?;
        let t0 = target.now_s();
        for _ in 0..steps_of(iv.duration_s) {
            if target.now_s() >= until_s {
                after_interval(target, iv, t0);
                return Ok(false);
            }
            target.tick()?;
            after_step(target);
        }
        after_interval(target, iv, t0);
    }
    Ok(true)
}

/// Runs `plan` on `backend`, calling `on_step` after every step. Stops early (returning
/// `Ok(false)`) when `until_s` is reached; `Ok(true)` when the plan ran to its end.
pub fn run_plan<B: Backend + ?Sized>(
    backend: &mut B,
    plan: &SignalPlan,
    until_s: f64,
    mut on_step: impl FnMut(&Observation),
) -> Result<bool, BackendError> {
    apply_plan(
        backend,
        plan,
        until_s,
        |b| on_step(b.observation()),
        |_, _, _| {},
    )
}
