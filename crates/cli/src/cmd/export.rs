//! `vclight export`: the testbed and its demand as SUMO files (openable in sumo-gui).

use crate::InputError;
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;
use vclight_sumo::export::{export_scenario, RunOptions};
use vclight_sumo::locate::SumoTools;

/// Arguments of `vclight export`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Total demand (veh/h).
    #[arg(long, default_value_t = 2000.0)]
    flow: f64,
    /// Horizon (s).
    #[arg(long, default_value_t = 3600.0)]
    duration: f64,
    /// Seed of demand and of SUMO.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Share of heavy vehicles.
    #[arg(long, default_value_t = 0.1)]
    heavy_share: f64,
    /// Output folder.
    #[arg(long)]
    out: std::path::PathBuf,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let tb = Testbed::paper();
    let cfg = DemandConfig {
        flow_veh_h: a.flow,
        duration_s: a.duration,
        heavy_share: a.heavy_share,
        ..Default::default()
    };
    let d = generate(&tb, &cfg, a.seed).map_err(|e| InputError(e.to_string()))?;
    let tools = SumoTools::find()?;
    let opts = RunOptions {
        end_s: a.duration,
        seed: a.seed,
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
