//! Early fidelity check: real SUMO and the native simulator on the same trips under the
//! same fixed-time plan (1000 and 2000 veh/h, one simulated hour). Prints the table of
//! node-9 throughput, node-9 mean waiting and mean travel time; asserts only loose
//! bounds (the SUMO-backend issue tightens this into the parity test).
//!
//! Needs SUMO; skipped when it is missing unless `VCLIGHT_REQUIRE_SUMO=1` (set by
//! `scripts/test`), which turns a missing SUMO into a failure.

use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::{Testbed, CONTROLLED_NODE};
use vclight_sim::{Engine, SimConfig};
use vclight_sumo::export::{export_scenario, run_sumo, RunOptions};
use vclight_sumo::locate::SumoTools;
use vclight_sumo::output::{read_edgedata, read_tripinfo};

struct Figures {
    throughput: f64,
    mean_wait: f64,
    travel: f64,
    arrived: usize,
}

fn native(tb: &Testbed, trips: &[vclight_core::demand::Trip], seed: u64) -> Figures {
    let mut e = Engine::new(tb, trips, seed, SimConfig::default()).unwrap();
    let (mut crossed, mut wait, mut travel, mut arrived) = (0usize, 0.0, 0.0, 0usize);
    e.run_fixed_time(3600.0, |e| {
        let o = e.observation();
        crossed += o.crossings.len();
        wait += o.crossings.iter().map(|c| c.waiting_s).sum::<f64>();
        for a in &o.arrived {
            arrived += 1;
            travel += a.arrived_s - a.inserted_s;
        }
    });
    Figures {
        throughput: crossed as f64,
        mean_wait: wait / crossed as f64,
        travel: travel / arrived as f64,
        arrived,
    }
}

fn sumo(
    tools: &SumoTools,
    tb: &Testbed,
    trips: &[vclight_core::demand::Trip],
    seed: u64,
    dir: &std::path::Path,
) -> Figures {
    let opts = RunOptions {
        end_s: 3600.0,
        seed,
        tripinfo: true,
        edgedata: true,
    };
    let ex = export_scenario(tools, tb, trips, &opts, dir).unwrap();
    run_sumo(tools, &ex).unwrap();
    let trips = read_tripinfo(&dir.join("tripinfo.xml")).unwrap();
    let edges = read_edgedata(&dir.join("edgedata.xml")).unwrap();
    let name = |a: u8, b: u8| {
        tb.edge(
            tb.edge_between(
                vclight_core::testbed::NodeId(a),
                vclight_core::testbed::NodeId(b),
            )
            .unwrap(),
        )
        .name
        .clone()
    };
    let sides = [6u8, 8, 10, 12];
    let throughput: f64 = sides
        .iter()
        .map(|&s| {
            edges
                .get(&name(CONTROLLED_NODE.0, s))
                .map_or(0.0, |e| e.entered)
        })
        .sum();
    let wait: f64 = sides
        .iter()
        .map(|&s| {
            edges
                .get(&name(s, CONTROLLED_NODE.0))
                .map_or(0.0, |e| e.waiting_time)
        })
        .sum();
    let left: f64 = sides
        .iter()
        .map(|&s| {
            edges
                .get(&name(s, CONTROLLED_NODE.0))
                .map_or(0.0, |e| e.left)
        })
        .sum();
    Figures {
        throughput,
        mean_wait: wait / left,
        travel: trips.iter().map(|t| t.duration).sum::<f64>() / trips.len() as f64,
        arrived: trips.len(),
    }
}

#[test]
fn native_and_sumo_agree_roughly_under_fixed_time() {
    let tools = match SumoTools::find() {
        Ok(t) => t,
        Err(e) => {
            assert!(
                std::env::var("VCLIGHT_REQUIRE_SUMO").is_err(),
                "SUMO required but missing: {e}"
            );
            eprintln!("skipping: {e}");
            return;
        }
    };
    let tb = Testbed::paper();
    let tmp = tempfile::tempdir().unwrap();
    println!("| flow | backend | node-9 throughput | node-9 mean waiting (s) | mean travel time (s) | arrived |");
    println!("|---|---|---|---|---|---|");
    for flow in [1000.0, 2000.0] {
        let seed = 1;
        let d = generate(
            &tb,
            &DemandConfig {
                flow_veh_h: flow,
                ..Default::default()
            },
            seed,
        )
        .unwrap();
        let n = native(&tb, &d.trips, seed);
        let s = sumo(
            &tools,
            &tb,
            &d.trips,
            seed,
            &tmp.path().join(format!("q{flow}")),
        );
        for (name, f) in [("native", &n), ("sumo", &s)] {
            println!(
                "| {flow} | {name} | {:.0} | {:.1} | {:.1} | {} |",
                f.throughput, f.mean_wait, f.travel, f.arrived
            );
        }
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        assert!(
            rel(n.throughput, s.throughput) < 0.10,
            "throughput {} vs {}",
            n.throughput,
            s.throughput
        );
        assert!(
            rel(n.travel, s.travel) < 0.10,
            "travel {} vs {}",
            n.travel,
            s.travel
        );
        assert!(
            rel(n.mean_wait, s.mean_wait) < 0.20,
            "waiting {} vs {}",
            n.mean_wait,
            s.mean_wait
        );
    }
}
