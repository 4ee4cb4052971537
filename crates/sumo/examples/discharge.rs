//! Queue discharge at node 9 per short green, native against SUMO: 600 cars from the
//! north every 1.5 s (a third turning left, the rest through), node 9 red for 200 s,
//! then 12 cycles of green G s / yellow 3 s / red R s for phase `PH` (default 2, the
//! north–south throughs: the north's left turns stay red, so its left lane fills).
//! Prints per cycle the vehicles crossing from each northern lane (right, through 1,
//! through 0, left) and how many stand on each; with `FRONT=1` also, on stderr, the
//! front of the through lane next to the left lane and where its left turners wait;
//! with `WAITS=1` the native changer waits beside the target lane's queue
//! (`SimConfig::sumo_changer_waits`).
//! `cargo run --release -p vclight-sumo --example discharge -- G R` (SUMO needed).
//! This is how the native changer's wait at its lane's end was found (docs/native.md).
use std::sync::Arc;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::demand::{Trip, VehicleClass};
use vclight_core::junction::{lane_signals, Phase, SignalState, N_INCOMING_LANES};
use vclight_core::testbed::{NodeId, Testbed};
use vclight_sim::NativeBackend;
use vclight_sumo::locate::SumoTools;
use vclight_sumo::{SumoBackend, SumoConfig};

fn signals(phase: usize) -> [SignalState; N_INCOMING_LANES] {
    lane_signals(&Phase::new(phase).unwrap().signals())
}

fn run<B: Backend>(b: &mut B, sc: &Scenario, g: usize, r: usize) -> Vec<[usize; 8]> {
    b.load(sc).unwrap();
    let (red, green) = (
        signals(0),
        signals(std::env::var("PH").map_or(2, |p| p.parse().unwrap())),
    );
    // Yellow for each lane green now and red next, lane by lane.
    let mut yellow = green;
    for (s, next) in yellow.iter_mut().zip(&red) {
        if s.is_green() && !next.is_green() {
            *s = SignalState::Yellow;
        }
    }
    let mut per = Vec::new();
    b.set_signals(&red).unwrap();
    for _ in 0..200 {
        b.step().unwrap();
    }
    for _ in 0..12 {
        let mut n = [0usize; 8];
        for (k, st) in [(g, green), (3, yellow), (r, red)] {
            b.set_signals(&st).unwrap();
            for _ in 0..k {
                for c in &b.step().unwrap().crossings {
                    if (c.lane / 4) as usize == 0 {
                        n[(c.lane % 4) as usize] += 1;
                    }
                }
            }
        }
        for k in 0..4 {
            n[4 + k] = b.observation().incoming[k].len();
        }
        if std::env::var("FRONT").is_ok() {
            let mut l2: Vec<(f64, u32)> = b.observation().incoming[2]
                .iter()
                .map(|v| (v.distance_m, v.id))
                .collect();
            l2.sort_by(|a, b| a.0.total_cmp(&b.0));
            let show: Vec<String> = l2
                .iter()
                .take(6)
                .map(|(d, id)| format!("{id}{}@{d:.0}", if id % 3 == 0 { "L" } else { "" }))
                .collect();
            let lefts: Vec<String> = l2
                .iter()
                .filter(|(_, id)| id % 3 == 0)
                .map(|(d, id)| format!("{id}@{d:.0}"))
                .collect();
            let l3 = b.observation().incoming[3]
                .iter()
                .map(|v| v.distance_m)
                .fold(0.0f64, f64::max);
            eprintln!(
                "t {} lane2 front {:?} lefts on lane 2: {lefts:?}; lane 3 back at {l3:.0} m",
                b.time_s(),
                show
            );
        }
        per.push(n);
    }
    per
}

fn main() {
    let a: Vec<usize> = std::env::args()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    let (g, r) = (
        a.first().copied().unwrap_or(6),
        a.get(1).copied().unwrap_or(30),
    );
    let tb = Arc::new(Testbed::paper());
    let trips: Vec<Trip> = (0..600)
        .map(|i| Trip {
            id: i,
            depart_s: i as f64 * 1.5,
            class: VehicleClass::Car,
            route: [
                1u8,
                6,
                9,
                if i % 3 == 0 { 10 } else { 12 },
                if i % 3 == 0 { 3 } else { 4 },
            ]
            .iter()
            .map(|&n| NodeId(n))
            .collect(),
        })
        .collect();
    let sc = Scenario {
        testbed: tb,
        trips: Arc::new(trips),
        seed: 1,
    };
    let cfg = vclight_sim::SimConfig {
        sumo_changer_waits: std::env::var("WAITS").is_ok_and(|w| w == "1"),
        ..Default::default()
    };
    let n = run(&mut NativeBackend::new(cfg), &sc, g, r);
    let tmp = tempfile::tempdir().unwrap();
    let mut sumo = SumoBackend::with_tools(
        SumoConfig {
            work_dir: Some(tmp.path().to_path_buf()),
            ..Default::default()
        },
        SumoTools::find().unwrap(),
    );
    let s = run(&mut sumo, &sc, g, r);
    for (i, (x, y)) in n.iter().zip(&s).enumerate() {
        println!("cycle {i}: native {x:?} sumo {y:?}");
    }
    let tot = |v: &[[usize; 8]]| {
        v.iter()
            .map(|c| c[..4].iter().sum::<usize>())
            .sum::<usize>()
    };
    println!("total native {} sumo {}", tot(&n), tot(&s));
}
