//! A vehicle already inside the junction, for one waiting at an internal junction
//! ([`SimConfig::sumo_inside_crossings`]), by hand at the T junction.

use super::tests::{place_inside, tjunction};
use super::*;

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
    let (mut e, lane, _) = tjunction(&routes, cfg);
    e.signals.fill(SignalState::GreenYield);
    let left = e.route_link(0, lane("EC_1"));
    let at = e.net.links[left as usize].cont.as_ref().unwrap().at_m;
    place_inside(&mut e, 0, left, at - 0.1);
    e.register_approaches();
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
