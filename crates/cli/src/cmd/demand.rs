//! `vclight demand`: generate the paper's random-walk demand on the testbed.

use crate::InputError;
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;
use vclight_core::Num;

/// The demand flags `demand`, `export` and `simulate` share.
#[derive(clap::Args, Debug, Clone)]
pub struct DemandArgs {
    /// Total flow Q over all four sources (veh/h).
    #[arg(long, default_value_t = 2000.0)]
    pub flow: f64,
    /// Horizon the departures span, and the simulated seconds (s).
    #[arg(long, default_value_t = 3600.0)]
    pub duration: f64,
    /// Seed of the demand (and of the simulator).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Share of heavy vehicles.
    #[arg(long, default_value_t = 0.1)]
    pub heavy_share: f64,
}

impl DemandArgs {
    /// Refuses out-of-range flags up front (exit 2), naming the flag and its bounds
    /// (the demand's own checks, `DemandConfig::validate`).
    pub fn check(&self) -> Result<(), InputError> {
        self.config().validate().map_err(|e| match e {
            vclight_core::demand::DemandError::BadConfig {
                field,
                expect,
                value,
            } => {
                let flag = field.trim_end_matches("_veh_h").trim_end_matches("_s");
                let flag = flag.replace('_', "-");
                InputError(format!("--{flag} must be {expect}, got {}", Num(value)))
            }
            e => InputError(e.to_string()),
        })
    }

    /// The demand configuration these flags give.
    pub fn config(&self) -> DemandConfig {
        DemandConfig {
            flow_veh_h: self.flow,
            duration_s: self.duration,
            heavy_share: self.heavy_share,
            ..DemandConfig::default()
        }
    }
}

/// Arguments of `vclight demand`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    demand: DemandArgs,
    /// Longest route in nodes; longer walks are redrawn.
    #[arg(long, default_value_t = 20)]
    max_route_nodes: usize,
    /// Print every trip as JSON instead of a summary.
    #[arg(long)]
    json: bool,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    a.demand.check()?;
    let cfg = DemandConfig {
        max_route_nodes: a.max_route_nodes,
        ..a.demand.config()
    };
    let tb = Testbed::paper();
    let d = generate(&tb, &cfg, a.demand.seed).map_err(|e| InputError(e.to_string()))?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&d.to_json())?);
        return Ok(());
    }
    let s = d.summary();
    println!(
        "{} trips, Q = {} veh/h over {} s, seed {}",
        s.trips,
        Num(a.demand.flow),
        Num(a.demand.duration),
        a.demand.seed
    );
    println!("per source: {}", fmt_map(&s.per_source));
    println!("per sink:   {}", fmt_map(&s.per_sink));
    println!(
        "through node 9: {:.1} %   heavy: {:.1} %",
        100.0 * s.share_through_node9,
        100.0 * s.heavy_share
    );
    println!("route length (nodes): trips");
    for (len, n) in &s.route_nodes_histogram {
        println!(
            "{len:>5}: {n:>6} {}",
            "#".repeat((n * 60).div_ceil(s.trips.max(1)))
        );
    }
    Ok(())
}

fn fmt_map(m: &std::collections::BTreeMap<u8, usize>) -> String {
    m.iter()
        .map(|(k, v)| format!("{k}: {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}
