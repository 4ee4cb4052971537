//! Runs the fixed-time testbed for several seeds under variants of the native
//! simulator's junction parameters, printing node-9 throughput, mean waiting and mean
//! travel time (compare with SUMO's figures from the fidelity test).
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;
use vclight_sim::{Engine, SimConfig};

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let d = SimConfig::default();
    let cfg = SimConfig {
        gap_acceptance_s: args.first().copied().unwrap_or(d.gap_acceptance_s),
        time_to_impatience_s: args.get(1).copied().unwrap_or(d.time_to_impatience_s),
        minor_visibility_m: args.get(2).copied().unwrap_or(d.minor_visibility_m),
        ..d
    };
    let tb = Testbed::paper();
    for flow in [1000.0, 2000.0] {
        let (mut thr, mut wait, mut travel, mut tele) = (0.0, 0.0, 0.0, 0);
        for seed in 1..=3 {
            let d = generate(
                &tb,
                &DemandConfig {
                    flow_veh_h: flow,
                    ..Default::default()
                },
                seed,
            )
            .unwrap();
            let mut e = Engine::new(&tb, &d.trips, seed, cfg).unwrap();
            let (mut c, mut w, mut tr, mut n) = (0usize, 0.0, 0.0, 0usize);
            vclight_sim::run_fixed_time(&mut e, 3600.0, |e| {
                let o = e.observation();
                c += o.crossings.len();
                w += o.crossings.iter().map(|x| x.waiting_s).sum::<f64>();
                for a in &o.arrived {
                    n += 1;
                    tr += a.arrived_s - a.inserted_s;
                }
            });
            thr += c as f64 / 3.0;
            wait += w / c as f64 / 3.0;
            travel += tr / n as f64 / 3.0;
            tele += e.totals().teleports;
        }
        println!("flow {flow}: throughput {thr:.0} waiting {wait:.1} travel {travel:.1} teleports {tele}");
    }
}
