//! A vehicle waiting at its internal junction, by hand at the T junction: SUMO's
//! estimate of its crossing ([`SimConfig::sumo_inside_estimate`]), its check at a
//! turned light ([`SimConfig::sumo_clearing`]) and the foes already inside
//! ([`SimConfig::sumo_inside_crossings`]).

use super::tests::{place_inside, tjunction};
use super::*;

/// The T junction with `routes` (vehicle 0 a left turner EC → CS), every light showing
/// a permitted green, and vehicle 0 standing 0.1 m before its internal junction,
/// approaches registered; the lane lookup and vehicle 0's link.
fn left_turner_waiting(
    routes: &[&[&str]],
    cfg: SimConfig,
) -> (Engine, impl Fn(&str) -> LaneIdx, LinkIdx) {
    let (mut e, lane, _) = tjunction(routes, cfg);
    e.signals.fill(SignalState::GreenYield);
    let left = e.route_link(0, lane("EC_1"));
    let at = e.net.links[left as usize].cont.as_ref().unwrap().at_m;
    place_inside(&mut e, 0, left, at - 0.1);
    e.register_approaches();
    (e, lane, left)
}

/// SUMO's estimate for a vehicle waiting inside (`SimConfig::sumo_inside_estimate`) and
/// its check at a turned light (`SimConfig::sumo_clearing`), by hand at the T junction.
/// A permitted left turner (EC → CS) stands 0.1 m before its internal junction, 13.1 m
/// of its path left (through CS's start); WC's right turner (→ CS too, a merge) is
/// registered 6 s away, able to stop (SUMO's braking arrival speed 0); no impatience.
/// - Arriving from its planned speed 2.6 m/s (0 + accel) it reaches the conflict at
///   0.04 s at 2.7 m/s and leaves at √(2.7² + 2 · 2.6 · 13.1) = 8.7 m/s, 18.1 m later:
///   at 0.04 + 18.1 / 5.7 = 3.2 s, before the foe (6 s > 3.2 + 1 s gap), which can
///   stop: it goes.
/// - A vehicle standing just ahead on its way caps its leave speed at 0: it leaves at
///   0.04 + 18.1 / 1.35 = 13.5 s, after the foe arrives: it waits.
/// - Its light turned red: without `sumo_clearing` it clears the junction whatever the
///   foe does; with it, the moving foe still counts, a standing one does not; at yellow
///   a standing one still does.
#[test]
fn waiting_inside_as_sumo_estimates_it() {
    let routes: [&[&str]; 2] = [&["EC", "CS"], &["WC", "CS"]];
    let cfg = SimConfig {
        sumo_inside_estimate: true,
        ..SimConfig::default()
    };
    let (mut e, lane, left) = left_turner_waiting(&routes, cfg);
    let at = e.net.links[left as usize].cont.as_ref().unwrap().at_m;
    let via = e.net.links[left as usize].via;
    assert!((e.net.lanes[via as usize].length - at - 13.1).abs() < 0.2);
    let right = e.route_link(1, lane("WC_0"));
    let now = e.time;
    let foe = ApproachRec {
        arrival: now + 6.0,
        arrival_braking: now + 36.0,
        leave: now + 7.0,
        leave_speed: 13.89,
        arrival_speed_braking: 0.0,
        dist: 83.0,
        decel: 4.5,
        speed: 13.89,
        back: f64::NEG_INFINITY,
    };
    e.approaches[right as usize] = vec![foe];
    let x = e.vehs[0].clone();
    assert!(!e.blocked_inside(&x, left, 0.1, f64::INFINITY));
    assert!(e.blocked_inside(&x, left, 0.1, 0.0));
    // Without the estimate, no leader caps its leave speed (and it arrives from 0 m/s:
    // 0.28 s, leaving 8.3 m/s at 4.1 s, still before the foe).
    e.cfg.sumo_inside_estimate = false;
    assert!(!e.blocked_inside(&x, left, 0.1, 0.0));
    e.cfg.sumo_inside_estimate = true;
    // Its light turned red.
    let Control::Signal(k) = e.net.links[left as usize].control else {
        panic!("a signalised link")
    };
    e.signals[k as usize] = SignalState::Red;
    assert!(!e.blocked_inside(&x, left, 0.1, 0.0));
    e.cfg.sumo_clearing = true;
    assert!(e.blocked_inside(&x, left, 0.1, 0.0));
    e.approaches[right as usize] = vec![ApproachRec { speed: 0.0, ..foe }];
    assert!(!e.blocked_inside(&x, left, 0.1, 0.0));
    e.signals[k as usize] = SignalState::Yellow;
    assert!(e.blocked_inside(&x, left, 0.1, 0.0));
}

/// The permitted left turner (EC → CS) stands 0.1 m before its internal junction. WC's
/// straight vehicle on lane 0 is already on its path `:C_6_0` (registered there: entered
/// 2 s ago, leaving in 3 s, after the left turner would reach the conflict). That path
/// crosses the left turn's 6.304 m along it (`the_t_junctions_left_turn_by_hand` works it
/// out), so the foe is clear of the crossing once its back is 6.304 + 1.6 = 7.904 m along.
/// - Its back at 7.0 m: it holds the left turner, with the rule and without.
/// - Its back at 8.0 m: with the rule it no longer does; without it, it holds the left
///   turner until it has left its whole path.
/// - Were the paths not to cross (side by side into one edge), it would not hold it at
///   all with the rule.
#[test]
fn a_foe_inside_holds_a_waiting_vehicle_until_past_the_crossing() {
    let routes: [&[&str]; 2] = [&["EC", "CS"], &["WC", "CE"]];
    let cfg = SimConfig {
        sumo_inside_crossings: true,
        ..SimConfig::default()
    };
    let (mut e, lane, left) = left_turner_waiting(&routes, cfg);
    let straight = e.route_link(1, lane("WC_0"));
    let c = e.net.links[left as usize].cont.as_ref().unwrap();
    let k = c.foes.iter().position(|&f| f == straight).unwrap();
    assert!((c.crossings[k].unwrap() - 6.304).abs() < 2e-3);
    let now = e.time;
    let inside = |back: f64| ApproachRec {
        arrival: now - 2.0,
        arrival_braking: now - 2.0,
        leave: now + 3.0,
        leave_speed: 5.0,
        arrival_speed_braking: 5.0,
        dist: 0.0,
        decel: 4.5,
        speed: 5.0,
        back,
    };
    let x = e.vehs[0].clone();
    for (rule, back, held) in [
        (true, 7.0, true),
        (true, 8.0, false),
        (false, 7.0, true),
        (false, 8.0, true),
    ] {
        e.cfg.sumo_inside_crossings = rule;
        e.approaches[straight as usize] = vec![inside(back)];
        assert_eq!(
            e.blocked_inside(&x, left, 0.1, f64::INFINITY),
            held,
            "rule {rule}, back at {back} m"
        );
    }
    e.cfg.sumo_inside_crossings = true;
    e.approaches[straight as usize] = vec![inside(7.0)];
    e.net.links[left as usize].cont.as_mut().unwrap().crossings[k] = None;
    assert!(!e.blocked_inside(&x, left, 0.1, f64::INFINITY));
}
