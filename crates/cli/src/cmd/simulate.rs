//! `vclight simulate`: one run under a classical controller — the testbed's node 9
//! (`vclight_eval::simulate::simulate_testbed`), or with `--scenario` every traffic
//! light of a SUMO scenario (`vclight_eval::simulate::simulate_scenario`).

use vclight_eval::simulate::simulate_testbed;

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

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.scenario.scenario != "testbed" {
        return crate::cmd::netsim::run(&a.scenario, &a.backend, &a.controller, a.json);
    }
    if a.scenario.native.sim.is_some() {
        return Err(crate::InputError("--sim: only with --scenario PATH".into()).into());
    }
    a.demand.check()?;
    let d = &a.demand;
    let s = simulate_testbed(&a.backend, &a.controller, &d.config(), d.seed, d.duration)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&s)?);
        return Ok(());
    }
    println!(
        "{} backend, {} trips, {} control, {} s",
        s.backend,
        s.trips,
        a.controller,
        vclight_core::Num(d.duration)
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
        d.duration / s.wall_s
    );
    Ok(())
}
