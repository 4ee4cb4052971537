//! The controlled 4-leg junction: approaches, lanes, movements and the 8 phases.
//!
//! Approaches are named by the side vehicles arrive from (SPEC §3): N is the edge 6→9,
//! E 10→9, S 12→9, W 8→9. Each approach has four incoming lanes in SUMO numbering
//! (0 = rightmost): 0 right-turn only, 1 and 2 through, 3 left-turn only. Right turns
//! are never signal controlled (always green-yield); the 12 other lanes are the rows of
//! the state tensor, in the fixed order N, E, S, W and within each approach left
//! (SUMO lane 3), through 0 (SUMO lane 2, next to the left lane), through 1 (SUMO
//! lane 1).
//!
//! The eight phases (paper Fig. 2, SPEC §4): 0 E–W through, 1 E–W left, 2 N–S through,
//! 3 N–S left, 4 East through+left, 5 South through+left, 6 West through+left,
//! 7 North through+left.
//!
//! These types are the contract; their data — which lane is which row, each lane's
//! movement and link, each phase's green movements and link states — is derived from
//! the testbed's network and phase set ([`crate::testbed_layout`]).

use crate::testbed_layout::testbed_layout;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The side of the junction vehicles arrive from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Approach {
    /// From the north (edge 6→9).
    N,
    /// From the east (edge 10→9).
    E,
    /// From the south (edge 12→9).
    S,
    /// From the west (edge 8→9).
    W,
}

impl Approach {
    /// All approaches in tensor row order.
    pub const ALL: [Approach; 4] = [Approach::N, Approach::E, Approach::S, Approach::W];

    /// Position in [`Approach::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// One-letter name.
    pub fn name(self) -> &'static str {
        match self {
            Approach::N => "N",
            Approach::E => "E",
            Approach::S => "S",
            Approach::W => "W",
        }
    }

    /// Parses `N`, `E`, `S`, `W` (case-insensitive; also the full words).
    pub fn parse(s: &str) -> Option<Self> {
        match s.to_ascii_uppercase().as_str() {
            "N" | "NORTH" => Some(Approach::N),
            "E" | "EAST" => Some(Approach::E),
            "S" | "SOUTH" => Some(Approach::S),
            "W" | "WEST" => Some(Approach::W),
            _ => None,
        }
    }
}

/// A turning movement relative to the direction of travel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Turn {
    /// Right turn (never signal controlled).
    Right,
    /// Straight on.
    Through,
    /// Left turn.
    Left,
}

impl Turn {
    /// All turns.
    pub const ALL: [Turn; 3] = [Turn::Right, Turn::Through, Turn::Left];

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Turn::Right => "right",
            Turn::Through => "through",
            Turn::Left => "left",
        }
    }
}

/// One of the junction's 12 movements (approach × turn).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Movement {
    /// Where it comes from.
    pub approach: Approach,
    /// Where it goes.
    pub turn: Turn,
}

/// Number of movements.
pub const N_MOVEMENTS: usize = 12;
/// Number of incoming lanes (4 approaches × 4 lanes).
pub const N_INCOMING_LANES: usize = 16;
/// Number of signal-controlled lanes: the rows of the state tensor.
pub const N_CONTROLLED_LANES: usize = 12;
/// Number of phases.
pub const N_PHASES: usize = 8;

impl Movement {
    /// Movement by index `approach·3 + turn` (turn order right, through, left).
    pub fn from_index(i: usize) -> Self {
        Movement {
            approach: Approach::ALL[i / 3],
            turn: Turn::ALL[i % 3],
        }
    }

    /// Index `approach·3 + turn`.
    pub fn index(self) -> usize {
        self.approach.index() * 3 + self.turn as usize
    }

    /// All 12 movements in index order.
    pub fn all() -> impl Iterator<Item = Movement> {
        (0..N_MOVEMENTS).map(Movement::from_index)
    }

    /// A name like `N-left`.
    pub fn name(self) -> String {
        format!("{}-{}", self.approach.name(), self.turn.name())
    }
}

/// One incoming lane of the junction, by approach and SUMO lane index (0 = rightmost).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct IncomingLane {
    /// Approach.
    pub approach: Approach,
    /// SUMO lane index: 0 right turn, 1–2 through, 3 left turn.
    pub sumo_index: u8,
}

impl IncomingLane {
    /// Lane by index `approach·4 + sumo_index`.
    pub fn from_index(i: usize) -> Self {
        IncomingLane {
            approach: Approach::ALL[i / 4],
            sumo_index: (i % 4) as u8,
        }
    }

    /// Index `approach·4 + sumo_index`.
    pub fn index(self) -> usize {
        self.approach.index() * 4 + self.sumo_index as usize
    }

    /// The movement this lane serves (its link's direction in the testbed's net).
    pub fn turn(self) -> Turn {
        testbed_layout().turn(self)
    }

    /// The movement (approach × turn) this lane serves.
    pub fn movement(self) -> Movement {
        Movement {
            approach: self.approach,
            turn: self.turn(),
        }
    }

    /// The state-tensor row of this lane, or `None` for the right-turn lane.
    pub fn controlled_row(self) -> Option<usize> {
        testbed_layout().row_of(self)
    }
}

/// One controlled lane of an approach, as a state-tensor row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RowLane {
    /// Its SUMO lane index (0 is the right-most lane).
    pub sumo_index: u8,
    /// The movement it serves, as a deployment frame names it (`left`, `through`).
    pub movement: &'static str,
    /// Its index among that movement's lanes, as a frame numbers them.
    pub index: u8,
}

/// The incoming lane of state-tensor row `row` (0..12): approach `row / 3` (N, E, S,
/// W), and within it left (SUMO 3), through 0 (SUMO 2), through 1 (SUMO 1) — the
/// derived layout's row order (SPEC §3, NETWORKS §3).
pub fn controlled_lane(row: usize) -> IncomingLane {
    assert!(
        row < N_CONTROLLED_LANES,
        "controlled row {row} out of range"
    );
    testbed_layout().row(row)
}

/// State-tensor row `row` as a deployment frame names it (its movement and index).
pub fn row_lane(row: usize) -> RowLane {
    assert!(
        row < N_CONTROLLED_LANES,
        "controlled row {row} out of range"
    );
    testbed_layout().row_lane(row)
}

/// A movement's signal, as SUMO's `r`, `y`, `G`, `g`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SignalState {
    /// Stop.
    Red,
    /// Clearing: stop if you can.
    Yellow,
    /// Protected green.
    Green,
    /// Permitted green: go, yielding to conflicting traffic (right turns).
    GreenYield,
}

impl SignalState {
    /// SUMO's state character.
    pub fn sumo_char(self) -> char {
        match self {
            SignalState::Red => 'r',
            SignalState::Yellow => 'y',
            SignalState::Green => 'G',
            SignalState::GreenYield => 'g',
        }
    }

    /// The state a SUMO state character shows vehicles: `G` and `O` (off, no signal)
    /// protected, `g`, `s` and `o` permitted (yield), `y` and `Y` yellow, anything else
    /// (`r`, `u`, …) red. The inverse of [`SignalState::sumo_char`] on its four.
    pub fn from_sumo_char(c: char) -> Self {
        match c {
            'G' | 'O' => SignalState::Green,
            'g' | 's' | 'o' => SignalState::GreenYield,
            'y' | 'Y' => SignalState::Yellow,
            _ => SignalState::Red,
        }
    }

    /// Whether vehicles may enter the junction.
    pub fn is_green(self) -> bool {
        matches!(self, SignalState::Green | SignalState::GreenYield)
    }

    /// Name as used in JSON (`red`, `yellow`, `green`, `green-yield`).
    pub fn name(self) -> &'static str {
        match self {
            SignalState::Red => "red",
            SignalState::Yellow => "yellow",
            SignalState::Green => "green",
            SignalState::GreenYield => "green-yield",
        }
    }
}

/// The signal of each of the 12 movements, indexed by [`Movement::index`].
pub type MovementSignals = [SignalState; N_MOVEMENTS];

/// One of the eight phases (0..8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "u8", into = "u8")]
pub struct Phase(u8);

impl TryFrom<u8> for Phase {
    type Error = String;
    fn try_from(v: u8) -> Result<Self, Self::Error> {
        Phase::new(v as usize).ok_or_else(|| format!("phase {v} out of range 0..8"))
    }
}

impl From<Phase> for u8 {
    fn from(p: Phase) -> u8 {
        p.0
    }
}

impl fmt::Display for Phase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({})", self.0, self.name())
    }
}

impl Phase {
    /// All eight phases.
    pub const ALL: [Phase; 8] = [
        Phase(0),
        Phase(1),
        Phase(2),
        Phase(3),
        Phase(4),
        Phase(5),
        Phase(6),
        Phase(7),
    ];

    /// Phase `i`, or `None` when `i ≥ 8`.
    pub fn new(i: usize) -> Option<Self> {
        (i < N_PHASES).then_some(Phase(i as u8))
    }

    /// Index 0..8 (the action).
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// Human-readable name.
    pub fn name(self) -> &'static str {
        [
            "E-W through",
            "E-W left",
            "N-S through",
            "N-S left",
            "East through+left",
            "South through+left",
            "West through+left",
            "North through+left",
        ][self.index()]
    }

    /// The signal-controlled movements this phase gives a protected green (the
    /// phase set's `G` links), in movement order.
    pub fn green_movements(self) -> [Movement; 2] {
        testbed_layout().phase_greens(self.index())
    }

    /// Each movement's signal while this phase is green, from the phase set: its two
    /// movements green, right turns green-yield, everything else red.
    pub fn signals(self) -> MovementSignals {
        testbed_layout().phase_signals(self.index())
    }
}

/// Expands per-movement signals to the 16 incoming lanes (each lane has exactly one
/// movement at this junction), in [`IncomingLane::index`] order; [`link_state`] puts
/// them in node 9's link order.
pub fn lane_signals(m: &MovementSignals) -> [SignalState; N_INCOMING_LANES] {
    std::array::from_fn(|i| m[IncomingLane::from_index(i).movement().index()])
}

/// Per-lane signals ([`lane_signals`]) as node 9's state string, in its link order:
/// SUMO's `setRedYellowGreenState` argument.
pub fn link_state(lanes: &[SignalState; N_INCOMING_LANES]) -> String {
    testbed_layout().link_state(lanes)
}

/// The pedestrian minimum green (s): the time to walk a crossing of `crossing_m` at
/// `walk_speed_mps` (the paper uses 1.1 m/s from the Chinese design guideline).
pub fn pedestrian_min_green(crossing_m: f64, walk_speed_mps: f64) -> f64 {
    crossing_m / walk_speed_mps
}

/// The paper's pedestrian walking speed (m/s).
pub const PEDESTRIAN_SPEED_MPS: f64 = 1.1;

/// The warning for a configured green below the pedestrian minimum, or `None` when the
/// green is long enough. vclight warns and does not refuse: the paper's own 15 s green
/// is below the 19.1 s its testbed's 21 m crossings need.
pub fn pedestrian_warning(green_s: f64, crossing_m: f64) -> Option<String> {
    let min = pedestrian_min_green(crossing_m, PEDESTRIAN_SPEED_MPS);
    (green_s < min).then(|| {
        format!(
            "green of {green_s} s is below the pedestrian minimum green of {min:.1} s \
             ({crossing_m} m crossing at {PEDESTRIAN_SPEED_MPS} m/s); continuing as configured"
        )
    })
}

static PEDESTRIAN_WARNED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// [`pedestrian_warning`] the first time it applies in this process, `None` after:
/// a command shows it once, up front, however many runs or episodes follow.
pub fn pedestrian_warning_once(green_s: f64, crossing_m: f64) -> Option<String> {
    let w = pedestrian_warning(green_s, crossing_m)?;
    (!PEDESTRIAN_WARNED.swap(true, std::sync::atomic::Ordering::Relaxed)).then_some(w)
}

/// Logs [`pedestrian_warning_once`] (training calls this every episode; it says
/// nothing when the command has already shown the warning).
pub fn warn_pedestrian_once(green_s: f64, crossing_m: f64) {
    if let Some(w) = pedestrian_warning_once(green_s, crossing_m) {
        tracing::warn!("{w}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SUMO's state characters as the native simulator shows them: `sumo_char`'s four back,
    /// `Y` yellow, `u` (red-yellow) red, `s`/`o` permitted, `O` protected.
    #[test]
    fn state_characters() {
        let got: Vec<SignalState> = "GgyYrRusoO"
            .chars()
            .map(SignalState::from_sumo_char)
            .collect();
        assert_eq!(
            got,
            [
                SignalState::Green,
                SignalState::GreenYield,
                SignalState::Yellow,
                SignalState::Yellow,
                SignalState::Red,
                SignalState::Red,
                SignalState::Red,
                SignalState::GreenYield,
                SignalState::GreenYield,
                SignalState::Green
            ]
        );
    }

    #[test]
    fn controlled_rows_follow_spec_order() {
        // Row 0 is N left (SUMO 3), row 1 N through 0 (SUMO 2), row 2 N through 1 (SUMO 1),
        // row 3 E left, … row 11 W through 1.
        assert_eq!(
            controlled_lane(0),
            IncomingLane {
                approach: Approach::N,
                sumo_index: 3
            }
        );
        assert_eq!(controlled_lane(1).sumo_index, 2);
        assert_eq!(controlled_lane(2).sumo_index, 1);
        assert_eq!(controlled_lane(3).approach, Approach::E);
        assert_eq!(
            controlled_lane(11),
            IncomingLane {
                approach: Approach::W,
                sumo_index: 1
            }
        );
        for row in 0..N_CONTROLLED_LANES {
            assert_eq!(controlled_lane(row).controlled_row(), Some(row));
        }
        let rights = (0..16)
            .map(IncomingLane::from_index)
            .filter(|l| l.controlled_row().is_none())
            .count();
        assert_eq!(rights, 4);
    }

    #[test]
    fn phases_match_paper_figure_2() {
        let s = Phase::new(5).unwrap().signals();
        assert_eq!(
            s[Movement {
                approach: Approach::S,
                turn: Turn::Left
            }
            .index()],
            SignalState::Green
        );
        assert_eq!(
            s[Movement {
                approach: Approach::S,
                turn: Turn::Through
            }
            .index()],
            SignalState::Green
        );
        assert_eq!(
            s[Movement {
                approach: Approach::N,
                turn: Turn::Through
            }
            .index()],
            SignalState::Red
        );
        for p in Phase::ALL {
            let s = p.signals();
            assert_eq!(s.iter().filter(|x| **x == SignalState::Green).count(), 2);
            assert_eq!(
                s.iter().filter(|x| **x == SignalState::GreenYield).count(),
                4
            );
        }
        let lanes = lane_signals(&Phase::new(0).unwrap().signals());
        let st: String = lanes.iter().map(|s| s.sumo_char()).collect();
        // N: r-ight g, through r r, left r; E: g G G r; S: g r r r; W: g G G r.
        assert_eq!(st, "grrrgGGrgrrrgGGr");
        assert!(Phase::new(8).is_none());
    }

    #[test]
    fn pedestrian_green_on_testbed_exceeds_paper_green() {
        // 4 incoming + 2 outgoing lanes × 3.5 m = 21 m; 21 / 1.1 = 19.09 s > 15 s.
        let g = pedestrian_min_green(21.0, 1.1);
        assert!((g - 19.0909).abs() < 1e-3);
        let w = pedestrian_warning(15.0, 21.0).unwrap();
        assert!(w.contains("19.1"), "{w}");
        assert!(pedestrian_warning(20.0, 21.0).is_none());
        // Once per process: the first caller gets it, later ones nothing.
        assert!(pedestrian_warning_once(20.0, 21.0).is_none());
        assert!(pedestrian_warning_once(15.0, 21.0).is_some());
        assert!(pedestrian_warning_once(15.0, 21.0).is_none());
    }
}
