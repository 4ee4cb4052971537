//! One run of any scenario in SUMO under a classical controller at every traffic light
//! (NETWORKS.md §5, §8): the network metrics of §4, the mean queue, and per junction
//! SPEC §8's metrics — what `vclight simulate --scenario` prints.

use crate::driven::DrivenRun;
use crate::locate::SumoTools;
use crate::SumoError;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::layout::JunctionLayout;
use vclight_core::metrics::{JunctionAccumulator, JunctionMetrics};
use vclight_core::netcontrol::{controller, run, RunError};
use vclight_core::netmetrics::NetworkMetrics;
use vclight_core::rewards::HALTING_MPS;
use vclight_net::Scenario;

/// What a scenario run reports.
#[derive(Debug, Clone, Serialize)]
pub struct ScenarioSummary {
    /// `sumo`.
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

/// Runs `s` in SUMO over `[begin, end)` with `controller_name` at every light of
/// `layouts` (not controllable ones replay their program), under `guard`, in `dir`.
#[allow(clippy::too_many_arguments)]
pub fn simulate_scenario(
    tools: &SumoTools,
    s: &Scenario,
    layouts: &[JunctionLayout],
    controller_name: &str,
    guard: &PhaseGuard,
    begin: f64,
    end: f64,
    warmup: f64,
    dir: &Path,
) -> Result<ScenarioSummary, SumoError> {
    let controls = layouts
        .iter()
        .map(|l| controller(controller_name, s, l, guard, begin, end))
        .collect::<Result<Vec<_>, String>>()
        .map_err(refused)?;
    let window = Window { begin, end, warmup };
    simulate_controls(
        tools,
        s,
        layouts,
        controller_name,
        controls,
        guard,
        window,
        dir,
    )
}

/// What vclight refused before or during a run (a controller that cannot be built, a
/// plan the guard refuses), in SUMO's error type.
fn refused(m: String) -> SumoError {
    SumoError::Tool {
        tool: "vclight".into(),
        status: "refused".into(),
        stderr: m,
    }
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

/// [`simulate_scenario`] with the controls given (one per light of `layouts`: a
/// classical controller, a trained model or the program), reported as `label`.
#[allow(clippy::too_many_arguments)]
pub fn simulate_controls(
    tools: &SumoTools,
    s: &Scenario,
    layouts: &[JunctionLayout],
    label: &str,
    controls: Vec<vclight_core::netcontrol::Control>,
    guard: &PhaseGuard,
    window: Window,
    dir: &Path,
) -> Result<ScenarioSummary, SumoError> {
    let Window { begin, end, warmup } = window;
    let started = Instant::now();
    let mut sim = DrivenRun::start(tools, s, layouts, dir, begin, end, warmup)?;
    let mut acc = vec![JunctionAccumulator::default(); layouts.len()];
    let (mut departed, mut arrived, mut vehicle_steps) = (0u64, 0u64, 0u64);
    let from = begin + warmup;
    run(&mut sim, s, layouts, controls, guard, end, |st| {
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
    })
    .map_err(|e| match e {
        RunError::Backend(b) => b,
        g => refused(g.to_string()),
    })?;
    let (network, mean_queue, _) = sim.finish()?;
    Ok(ScenarioSummary {
        backend: "sumo".into(),
        scenario: s.path.display().to_string(),
        controller: label.into(),
        begin_s: begin,
        end_s: end,
        warmup_s: warmup,
        network,
        mean_queue,
        departed,
        vehicle_steps,
        wall_s: started.elapsed().as_secs_f64(),
        guard: *guard.config(),
        junctions: layouts
            .iter()
            .zip(&acc)
            .map(|(l, a)| (l.id.clone(), a.metrics()))
            .collect(),
    })
}
