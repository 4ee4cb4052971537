//! `vclight export`: the testbed and its demand as SUMO files (openable in sumo-gui).
//! It needs SUMO installed: `netconvert` builds the network file.

use crate::InputError;
use vclight_core::demand::generate;
use vclight_core::testbed::Testbed;
use vclight_sumo::export::{export_scenario, RunOptions};
use vclight_sumo::locate::SumoTools;

/// Arguments of `vclight export`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    demand: crate::cmd::demand::DemandArgs,
    #[command(flatten)]
    scenario: crate::cmd::netsim::ScenarioArgs,
    /// Output folder.
    #[arg(long)]
    out: std::path::PathBuf,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.scenario.native.sim.is_some() {
        return Err(crate::InputError(
            "--sim: the native simulator's settings; export writes SUMO's files".into(),
        )
        .into());
    }
    if a.scenario.scenario != "testbed" {
        // Any scenario: the run both backends would run (vclight's routed demand,
        // scaled and seeded as asked, the window, programs from additional files).
        let r = a.scenario.run().resolve()?;
        let files = vclight_sumo::scenario::write_run(&r.scenario, &a.out, r.begin, r.end)?;
        println!(
            "wrote {} vehicles of {} to {}",
            r.scenario.vehicles.len(),
            a.scenario.scenario,
            a.out.display()
        );
        println!("  routes:  {}", a.out.join("routes.rou.xml").display());
        println!(
            "  config:  {}  (sumo-gui -c {})",
            files.config.display(),
            files.config.display()
        );
        return Ok(());
    }
    a.demand.check()?;
    let tb = Testbed::paper();
    let dem = &a.demand;
    let d = generate(&tb, &dem.config(), dem.seed).map_err(|e| InputError(e.to_string()))?;
    let tools = SumoTools::find()?;
    let opts = RunOptions {
        end_s: dem.duration,
        seed: dem.seed,
        tripinfo: true,
        edgedata: true,
    };
    let ex = export_scenario(&tools, &tb, &d.trips, &opts, &a.out)?;
    println!("wrote {} trips to {}", d.trips.len(), ex.dir.display());
    println!("  network: {}", ex.net.display());
    println!("  routes:  {}", ex.routes.display());
    println!(
        "  config:  {}  (sumo-gui -c {})",
        ex.config.display(),
        ex.config.display()
    );
    Ok(())
}
