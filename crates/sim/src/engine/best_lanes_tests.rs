//! SUMO's best lanes for the strategic choice ([`SimConfig::sumo_best_lanes`]) and the
//! lane-change counts, on the testbed's corner edge 6to7, with values worked out by hand.

use super::tests::place;
use super::*;
use vclight_core::demand::{Trip, VehicleClass};
use vclight_core::testbed::NodeId;

/// The testbed with vehicle 0 on route 1 → 6 → 7 → 10 → 3 and `extra` more on the same
/// route, none yet inserted, no dawdling; and the lanes 6to7_0, 6to7_1, 7to10_1.
fn corner(extra: usize, best_lanes: bool) -> (Engine, [LaneIdx; 3]) {
    let tb = Testbed::paper();
    let trips: Vec<Trip> = (0..=extra as u32)
        .map(|id| Trip {
            id,
            depart_s: 0.0,
            class: VehicleClass::Car,
            route: [1, 6, 7, 10, 3].map(NodeId).to_vec(),
        })
        .collect();
    let cfg = SimConfig {
        sigma: Some(0.0),
        speed_dev: Some(0.0),
        sumo_best_lanes: best_lanes,
        ..SimConfig::default()
    };
    let e = Engine::new(&tb, &trips, 1, cfg).unwrap();
    let lane = |from: u8, to: u8, i: usize| {
        let id = tb
            .edges
            .iter()
            .find(|x| x.from.0 == from && x.to.0 == to)
            .unwrap()
            .id;
        e.net.edge_lanes[id.index()][i]
    };
    let lanes = [lane(6, 7, 0), lane(6, 7, 1), lane(7, 10, 1)];
    (e, lanes)
}

/// Vehicle 0 on 6to7_0 at 400 m, 10 m/s, look-ahead speed 10 m/s, and `queue` cars
/// standing nose to tail on 7to10_1 from its end back (7.5 m each with their minGap),
/// and, with `blocker`, one standing 20 m ahead of it on 6to7_0.
fn scene(queue: usize, blocker: bool, best_lanes: bool) -> (Engine, [LaneIdx; 3]) {
    let (mut e, [l0, l1, t1]) = corner(queue + 1, best_lanes);
    // Route edges: 1to6, 6to7, 7to10, 10to3.
    for v in &mut e.vehs {
        v.route_idx = 1;
    }
    place(&mut e, 0, l0, 400.0, 10.0);
    e.vehs[0].look_ahead_speed = 10.0;
    let end = e.net.lanes[t1 as usize].length;
    for k in 0..queue {
        e.vehs[1 + k].route_idx = 2;
        place(&mut e, 1 + k as u32, t1, end - 7.5 * k as f64, 0.0);
    }
    if blocker {
        place(&mut e, 1 + queue as u32, l0, 425.0, 0.0);
    }
    (e, [l0, l1, t1])
}

/// 6to7's lanes both lead to 7to10, but only 7to10_1 leads on to 10to3. SUMO's best
/// lanes count lane 0 as leading 482.5 + 482.5 = 965 m along the route (the two edges'
/// lengths; 7to10_0 has no link to 10to3), lane 1 farther. LC2013's look-ahead distance
/// to the left at 10 m/s: 10 × 10 s × 2 + 2 × (5 + 2.5) = 215 m.
/// - 60 standing cars on 7to10_1 (450 m): usable 965 − 400 − 450 = 115 m < 215 m,
///   urgent; 6to7_1 is empty, so it changes left, one edge early.
/// - 40 (300 m): usable 265 m > 215 m, not urgent, and both lanes of 6to7 are as fast
///   (free): it stays.
/// - No queue but a car standing 20 m ahead on 6to7_0: 6to7_1 is faster, so it changes
///   ("change towards the correct lane, speedwise it does not hurt").
/// - Without the switch it never changes here: its lane leads on to 7to10.
#[test]
fn best_lanes_change_early_when_urgent_or_faster() {
    let (e, [l0, _, t1]) = scene(0, false, true);
    let reach = e.net.lanes[l0 as usize].length + e.net.lanes[t1 as usize].length;
    assert_eq!(reach, 965.0);
    assert_eq!(e.vehs[0].edge_reach[0].metres, reach);
    for (queue, blocker, changes) in [(60, false, true), (40, false, false), (0, true, true)] {
        for best_lanes in [true, false] {
            let (mut e, [l0, l1, _]) = scene(queue, blocker, best_lanes);
            let qi = e.lane_q[l0 as usize].iter().position(|&u| u == 0).unwrap();
            let got = if best_lanes {
                e.toward_best_lane(l0, qi, 0)
            } else {
                None
            };
            assert_eq!(
                got,
                (changes && best_lanes).then_some(l1),
                "{queue} {blocker}"
            );
            // The engine's own step agrees, and counts the change.
            e.change_lanes();
            let on = e.vehs[0].lane;
            assert_eq!(
                on == l1,
                changes && best_lanes,
                "{queue} {blocker} {best_lanes}"
            );
            let n = u64::from(on == l1);
            assert_eq!(e.totals().lane_changes, n);
            assert_eq!(e.lane_changes()[l0 as usize], [n as u32, 0]);
            assert_eq!(e.lane_changes()[l1 as usize], [0, n as u32]);
        }
    }
}

/// SUMO's best-lanes lengths (`Network::best_lengths`) for route 1to6, 6to9, 9to10,
/// 10to3 (left at node 9), by hand from the edges' lengths (source edges 489.5 m, the
/// others 482.5 m), backwards:
/// - 10to3, the last edge: each lane 489.5.
/// - 9to10: both lanes reach 10to3 at its best: 482.5 + 489.5 = 972.
/// - 6to9: only lane 3 (left) reaches 9to10: 482.5 + 972 = 1 454.5; lanes 0–2 482.5,
///   three, two and one lane changes from it.
/// - 1to6: lane 0 reaches 6to9_1, two changes from the best: 489.5 + 482.5 = 972;
///   lane 1 reaches 6to9_2, one change from it, so it counts as on it: 489.5 + 1 454.5
///   = 1 944.
///
/// So SUMO inserts this vehicle on 1to6_1 (`departLane="best"`) with both lanes empty,
/// and so does the switch; the default engine's step-and-metre reach counts the two
/// lanes level and takes the rightmost.
#[test]
fn best_lengths_count_a_lane_one_change_from_the_best_in_full() {
    let tb = Testbed::paper();
    let trip = Trip {
        id: 0,
        depart_s: 0.0,
        class: VehicleClass::Car,
        route: [1, 6, 9, 10, 3].map(NodeId).to_vec(),
    };
    let edge = |from: u8, to: u8| {
        tb.edges
            .iter()
            .find(|x| x.from.0 == from && x.to.0 == to)
            .unwrap()
            .id
    };
    for best_lanes in [true, false] {
        let cfg = SimConfig {
            sumo_best_lanes: best_lanes,
            ..SimConfig::default()
        };
        let e = Engine::new(&tb, std::slice::from_ref(&trip), 1, cfg).unwrap();
        let len = |from: u8, to: u8| {
            e.net.lanes[e.net.edge_lanes[edge(from, to).index()][0] as usize].length
        };
        assert_eq!((len(1, 6), len(6, 9)), (489.5, 482.5));
        let rest = [edge(6, 9), edge(9, 10), edge(10, 3)];
        let got = e
            .net
            .best_lengths(edge(1, 6), &rest, crate::network::class::PASSENGER);
        assert_eq!(got, vec![972.0, 1944.0]);
        let on_6to9 = e
            .net
            .best_lengths(edge(6, 9), &rest[1..], crate::network::class::PASSENGER);
        assert_eq!(on_6to9, vec![482.5, 482.5, 482.5, 1454.5]);
        // Inserted at once (the network is empty): on the lane the lengths choose.
        let lanes = &e.net.edge_lanes[edge(1, 6).index()];
        assert_eq!(
            e.vehs[0].lane,
            lanes[usize::from(best_lanes)],
            "{best_lanes}"
        );
    }
}
