//! `vclight simulate`: one run of the testbed under a classical controller.

use crate::InputError;
use serde::Serialize;
use std::sync::Arc;
use std::time::Instant;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::control::{run_plan, FixedTime};
use vclight_core::demand::generate;
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::metrics::MetricsAccumulator;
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
    /// Controller at node 9.
    #[arg(long, default_value = "fixed")]
    controller: String,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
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

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.backend != "native" && a.backend != "sumo" {
        return Err(InputError(format!("unknown backend {:?} (native or sumo)", a.backend)).into());
    }
    if a.controller != "fixed" {
        return Err(InputError(format!("unknown controller {:?} (fixed)", a.controller)).into());
    }
    if !(a.demand.duration.is_finite() && a.demand.duration > 0.0) {
        return Err(InputError(format!(
            "--duration must be positive, got {}",
            a.demand.duration
        ))
        .into());
    }
    let s = if a.backend == "sumo" {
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
            "{} backend, {} trips, fixed-time control, {} s",
            s.backend, s.trips, a.demand.duration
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
