//! `vclight simulate`: one run of the testbed under a classical controller.
//!
//! Fixed time runs its plans straight on the backend (as it always has: the same
//! numbers); the other controllers decide through the environment, as in `evaluate`
//! (range 500 m, no warm-up), with the same summary counted from every step.

use crate::InputError;
use serde::Serialize;
use std::sync::Arc;
use std::time::Instant;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::controllers::FixedTime;
use vclight_core::demand::generate;
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::metrics::MetricsAccumulator;
use vclight_core::signals::run_plan;
use vclight_core::testbed::Testbed;
use vclight_sim::NativeBackend;

/// Arguments of `vclight simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Simulation backend.
    #[arg(long, default_value = "native")]
    backend: String,
    #[command(flatten)]
    demand: crate::cmd::demand::DemandArgs,
    /// Controller at node 9: fixed, webster, actuated, max-pressure or sotl.
    #[arg(long, default_value = "fixed")]
    controller: String,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub scenario: crate::cmd::netsim::ScenarioArgs,
}

/// What one simulation run reports.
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

/// The testbed scenario for a flow, horizon, seed and heavy share.
pub fn scenario(flow: f64, duration: f64, seed: u64, heavy_share: f64) -> anyhow::Result<Scenario> {
    let tb = Arc::new(Testbed::paper());
    let cfg = crate::cmd::demand::DemandArgs {
        flow,
        duration,
        seed,
        heavy_share,
    }
    .config();
    let demand = generate(&tb, &cfg, seed).map_err(|e| InputError(e.to_string()))?;
    Ok(Scenario {
        testbed: tb,
        trips: Arc::new(demand.trips),
        seed,
    })
}

/// Runs the testbed with fixed-time control on the native backend.
pub fn simulate_native(
    flow: f64,
    duration: f64,
    seed: u64,
    heavy_share: f64,
) -> anyhow::Result<SimSummary> {
    let s = scenario(flow, duration, seed, heavy_share)?;
    run_fixed(&mut NativeBackend::default(), &s, duration, s.trips.len())
}

/// Runs fixed-time control on any backend for `duration` seconds.
pub fn run_fixed<B: Backend>(
    backend: &mut B,
    scenario: &Scenario,
    duration: f64,
    n_trips: usize,
) -> anyhow::Result<SimSummary> {
    let start = Instant::now();
    backend.load(scenario)?;
    let guard = PhaseGuard::new(GuardConfig::default())?;
    let mut ctl = FixedTime::paper(guard);
    let mut acc = MetricsAccumulator::new(0.0);
    let mut departed = 0u64;
    let mut teleports = 0u64;
    let mut vehicle_steps = 0u64;
    while backend.time_s() < duration {
        let plan = ctl.next_plan()?;
        run_plan(backend, &plan, duration, |o| {
            acc.observe(o);
            departed += o.departed.len() as u64;
            teleports += o.teleports as u64;
            vehicle_steps += o.running as u64;
        })?;
    }
    let wall_s = start.elapsed().as_secs_f64();
    let m = acc.metrics();
    let o = backend.observation();
    Ok(SimSummary {
        backend: backend.name().to_string(),
        trips: n_trips,
        departed,
        arrived: acc.all_arrived,
        teleports,
        vehicle_steps,
        mean_travel_time_s: if acc.all_arrived > 0 {
            acc.all_travel_s / acc.all_arrived as f64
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
    })
}

/// A backend that counts, step by step, what [`SimSummary`] reports.
struct Counting<B> {
    inner: B,
    departed: u64,
    teleports: u64,
    vehicle_steps: u64,
    acc: MetricsAccumulator,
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
        self.acc.observe(o);
        self.departed += o.departed.len() as u64;
        self.teleports += o.teleports as u64;
        self.vehicle_steps += o.running as u64;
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
) -> anyhow::Result<SimSummary> {
    let start = Instant::now();
    let counting = Counting {
        inner: backend,
        departed: 0,
        teleports: 0,
        vehicle_steps: 0,
        acc: MetricsAccumulator::new(0.0),
    };
    let cfg = vclight_core::env::EnvConfig {
        horizon_s: duration,
        ..Default::default()
    };
    let mut ctl = vclight_eval::classical_factory(controller, scenario, &cfg.guard)?;
    let mut env = vclight_core::env::Env::new(counting, cfg)?;
    env.reset(scenario)?;
    vclight_core::controllers::run_controller(&mut env, ctl.as_mut())?;
    let wall_s = start.elapsed().as_secs_f64();
    let b = env.backend();
    let m = b.acc.metrics();
    let o = b.observation();
    Ok(SimSummary {
        backend: b.name().to_string(),
        trips: scenario.trips.len(),
        departed: b.departed,
        arrived: b.acc.all_arrived,
        teleports: b.teleports,
        vehicle_steps: b.vehicle_steps,
        mean_travel_time_s: if b.acc.all_arrived > 0 {
            b.acc.all_travel_s / b.acc.all_arrived as f64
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
    })
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.scenario.scenario != "testbed" {
        return crate::cmd::netsim::run(&a.scenario, &a.backend, &a.controller, a.json);
    }
    if a.backend != "native" && a.backend != "sumo" {
        return Err(InputError(format!("unknown backend {:?} (native or sumo)", a.backend)).into());
    }
    if !vclight_core::controllers::NAMES.contains(&a.controller.as_str()) {
        return Err(InputError(format!(
            "unknown controller {:?} (one of {})",
            a.controller,
            vclight_core::controllers::NAMES.join(", ")
        ))
        .into());
    }
    a.demand.check()?;
    let s = if a.controller != "fixed" {
        let sc = scenario(
            a.demand.flow,
            a.demand.duration,
            a.demand.seed,
            a.demand.heavy_share,
        )?;
        if a.backend == "sumo" {
            let b = vclight_sumo::SumoBackend::new(vclight_sumo::SumoConfig::default())?;
            run_controller_on(b, &sc, &a.controller, a.demand.duration)?
        } else {
            run_controller_on(
                NativeBackend::default(),
                &sc,
                &a.controller,
                a.demand.duration,
            )?
        }
    } else if a.backend == "sumo" {
        let sc = scenario(
            a.demand.flow,
            a.demand.duration,
            a.demand.seed,
            a.demand.heavy_share,
        )?;
        let mut b = vclight_sumo::SumoBackend::new(vclight_sumo::SumoConfig::default())?;
        run_fixed(&mut b, &sc, a.demand.duration, sc.trips.len())?
    } else {
        simulate_native(
            a.demand.flow,
            a.demand.duration,
            a.demand.seed,
            a.demand.heavy_share,
        )?
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&s)?);
    } else {
        println!(
            "{} backend, {} trips, {} control, {} s",
            s.backend,
            s.trips,
            a.controller,
            vclight_core::Num(a.demand.duration)
        );
        println!(
            "departed {}  arrived {}  teleports {}  still running {}  waiting to insert {}",
            s.departed, s.arrived, s.teleports, s.running, s.waiting_to_insert
        );
        println!("mean travel time {:.1} s", s.mean_travel_time_s);
        println!(
            "node 9: throughput {}  mean waiting {:.1} s  cumulative queue {:.0} veh·s",
            s.node9_throughput, s.node9_mean_waiting_s, s.node9_cumulative_queue_veh_s
        );
        println!(
            "{} vehicle-steps in {:.3} s wall ({:.0} simulated s per wall s)",
            s.vehicle_steps,
            s.wall_s,
            a.demand.duration / s.wall_s
        );
    }
    Ok(())
}
