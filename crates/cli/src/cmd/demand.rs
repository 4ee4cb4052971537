//! `vclight demand`: generate the paper's random-walk demand on the testbed.

use crate::InputError;
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;

/// Arguments of `vclight demand`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Total flow Q over all four sources (veh/h).
    #[arg(long)]
    flow: f64,
    /// Horizon the departures span (s).
    #[arg(long, default_value_t = 3600.0)]
    duration: f64,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Share of heavy vehicles.
    #[arg(long, default_value_t = 0.1)]
    heavy_share: f64,
    /// Longest route in nodes; longer walks are redrawn.
    #[arg(long, default_value_t = 20)]
    max_route_nodes: usize,
    /// Print every trip as JSON instead of a summary.
    #[arg(long)]
    json: bool,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let cfg = DemandConfig {
        flow_veh_h: a.flow,
        duration_s: a.duration,
        heavy_share: a.heavy_share,
        max_route_nodes: a.max_route_nodes,
        ..DemandConfig::default()
    };
    let tb = Testbed::paper();
    let d = generate(&tb, &cfg, a.seed).map_err(|e| InputError(e.to_string()))?;
    if a.json {
        let trips: Vec<serde_json::Value> = d
            .trips
            .iter()
            .map(|t| {
                serde_json::json!({
                    "id": t.id,
                    "depart_s": t.depart_s,
                    "class": t.class,
                    "route": t.route.iter().map(|n| n.0).collect::<Vec<_>>(),
                })
            })
            .collect();
        let v = serde_json::json!({ "config": d.config, "seed": d.seed, "summary": d.summary(), "trips": trips });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    let s = d.summary();
    println!(
        "{} trips, Q = {} veh/h over {} s, seed {}",
        s.trips, a.flow, a.duration, a.seed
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
