//! A trained model driving a simulated node 9 through exactly the deployment path:
//! each decision is a sensor frame built from the backend's observation, answered by
//! the [`Decider`] (policy, guard, holds) and applied as its plan — what `vclight
//! control` runs in a live SUMO, so the service's decisions can be watched.

use crate::{Decider, DeployError, Frame};
use std::collections::BTreeMap;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::metrics::{Metrics, MetricsAccumulator};

/// What a controlled run did.
#[derive(Debug, Clone)]
pub struct ControlReport {
    /// Decisions asked for.
    pub decisions: usize,
    /// Decisions per mode (`model`, `hold`, `fallback`, …).
    pub modes: BTreeMap<String, usize>,
    /// Node 9's metrics over the run.
    pub metrics: Metrics,
    /// Jam teleports.
    pub teleports: u64,
}

/// A failure of a controlled run: the backend's, or a decision's (with its time).
#[derive(Debug, thiserror::Error)]
pub enum ControlError {
    /// The backend failed.
    #[error(transparent)]
    Backend(#[from] vclight_core::BackendError),
    /// A frame was refused.
    #[error("decision at {time_s} s: {source}")]
    Decision {
        /// Simulated time (s).
        time_s: f64,
        /// Why.
        source: DeployError,
    },
}

/// Runs `scenario` on `b` for `duration` seconds with `d` deciding at every decision
/// point from a frame of the vehicles within `range_m` (intersection id `n9`).
pub fn drive<B: Backend>(
    b: &mut B,
    d: &mut Decider,
    scenario: &Scenario,
    duration: f64,
    range_m: f64,
) -> Result<ControlReport, ControlError> {
    b.load(scenario)?;
    let mut acc = MetricsAccumulator::new(0.0);
    let mut decisions = 0usize;
    let mut modes = BTreeMap::new();
    while b.time_s() < duration {
        let time_s = b.time_s();
        let frame = Frame::from_observation(b.observation(), "n9", time_s, range_m);
        let out = d
            .decide(&frame)
            .map_err(|source| ControlError::Decision { time_s, source })?;
        *modes.entry(out.mode.clone()).or_insert(0usize) += 1;
        decisions += 1;
        let plan = d.last_plan("n9").cloned().expect("a decision has a plan");
        vclight_core::signals::run_plan(b, &plan, duration, |o| acc.observe(o))?;
    }
    Ok(ControlReport {
        decisions,
        modes,
        metrics: acc.metrics(),
        teleports: acc.teleports,
    })
}
