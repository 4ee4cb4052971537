//! One run of any scenario in SUMO under the controls given at every traffic light
//! (NETWORKS.md §5, §8): the network metrics of §4, the mean queue, and per junction
//! SPEC §8's metrics — what `vclight simulate --scenario` prints.

use crate::driven::DrivenRun;
use crate::locate::SumoTools;
use crate::SumoError;
use std::path::Path;
use vclight_core::guard::PhaseGuard;
use vclight_core::layout::JunctionLayout;
use vclight_core::netcontrol::RunError;
use vclight_core::netsummary::{drive, RunLabels};
use vclight_net::Scenario;

pub use vclight_core::netsummary::{ScenarioSummary, Window};

/// What vclight refused during a run (a controller that failed, a plan the guard
/// refuses), in SUMO's error type.
fn refused(m: String) -> SumoError {
    SumoError::Tool {
        tool: "vclight".into(),
        status: "refused".into(),
        stderr: m,
    }
}

/// Runs `s` in SUMO over the window with the controls given (one per light of
/// `layouts`: a classical controller, a trained model or the program; each
/// classical one from `vclight_core::netcontrol::controller`), under `guard`, in `dir`,
/// reported as `label`.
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
    let mut sim = DrivenRun::start(tools, s, layouts, dir, begin, end, warmup)?;
    let driven = drive(&mut sim, s, layouts, controls, guard, window).map_err(|e| match e {
        RunError::Backend(b) => b,
        g => refused(g.to_string()),
    })?;
    let (network, mean_queue, _) = sim.finish(s)?;
    let labels = RunLabels {
        backend: "sumo",
        scenario: s,
        layouts,
        controller: label,
        guard: guard.config(),
        window,
    };
    Ok(driven.summary(labels, network, mean_queue))
}
