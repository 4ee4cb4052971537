//! The testbed's junction tables, derived: node 9's rows, its lanes' movements and SUMO
//! link indices, and the 8 phases' link states come from the embedded
//! `testbed.net.xml` and `testbed.phases.json` ([`crate::netinfo`]) through
//! [`JunctionLayout::derive_with`], like any other traffic light's layout
//! (NETWORKS.md §2/§3), instead of being written out by hand.
//!
//! [`crate::junction`]'s types stay the contract the rest of vclight uses (phase
//! numbers 0..8, [`Approach`], [`Turn`], [`IncomingLane`] indexed `approach·4 + SUMO
//! lane`, the tensor row `approach·3 + k`); their data is read from here. The sizes
//! those types fix ([`N_INCOMING_LANES`], [`N_CONTROLLED_LANES`], [`N_PHASES`]) are
//! checked against the derived layout when it is built: a net or phase set that
//! disagrees is an error naming the difference, never a silent fallback.
//!
//! An approach is named by the side its vehicles come from, read from the bearing of
//! travel at the stop line (travelling south, 180°, is N). The native simulator still
//! builds its own copy of the network ([`crate::testbed`]); this is what both backends
//! and everything above them read for node 9.

use crate::junction::{
    Approach, IncomingLane, Movement, MovementSignals, RowLane, SignalState, Turn,
    N_CONTROLLED_LANES, N_INCOMING_LANES, N_MOVEMENTS, N_PHASES,
};
use crate::layout::{Detection, Feeders, JunctionLayout, LayoutConfig, LayoutError, PhaseSets};
use std::sync::LazyLock;
use thiserror::Error;
use vclight_net::{LaneIdx, Network};

/// The traffic-light id of node 9 in the testbed's network.
pub const TESTBED_TLS_ID: &str = "9";

/// Why the testbed's files do not give SPEC §3/§4's junction.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TestbedLayoutError {
    /// The layout itself could not be derived.
    #[error(transparent)]
    Layout(#[from] LayoutError),
    /// The layout differs from what vclight's junction types hold.
    #[error("testbed layout: {0}")]
    Mismatch(String),
}

/// Node 9's tables, derived from the testbed's network and phase set.
#[derive(Debug, Clone)]
pub struct TestbedLayout {
    /// The derived layout (`lane` detection at 500 m: the rows, links and actions do
    /// not depend on the range).
    pub layout: JunctionLayout,
    /// Per incoming lane ([`IncomingLane::index`]): its SUMO lane id.
    lane_ids: Vec<String>,
    /// Per incoming lane: the turn of its link.
    turns: [Turn; N_INCOMING_LANES],
    /// Per incoming lane: its link index in node 9's state string.
    links: [usize; N_INCOMING_LANES],
    /// Per link: its incoming lane ([`IncomingLane::index`]).
    link_lanes: [usize; N_INCOMING_LANES],
    /// Per tensor row: its incoming lane.
    rows: [IncomingLane; N_CONTROLLED_LANES],
    /// Per tensor row: its movement and index as a deployment frame names it.
    row_lanes: [RowLane; N_CONTROLLED_LANES],
    /// Per movement ([`Movement::index`]): the incoming lanes serving it, ascending.
    movement_lanes: Vec<Vec<usize>>,
    /// Per phase: each movement's signal while it is green.
    phase_signals: [MovementSignals; N_PHASES],
    /// Per phase: the movements it gives a protected green, in movement order.
    phase_greens: [[Movement; 2]; N_PHASES],
}

fn mismatch(m: impl Into<String>) -> TestbedLayoutError {
    TestbedLayoutError::Mismatch(m.into())
}

/// The side vehicles travelling at `bearing_deg` (0 = north, clockwise) arrive from,
/// or `None` when it is not within 10° of a compass point.
fn side_of_travel(bearing_deg: f64) -> Option<Approach> {
    let from = (bearing_deg + 180.0).rem_euclid(360.0);
    let k = (from / 90.0).round();
    ((from - 90.0 * k).abs() <= 10.0).then(|| Approach::ALL[k as usize % 4])
}

fn turn_of(dir: &str) -> Option<Turn> {
    match dir {
        "r" => Some(Turn::Right),
        "s" => Some(Turn::Through),
        "l" => Some(Turn::Left),
        _ => None,
    }
}

/// The testbed's phase files use only `G`, `g`, `y` and `r`.
fn signal_of(c: char) -> Option<SignalState> {
    matches!(c, 'G' | 'g' | 'y' | 'r').then(|| SignalState::from_sumo_char(c))
}

impl TestbedLayout {
    /// Derives node 9's tables from the testbed's network and phase set, checking them
    /// against the junction types' sizes and conventions.
    pub fn derive(net: &Network, sets: &PhaseSets) -> Result<Self, TestbedLayoutError> {
        let tls = net
            .tl(TESTBED_TLS_ID)
            .ok_or_else(|| mismatch(format!("no traffic light {TESTBED_TLS_ID:?}")))?;
        let cfg = LayoutConfig {
            detection: Detection::Lane,
            range_m: 500.0,
        };
        let actions = sets.get(TESTBED_TLS_ID).map(Vec::as_slice);
        let layout = JunctionLayout::derive_with(net, tls, &cfg, actions, &Feeders::default())?;
        if layout.links != N_INCOMING_LANES {
            return Err(mismatch(format!(
                "{} links, the junction has {N_INCOMING_LANES} incoming lanes",
                layout.links
            )));
        }
        // Each link: one connection, from one incoming lane, a lane with one link.
        let mut incoming: Vec<(LaneIdx, IncomingLane)> = Vec::new();
        let mut turns = [Turn::Right; N_INCOMING_LANES];
        let mut links = [usize::MAX; N_INCOMING_LANES];
        let mut link_lanes = [usize::MAX; N_INCOMING_LANES];
        let mut lane_ids = vec![String::new(); N_INCOMING_LANES];
        for (k, conns) in net.tl_links(tls).iter().enumerate() {
            let [c] = conns.as_slice() else {
                return Err(mismatch(format!(
                    "link {k} has {} connections, expected 1",
                    conns.len()
                )));
            };
            let c = &net.connections[c.ix()];
            let lane = &net.lanes[c.from.ix()];
            let approach = side_of_travel(lane.end_bearing_deg()).ok_or_else(|| {
                mismatch(format!(
                    "lane {} heads {}°, not a compass point",
                    lane.id,
                    lane.end_bearing_deg()
                ))
            })?;
            if lane.index >= 4 {
                return Err(mismatch(format!(
                    "lane {} has index {}",
                    lane.id, lane.index
                )));
            }
            let il = IncomingLane {
                approach,
                sumo_index: lane.index as u8,
            };
            let i = il.index();
            if links[i] != usize::MAX {
                return Err(mismatch(format!(
                    "lane {} has links {} and {k}",
                    lane.id, links[i]
                )));
            }
            turns[i] = turn_of(&c.dir).ok_or_else(|| {
                mismatch(format!("link {k} turns {:?}, expected r, s or l", c.dir))
            })?;
            links[i] = k;
            link_lanes[k] = i;
            lane_ids[i] = lane.id.clone();
            incoming.push((c.from, il));
        }
        let incoming_of = |l: LaneIdx| incoming.iter().find(|(x, _)| *x == l).map(|(_, il)| *il);
        // Rows: the tensor's row = approach·3 + k, approaches in Approach::ALL order.
        if layout.rows.len() != N_CONTROLLED_LANES {
            return Err(mismatch(format!(
                "{} rows, expected {N_CONTROLLED_LANES}",
                layout.rows.len()
            )));
        }
        let mut rows = [IncomingLane::from_index(0); N_CONTROLLED_LANES];
        let mut row_lanes = [RowLane {
            sumo_index: 0,
            movement: "",
            index: 0,
        }; N_CONTROLLED_LANES];
        for (row, r) in layout.rows.iter().enumerate() {
            let il = incoming_of(r.lane_idx)
                .ok_or_else(|| mismatch(format!("row {row} ({}) has no link", r.lane)))?;
            let per = N_CONTROLLED_LANES / Approach::ALL.len();
            if il.approach != Approach::ALL[row / per] {
                return Err(mismatch(format!(
                    "row {row} ({}) is on approach {}, expected {}",
                    r.lane,
                    il.approach.name(),
                    Approach::ALL[row / per].name()
                )));
            }
            let turn = turns[il.index()];
            let index = rows[row - row % per..row]
                .iter()
                .filter(|x| turns[x.index()] == turn)
                .count() as u8;
            rows[row] = il;
            row_lanes[row] = RowLane {
                sumo_index: il.sumo_index,
                movement: turn.name(),
                index,
            };
        }
        let movement_of = |i: usize| Movement {
            approach: IncomingLane::from_index(i).approach,
            turn: turns[i],
        };
        let mut movement_lanes = vec![Vec::new(); N_MOVEMENTS];
        for i in 0..N_INCOMING_LANES {
            movement_lanes[movement_of(i).index()].push(i);
        }
        // Phases: the actions in phase-number order.
        if layout.actions.len() != N_PHASES {
            return Err(mismatch(format!(
                "{} actions, expected the {N_PHASES} phases",
                layout.actions.len()
            )));
        }
        let mut phase_signals = [[SignalState::Red; N_MOVEMENTS]; N_PHASES];
        let mut phase_greens = [[Movement::from_index(0); 2]; N_PHASES];
        for (p, state) in layout.actions.iter().enumerate() {
            phase_signals[p] = movement_signals(state, &link_lanes, movement_of)
                .map_err(|e| mismatch(format!("phase {p}: {e}")))?;
            let greens: Vec<Movement> = Movement::all()
                .filter(|m| phase_signals[p][m.index()] == SignalState::Green)
                .collect();
            phase_greens[p] = greens.as_slice().try_into().map_err(|_| {
                mismatch(format!(
                    "phase {p} ({state}) gives {} movements a protected green, expected 2",
                    greens.len()
                ))
            })?;
        }
        Ok(Self {
            layout,
            lane_ids,
            turns,
            links,
            link_lanes,
            rows,
            row_lanes,
            movement_lanes,
            phase_signals,
            phase_greens,
        })
    }

    /// The incoming lane of tensor row `row`.
    pub fn row(&self, row: usize) -> IncomingLane {
        self.rows[row]
    }

    /// Tensor row `row` as a deployment frame names it.
    pub fn row_lane(&self, row: usize) -> RowLane {
        self.row_lanes[row]
    }

    /// The tensor row of `lane`, or `None` when it is not a row (its link is green in
    /// every phase: the right turns).
    pub fn row_of(&self, lane: IncomingLane) -> Option<usize> {
        self.rows.iter().position(|r| *r == lane)
    }

    /// The turn of `lane`'s link.
    pub fn turn(&self, lane: IncomingLane) -> Turn {
        self.turns[lane.index()]
    }

    /// `lane`'s link index in node 9's state string.
    pub fn link(&self, lane: IncomingLane) -> usize {
        self.links[lane.index()]
    }

    /// `lane`'s SUMO lane id.
    pub fn lane_id(&self, lane: IncomingLane) -> &str {
        &self.lane_ids[lane.index()]
    }

    /// The incoming lanes ([`IncomingLane::index`]) serving `m`, ascending.
    pub fn movement_lanes(&self, m: Movement) -> &[usize] {
        &self.movement_lanes[m.index()]
    }

    /// Each movement's signal while phase `p` is green.
    pub fn phase_signals(&self, p: usize) -> MovementSignals {
        self.phase_signals[p]
    }

    /// The two movements phase `p` gives a protected green.
    pub fn phase_greens(&self, p: usize) -> [Movement; 2] {
        self.phase_greens[p]
    }

    /// Phase `p`'s link states (the phase set's string).
    pub fn phase_state(&self, p: usize) -> &str {
        &self.layout.actions[p]
    }

    /// The movement signals of a node-9 link state string; an error for a string of the
    /// wrong length, a character other than `G g y r`, or two links of one movement
    /// that disagree.
    pub fn movement_signals(&self, state: &str) -> Result<MovementSignals, String> {
        let turns = self.turns;
        movement_signals(state, &self.link_lanes, |i| Movement {
            approach: IncomingLane::from_index(i).approach,
            turn: turns[i],
        })
    }

    /// The state string of per-incoming-lane signals, in link order: SUMO's
    /// `setRedYellowGreenState` argument and a `tlLogic` phase's `state`.
    pub fn link_state(&self, lanes: &[SignalState; N_INCOMING_LANES]) -> String {
        self.link_lanes
            .iter()
            .map(|&i| lanes[i].sumo_char())
            .collect()
    }
}

/// Per movement, the signal of its links in `state` (link `k` on lane
/// `link_lanes[k]`); every link of a movement must agree.
fn movement_signals(
    state: &str,
    link_lanes: &[usize; N_INCOMING_LANES],
    movement_of: impl Fn(usize) -> Movement,
) -> Result<MovementSignals, String> {
    let chars: Vec<char> = state.chars().collect();
    if chars.len() != N_INCOMING_LANES {
        return Err(format!(
            "state {state:?} has {} links, expected {N_INCOMING_LANES}",
            chars.len()
        ));
    }
    let mut m: [Option<SignalState>; N_MOVEMENTS] = [None; N_MOVEMENTS];
    for (k, &c) in chars.iter().enumerate() {
        let s = signal_of(c).ok_or_else(|| format!("state {state:?} has {c:?} at link {k}"))?;
        let mv = movement_of(link_lanes[k]);
        match m[mv.index()] {
            Some(prev) if prev != s => {
                return Err(format!(
                    "state {state:?}: the links of {} disagree",
                    mv.name()
                ))
            }
            _ => m[mv.index()] = Some(s),
        }
    }
    let mut out = [SignalState::Red; N_MOVEMENTS];
    for (i, s) in m.iter().enumerate() {
        out[i] =
            s.ok_or_else(|| format!("movement {} has no link", Movement::from_index(i).name()))?;
    }
    Ok(out)
}

static TESTBED_LAYOUT: LazyLock<TestbedLayout> = LazyLock::new(|| {
    let (net, sets) = crate::netinfo::testbed();
    TestbedLayout::derive(&net, &sets).unwrap_or_else(|e| {
        panic!("the embedded testbed files do not give SPEC §3/§4's junction: {e}")
    })
});

/// The testbed's node-9 tables, derived once per process from the embedded files
/// (their consistency is tested, so deriving them cannot fail at run time).
pub fn testbed_layout() -> &'static TestbedLayout {
    &TESTBED_LAYOUT
}

#[cfg(test)]
pub(crate) mod tests;
