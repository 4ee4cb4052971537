//! Driving node 9: the fixed-time plan, and running a guard's signal plan on a backend.
//!
//! Every controller turns its choice into a [`SignalPlan`] through the
//! [`PhaseGuard`]; [`run_plan`] then holds each interval's signals on the backend for
//! its duration, one 1 s step at a time.

use crate::backend::{Backend, BackendError, Observation};
use crate::guard::{GuardError, PhaseGuard, Running, SignalPlan};
use crate::junction::{lane_signals, Phase};

/// The paper's fixed-time stages (SPEC §8): E–W through 25 s, E–W left 15 s, N–S
/// through 25 s, N–S left 15 s, with the guard's yellow between them.
pub const FIXED_STAGES: [(usize, f64); 4] = [(0, 25.0), (1, 15.0), (2, 25.0), (3, 15.0)];

/// A fixed-time controller cycling through stages.
#[derive(Debug, Clone)]
pub struct FixedTime {
    guard: PhaseGuard,
    stages: Vec<(Phase, f64)>,
    next: usize,
    running: Option<Running>,
}

impl FixedTime {
    /// Cycles `stages` (phase, green seconds) in order.
    pub fn new(guard: PhaseGuard, stages: Vec<(Phase, f64)>) -> Self {
        assert!(!stages.is_empty(), "fixed-time plan needs a stage");
        Self {
            guard,
            stages,
            next: 0,
            running: None,
        }
    }

    /// The documented 4-stage plan of SPEC §8.
    pub fn paper(guard: PhaseGuard) -> Self {
        let stages = FIXED_STAGES
            .iter()
            .map(|&(p, g)| (Phase::new(p).expect("phase"), g))
            .collect();
        Self::new(guard, stages)
    }

    /// The stages.
    pub fn stages(&self) -> &[(Phase, f64)] {
        &self.stages
    }

    /// The next stage's timed signal sequence.
    pub fn next_plan(&mut self) -> Result<SignalPlan, GuardError> {
        let (phase, green) = self.stages[self.next];
        self.next = (self.next + 1) % self.stages.len();
        let plan = self.guard.plan(self.running, phase, green)?;
        self.running = Some(match self.running {
            Some(r) if !plan.switched && r.phase == plan.phase => Running {
                phase: r.phase,
                green_elapsed_s: r.green_elapsed_s + plan.green_s(),
            },
            _ => Running {
                phase: plan.phase,
                green_elapsed_s: plan.green_s(),
            },
        });
        Ok(plan)
    }
}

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
