//! Runs a scenario natively with its programs and prints per (first edge, last edge)
//! the vehicles and their mean trip time and time loss: for comparing with SUMO's
//! tripinfo by origin and destination. With `LINK=k`, also the seconds into the cycle
//! (`CYCLE`, default 90) at which vehicles entered native link k's junction path.
//! `cargo run --release -p vclight-sim --example scenario_trips -- FILE.sumocfg [scale]`
use std::collections::{BTreeMap, BTreeSet};
use vclight_core::layout::{JunctionLayout, LayoutConfig};
use vclight_core::netbackend::NetworkBackend;
use vclight_core::program::program_at;
use vclight_sim::{NativeRun, SimConfig};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut s = vclight_net::Scenario::load(std::path::Path::new(&args[1])).unwrap();
    if let Some(f) = args.get(2) {
        s = s.scaled(f.parse().unwrap(), s.seed).unwrap();
    }
    let cfg = LayoutConfig::from_names(None, 500.0, false).unwrap();
    let layouts = JunctionLayout::all(&s.net, &cfg, &Default::default()).unwrap();
    let (begin, end) = s.window(None, None).unwrap();
    // The scenario settings vclight runs; INSIDE=0|1 and GAP=s override them.
    let mut sc = SimConfig::default();
    if let Ok(a) = std::env::var("INSIDE") {
        sc.internal_junctions = a == "1";
    }
    if let Ok(g) = std::env::var("GAP") {
        sc.gap_acceptance_s = g.parse().unwrap();
    }
    let mut sim = NativeRun::start(&s, &layouts, (begin, end, 0.0), s.seed, sc).unwrap();
    let trace: Option<usize> = std::env::var("LINK").ok().map(|x| x.parse().unwrap());
    let cycle: f64 = std::env::var("CYCLE").map_or(90.0, |x| x.parse().unwrap());
    let mut seen = BTreeSet::new();
    let mut hist: BTreeMap<i64, usize> = BTreeMap::new();
    while sim.time_s() < end {
        let t = sim.time_s();
        for (k, l) in layouts.iter().enumerate() {
            let st = program_at(&s.net.tls[l.tls.ix()], t).state.to_string();
            sim.set_state(k, &st);
        }
        sim.step().unwrap();
        if let Some(k) = trace {
            let via = sim.engine().network().links[k].via;
            for v in sim.engine().lane_vehicles(via) {
                if seen.insert(v.id) {
                    *hist.entry(((t + 1.0) % cycle) as i64).or_default() += 1;
                }
            }
        }
    }
    if trace.is_some() {
        println!("entries {} by second of the cycle: {hist:?}", seen.len());
    }
    let recs = sim.records();
    let mut by: BTreeMap<(String, String), (usize, f64, f64)> = BTreeMap::new();
    for (r, v) in recs.iter().zip(&s.vehicles) {
        let (Some(a), Some(i)) = (r.arrived_s, r.inserted_s) else {
            continue;
        };
        let k = (
            s.net.edges[v.route[0].ix()].id.clone(),
            s.net.edges[v.route.last().unwrap().ix()].id.clone(),
        );
        let e = by.entry(k).or_default();
        e.0 += 1;
        e.1 += a - i;
        e.2 += r.time_loss_s;
    }
    for ((f, t), (n, tt, tl)) in by {
        println!("{f} {t} {n} {:.1} {:.1}", tt / n as f64, tl / n as f64);
    }
}
