//! One run of any scenario under a set of controls, summarised the same way on every
//! backend (NETWORKS.md §4, §8): the network metrics, the mean queue, and per junction
//! SPEC §8's metrics — what `vclight simulate --scenario` prints and the scenario
//! evaluation records. The backend drives ([`drive`]); it then adds what only it
//! knows at the end (the trips' metrics, [`Driven::summary`]).

use crate::guard::{GuardConfig, PhaseGuard};
use crate::layout::JunctionLayout;
use crate::metrics::{JunctionAccumulator, JunctionMetrics};
use crate::netbackend::NetworkBackend;
use crate::netcontrol::{run, Control, RunError};
use crate::netmetrics::NetworkMetrics;
use crate::rewards::HALTING_MPS;
use serde::Serialize;
use std::collections::BTreeMap;
use vclight_net::Scenario;

/// What a scenario run reports.
#[derive(Debug, Clone, Serialize)]
pub struct ScenarioSummary {
    /// `sumo` or `native`.
    pub backend: String,
    /// The scenario file.
    pub scenario: String,
    /// The controller at every light.
    pub controller: String,
    /// Begin, end and warm-up (s).
    pub begin_s: f64,
    /// End (s).
    pub end_s: f64,
    /// Warm-up (s).
    pub warmup_s: f64,
    /// NETWORKS §4's network metrics.
    #[serde(flatten)]
    pub network: NetworkMetrics,
    /// Halting vehicles on the controlled rows per step, averaged over lights.
    pub mean_queue: f64,
    /// Vehicles inserted.
    pub departed: u64,
    /// Σ over steps of the vehicles running (inserted, not yet arrived), as the
    /// testbed's `simulate` counts it.
    pub vehicle_steps: u64,
    /// Wall-clock seconds of the run.
    pub wall_s: f64,
    /// The guard every controller ran under.
    pub guard: GuardConfig,
    /// Per traffic light, SPEC §8's junction metrics over the window.
    pub junctions: BTreeMap<String, JunctionMetrics>,
}

/// A run's time window: `[begin, end)` (s), measured after `warmup` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Begin (s).
    pub begin: f64,
    /// End (s).
    pub end: f64,
    /// Warm-up (s).
    pub warmup: f64,
}

/// What [`drive`] counted over a run.
#[derive(Debug, Clone)]
pub struct Driven {
    acc: Vec<JunctionAccumulator>,
    departed: u64,
    vehicle_steps: u64,
    started: std::time::Instant,
}

/// Runs `controls` (one per light of `layouts`) on `sim` to the window's end under
/// `guard`, counting the junction metrics after the warm-up.
pub fn drive<B: NetworkBackend>(
    sim: &mut B,
    s: &Scenario,
    layouts: &[JunctionLayout],
    controls: Vec<Control>,
    guard: &PhaseGuard,
    window: Window,
) -> Result<Driven, RunError<B::Error>> {
    let started = std::time::Instant::now();
    let mut acc = vec![JunctionAccumulator::default(); layouts.len()];
    let (mut departed, mut arrived, mut vehicle_steps) = (0u64, 0u64, 0u64);
    let from = window.begin + window.warmup;
    run(sim, s, layouts, controls, guard, window.end, |st| {
        departed += st.departed as u64;
        arrived += st.arrived as u64;
        vehicle_steps += departed.saturating_sub(arrived);
        for (a, v) in acc.iter_mut().zip(&st.tls) {
            if st.time_s > from {
                let halting = v
                    .scored
                    .iter()
                    .filter(|x| x.speed_mps < HALTING_MPS)
                    .count() as u32;
                a.observe(
                    halting,
                    v.scored.iter().map(|x| x.waiting_s),
                    v.crossed_waiting.iter().copied(),
                );
            }
        }
    })?;
    Ok(Driven {
        acc,
        departed,
        vehicle_steps,
        started,
    })
}

/// What the backend adds at the end of a run: its name, the scenario and the labels.
#[derive(Debug, Clone, Copy)]
pub struct RunLabels<'a> {
    /// `sumo` or `native`.
    pub backend: &'a str,
    /// The scenario.
    pub scenario: &'a Scenario,
    /// The lights' layouts.
    pub layouts: &'a [JunctionLayout],
    /// The controller's name.
    pub controller: &'a str,
    /// The guard.
    pub guard: &'a GuardConfig,
    /// The window.
    pub window: Window,
}

impl Driven {
    /// The summary, with the backend's network metrics and mean queue.
    pub fn summary(
        self,
        l: RunLabels<'_>,
        network: NetworkMetrics,
        mean_queue: f64,
    ) -> ScenarioSummary {
        ScenarioSummary {
            backend: l.backend.into(),
            scenario: l.scenario.path.display().to_string(),
            controller: l.controller.into(),
            begin_s: l.window.begin,
            end_s: l.window.end,
            warmup_s: l.window.warmup,
            network,
            mean_queue,
            departed: self.departed,
            vehicle_steps: self.vehicle_steps,
            wall_s: self.started.elapsed().as_secs_f64(),
            guard: *l.guard,
            junctions: l
                .layouts
                .iter()
                .zip(&self.acc)
                .map(|(l, a)| (l.id.clone(), a.metrics()))
                .collect(),
        }
    }
}
