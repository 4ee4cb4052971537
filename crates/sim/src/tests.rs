//! Behavioural tests of the whole engine on the paper's testbed.

use crate::engine::{Engine, SimConfig};
use crate::fuel::fuel_ml_per_step;
use vclight_core::demand::{generate, DemandConfig, Trip, VehicleClass};
use vclight_core::junction::{lane_signals, Phase, SignalState, N_INCOMING_LANES};
use vclight_core::testbed::{NodeId, Testbed};

fn trip(id: u32, depart_s: f64, route: &[u8]) -> Trip {
    Trip {
        id,
        depart_s,
        class: VehicleClass::Car,
        route: route.iter().map(|&n| NodeId(n)).collect(),
    }
}

fn exact() -> SimConfig {
    SimConfig {
        sigma: Some(0.0),
        speed_dev: Some(0.0),
        ..SimConfig::default()
    }
}

fn signals(phase: usize) -> [SignalState; N_INCOMING_LANES] {
    lane_signals(&Phase::new(phase).unwrap().signals())
}

/// The paper's testbed with its generated demand (`flow_veh_h` over `duration_s`, the
/// other demand settings at their defaults) and the default configuration, demand and
/// engine both seeded with `seed`; and the number of trips.
pub(crate) fn testbed_engine(flow_veh_h: f64, duration_s: f64, seed: u64) -> (Engine, usize) {
    let tb = Testbed::paper();
    let d = generate(
        &tb,
        &DemandConfig {
            flow_veh_h,
            duration_s,
            ..Default::default()
        },
        seed,
    )
    .unwrap();
    let e = Engine::new(&tb, &d.trips, seed, SimConfig::default()).unwrap();
    (e, d.trips.len())
}

/// One car 1 → 6 → 9 → 12 → 4 (through at node 9 from the north) with σ = 0 and
/// speed factor 1. Node 9 stays red: it must stop before the stop line and wait there,
/// idling (waiting +1 s and 837.22 / 742 = 1.1283 mL per step). Then N–S through goes
/// green and it accelerates from rest as Krauss gives: each step min(v + 2.6, limit),
/// i.e. 2.6, 5.2, 7.8, 10.4, 13.0, 15.6, 18.2, 20.0 (the through path's limit is 20).
#[test]
fn stops_at_red_waits_idles_then_accelerates_as_krauss() {
    let tb = Testbed::paper();
    let trips = vec![trip(0, 0.0, &[1, 6, 9, 12, 4])];
    let mut e = Engine::new(&tb, &trips, 1, exact()).unwrap();
    e.set_signals(&signals(0)); // E–W through: north is red
    let approach = e.network().node9_incoming[1]; // N, lane 1 (through)
    let approach2 = e.network().node9_incoming[2];
    let mut stopped_for = 0;
    for _ in 0..120 {
        e.step();
        let v = e.vehicle(0).expect("on the network");
        if (v.lane == approach || v.lane == approach2) && v.speed == 0.0 {
            stopped_for += 1;
            let len = e.network().lanes[v.lane as usize].length;
            let dist = len - v.pos;
            // SUMO stops ~1 m before the line (jmStoplineGap); never past it.
            assert!(dist > 0.0 && dist < 2.0, "stopped {dist} m before the line");
            assert_eq!(v.waiting_s, stopped_for as f64);
            let o = e.observation();
            let lane_obs = o.incoming.iter().flatten().find(|x| x.id == 0).unwrap();
            if stopped_for == 1 {
                // The step that ended at 0 m/s decelerated: HBEFA3 burns nothing.
                assert_eq!(lane_obs.fuel_ml, 0.0);
            } else {
                assert!((lane_obs.fuel_ml - 837.222 / 742.0).abs() < 1e-3);
                assert!((lane_obs.fuel_ml - fuel_ml_per_step(0.0, 0.0)).abs() < 1e-12);
            }
            assert_eq!(o.incoming_halting.iter().sum::<u32>(), 1);
        }
    }
    assert!(stopped_for > 50, "waited {stopped_for} s at red");
    e.set_signals(&signals(2));
    let mut speeds = vec![];
    for _ in 0..8 {
        e.step();
        speeds.push(e.vehicle(0).unwrap().speed);
    }
    let want = [2.6, 5.2, 7.8, 10.4, 13.0, 15.6, 18.2, 20.0];
    for (g, w) in speeds.iter().zip(want) {
        assert!((g - w).abs() < 1e-9, "{speeds:?}");
    }
    // Crossing the stop line is reported once, with the waiting time on the approach.
    for _ in 0..200 {
        e.step();
    }
    assert!(e.finished(), "the car should have arrived");
}

/// At yellow a vehicle that can brake (brakeGap(v, 4.5) below the distance) stops.
#[test]
fn yellow_stops_vehicles_that_can_brake() {
    let tb = Testbed::paper();
    let trips = vec![trip(0, 0.0, &[1, 6, 9, 12, 4])];
    let mut e = Engine::new(&tb, &trips, 1, exact()).unwrap();
    e.set_signals(&signals(2));
    let approach = e.network().node9_incoming[1];
    let len = e.network().lanes[approach as usize].length;
    // Drive until the car is ~150 m before node 9 at 20 m/s, then show yellow forever.
    loop {
        e.step();
        let v = e.vehicle(0).unwrap();
        if v.lane == approach && len - v.pos < 150.0 {
            break;
        }
    }
    let mut y = signals(2);
    for s in y.iter_mut() {
        if *s == SignalState::Green {
            *s = SignalState::Yellow;
        }
    }
    e.set_signals(&y);
    for _ in 0..60 {
        e.step();
    }
    let v = e.vehicle(0).unwrap();
    assert_eq!(v.lane, approach);
    assert_eq!(v.speed, 0.0);
}

/// Checks that no two vehicles overlap anywhere; returns (consecutive pairs on normal
/// lanes, pairs closer than minGap there).
fn check_invariants(e: &Engine, step: usize) -> (usize, usize) {
    let net = e.network();
    let (mut pairs, mut close) = (0, 0);
    for (l, lane) in net.lanes.iter().enumerate() {
        let c = e.lane_contents(l as u32);
        for w in c.windows(2) {
            let (a, b) = (w[0], w[1]);
            let bumper_gap = (a.1 - a.2) - b.1;
            assert!(
                bumper_gap >= -1e-6,
                "step {step}: overlap on lane {l}: {bumper_gap}"
            );
            if lane.internal.is_none() {
                pairs += 1;
                if bumper_gap < 2.5 - 1e-6 {
                    close += 1;
                }
            }
        }
        if let Some(&(_, pos, _)) = c.first() {
            assert!(
                pos < lane.length + 1e-9,
                "step {step}: vehicle past the lane end"
            );
        }
    }
    (pairs, close)
}

/// A full hour at 2000 veh/h: no two vehicles overlap on any lane at any step, every
/// departed vehicle is on the network, arrived or teleporting, and traffic keeps
/// flowing (no gridlock of the outer priority junctions).
#[test]
fn conservation_and_no_overlap_at_2000() {
    let (mut e, n_trips) = testbed_engine(2000.0, DemandConfig::default().duration_s, 11);
    let mut arrived_last_10min = 0;
    let mut step = 0;
    let (mut pairs, mut close) = (0usize, 0usize);
    crate::run_fixed_time(&mut e, 3600.0, |e| {
        step += 1;
        let (p, c) = check_invariants(e, step);
        pairs += p;
        close += c;
        let (not_yet, pending, running, teleporting, done) = e.state_counts();
        let t = e.totals();
        assert_eq!(not_yet + pending + running + teleporting + done, n_trips);
        assert_eq!(t.departed as usize, running + teleporting + done);
        assert_eq!(t.arrived as usize, done);
        assert_eq!(e.observation().running as usize, running);
        if e.time() > 3000.0 {
            arrived_last_10min += e.observation().arrived.len();
        }
    });
    assert!(
        arrived_last_10min > 150,
        "only {arrived_last_10min} arrivals in the last 10 minutes"
    );
    // Car following alone never closes below minGap; merges at junctions and lane
    // changes may briefly (as in SUMO), but rarely.
    assert!(
        (close as f64) < 1e-3 * pairs as f64,
        "{close} of {pairs} follower pairs below minGap"
    );
    assert!(
        e.totals().teleports < 20,
        "{} teleports",
        e.totals().teleports
    );
}

/// At 500 veh/h nothing jams: no teleport, and every trip departing in the first
/// 30 minutes has arrived an hour later.
#[test]
fn light_demand_never_jams() {
    let (mut e, _) = testbed_engine(500.0, 1800.0, 5);
    crate::run_fixed_time(&mut e, 3600.0, |_| {});
    assert_eq!(e.totals().teleports, 0);
    assert!(e.finished(), "{:?}", e.state_counts());
}

fn fingerprint(seed: u64) -> (crate::engine::Totals, Vec<u64>) {
    let (mut e, _) = testbed_engine(1500.0, 900.0, seed);
    e.set_signals(&signals(0));
    let mut trace = Vec::new();
    for k in 0..900 {
        if k % 60 == 0 {
            e.set_signals(&signals((k / 60) % 8));
        }
        e.step();
        let o = e.observation();
        let mut h: u64 = 0;
        for v in o.incoming.iter().flatten() {
            h = h
                .wrapping_mul(31)
                .wrapping_add(v.distance_m.to_bits() ^ v.speed_mps.to_bits());
        }
        trace.push(h);
    }
    (e.totals(), trace)
}

#[test]
fn same_seed_is_bit_identical_and_seeds_differ() {
    assert_eq!(fingerprint(3), fingerprint(3));
    assert_ne!(fingerprint(3).1, fingerprint(4).1);
}

/// A platoon on one route with dawdling (σ = 0.5): between vehicles that only follow
/// each other on a lane, the bumper gap never drops below minGap.
#[test]
fn platoon_never_closes_below_min_gap() {
    let tb = Testbed::paper();
    let trips: Vec<Trip> = (0..60)
        .map(|i| trip(i, i as f64 * 2.0, &[2, 8, 9, 10, 3]))
        .collect();
    let mut e = Engine::new(&tb, &trips, 9, SimConfig::default()).unwrap();
    for k in 0..600 {
        // Stop-and-go at node 9: E–W through green 30 s, red 30 s.
        e.set_signals(&signals(if (k / 30) % 2 == 0 { 0 } else { 2 }));
        e.step();
        let (_, close) = check_invariants(&e, k);
        assert_eq!(close, 0, "step {k}");
    }
}

/// A route turning back where it came from (1 → 6 → 1: a U-turn at node 6) is refused
/// by `Engine::new` with an error naming the trip; it used to pass and then panic in
/// the engine when the vehicle reached the junction.
#[test]
fn u_turn_routes_are_refused_up_front() {
    let tb = Testbed::paper();
    let trips = vec![
        trip(0, 0.0, &[1, 6, 9, 12, 4]),
        trip(1, 1.0, &[1, 6, 9, 6, 1]),
    ];
    let Err(err) = Engine::new(&tb, &trips, 1, exact()) else {
        panic!("a U-turn must be refused");
    };
    assert!(err.contains("trip 1") && err.contains("U-turn"), "{err}");
}

/// The native testbed is the checked-in `.net.xml`'s layout (NETWORKS §2): every row of
/// the layout derived from that file is the native lane its link index names, on the
/// same edge, of the file's length, and the native link from it is driven by that
/// signal index.
#[test]
fn native_testbed_matches_the_layout_of_the_checked_in_net() {
    use crate::network::Control;
    use vclight_core::layout::{Detection, JunctionLayout, LayoutConfig};
    let (net, sets) = vclight_core::netinfo::testbed();
    let cfg = LayoutConfig {
        detection: Detection::Lane,
        range_m: 500.0,
    };
    let layout = JunctionLayout::all(&net, &cfg, &sets).unwrap().remove(0);
    let tb = Testbed::paper();
    let native = crate::testbed::testbed_network(&tb).unwrap();
    for r in &layout.rows {
        let k = r.links[0];
        let lane = &native.lanes[native.node9_incoming[k] as usize];
        assert_eq!(tb.edge(lane.edge).name, r.edge, "link {k}");
        assert_eq!(format!("{}_{}", r.edge, lane.index), r.lane, "link {k}");
        let file_len = net.lanes[r.lane_idx.ix()].length;
        assert!(
            lane.length == file_len,
            "{}: {} vs {file_len}",
            r.lane,
            lane.length
        );
        for &l in &native.lane_links[native.node9_incoming[k] as usize] {
            assert_eq!(native.links[l as usize].control, Control::Signal(k as u32));
        }
    }
}
