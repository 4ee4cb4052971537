//! Node 9's derived tables against SPEC §3/§4/§6, with the values quoted from SPEC
//! here (an independent reference, not read from the code under test), and the checks
//! that refuse a phase set that does not give SPEC's junction.

use super::*;
use crate::junction::{lane_signals, Phase};
use Approach::{E, N, S, W};
use Turn::{Left, Right, Through};

/// SPEC §3: rows N, E, S, W (the edges 6→9, 10→9, 12→9, 8→9), each left (SUMO lane
/// 3), through 0 (lane 2, next to the left lane), through 1 (lane 1); the frame's
/// movement names and indices.
pub(crate) const SPEC_ROWS: [(&str, Approach, u8, &str, u8); 12] = [
    ("6to9_3", N, 3, "left", 0),
    ("6to9_2", N, 2, "through", 0),
    ("6to9_1", N, 1, "through", 1),
    ("10to9_3", E, 3, "left", 0),
    ("10to9_2", E, 2, "through", 0),
    ("10to9_1", E, 1, "through", 1),
    ("12to9_3", S, 3, "left", 0),
    ("12to9_2", S, 2, "through", 0),
    ("12to9_1", S, 1, "through", 1),
    ("8to9_3", W, 3, "left", 0),
    ("8to9_2", W, 2, "through", 0),
    ("8to9_1", W, 1, "through", 1),
];

/// SPEC §4: 0 E–W through, 1 E–W left, 2 N–S through, 3 N–S left, 4 East
/// through+left, 5 South through+left, 6 West through+left, 7 North through+left.
const SPEC_PHASES: [[(Approach, Turn); 2]; 8] = [
    [(E, Through), (W, Through)],
    [(E, Left), (W, Left)],
    [(N, Through), (S, Through)],
    [(N, Left), (S, Left)],
    [(E, Through), (E, Left)],
    [(S, Through), (S, Left)],
    [(W, Through), (W, Left)],
    [(N, Through), (N, Left)],
];

/// The same phases as node 9's link states: link `approach·4 + SUMO lane` (N, E, S,
/// W; lane 0 right `g` always — SPEC §4 "right turns are always permitted and yield").
pub(crate) const SPEC_STATES: [&str; 8] = [
    "grrrgGGrgrrrgGGr",
    "grrrgrrGgrrrgrrG",
    "gGGrgrrrgGGrgrrr",
    "grrGgrrrgrrGgrrr",
    "grrrgGGGgrrrgrrr",
    "grrrgrrrgGGGgrrr",
    "grrrgrrrgrrrgGGG",
    "gGGGgrrrgrrrgrrr",
];

fn lane(approach: Approach, sumo_index: u8) -> IncomingLane {
    IncomingLane {
        approach,
        sumo_index,
    }
}

/// Rows, their order, lane ids and frame names are SPEC §3's; right-turn lanes are no
/// rows.
#[test]
fn rows_are_spec_3() {
    let t = testbed_layout();
    assert_eq!(t.layout.id, "9");
    assert!(t.layout.controllable);
    assert_eq!(t.layout.rows.len(), 12);
    for (row, &(id, a, sumo, movement, index)) in SPEC_ROWS.iter().enumerate() {
        assert_eq!(t.layout.rows[row].lane, id, "row {row}");
        assert_eq!(t.row(row), lane(a, sumo), "row {row}");
        assert_eq!(t.lane_id(lane(a, sumo)), id);
        assert_eq!(t.row_of(lane(a, sumo)), Some(row));
        assert_eq!(
            t.row_lane(row),
            RowLane {
                sumo_index: sumo,
                movement,
                index
            },
            "row {row}"
        );
        assert_eq!(crate::junction::controlled_lane(row), lane(a, sumo));
    }
    for a in Approach::ALL {
        assert_eq!(t.row_of(lane(a, 0)), None);
    }
}

/// SPEC §6's lane use at node 9 (lane 0 right only, 1–2 through, 3 left only), the
/// export's link numbering `approach·4 + lane`, and each movement's lanes.
#[test]
fn lanes_turns_and_links() {
    let t = testbed_layout();
    for a in Approach::ALL {
        let turns: Vec<Turn> = (0..4).map(|i| t.turn(lane(a, i))).collect();
        assert_eq!(turns, [Right, Through, Through, Left], "{a:?}");
        for i in 0..4u8 {
            assert_eq!(t.link(lane(a, i)), a.index() * 4 + i as usize);
        }
        let base = a.index() * 4;
        let m = |turn| Movement { approach: a, turn };
        assert_eq!(t.movement_lanes(m(Right)), [base]);
        assert_eq!(t.movement_lanes(m(Through)), [base + 1, base + 2]);
        assert_eq!(t.movement_lanes(m(Left)), [base + 3]);
    }
}

/// The 8 phases: their protected greens are SPEC §4's, right turns green-yield and
/// every other movement red; their link states are the phase set's, and the per-lane
/// signals put back in link order give the same strings.
#[test]
fn phases_are_spec_4() {
    let t = testbed_layout();
    assert_eq!(t.layout.actions, SPEC_STATES);
    for (p, greens) in SPEC_PHASES.iter().enumerate() {
        let want = greens.map(|(approach, turn)| Movement { approach, turn });
        assert_eq!(t.phase_greens(p), want, "phase {p}");
        assert_eq!(Phase::new(p).unwrap().green_movements(), want);
        let s = t.phase_signals(p);
        for m in Movement::all() {
            let expect = if want.contains(&m) {
                SignalState::Green
            } else if m.turn == Right {
                SignalState::GreenYield
            } else {
                SignalState::Red
            };
            assert_eq!(s[m.index()], expect, "phase {p} {}", m.name());
        }
        assert_eq!(t.phase_state(p), SPEC_STATES[p]);
        assert_eq!(t.link_state(&lane_signals(&s)), SPEC_STATES[p]);
        assert_eq!(t.movement_signals(SPEC_STATES[p]).unwrap(), s);
    }
    // The fixed-time plan's stages are phases 0..3 (SPEC §8).
    assert_eq!(t.layout.stages, SPEC_STATES[..4]);
}

/// Transitions (SPEC §4, NETWORKS §3): a link losing green shows `y` for the yellow
/// (then `r` for any all-red); links green in both keep their state; switching to the
/// running phase or to one that takes no green away has none. The guard's plans use
/// them: the yellow of every switch is the layout's.
#[test]
fn transitions_are_spec_4() {
    let guard = crate::guard::PhaseGuard::new(crate::guard::GuardConfig::default()).unwrap();
    for (a, from) in SPEC_STATES.iter().enumerate() {
        for (b, to) in SPEC_STATES.iter().enumerate() {
            let yellow: String = from
                .chars()
                .zip(to.chars())
                .map(|(x, y)| match (x, y) {
                    ('G' | 'g', 'r') => 'y',
                    ('G' | 'g', _) => x,
                    _ => 'r',
                })
                .collect();
            let all_red: String = yellow
                .chars()
                .map(|c| if c == 'y' { 'r' } else { c })
                .collect();
            let t = JunctionLayout::transition(from, to, 3.0, 2.0);
            if a == b {
                assert!(t.is_empty());
                continue;
            }
            assert_eq!(t, [(3.0, yellow.clone()), (2.0, all_red)], "{a} -> {b}");
            let plan = guard
                .plan(
                    Some(crate::guard::Running {
                        phase: Phase::new(a).unwrap(),
                        green_elapsed_s: 30.0,
                    }),
                    Phase::new(b).unwrap(),
                    15.0,
                )
                .unwrap();
            assert_eq!(plan.intervals.len(), 2, "{a} -> {b}");
            assert_eq!(plan.intervals[0].duration_s, 3.0);
            assert_eq!(
                t_link_state(&plan.intervals[0].signals),
                yellow,
                "{a} -> {b}"
            );
            assert_eq!(t_link_state(&plan.intervals[1].signals), *to);
        }
    }
    // One by hand: E–W through to E–W left, the four through lanes turn yellow.
    assert_eq!(
        JunctionLayout::transition(SPEC_STATES[0], SPEC_STATES[1], 3.0, 0.0),
        [(3.0, "grrrgyyrgrrrgyyr".to_string())]
    );
}

fn t_link_state(m: &MovementSignals) -> String {
    testbed_layout().link_state(&lane_signals(m))
}

/// A phase set that does not give SPEC §4's junction is refused, naming why.
#[test]
fn a_phase_set_unlike_spec_4_is_refused() {
    let (net, sets) = crate::netinfo::testbed();
    let with = |states: Vec<String>| {
        let mut s = sets.clone();
        s.insert("9".to_string(), states);
        TestbedLayout::derive(&net, &s).unwrap_err().to_string()
    };
    let spec: Vec<String> = SPEC_STATES.iter().map(|s| s.to_string()).collect();
    let e = with(spec[..7].to_vec());
    assert!(e.contains("7 actions"), "{e}");
    // One of N's two through lanes green, the other red.
    let mut split = spec.clone();
    split[2] = "gGrrgrrrgGGrgrrr".to_string();
    let e = with(split);
    assert!(
        e.contains("phase 2") && e.contains("N-through disagree"),
        "{e}"
    );
    let mut three = spec.clone();
    three[0] = "grrGgGGrgrrrgGGr".to_string();
    let e = with(three);
    assert!(e.contains("phase 0") && e.contains("expected 2"), "{e}");
    // Without the phase set the actions are the program's 4 stages.
    let e = TestbedLayout::derive(&net, &PhaseSets::new())
        .unwrap_err()
        .to_string();
    assert!(e.contains("4 actions"), "{e}");
}
