//! The lane-change model and insertion on a small imported network (the T junction:
//! two-lane arms EC and WC, one-lane arm SC), with values worked out by hand.

use super::*;
use crate::import::tests::tjunction_with;
use crate::network::class;
use vclight_net::Scenario;

/// The T junction's network, an engine with `routes` (edge ids) all departing at 0 s
/// with SUMO's default vType and no dawdling or speed spread, and the lane and edge
/// lookups.
pub(super) fn tjunction(
    routes: &[&[&str]],
    cfg: SimConfig,
) -> (Engine, impl Fn(&str) -> LaneIdx, impl Fn(&str) -> EdgeId) {
    let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/tjunction/tjunction.net.xml");
    let s = Scenario::load(&p).unwrap();
    let (net, imp) = Network::from_net(&s.net).unwrap();
    let edge = {
        let (s, imp) = (s.clone(), imp.clone());
        move |id: &str| imp.edge[s.net.edge(id).unwrap().ix()].unwrap()
    };
    let lane = move |id: &str| imp.lane[s.net.lane(id).unwrap().ix()].unwrap();
    let specs: Vec<VehicleSpec> = routes
        .iter()
        .map(|r| car_spec(r.iter().map(|e| edge(e)).collect(), class::PASSENGER))
        .collect();
    let n_edges = net.edge_lanes.len();
    let cfg = SimConfig {
        sigma: Some(0.0),
        speed_dev: Some(0.0),
        ..cfg
    };
    let e = Engine::with(net, n_edges, &specs, 0.0, 1, cfg).unwrap();
    (e, lane, edge)
}

/// A vehicle of SUMO's default vType (no speed spread) of class bit `class` on
/// `route`, due at 0 s.
fn car_spec(route: Vec<EdgeId>, class: u8) -> VehicleSpec {
    VehicleSpec {
        depart_s: 0.0,
        route,
        params: crate::krauss::car(),
        length_m: 5.0,
        min_gap_m: 2.5,
        speed_factor: 1.0,
        speed_dev: 0.0,
        lc_speed_gain: 1.0,
        lc_keep_right: 1.0,
        class,
    }
}

/// Takes vehicle `v` off its lane, or out of the insertion queue, running (for a test
/// scene to put it elsewhere).
pub(super) fn take(e: &mut Engine, v: u32) {
    let old = e.vehs[v as usize].lane;
    if old == NONE {
        // Still waiting for insertion.
        for (_, q) in &mut e.pending {
            q.retain(|&u| u != v);
        }
        e.vehs[v as usize].state = VehState::Running;
    } else {
        e.lane_q[old as usize].retain(|&u| u != v);
    }
}

/// Puts vehicle `v` on `lane` at `pos` with `speed` (as a test scene).
pub(super) fn place(e: &mut Engine, v: u32, lane: LaneIdx, pos: f64, speed: f64) {
    take(e, v);
    e.vehs[v as usize].pos = pos;
    e.vehs[v as usize].speed = speed;
    e.enqueue(lane, v);
    e.enter_edge(v as usize, lane);
}

/// Puts vehicle `v`, standing, on `link`'s junction path at `pos` (as a test scene).
pub(super) fn place_inside(e: &mut Engine, v: u32, link: LinkIdx, pos: f64) {
    take(e, v);
    let (via, to) = (
        e.net.links[link as usize].via,
        e.net.links[link as usize].to_lane,
    );
    let x = &mut e.vehs[v as usize];
    (x.pos, x.speed, x.next_lane) = (pos, 0.0, to);
    e.enqueue(via, v);
}

/// Speed gain to the right, by hand. Vehicle 1 stands on EC_1 2.5 m behind vehicle 0 (a
/// gap after the minGap; vehicle 0 stands too), EC_0 is empty; both go straight to CW.
/// - On its lane it expects `max_safe_stop_speed(2.5 − 0.001, 4.5, τ 1)`: n = 0 steps of
///   braking, so v = gap / τ = 2.499 m/s.
/// - On EC_0 it expects the limit, 13.89 m/s: gain (13.89 − 2.499) / 13.89 = 0.8201.
/// - The wish falls by that each step: −0.820, −1.640, −2.460; the change right comes
///   at the third step, when it passes −2 (LC2013's 0.2 / lcSpeedGainRight 0.1).
/// - Keep right adds −2·(7/7)/5 = −0.4 a step (standing: acceptance 7·1·max(1, 0) s,
///   all 7 s of free driving on EC_0), −1.2 by then: not what triggers it.
///
/// With `lcSpeedGain` and `lcKeepRight` 0 it never changes.
#[test]
fn speed_gain_changes_right_at_the_third_step() {
    let (mut e, lane, _) = tjunction(&[&["EC", "CW"], &["EC", "CW"]], SimConfig::default());
    let (l0, l1) = (lane("EC_0"), lane("EC_1"));
    place(&mut e, 0, l1, 200.0, 0.0);
    place(&mut e, 1, l1, 190.0, 0.0);
    assert_eq!(e.lane_q[l1 as usize], vec![0, 1]);
    let mut wishes = Vec::new();
    for step in 1..=3 {
        let got = e.speed_gain(l1, 1, 1);
        wishes.push(e.vehs[1].gain_wish);
        assert_eq!(got.is_some(), step == 3, "step {step}: {wishes:?}");
        if step == 3 {
            assert_eq!(got, Some(l0));
        }
    }
    let gain = (13.89 - 2.499) / 13.89;
    for (k, w) in wishes.iter().enumerate() {
        assert!((w + gain * (k + 1) as f64).abs() < 1e-3, "{wishes:?}");
    }
    assert!((e.vehs[1].keep_right_wish + 1.2).abs() < 1e-9);
    // The front vehicle expects the limit on both lanes: no gain, only keep right.
    assert_eq!(e.speed_gain(l1, 0, 0), None);
    assert_eq!(e.vehs[0].gain_wish, 0.0);

    let (mut e, lane, _) = tjunction(&[&["EC", "CW"], &["EC", "CW"]], SimConfig::default());
    let l1 = lane("EC_1");
    for v in 0..2 {
        e.vehs[v].lc_speed_gain = 0.0;
        e.vehs[v].lc_keep_right = 0.0;
    }
    place(&mut e, 0, l1, 200.0, 0.0);
    place(&mut e, 1, l1, 190.0, 0.0);
    assert!((0..20).all(|_| e.speed_gain(l1, 1, 1).is_none()));
}

/// A lane that leads off the route is no speed-gain target: a left turner (EC → CS,
/// only EC_1 turns left) behind a standing vehicle never moves to the free EC_0.
#[test]
fn speed_gain_never_leaves_the_route() {
    let (mut e, lane, _) = tjunction(&[&["EC", "CW"], &["EC", "CS"]], SimConfig::default());
    let l1 = lane("EC_1");
    place(&mut e, 0, l1, 200.0, 0.0);
    place(&mut e, 1, l1, 190.0, 0.0);
    assert!((0..20).all(|_| e.speed_gain(l1, 1, 1).is_none()));
    assert_eq!(e.vehs[1].gain_wish, 0.0);
}

/// Insertion as SUMO's: three vehicles due at 0 s on EC, a left turner (EC_1 only),
/// another left turner, then a through vehicle. The first enters EC_1; the second does
/// not fit behind it and EC_1 refuses it; the through vehicle still enters EC_0 in the
/// same step. With the first native model's insertion (`sumo_insertion` off) the
/// refused one holds up the edge.
#[test]
fn a_refused_lane_does_not_hold_up_the_other_lanes() {
    let routes: [&[&str]; 3] = [&["EC", "CS"], &["EC", "CS"], &["EC", "CW"]];
    let (e, lane, _) = tjunction(&routes, SimConfig::default());
    assert_eq!(e.state_counts().1, 1, "one pending");
    assert_eq!(e.vehs[0].lane, lane("EC_1"));
    assert_eq!(e.vehs[1].state, VehState::Pending);
    assert_eq!(e.vehs[2].lane, lane("EC_0"));
    let first = SimConfig {
        sumo_insertion: false,
        ..SimConfig::default()
    };
    let (e, _, _) = tjunction(&routes, first);
    assert_eq!(e.state_counts().1, 2, "two pending");
    assert_eq!(e.vehs[2].state, VehState::Pending);
}

/// SUMO's junction blocking rule, by hand. A through vehicle at EC_0's end (→ CW_0,
/// a link with foes) needs length + minGap = 7.5 m behind the junction. On CW_0 one
/// vehicle stands with its back at 15 m; a vehicle moving behind it will queue there
/// too and takes its 7.5 m: 15 − 7.5 = 7.5 m left, room. A second mover takes the rest:
/// no room. The first native model's rule (`sumo_keep_clear` off) sees only the last
/// vehicle, moving: room both times.
#[test]
fn junction_blocking_counts_the_movers_that_will_queue() {
    let routes: [&[&str]; 4] = [&["EC", "CW"], &["CW"], &["CW"], &["CW"]];
    let (mut e, lane, _) = tjunction(&routes, SimConfig::default());
    let (ec0, cw0) = (lane("EC_0"), lane("CW_0"));
    place(&mut e, 0, ec0, 292.0, 0.0);
    place(&mut e, 1, cw0, 20.0, 0.0);
    place(&mut e, 2, cw0, 8.0, 5.0);
    // Vehicle 3 off the lane for now.
    place(&mut e, 3, lane("SC_0"), 100.0, 0.0);
    assert_eq!(e.vehs[0].next_lane, cw0);
    assert!(e.room_behind(&e.vehs[0]));
    place(&mut e, 3, cw0, 0.5, 5.0);
    assert!(!e.room_behind(&e.vehs[0]));
    e.cfg.sumo_keep_clear = false;
    assert!(e.room_behind(&e.vehs[0]));
}

/// SUMO's leave time, by hand: standing 0.1 m before a path of 13.14 m (plus its 5 m),
/// accelerating at 2.6 m/s²: arrival speed √(2·2.6·0.1) = 0.721 m/s, leave speed
/// √(0.721² + 2·2.6·18.14) = 9.74, capped at the path's 8.67 m/s; the mean 4.696 m/s
/// takes 18.14 / 4.696 = 3.863 s. The first native model's estimate
/// (`sumo_leave_times` off) accelerates from 0: 3.335 s to 8.67 m/s over 14.46 m, then
/// 3.68 m at 8.67 m/s, 3.759 s.
#[test]
fn leave_times_as_sumo_estimates_them() {
    let (mut e, _, _) = tjunction(&[&["EC", "CS"]], SimConfig::default());
    e.vehs[0].speed = 0.0;
    let t = e.crossing_time(&e.vehs[0], (0.1, 18.14), (8.67, 8.67), 0.0);
    assert!((t - 3.863).abs() < 1e-3, "{t}");
    e.cfg.sumo_leave_times = false;
    let t = e.crossing_time(&e.vehs[0], (0.1, 18.14), (8.67, 8.67), 0.0);
    assert!((t - 3.759).abs() < 1e-3, "{t}");
}

/// A vehicle held at its link for its right of way does not register as approaching
/// (SUMO's request); one free to go does. Signals all show green here.
#[test]
fn a_held_vehicle_does_not_count_as_approaching() {
    let (mut e, lane, _) = tjunction(&[&["EC", "CW"]], SimConfig::default());
    e.signals.fill(SignalState::Green);
    place(&mut e, 0, lane("EC_0"), 290.0, 0.0);
    let link = e.vehs[0].next_link as usize;
    e.register_approaches();
    assert_eq!(e.approaches[link].len(), 1);
    e.vehs[0].holds = true;
    e.register_approaches();
    assert!(e.approaches[link].is_empty());
    e.cfg.sumo_requests = false;
    e.register_approaches();
    assert_eq!(e.approaches[link].len(), 1);
}

/// A permitted left turner (EC → CS) waiting at its internal junction yields there to
/// the right turn from WC (→ CS as well): it is not that right turner's leader on CS.
/// Further along its path, past the internal junction, it is.
#[test]
fn a_vehicle_waiting_for_us_inside_is_not_our_leader() {
    let routes: [&[&str]; 2] = [&["EC", "CS"], &["WC", "CS"]];
    let (mut e, lane, _) = tjunction(&routes, SimConfig::default());
    let cs = lane("CS_0");
    place(&mut e, 1, lane("WC_0"), 290.0, 5.0);
    let left = e.route_link(0, lane("EC_1"));
    let (via, at) = {
        let lk = &e.net.links[left as usize];
        (lk.via, lk.cont.as_ref().expect("an internal junction").at_m)
    };
    let right = e.vehs[1].next_link;
    assert!(e.net.links[left as usize]
        .cont
        .as_ref()
        .unwrap()
        .foes
        .contains(&right));
    let x = e.vehs[1].clone();
    // The right turner 30 m before its path (9.03 m): 39 m from CS, farther than the left
    // turner, whose path ends 13.2 m on.
    let dist = 30.0 + e.net.lanes[e.net.links[right as usize].via as usize].length;
    // Waiting just before its internal junction.
    e.lane_q[e.vehs[0].lane as usize].retain(|&u| u != 0);
    e.vehs[0].pos = at - 0.1;
    e.vehs[0].speed = 0.0;
    e.vehs[0].next_lane = cs;
    e.enqueue(via, 0);
    assert_eq!(e.beyond(&x, cs, dist, 1), f64::INFINITY);
    // Without internal junctions it would be a leader.
    e.cfg.internal_junctions = false;
    assert!(e.beyond(&x, cs, dist, 1).is_finite());
    e.cfg.internal_junctions = true;
    // Past it, about to enter CS ahead of the right turner.
    e.vehs[0].pos = e.net.lanes[via as usize].length - 0.5;
    assert!(e.beyond(&x, cs, dist, 1).is_finite());
}

/// SUMO's merge check (`SimConfig::sumo_merges`), by hand. A foe 150 m before its link
/// at 13.89 m/s (decel 4.5; it could still stop: 13.89² / 9 = 21.4 m < 150) is due in
/// 10.8 s; we would cross over [0.3, 3] s and leave the junction at 5 m/s.
/// - Not impatient (no waiting yet): SUMO takes a foe that can stop as braking to 0, and
///   5² / 4.5 > 0: we may merge in front of it.
/// - Waited 18 s (impatience 0.1): the foe brakes only at 0.45 m/s². Its speed is
///   150 / 10.8 = 13.889 m/s, and it cannot stop in the 150 m it has when our arrival
///   (rounded up to the step, 1 s) comes (13.889² / 0.9 = 214.3 m). It is delayed
///   2.418 s and arrives at 8.39 m/s (worked in the body): its braking distance exceeds
///   ours (8.39² > 5²), we wait; leaving at 9 m/s we would not.
/// - Waited 90 s (0.5): it can stop (13.889² / 4.5 = 42.9 m ≤ 150 m): we go again.
/// - A foe that left 3 s before we arrive, at 3 m/s, while we arrive at 8 m/s: we would
///   close up on it (3² < 8²), so we wait, although 3 s is more than the 1 s gap.
///
/// Without the switch, the first three merge and so does the last (only the 1 s gap).
#[test]
fn merges_wait_for_far_foes_that_would_not_brake() {
    for sumo in [true, false] {
        let cfg = SimConfig {
            sumo_merges: sumo,
            ..SimConfig::default()
        };
        let (mut e, _, _) = tjunction(&[&["WC", "CS"]], cfg);
        let now = e.time;
        let foe = ApproachRec {
            arrival: now + 10.8,
            arrival_braking: now + 10.8 + 30.0,
            leave: now + 12.0,
            leave_speed: 13.89,
            arrival_speed_braking: 0.0,
            dist: 150.0,
            decel: 4.5,
            speed: 13.89,
            back: f64::NEG_INFINITY,
        };
        e.approaches[0] = vec![foe];
        let due = |e: &Engine, wait: f64, speeds: (f64, f64), moving_only: bool| {
            let mut x = e.vehs[0].clone();
            x.wait_consec = wait;
            e.foe_due(
                &x,
                0,
                true,
                (now + 0.3, now + 3.0),
                speeds,
                moving_only,
                f64::INFINITY,
            )
        };
        assert!(!due(&e, 0.0, (1.0, 5.0), false));
        assert_eq!(due(&e, 18.0, (1.0, 5.0), false), sumo);
        assert!(!due(&e, 18.0, (1.0, 9.0), false), "9² / 4.5 > 8.39² / 4.5");
        assert!(!due(&e, 90.0, (1.0, 5.0), false));
        // By hand, SUMO's `computeFoeArrivalTimeBraking` at impatience 0.1: our arrival
        // 0.3 s rounds up to 1 s; m = 4.5 · 0.1 = 0.45; dt = 10.8 − 1 = 9.8, d = 4.41,
        // area = 9.8 · 4.41 / 2 = 21.609; the foe's speed v = 150 / 10.8 = 13.889 (SUMO's
        // arrival stamps start a step earlier, so its `+ DELTA_T` gives the foe's own
        // speed), dist2 = 150 − v · 0 = 150 < v² / 2m = 214.3: it cannot stop.
        // x = (v − d − ½√(4(v − d)² − 8 m · area)) / m = 2.4185 s, so it arrives at 13.219
        // s at v − (dt + x) m = 8.391 m/s.
        let (t, v) = e.foe_arrival_braking(now + 0.3, &foe, 0.1);
        assert!(
            (t - now - 13.2185).abs() < 2e-3 && (v - 8.3905).abs() < 2e-3,
            "{t} {v}"
        );
        // A foe standing does not count where only moving ones do (at red inside).
        e.approaches[0] = vec![ApproachRec { speed: 0.0, ..foe }];
        assert!(!due(&e, 18.0, (1.0, 5.0), true));
        assert_eq!(due(&e, 18.0, (1.0, 5.0), false), sumo);
        e.approaches[0] = vec![foe];
        e.approaches[0] = vec![ApproachRec {
            arrival: now - 3.0,
            arrival_braking: now - 3.0,
            leave: now - 2.7,
            leave_speed: 3.0,
            ..foe
        }];
        assert_eq!(due(&e, 0.0, (8.0, 9.0), false), sumo);
    }
}

/// LC2013's help for a blocked changer (`SimConfig::sumo_cooperation`), by hand.
/// Vehicle 0 turns left (EC → CS: only EC_1 turns left) but stands on EC_0 at 280 m of
/// 292.8; vehicle 1, a left turner too, comes along EC_1 at 6 m/s with its front at
/// 268 m.
/// - Vehicle 0's change is urgent: its look-ahead speed is 0, so `laDist` is two of
///   its lengths with minGap, 15 m, and 12.8 m of lane are left (nothing queues ahead
///   on EC_1).
/// - The change is blocked: our back at 275 m is 7 m ahead of vehicle 1's front, below
///   its secure gap at 6 m/s plus its minGap.
/// - Vehicle 1 is asked to follow us with the gap 275 − 268 − 2.5 = 4.5 m to a
///   standing leader: `max_safe_stop_speed(4.5 − 0.001, 4.5, τ 1)`, with n = 0 steps
///   of braking, is v = g / τ = 4.499 m/s. That needs 1.5 m/s of braking, within its
///   decel: the request stands.
///
/// So vehicle 1 slows behind us and we change in front of it, in the next step. Without
/// the rule it drives on to the stop line (the light is red) and stands beside us: ten
/// seconds on, we still wait on EC_0. Further up the lane (200 m), the change is not
/// urgent yet and nobody is asked.
#[test]
fn a_blocked_urgent_changer_is_let_in() {
    let scene = |coop: bool, at: f64| {
        let cfg = SimConfig {
            sumo_cooperation: coop,
            ..SimConfig::default()
        };
        let (mut e, lane, _) = tjunction(&[&["EC", "CS"], &["EC", "CS"]], cfg);
        place(&mut e, 0, lane("EC_0"), at, 0.0);
        place(&mut e, 1, lane("EC_1"), at - 12.0, 6.0);
        (e, lane("EC_1"))
    };
    let (mut e, l1) = scene(true, 280.0);
    e.change_lanes();
    assert!(
        (e.vehs[1].help_cap - 4.499).abs() < 1e-9,
        "{}",
        e.vehs[1].help_cap
    );
    assert_eq!(e.lane_q[l1 as usize], vec![1], "still blocked");
    let (mut e, _) = scene(false, 280.0);
    e.change_lanes();
    assert_eq!(e.vehs[1].help_cap, f64::INFINITY);
    let (mut e, _) = scene(true, 200.0);
    e.change_lanes();
    assert_eq!(e.vehs[1].help_cap, f64::INFINITY, "not urgent at 200 m");

    for (coop, order) in [(true, vec![0, 1]), (false, vec![1])] {
        // The scene as the last step's lane-change pass left it, then ten steps.
        let (mut e, l1) = scene(coop, 280.0);
        e.change_lanes();
        for _ in 0..10 {
            e.step();
        }
        assert_eq!(e.lane_q[l1 as usize], order, "cooperation {coop}");
    }
}

/// Lane permissions between the native classes: with EC_0 a bus lane
/// (`allow="bus"`), two cars and a bus due at 0 s on EC toward CW (both lanes lead
/// there). The first car takes EC_1, the only lane it may use; the second follows it
/// there a step later rather than take the free bus lane; the bus takes EC_0, free,
/// the rightmost. For a minute, with keep right and speed gain on, no car is ever on
/// EC_0. Without the restriction the first car departs on EC_0, the rightmost of two
/// free lanes.
#[test]
fn cars_keep_off_a_bus_lane() {
    for bus_lane in [true, false] {
        let extra: &[(&str, &str)] = if bus_lane {
            &[("EC_0", r#"allow="bus""#)]
        } else {
            &[]
        };
        let model = tjunction_with(extra);
        let (net, imp) = Network::from_net(&model).unwrap();
        let edge = |id: &str| imp.edge[model.edge(id).unwrap().ix()].unwrap();
        let lane = |id: &str| imp.lane[model.lane(id).unwrap().ix()].unwrap();
        let spec = |class| car_spec(vec![edge("EC"), edge("CW")], class);
        let specs = [
            spec(class::PASSENGER),
            spec(class::PASSENGER),
            spec(class::BUS),
        ];
        let cfg = SimConfig {
            sigma: Some(0.0),
            speed_dev: Some(0.0),
            ..SimConfig::default()
        };
        let n_edges = net.edge_lanes.len();
        let mut e = Engine::with(net, n_edges, &specs, 0.0, 1, cfg).unwrap();
        let (l0, l1) = (lane("EC_0"), lane("EC_1"));
        e.step();
        if bus_lane {
            assert_eq!(e.lane_q[l1 as usize], vec![0, 1], "the cars");
            assert_eq!(e.lane_q[l0 as usize], vec![2], "the bus");
            for _ in 0..60 {
                e.step();
                for v in [0, 1] {
                    assert_ne!(e.vehs[v].lane, l0, "car {v} at {} s", e.time);
                }
            }
        } else {
            assert_eq!(e.vehs[0].lane, l0, "the first car takes the rightmost lane");
        }
    }
}

/// A route its class may not drive is refused when the engine is built, naming the
/// vehicle: a car on EC when both of EC's lanes are bus lanes.
#[test]
fn a_route_closed_to_its_class_is_refused() {
    let model = tjunction_with(&[("EC_0", r#"allow="bus""#), ("EC_1", r#"allow="bus""#)]);
    let (net, imp) = Network::from_net(&model).unwrap();
    let edge = |id: &str| imp.edge[model.edge(id).unwrap().ix()].unwrap();
    let spec = |route| car_spec(route, class::PASSENGER);
    let n = net.edge_lanes.len();
    for (route, want) in [
        (vec![edge("EC"), edge("CW")], "no lane of edge"),
        (vec![edge("EC")], "no lane of its first edge"),
    ] {
        let built = Engine::with(net.clone(), n, &[spec(route)], 0.0, 1, SimConfig::default());
        let Err(err) = built else {
            panic!("accepted a route closed to its class ({want})");
        };
        assert!(
            err.starts_with("vehicle 0: ") && err.contains(want),
            "{err}"
        );
    }
}

/// SUMO's leaders across a lane split (`SimConfig::sumo_split_leaders`), by hand, on the
/// 4×4 grid: `A1A0` (one lane) splits over 8.4 m paths into `A1A0.150.00`'s right/
/// straight lane 0 and its left bay, lane 1 (links without foes). A left turner stands
/// on the bay's path, its front 7 m along; a through vehicle stands 10 m before the
/// split on `A1A0_0`.
/// - The left turner's back is at 7 − 5 = 2 m along its path, which it has not left: a
///   leader 10 + 2 − 2.5 (minGap) = 9.5 m ahead; standing, the through vehicle may go
///   `max_safe_stop_speed(9.5)` (as `krauss::follow_speed` gives it, finite).
/// - Past its path (its back 1 m onto the bay), it no longer is.
/// - At the T junction (links with foes), a vehicle on another path from our lane is a
///   leader only while its back is still on our lane: EC_1's left turner 2 m onto its
///   path (back 3 m before the stop line) holds EC_1's through vehicle 10 m back, at
///   4 m along it does not.
///
/// Without the switch the through vehicle sees none of them.
#[test]
fn vehicles_on_our_lane_s_other_paths_lead_until_they_diverge() {
    let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/grid4/grid4.net.xml");
    let s = Scenario::load(&p).unwrap();
    let (net, imp) = Network::from_net(&s.net).unwrap();
    let edge = |id: &str| imp.edge[s.net.edge(id).unwrap().ix()].unwrap();
    let lane = |id: &str| imp.lane[s.net.lane(id).unwrap().ix()].unwrap();
    let specs = vec![
        car_spec(
            vec![edge("A1A0"), edge("A1A0.150.00"), edge("A0B0")],
            class::PASSENGER,
        ),
        car_spec(
            vec![edge("A1A0"), edge("A1A0.150.00"), edge("A0bottom0")],
            class::PASSENGER,
        ),
    ];
    let n_edges = net.edge_lanes.len();
    let cfg = SimConfig {
        sigma: Some(0.0),
        speed_dev: Some(0.0),
        ..SimConfig::default()
    };
    let mut e = Engine::with(net, n_edges, &specs, 0.0, 1, cfg).unwrap();
    let from = lane("A1A0_0");
    let len = e.net.lanes[from as usize].length;
    place(&mut e, 1, from, len - 10.0, 0.0);
    let bay = e.route_link(0, from);
    let through = e.vehs[1].next_link;
    assert_ne!(bay, through);
    assert!(e.net.links[bay as usize].foes.is_empty());
    let path = e.net.links[bay as usize].via;
    assert!((e.net.lanes[path as usize].length - 8.4).abs() < 0.5);
    place_inside(&mut e, 0, bay, 7.0);
    let x = e.vehs[1].clone();
    let held = e.split_leaders(&x, from, 10.0);
    let p = x.p;
    assert!((held - krauss::follow_speed(&p, 0.0, 9.5, 0.0, p.decel)).abs() < 1e-9);
    assert!(held < 5.0, "{held}");
    let bay_lane = e.net.links[bay as usize].to_lane;
    take(&mut e, 0);
    e.vehs[0].pos = 6.0;
    e.enqueue(bay_lane, 0);
    assert_eq!(e.split_leaders(&x, from, 10.0), f64::INFINITY);
    // At the T junction: only while the back is on our lane.
    let routes: [&[&str]; 2] = [&["EC", "CS"], &["EC", "CW"]];
    let (mut t, lane, _) = tjunction(&routes, SimConfig::default());
    let ec1 = lane("EC_1");
    let len = t.net.lanes[ec1 as usize].length;
    place(&mut t, 1, ec1, len - 10.0, 0.0);
    let left = t.route_link(0, ec1);
    assert!(!t.net.links[left as usize].foes.is_empty());
    assert_ne!(left, t.vehs[1].next_link);
    place_inside(&mut t, 0, left, 2.0);
    let x = t.vehs[1].clone();
    let held = t.split_leaders(&x, ec1, 10.0);
    assert!((held - krauss::follow_speed(&p, 0.0, 10.0 - 3.0 - 2.5, 0.0, p.decel)).abs() < 1e-9);
    place_inside(&mut t, 0, left, 6.0);
    assert_eq!(t.split_leaders(&x, ec1, 10.0), f64::INFINITY);
    // In planning, at green: 8 m/s, it brakes for the left turner; without the switch
    // it does not.
    t.signals.fill(SignalState::Green);
    t.vehs[1].speed = 8.0;
    t.cfg.sumo_split_leaders = false;
    place_inside(&mut t, 0, left, 2.0);
    t.register_approaches();
    let (v, _) = t.safe_speed(ec1, 0, 1);
    t.cfg.sumo_split_leaders = true;
    let (w, _) = t.safe_speed(ec1, 0, 1);
    assert!(w < v, "{w} {v}");
}

/// A change at the start of a lane looks back across the junction, by hand (SUMO's
/// followers on the lanes before). Vehicle 0 stands on CE_0 with its front at 8 m, so
/// its back is at 3 m; vehicle 1 comes from WC_1 toward CE_1 at 13 m/s, its front
/// `d` m before CE_1's start. Its gap to our back is 3 + d; it needs its secure gap
/// behind a standing leader, `brake_gap(13, 4.5, τ 1)` with k = ⌊13 / 4.5⌋ = 2 steps:
/// 2·13 − 4.5·2·3/2 + 13 = 25.5 m, plus its minGap 2.5: 28 m, so d ≥ 25 m.
/// - On the junction path, 2 m before its end (d = 2): refused. Before the rule the
///   change was secure: nothing stood on CE_1.
/// - On WC_1 with d = 24 and d = 26 (its path's length included): refused, then secure.
#[test]
fn a_change_at_a_lane_start_looks_back_across_the_junction() {
    let (mut e, lane, _) = tjunction(&[&["CE"], &["WC", "CE"]], SimConfig::default());
    let (ce1, wc1) = (lane("CE_1"), lane("WC_1"));
    let link = e.net.lane_links[wc1 as usize][0];
    assert_eq!(e.net.links[link as usize].to_lane, ce1);
    let via_len = e.net.lanes[e.net.links[link as usize].via as usize].length;
    assert!(via_len < 24.0, "the scene's positions fit: {via_len}");
    let wc_len = e.net.lanes[wc1 as usize].length;
    place(&mut e, 0, lane("CE_0"), 8.0, 0.0);
    assert!(e.secure_on(ce1, 0, None, false), "nothing comes");
    place_inside(&mut e, 1, link, via_len - 2.0);
    e.vehs[1].speed = 13.0;
    assert!(!e.secure_on(ce1, 0, None, false), "inside the junction");
    for (d, secure) in [(24.0, false), (26.0, true)] {
        place(&mut e, 1, wc1, wc_len - (d - via_len), 13.0);
        assert_eq!(e.vehs[1].next_link, link);
        assert_eq!(e.secure_on(ce1, 0, None, false), secure, "d = {d}");
    }
}

/// LC2013's fall-in-behind (`SimConfig::sumo_changer_waits`), by hand. Vehicle 0, a
/// left turner (only EC_1 turns left to CS), stands on EC_0 at 150 m of 292.8 beside
/// a standing queue of left turners on EC_1 (fronts at 291.8, 284.3, … 119.3 m: the
/// first 1 m before the stop line of the red light, the others packed behind).
/// - Its change is urgent: its look-ahead speed is 0, so `laDist` is 15 m, and the
///   queue ahead of it on EC_1 (19 vehicles with minGap, 142.5 m) leaves 0.3 m of the
///   142.8 m ahead.
/// - Its leader there is expected to brake by 1 m/s, to −1: the gap in the next step,
///   −0.7 − 1 − 0, is negative, and so the speed that follows it is 0.
/// - It is blocked by the vehicle beside it (front at 156.8 m, back at 151.8 m: the
///   gap less its minGap is −0.7 m), which it cannot overtake: it stands, so its
///   planned speed is no higher than that leader's.
/// - That is its current speed: it stays at 0.
///
/// So with the rule it waits where it is, beside the queue; without it, it drives on to
/// the end of EC_0, where it would stop the through vehicles behind it.
#[test]
fn a_blocked_changer_waits_beside_the_queue() {
    for waits in [true, false] {
        let cfg = SimConfig {
            sumo_changer_waits: waits,
            ..SimConfig::default()
        };
        let routes: Vec<&[&str]> = vec![&["EC", "CS"]; 25];
        let (mut e, lane, _) = tjunction(&routes, cfg);
        place(&mut e, 0, lane("EC_0"), 150.0, 0.0);
        for i in 1..25u32 {
            place(&mut e, i, lane("EC_1"), 291.8 - 7.5 * (i - 1) as f64, 0.0);
        }
        e.change_lanes();
        for _ in 0..20 {
            e.step();
        }
        let x = &e.vehs[0];
        assert_eq!(x.lane, lane("EC_0"));
        if waits {
            assert_eq!((x.pos, x.speed), (150.0, 0.0), "waits beside the queue");
        } else {
            assert!(x.pos > 280.0, "drives to the lane end: {}", x.pos);
        }
    }
}

/// LC2013's `informFollower` for a follower beside the changer
/// (`SimConfig::sumo_changer_waits`), by hand. Vehicle 0, a left turner, drives on
/// EC_0 at 3 m/s with its front at 280 m; vehicle 1, a left turner too, is beside it
/// on EC_1 at 1 m/s, its front at 279 m.
/// - The change is urgent (12.8 m left, `laDist` 15 m) and blocked: our back is 4 m
///   behind vehicle 1's front. Nothing leads on EC_1, so we plan our speed, 3 m/s.
/// - Vehicle 1 braking at its decel would stand (max(0, 1 − 4.5) = 0): we would be
///   3 m/s faster, the gap −6.5 m (our back less its front and minGap) growing by 3 m a
///   second to the secure gap behind us standing, 0, within the time left (12.8 m at
///   a look-ahead speed of 0). So it is asked to brake to 0.
///
/// Without the rule only a follower wholly behind us is asked: vehicle 1 drives on
/// beside us to the stop line and we stay on EC_0. With it, it stops, we pass it and
/// change in front of it.
#[test]
fn a_follower_beside_a_changer_brakes_for_it() {
    for waits in [true, false] {
        let cfg = SimConfig {
            sumo_changer_waits: waits,
            ..SimConfig::default()
        };
        let (mut e, lane, _) = tjunction(&[&["EC", "CS"], &["EC", "CS"]], cfg);
        let l1 = lane("EC_1");
        place(&mut e, 0, lane("EC_0"), 280.0, 3.0);
        place(&mut e, 1, l1, 279.0, 1.0);
        e.change_lanes();
        let asked = if waits { 0.0 } else { f64::INFINITY };
        assert_eq!(e.vehs[1].help_cap, asked, "waits {waits}");
        for _ in 0..10 {
            e.step();
        }
        let order = if waits { vec![0, 1] } else { vec![1] };
        assert_eq!(e.lane_q[l1 as usize], order, "waits {waits}");
    }
}

/// A vehicle changes one lane a step, as in SUMO, also to the left, where the lanes it
/// changes onto are visited later in the same pass. A left turner at node 9 (12 → 9 →
/// 8) stands on the testbed's four-lane approach 12to9 in its rightmost lane, and only
/// lane 3 turns left; nothing else is on the network, so every change is secure. It
/// reaches lane 1 in the first pass, lane 2 in the second and lane 3 in the third.
/// Before, it crossed all three lanes in the first pass.
#[test]
fn a_vehicle_changes_one_lane_a_step() {
    use vclight_core::demand::{Trip, VehicleClass};
    use vclight_core::testbed::NodeId;
    let tb = Testbed::paper();
    let trip = Trip {
        id: 0,
        depart_s: 0.0,
        class: VehicleClass::Car,
        route: [4u8, 12, 9, 8, 2].iter().map(|&n| NodeId(n)).collect(),
    };
    let mut e = Engine::new(&tb, &[trip], 1, SimConfig::default()).unwrap();
    let approach = tb.edge_between(NodeId(12), NodeId(9)).unwrap();
    let lanes = e.net.edge_lanes[approach.index()].clone();
    assert_eq!(lanes.len(), 4);
    e.vehs[0].route_idx = 1;
    place(&mut e, 0, lanes[0], 100.0, 0.0);
    for (k, &lane) in lanes.iter().enumerate().skip(1) {
        e.change_lanes();
        assert_eq!(e.vehs[0].lane, lane, "pass {k}");
        e.time += 1.0;
    }
}

/// Phase 1 registers approaches only on watched links (some right of way reads them).
/// Registering on every link instead changes nothing: the same testbed run with every
/// link watched gives every vehicle the same position and speed, bit for bit, at every
/// step (signals cycling through the eight phases, 1 500 veh/h for 15 min).
#[test]
fn registering_only_on_watched_links_changes_nothing() {
    use vclight_core::junction::{lane_signals, Phase};
    let (mut a, _) = crate::tests::testbed_engine(1500.0, 900.0, 7);
    assert!(
        a.watched.iter().any(|&w| !w),
        "the testbed has links no right of way reads"
    );
    let mut b = a.clone();
    b.watched.fill(true);
    let mut moving = 0;
    for k in 0..900 {
        let s = lane_signals(&Phase::new((k / 30) % 8).unwrap().signals());
        a.set_signals(&s);
        b.set_signals(&s);
        a.step();
        b.step();
        for (x, y) in a.vehs.iter().zip(&b.vehs) {
            assert_eq!(
                (x.lane, x.pos.to_bits(), x.speed.to_bits()),
                (y.lane, y.pos.to_bits(), y.speed.to_bits()),
                "step {k}"
            );
            moving += usize::from(x.state == VehState::Running && x.speed > 1.0);
        }
    }
    assert!(moving > 10_000, "the run must have traffic: {moving}");
}
