//! One simulation run under a classical controller, as `vclight simulate` reports it.
//!
//! - On the testbed ([`simulate_testbed`]): fixed time runs its plans straight on the
//!   backend (as it always has: the same numbers); the other controllers decide
//!   through the environment, as in the evaluation (range 500 m, no warm-up), with the
//!   same summary ([`SimSummary`]) counted from every step.
//! - On any SUMO scenario ([`ScenarioRun`], [`simulate_scenario`]): every traffic light
//!   asked for under one classical controller, through the comparison guard
//!   (NETWORKS.md §8), the others replaying their programs.

use crate::{Error, Result};
use serde::Serialize;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::controllers::FixedTime;
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::layout::{JunctionLayout, LayoutConfig};
use vclight_core::metrics::MetricsAccumulator;
use vclight_core::netsummary::{drive, RunLabels, Window};
use vclight_core::signals::run_plan;
use vclight_core::testbed::Testbed;

/// What one simulation run of the testbed reports (the `simulate --json` fields: a
/// contract, the `node9_*` names included).
#[derive(Debug, Clone, Serialize)]
pub struct SimSummary {
    /// Backend name.
    pub backend: String,
    /// Trips in the demand.
    pub trips: usize,
    /// Vehicles inserted.
    pub departed: u64,
    /// Trips completed.
    pub arrived: u64,
    /// Jam teleports.
    pub teleports: u64,
    /// Σ running vehicles over steps.
    pub vehicle_steps: u64,
    /// Mean travel time of completed trips (s, from insertion).
    pub mean_travel_time_s: f64,
    /// Vehicles that crossed node 9's stop line.
    pub node9_throughput: f64,
    /// Their mean waiting time on the approach (s).
    pub node9_mean_waiting_s: f64,
    /// Σ_t halting vehicles on node 9's incoming lanes (veh·s).
    pub node9_cumulative_queue_veh_s: f64,
    /// Σ_t waiting times on node 9's incoming lanes (s).
    pub node9_cumulative_waiting_s: f64,
    /// Fuel on node 9's incoming lanes (L).
    pub node9_fuel_l: f64,
    /// Vehicles still waiting to be inserted at the end.
    pub waiting_to_insert: u32,
    /// Vehicles on the network at the end.
    pub running: u32,
    /// Wall-clock seconds of the simulation loop.
    pub wall_s: f64,
}

/// What [`SimSummary`] counts, step by step.
#[derive(Debug, Clone)]
struct Tally {
    departed: u64,
    teleports: u64,
    vehicle_steps: u64,
    acc: MetricsAccumulator,
}

impl Tally {
    fn new() -> Self {
        Self {
            departed: 0,
            teleports: 0,
            vehicle_steps: 0,
            acc: MetricsAccumulator::new(0.0),
        }
    }

    fn observe(&mut self, o: &vclight_core::Observation) {
        self.acc.observe(o);
        self.departed += o.departed.len() as u64;
        self.teleports += o.teleports as u64;
        self.vehicle_steps += o.running as u64;
    }

    fn summary(&self, backend: &dyn Backend, trips: usize, wall_s: f64) -> SimSummary {
        let m = self.acc.metrics();
        let o = backend.observation();
        let arrived = self.acc.all_arrived;
        SimSummary {
            backend: backend.name().to_string(),
            trips,
            departed: self.departed,
            arrived,
            teleports: self.teleports,
            vehicle_steps: self.vehicle_steps,
            mean_travel_time_s: if arrived > 0 {
                self.acc.all_travel_s / arrived as f64
            } else {
                0.0
            },
            node9_throughput: m.throughput,
            node9_mean_waiting_s: m.mean_waiting_per_vehicle_s,
            node9_cumulative_queue_veh_s: m.cumulative_queue_veh_s,
            node9_cumulative_waiting_s: m.cumulative_waiting_s,
            node9_fuel_l: m.fuel_l,
            waiting_to_insert: o.waiting_to_insert,
            running: o.running,
            wall_s,
        }
    }
}

/// The testbed with the demand of `cfg` drawn with `seed` (which also seeds the
/// simulator).
pub fn testbed_scenario(cfg: &DemandConfig, seed: u64) -> Result<Scenario> {
    let tb = Arc::new(Testbed::paper());
    let demand = generate(&tb, cfg, seed).map_err(|e| Error::Input(e.to_string()))?;
    Ok(Scenario {
        testbed: tb,
        trips: Arc::new(demand.trips),
        seed,
    })
}

/// Runs fixed-time control (the paper's plan) on any backend for `duration` seconds.
pub fn run_fixed<B: Backend>(
    backend: &mut B,
    scenario: &Scenario,
    duration: f64,
) -> Result<SimSummary> {
    let start = Instant::now();
    backend.load(scenario)?;
    let mut ctl = FixedTime::paper(PhaseGuard::new(GuardConfig::default())?);
    let mut tally = Tally::new();
    while backend.time_s() < duration {
        let plan = ctl.next_plan()?;
        run_plan(backend, &plan, duration, |o| tally.observe(o))?;
    }
    Ok(tally.summary(backend, scenario.trips.len(), start.elapsed().as_secs_f64()))
}

/// A backend that tallies, step by step, what [`SimSummary`] reports.
struct Counting<B> {
    inner: B,
    tally: Tally,
}

impl<B: Backend> Backend for Counting<B> {
    fn name(&self) -> &'static str {
        self.inner.name()
    }
    fn load(&mut self, scenario: &Scenario) -> Result<(), vclight_core::BackendError> {
        self.inner.load(scenario)
    }
    fn set_signals(
        &mut self,
        signals: &[vclight_core::SignalState; vclight_core::junction::N_INCOMING_LANES],
    ) -> Result<(), vclight_core::BackendError> {
        self.inner.set_signals(signals)
    }
    fn step(&mut self) -> Result<&vclight_core::Observation, vclight_core::BackendError> {
        let o = self.inner.step()?;
        self.tally.observe(o);
        Ok(o)
    }
    fn observation(&self) -> &vclight_core::Observation {
        self.inner.observation()
    }
}

/// Runs a classical controller other than fixed time through the environment.
pub fn run_controller_on<B: Backend>(
    backend: B,
    scenario: &Scenario,
    controller: &str,
    duration: f64,
) -> Result<SimSummary> {
    let start = Instant::now();
    let counting = Counting {
        inner: backend,
        tally: Tally::new(),
    };
    let cfg = vclight_core::env::EnvConfig {
        horizon_s: duration,
        ..Default::default()
    };
    let mut ctl = crate::classical_factory(controller, scenario, &cfg.guard)?;
    let mut env = vclight_core::env::Env::new(counting, cfg)?;
    env.reset(scenario)?;
    vclight_core::controllers::run_controller(&mut env, ctl.as_mut())?;
    let wall_s = start.elapsed().as_secs_f64();
    let b = env.backend();
    Ok(b.tally.summary(&b.inner, scenario.trips.len(), wall_s))
}

/// One run of the testbed: `controller` (a classical controller's name) at node 9 on
/// the backend called `backend` (`native` or `sumo`), for `duration` seconds of the
/// demand `cfg` drawn with `seed`.
pub fn simulate_testbed(
    backend: &str,
    controller: &str,
    cfg: &DemandConfig,
    seed: u64,
    duration: f64,
) -> Result<SimSummary> {
    if !vclight_train::backend::NAMES.contains(&backend) {
        return Err(Error::Input(format!(
            "unknown backend {backend:?} (native or sumo)"
        )));
    }
    if !vclight_core::controllers::NAMES.contains(&controller) {
        return Err(Error::Input(format!(
            "unknown controller {controller:?} (one of {})",
            vclight_core::controllers::NAMES.join(", ")
        )));
    }
    let sc = testbed_scenario(cfg, seed)?;
    let settings = vclight_train::BackendSettings::default();
    let mut b = vclight_train::make_backend(backend, &settings)?;
    if controller == "fixed" {
        run_fixed(&mut b, &sc, duration)
    } else {
        run_controller_on(b, &sc, controller, duration)
    }
}

/// A run of a SUMO scenario as asked for: the file, the lights to control, the window
/// and the demand's scale (the `--scenario` flags).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioRun {
    /// The `.sumocfg` (or what [`vclight_net::Scenario::load`] takes).
    pub path: PathBuf,
    /// Traffic lights to control (empty: every controllable one); the others replay
    /// their programs.
    pub tls: Vec<String>,
    /// Begin (s; `None`: the file's).
    pub begin: Option<f64>,
    /// End (s; `None`: the file's).
    pub end: Option<f64>,
    /// Warm-up before the measurement window (s).
    pub warmup: f64,
    /// The demand's scale (as SUMO's `--scale`).
    pub scale: f64,
    /// SUMO's seed (`None`: the file's).
    pub sumo_seed: Option<u64>,
    /// The sensors' range (m): how far upstream each row's detection reaches.
    pub range_m: f64,
    /// Per traffic light, its sensors' own range (m; the others `range_m`).
    pub ranges: std::collections::BTreeMap<String, f64>,
    /// The native simulator's settings (`--sim`; SUMO does not read them).
    pub sim: vclight_sim::SimConfig,
}

/// A [`ScenarioRun`] loaded and checked: the scenario, every light's layout (those
/// not asked for made uncontrollable) and the window.
#[derive(Debug, Clone)]
pub struct ResolvedRun {
    /// The scenario, seed and scale applied.
    pub scenario: vclight_net::Scenario,
    /// Every traffic light's layout.
    pub layouts: Vec<JunctionLayout>,
    /// Begin (s).
    pub begin: f64,
    /// End (s).
    pub end: f64,
}

impl ScenarioRun {
    /// Loads the scenario and the layouts of the lights asked for; a bad window, an
    /// unknown or uncontrollable light is an [`Error::Input`] naming it.
    pub fn resolve(&self) -> Result<ResolvedRun> {
        let mut s =
            vclight_net::Scenario::load(&self.path).map_err(|e| Error::Input(e.to_string()))?;
        if let Some(seed) = self.sumo_seed {
            s.seed = seed;
        }
        if self.scale != 1.0 {
            s = s
                .scaled(self.scale, s.seed)
                .map_err(|e| Error::Input(format!("--scale: {e}")))?;
        }
        let (begin, end) = s.window(self.begin, self.end).map_err(Error::Input)?;
        if !(self.warmup >= 0.0 && self.warmup < end - begin) {
            return Err(Error::Input(format!(
                "--warmup {} must be shorter than the run ({} s)",
                self.warmup,
                end - begin
            )));
        }
        let layout_cfg =
            LayoutConfig::from_names(None, self.range_m, false).map_err(Error::Input)?;
        let mut layouts =
            JunctionLayout::all_ranged(&s.net, &layout_cfg, &Default::default(), &self.ranges)
                .map_err(Error::Input)?;
        JunctionLayout::select(&mut layouts, &self.tls).map_err(Error::Input)?;
        Ok(ResolvedRun {
            scenario: s,
            layouts,
            begin,
            end,
        })
    }
}

/// Runs a SUMO scenario on `backend` (`sumo` or `native`) with `controller` at every
/// light asked for, under [`GuardConfig::comparison`]; SUMO's files go to a temporary
/// folder that is removed afterwards.
pub fn simulate_scenario(
    run: &ScenarioRun,
    backend: &str,
    controller: &str,
) -> Result<vclight_sumo::simulate::ScenarioSummary> {
    if !vclight_train::backend::NAMES.contains(&backend) {
        return Err(Error::Input(format!(
            "unknown backend {backend:?} (native or sumo)"
        )));
    }
    run.sim.only_native(backend).map_err(Error::Input)?;
    let r = run.resolve()?;
    let guard = PhaseGuard::new(GuardConfig::comparison())?;
    let controls = r
        .layouts
        .iter()
        .map(|l| {
            vclight_core::netcontrol::controller(controller, &r.scenario, l, &guard, r.begin, r.end)
        })
        .collect::<std::result::Result<Vec<_>, String>>()
        .map_err(Error::Input)?;
    let window = Window {
        begin: r.begin,
        end: r.end,
        warmup: run.warmup,
    };
    if backend == "native" {
        return simulate_controls_native(
            &r.scenario,
            &r.layouts,
            controller,
            controls,
            &guard,
            window,
            run.sim,
        );
    }
    let tools = vclight_sumo::locate::SumoTools::find().map_err(|e| Error::Input(e.to_string()))?;
    let dir = temp_dir("vclight-scenario");
    let out = vclight_sumo::simulate::simulate_controls(
        &tools,
        &r.scenario,
        &r.layouts,
        controller,
        controls,
        &guard,
        window,
        &dir,
    );
    let _ = std::fs::remove_dir_all(&dir);
    out.map_err(|e| Error::Input(e.to_string()))
}

/// [`simulate_scenario`] on the native simulator with the settings `cfg` and the
/// controls given (one per light of `layouts`), reported as `label`; the scenario's
/// seed seeds the engine.
pub fn simulate_controls_native(
    s: &vclight_net::Scenario,
    layouts: &[JunctionLayout],
    label: &str,
    controls: Vec<vclight_core::netcontrol::Control>,
    guard: &PhaseGuard,
    window: Window,
    cfg: vclight_sim::SimConfig,
) -> Result<vclight_sumo::simulate::ScenarioSummary> {
    let mut sim = vclight_sim::NativeRun::start(
        s,
        layouts,
        (window.begin, window.end, window.warmup),
        s.seed,
        cfg,
    )
    .map_err(|e| Error::Input(format!("{}: {e}", s.path.display())))?;
    let driven = drive(&mut sim, s, layouts, controls, guard, window)
        .map_err(|e| Error::Input(e.to_string()))?;
    let (network, mean_queue, _) = sim.finish();
    let labels = RunLabels {
        backend: "native",
        scenario: s,
        layouts,
        controller: label,
        guard: guard.config(),
        window,
    };
    Ok(driven.summary(labels, network, mean_queue))
}

/// A temporary folder named after `what`.
/// Each call its own (a counter after the process id), so runs in parallel threads
/// never share SUMO's files.
pub(crate) fn temp_dir(what: &str) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    std::env::temp_dir().join(format!("{what}-{}-{k}", std::process::id()))
}
