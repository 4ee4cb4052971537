//! Edge-by-edge comparison of the native simulator with SUMO on the same trips
//! (fixed time): `cargo run --release -p vclight-sumo --example compare_edges -- FLOW SEED`.
//! With `LANES=1` it prints lane by lane instead (vehicle-seconds, halting seconds and
//! lane changes off and onto each lane, as SUMO's `laneData` counts them): how the
//! saturated testbed's queues were found in the right lanes natively and the left ones
//! in SUMO (`docs/native.md`).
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
    let by_lane = std::env::var("LANES").is_ok_and(|v| v == "1");
    let mut e = Engine::new(&tb, &d.trips, seed, SimConfig::default()).unwrap();
    // Per lane: vehicle-seconds, seconds below 0.1 m/s, lane changes off and onto it
    // (a vehicle on another lane of the same edge than a step before).
    let mut lanes = vec![[0.0; 4]; e.network().lanes.len()];
    let mut was_on = vec![u32::MAX; d.trips.len()];
    vclight_sim::run_fixed_time(&mut e, 3600.0, |e| {
        if !by_lane {
            return;
        }
        let net = e.network();
        for l in 0..lanes.len() {
            for (id, _, _) in e.lane_contents(l as u32) {
                lanes[l][0] += 1.0;
                if e.vehicle(id).unwrap().speed < 0.1 {
                    lanes[l][1] += 1.0;
                }
                let before = std::mem::replace(&mut was_on[id as usize], l as u32);
                let lane = &net.lanes[l];
                if before != u32::MAX && before != l as u32 && lane.internal.is_none() {
                    let b = &net.lanes[before as usize];
                    if b.internal.is_none() && b.edge == lane.edge {
                        lanes[before as usize][2] += 1.0;
                        lanes[l][3] += 1.0;
                    }
                }
            }
        }
    });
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
                let [n_s, n_w, n_f, n_t] = lanes[l];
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
