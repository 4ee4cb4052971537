//! Edge-by-edge comparison of the native simulator with SUMO on the same trips
//! (fixed time): `cargo run --release -p vclight-sumo --example compare_edges -- FLOW SEED`.
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;
use vclight_sim::{Engine, SimConfig};
use vclight_sumo::export::{export_scenario, run_sumo, RunOptions};
use vclight_sumo::locate::SumoTools;
use vclight_sumo::output::read_edgedata;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flow: f64 = args.get(1).map_or(2000.0, |a| a.parse().unwrap());
    let seed: u64 = args.get(2).map_or(1, |a| a.parse().unwrap());
    let tb = Testbed::paper();
    let d = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: flow,
            ..Default::default()
        },
        seed,
    )
    .unwrap();
    let mut e = Engine::new(&tb, &d.trips, seed, SimConfig::default()).unwrap();
    vclight_sim::run_fixed_time(&mut e, 3600.0, |_| {});
    let tools = SumoTools::find().unwrap();
    let dir = std::env::temp_dir().join(format!("vclight-cmp-{flow}-{seed}"));
    let opts = RunOptions {
        end_s: 3600.0,
        seed,
        tripinfo: true,
        edgedata: true,
    };
    let ex = export_scenario(&tools, &tb, &d.trips, &opts, &dir).unwrap();
    run_sumo(&tools, &ex).unwrap();
    let sumo = read_edgedata(&dir.join("edgedata.xml")).unwrap();
    println!(
        "{:>6} | {:>7} {:>7} | {:>7} {:>7} | {:>9} {:>9} | {:>9} {:>9}",
        "edge", "ent N", "ent S", "left N", "left S", "wait N", "wait S", "samp N", "samp S"
    );
    let (mut wn, mut ws, mut sn, mut ss) = (0.0, 0.0, 0.0, 0.0);
    for (i, edge) in tb.edges.iter().enumerate() {
        let n = e.edge_stats()[i];
        let s = sumo.get(&edge.name).cloned().unwrap_or_default();
        wn += n.waiting_s;
        ws += s.waiting_time;
        sn += n.sampled_s;
        ss += s.sampled_seconds;
        println!(
            "{:>6} | {:>7} {:>7.0} | {:>7} {:>7.0} | {:>9.0} {:>9.0} | {:>9.0} {:>9.0}",
            edge.name,
            n.entered,
            s.entered,
            n.left,
            s.left,
            n.waiting_s,
            s.waiting_time,
            n.sampled_s,
            s.sampled_seconds
        );
    }
    println!("total waiting native {wn:.0} sumo {ws:.0}; sampled native {sn:.0} sumo {ss:.0}");
}
