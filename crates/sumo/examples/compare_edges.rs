//! Edge-by-edge comparison of the native simulator with SUMO on the same trips
//! (fixed time): `cargo run --release -p vclight-sumo --example compare_edges -- FLOW SEED`.
//! With `LANES=1` it prints lane by lane instead (vehicle-seconds, halting seconds and
//! lane changes off and onto each lane, as SUMO's `laneData` counts them): how the
//! saturated testbed's queues were found in the right lanes natively and the left ones
//! in SUMO (`docs/native.md`). `DURATION=S` runs S seconds instead of an hour;
//! `SWITCHES=a,b` turns on `SimConfig`'s switches of those names (`sumo_changer_waits`,
//! `sumo_split_leaders`, `sumo_inside_estimate`, `sumo_clearing`, `sumo_best_lanes`,
//! `sumo_inside_crossings`).
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;
use vclight_sim::{Engine, SimConfig};
use vclight_sumo::export::{export_scenario, run_sumo, RunOptions};
use vclight_sumo::locate::SumoTools;
use vclight_sumo::output::{read_edgedata, read_lanedata};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flow: f64 = args.get(1).map_or(2000.0, |a| a.parse().unwrap());
    let seed: u64 = args.get(2).map_or(1, |a| a.parse().unwrap());
    let duration: f64 = std::env::var("DURATION").map_or(3600.0, |d| d.parse().unwrap());
    let mut cfg = SimConfig::default();
    for sw in std::env::var("SWITCHES").unwrap_or_default().split(',') {
        match sw {
            "" => {}
            "sumo_changer_waits" => cfg.sumo_changer_waits = true,
            "sumo_split_leaders" => cfg.sumo_split_leaders = true,
            "sumo_inside_estimate" => cfg.sumo_inside_estimate = true,
            "sumo_clearing" => cfg.sumo_clearing = true,
            "sumo_best_lanes" => cfg.sumo_best_lanes = true,
            "sumo_inside_crossings" => cfg.sumo_inside_crossings = true,
            other => panic!("unknown switch {other}"),
        }
    }
    let tb = Testbed::paper();
    let d = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: flow,
            duration_s: duration,
            ..Default::default()
        },
        seed,
    )
    .unwrap();
    let by_lane = std::env::var("LANES").is_ok_and(|v| v == "1");
    let mut e = Engine::new(&tb, &d.trips, seed, cfg).unwrap();
    // Per lane: vehicle-seconds and seconds below 0.1 m/s; the lane changes off and
    // onto it are the engine's own counts (`Engine::lane_changes`).
    let mut lanes = vec![[0.0; 2]; e.network().lanes.len()];
    vclight_sim::run_fixed_time(&mut e, duration, |e| {
        if !by_lane {
            return;
        }
        for (l, acc) in lanes.iter_mut().enumerate() {
            for (id, _, _) in e.lane_contents(l as u32) {
                acc[0] += 1.0;
                if e.vehicle(id).unwrap().speed < 0.1 {
                    acc[1] += 1.0;
                }
            }
        }
    });
    let tools = SumoTools::find().unwrap();
    let dir = std::env::temp_dir().join(format!("vclight-cmp-{flow}-{seed}-{duration}"));
    let opts = RunOptions {
        end_s: duration,
        seed,
        tripinfo: true,
        edgedata: true,
    };
    let ex = export_scenario(&tools, &tb, &d.trips, &opts, &dir).unwrap();
    run_sumo(&tools, &ex).unwrap();
    if by_lane {
        let sumo = read_lanedata(&dir.join("lanedata.xml")).unwrap();
        println!(
            "lane,sampled_native,sampled_sumo,waiting_native,waiting_sumo,\
             changed_from_native,changed_from_sumo,changed_to_native,changed_to_sumo"
        );
        for (l, lane) in e.network().lanes.iter().enumerate() {
            if lane.internal.is_none() {
                let id = format!("{}_{}", tb.edge(lane.edge).name, lane.index);
                let s = sumo.get(&id).cloned().unwrap_or_default();
                let [n_s, n_w] = lanes[l];
                let [n_f, n_t] = e.lane_changes()[l];
                println!(
                    "{id},{n_s},{},{n_w},{},{n_f},{},{n_t},{}",
                    s.sampled_seconds, s.waiting_time, s.lane_changed_from, s.lane_changed_to
                );
            }
        }
        return;
    }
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
