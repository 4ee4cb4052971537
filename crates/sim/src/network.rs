//! The static network the native simulator runs on, built once from the core
//! [`Testbed`] and never mutated while simulating (runtime state lives in
//! [`crate::engine`]).
//!
//! Every edge lane is a [`Lane`]; every connection of the testbed becomes a [`Link`]
//! with its own internal lane (the path across the junction), like SUMO's `:node_k_i`
//! lanes. Internal lane geometry: the path starts where the incoming lane ends (lane
//! centre, `(i + ½)·w` right of the road axis) and ends where the outgoing lane starts;
//! straight paths are the segment between them (plus netconvert's junction margin, see
//! [`THROUGH_EXTRA_M`]), turns a quarter ellipse through the corner of the two lane axes. Turn speeds follow netconvert's rule
//! (`junctions.limit-turn-speed` 5.5 m/s²): `v = sqrt(5.5 · r)` with
//! `r = length / (angle − 15°) + w/4`.
//!
//! Conflicts between links of one junction come from the order of their ends around
//! the junction: going clockwise, each side has its incoming lanes then its outgoing
//! ones (right-hand traffic), so two paths cross exactly when their end points
//! interleave on that circle; paths ending on the same outgoing edge merge.
//! Right of way: at the signalised node 9 a green-yield link yields to the green links
//! it conflicts with; at priority junctions links from the major road (highest edge
//! priority) have way over the minor road's, and between links of equal rank the left
//! turn yields.

use vclight_core::junction::{Approach, IncomingLane, Turn, N_INCOMING_LANES};
use vclight_core::testbed::{EdgeId, NodeKind, Testbed, CONTROLLED_NODE};

/// netconvert's junction polygon reaches past the crossing road by about its corner
/// radius on each side, which lengthens straight paths: measured on SUMO 1.28's build
/// of this testbed, 4-leg priority junctions add ≈ 4 m per side (through 22.36 m
/// across a 14 m road, 29.0 m across 21 m) and node 9 ≈ 7.5 m (36.21 m across 21 m).
pub const THROUGH_EXTRA_M: f64 = 4.2;
/// See [`THROUGH_EXTRA_M`]; node 9's value.
pub const THROUGH_EXTRA_TLS_M: f64 = 7.5;

/// How many route steps ahead [`Network::route_link`] looks when a lane has several
/// links to the next edge: enough for a chain of short edges before a turn bay.
pub const ROUTE_LOOKAHEAD: usize = 4;

/// How far a lane leads along a route without a lane change ([`Network::reach`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Route steps (junctions) passed.
    pub steps: u8,
    /// Metres from the lane's start to where it stops leading on (or the look-ahead ends).
    pub metres: f64,
}

impl Reach {
    /// More steps, then more metres.
    pub fn better_than(self, o: Reach) -> bool {
        self.steps > o.steps || (self.steps == o.steps && self.metres > o.metres + 1e-9)
    }
}

/// Index of a lane (normal or internal) in [`Network::lanes`].
pub type LaneIdx = u32;
/// Index of a link in [`Network::links`].
pub type LinkIdx = u32;

/// A lane of the simulated network.
#[derive(Debug, Clone, PartialEq)]
pub struct Lane {
    /// Edge of a normal lane; for an internal lane, the edge it comes from.
    pub edge: EdgeId,
    /// SUMO lane index on the edge (0 = rightmost); 0 for internal lanes.
    pub index: u8,
    /// Length (m).
    pub length: f64,
    /// Speed limit (m/s).
    pub speed: f64,
    /// `Some(link)` for the internal lane of a link.
    pub internal: Option<LinkIdx>,
    /// For node 9's incoming lanes, the index `approach·4 + lane`.
    pub node9_incoming: Option<u8>,
    /// For node 9's exit lanes, the index `approach·2 + lane`.
    pub node9_exit: Option<u8>,
    /// The vehicle classes that may use it ([`class`] bits; `allow`/`disallow` of an
    /// imported lane, every class elsewhere).
    pub classes: u8,
}

/// The vehicle classes the native backend tells apart on lanes, one bit each.
pub mod class {
    /// `passenger` (and the testbed's cars).
    pub const PASSENGER: u8 = 1;
    /// `truck`.
    pub const TRUCK: u8 = 2;
    /// `bus`.
    pub const BUS: u8 = 4;
    /// `delivery`.
    pub const DELIVERY: u8 = 8;
    /// Every class.
    pub const ALL: u8 = PASSENGER | TRUCK | BUS | DELIVERY;
    /// The classes by SUMO name, in bit order.
    pub const NAMES: [(&str, u8); 4] = [
        ("passenger", PASSENGER),
        ("truck", TRUCK),
        ("bus", BUS),
        ("delivery", DELIVERY),
    ];

    /// The bit of SUMO vehicle class `name`, if the native backend runs it.
    pub fn of(name: &str) -> Option<u8> {
        NAMES.iter().find(|(n, _)| *n == name).map(|&(_, b)| b)
    }
}

/// How a link's right of way is decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Signal-controlled: slot `index` of the engine's signal vector (on the testbed,
    /// node 9's incoming lane `approach·4 + lane`; on an imported network, the traffic
    /// light's first slot plus the link index, see [`crate::import`]).
    Signal(u32),
    /// At a priority junction: `true` for links from the major road.
    Priority(bool),
}

/// How two links of one junction conflict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConflictKind {
    /// The paths cross.
    Cross,
    /// The paths end on the same outgoing edge.
    Merge,
}

/// A conflicting link and whether this link must yield to it at a priority junction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Foe {
    /// The other link.
    pub link: LinkIdx,
    /// How the paths conflict.
    pub kind: ConflictKind,
    /// At priority junctions: this link yields to the foe.
    pub yields: bool,
}

/// A connection across a junction.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// Junction (the testbed's node number, or the model's junction index).
    pub node: u32,
    /// Normal lane it leaves from.
    pub from_lane: LaneIdx,
    /// Its internal lane.
    pub via: LaneIdx,
    /// Edge it leads to.
    pub to_edge: EdgeId,
    /// The testbed's nominal target lane (the SUMO export's `toLane`).
    pub to_lane: LaneIdx,
    /// Movement.
    pub turn: Turn,
    /// Right-of-way rule.
    pub control: Control,
    /// Conflicting links at the same junction.
    pub foes: Vec<Foe>,
    /// Where its path passes an internal junction (SUMO's `cont`: a left turn enters
    /// and waits inside the junction for the links that cross it there).
    pub cont: Option<Cont>,
}

/// An internal junction on a link's path.
#[derive(Debug, Clone, PartialEq)]
pub struct Cont {
    /// Distance along the path to the internal junction (m): where a vehicle waits.
    pub at_m: f64,
    /// The links it yields to there (those from the internal junction's other incoming
    /// lanes through its internal lanes), and whose paths it then crosses.
    pub foes: Vec<LinkIdx>,
}

/// The static network.
#[derive(Debug, Clone)]
pub struct Network {
    /// Normal lanes first (edge by edge, lane by lane), then internal lanes.
    pub lanes: Vec<Lane>,
    /// Links.
    pub links: Vec<Link>,
    /// Lanes of each edge, by edge index.
    pub edge_lanes: Vec<Vec<LaneIdx>>,
    /// Links entering each edge, by edge index (for merges).
    pub edge_incoming_links: Vec<Vec<LinkIdx>>,
    /// Outgoing links of each normal lane.
    pub lane_links: Vec<Vec<LinkIdx>>,
    /// Node 9's incoming lanes by `approach·4 + lane`.
    pub node9_incoming: [LaneIdx; N_INCOMING_LANES],
    /// Node 9's exit lanes by `approach·2 + lane`.
    pub node9_exit: [LaneIdx; 8],
    /// Length of the engine's signal vector (the testbed: node 9's 16 lanes).
    pub signals: usize,
    /// Whether this is the testbed (node 9's lanes above are set, and the engine
    /// reports the testbed's observation).
    pub testbed: bool,
}

fn unit(a: Approach) -> (f64, f64) {
    match a {
        Approach::N => (0.0, 1.0),
        Approach::E => (1.0, 0.0),
        Approach::S => (0.0, -1.0),
        Approach::W => (-1.0, 0.0),
    }
}

/// Whether the chord (p1, q1) crosses the chord (p2, q2) on a circle of points 0..8,
/// all four distinct.
fn chords_cross(p1: usize, q1: usize, p2: usize, q2: usize) -> bool {
    let inside = |x: usize| {
        let (lo, hi) = (p1.min(q1), p1.max(q1));
        x > lo && x < hi
    };
    inside(p2) != inside(q2)
}

impl Network {
    /// Builds the simulated network of a testbed.
    pub fn build(tb: &Testbed) -> Self {
        let w = tb.config.lane_width_m;
        let mut lanes = Vec::new();
        let mut edge_lanes = vec![Vec::new(); tb.edges.len()];
        let mut node9_incoming = [u32::MAX; N_INCOMING_LANES];
        let mut node9_exit = [u32::MAX; 8];
        for e in &tb.edges {
            for (i, _) in e.lanes.iter().enumerate() {
                let idx = lanes.len() as LaneIdx;
                let incoming = tb.approach_of(e.id).map(|a| {
                    (IncomingLane {
                        approach: a,
                        sumo_index: i as u8,
                    })
                    .index() as u8
                });
                let exit = (e.from == CONTROLLED_NODE).then(|| {
                    let a = tb.side(CONTROLLED_NODE, e.to);
                    (a.index() * 2 + i) as u8
                });
                if let Some(k) = incoming {
                    node9_incoming[k as usize] = idx;
                }
                if let Some(k) = exit {
                    node9_exit[k as usize] = idx;
                }
                lanes.push(Lane {
                    edge: e.id,
                    index: i as u8,
                    length: e.length_m,
                    speed: e.speed_mps,
                    internal: None,
                    node9_incoming: incoming,
                    node9_exit: exit,
                    classes: class::ALL,
                });
                edge_lanes[e.id.index()].push(idx);
            }
        }
        let n_normal = lanes.len();
        let mut links = Vec::new();
        let mut lane_links = vec![Vec::new(); n_normal];
        let mut edge_incoming_links = vec![Vec::new(); tb.edges.len()];
        for c in &tb.connections {
            let from = tb.edge(c.from_edge);
            let to = tb.edge(c.to_edge);
            let node = tb.node(from.to);
            let side_in = tb.side(from.to, from.from);
            let side_out = tb.side(to.from, to.to);
            // Entry point: end of the incoming lane, right of the travel direction.
            let (ux, uy) = unit(side_in);
            let (dx, dy) = (-ux, -uy); // travel direction into the junction
            let off_in = (c.from_lane as f64 + 0.5) * w;
            let p = (
                node.x + ux * from.end_offset_m + dy * off_in,
                node.y + uy * from.end_offset_m - dx * off_in,
            );
            let (ox, oy) = unit(side_out);
            let off_out = (c.to_lane as f64 + 0.5) * w;
            let q = (
                node.x + ox * to.start_offset_m + oy * off_out,
                node.y + oy * to.start_offset_m - ox * off_out,
            );
            let (length, speed) = match c.turn {
                Turn::Through => {
                    let ext = if node.kind == NodeKind::TrafficLight {
                        THROUGH_EXTRA_TLS_M
                    } else {
                        THROUGH_EXTRA_M
                    };
                    let straight = ((q.0 - p.0).powi(2) + (q.1 - p.1).powi(2)).sqrt();
                    (
                        (straight + 2.0 * ext).max(0.1),
                        (from.speed_mps + to.speed_mps) / 2.0,
                    )
                }
                _ => {
                    // Legs to the corner of the two lane axes.
                    let l1 = ((q.0 - p.0) * dx + (q.1 - p.1) * dy).abs();
                    let l2 = ((q.0 - p.0) * ox + (q.1 - p.1) * oy).abs();
                    let len =
                        (std::f64::consts::FRAC_PI_2 * ((l1 * l1 + l2 * l2) / 2.0).sqrt()).max(0.1);
                    let angle = (90.0f64 - 15.0).to_radians();
                    let radius = len / angle + w / 4.0;
                    let v = ((from.speed_mps + to.speed_mps) / 2.0).min((5.5 * radius).sqrt());
                    (len, v)
                }
            };
            let link_idx = links.len() as LinkIdx;
            let via = lanes.len() as LaneIdx;
            lanes.push(Lane {
                edge: from.id,
                index: 0,
                length,
                speed,
                internal: Some(link_idx),
                node9_incoming: None,
                node9_exit: None,
                classes: class::ALL,
            });
            let from_lane = edge_lanes[from.id.index()][c.from_lane as usize];
            let to_lane = edge_lanes[to.id.index()][c.to_lane as usize];
            let control = if node.kind == NodeKind::TrafficLight {
                Control::Signal(
                    lanes[from_lane as usize]
                        .node9_incoming
                        .expect("node 9 lane") as u32,
                )
            } else {
                let max_prio = tb
                    .edges
                    .iter()
                    .filter(|e| e.to == from.to)
                    .map(|e| e.priority)
                    .max()
                    .unwrap_or(0);
                Control::Priority(from.priority == max_prio)
            };
            lane_links[from_lane as usize].push(link_idx);
            edge_incoming_links[to.id.index()].push(link_idx);
            links.push(Link {
                node: from.to.0 as u32,
                from_lane,
                via,
                to_edge: to.id,
                to_lane,
                turn: c.turn,
                control,
                foes: Vec::new(),
                cont: None,
            });
        }
        // Conflicts, junction by junction.
        let ends: Vec<(usize, usize, EdgeId)> = tb
            .connections
            .iter()
            .map(|c| {
                let from = tb.edge(c.from_edge);
                let to = tb.edge(c.to_edge);
                let a = tb.side(from.to, from.from).index();
                let b = tb.side(to.from, to.to).index();
                (2 * a, 2 * b + 1, to.id)
            })
            .collect();
        for i in 0..links.len() {
            for j in 0..links.len() {
                let (li, lj) = (&links[i], &links[j]);
                if i == j || li.node != lj.node {
                    continue;
                }
                let ei = ends[i];
                let ej = ends[j];
                if ei.0 == ej.0 {
                    continue; // same approach: side-by-side lanes never conflict here
                }
                let kind = if ei.2 == ej.2 {
                    ConflictKind::Merge
                } else if chords_cross(ei.0, ei.1, ej.0, ej.1) {
                    ConflictKind::Cross
                } else {
                    continue;
                };
                let yields = match (li.control, lj.control) {
                    (Control::Priority(mi), Control::Priority(mj)) => {
                        if mi != mj {
                            !mi
                        } else {
                            li.turn == Turn::Left && lj.turn != Turn::Left
                        }
                    }
                    _ => false, // decided by the signal states at run time
                };
                links[i].foes.push(Foe {
                    link: j as LinkIdx,
                    kind,
                    yields,
                });
            }
        }
        assert!(
            node9_incoming.iter().all(|&l| l != u32::MAX),
            "node 9 incoming lanes"
        );
        assert!(
            node9_exit.iter().all(|&l| l != u32::MAX),
            "node 9 exit lanes"
        );
        Network {
            lanes,
            links,
            edge_lanes,
            edge_incoming_links,
            lane_links,
            node9_incoming,
            node9_exit,
            signals: N_INCOMING_LANES,
            testbed: true,
        }
    }

    /// The first step of `edges` that no lane connects for class bits `class` (e.g. a
    /// U-turn, which the testbed's junctions do not allow, or a bus-only connection for
    /// a car), as `(k, from, to)`: `edges[k]` → `edges[k+1]`.
    pub fn unconnected_step(&self, edges: &[EdgeId], class: u8) -> Option<(usize, EdgeId, EdgeId)> {
        edges.windows(2).enumerate().find_map(|(k, w)| {
            let connected = self.edge_lanes[w[0].index()]
                .iter()
                .any(|&l| self.allows(l, class) && self.link_for(l, w[1], class).is_some());
            (!connected).then_some((k, w[0], w[1]))
        })
    }

    /// The link from normal lane `lane` to edge `to`, if any.
    pub fn link_to(&self, lane: LaneIdx, to: EdgeId) -> Option<LinkIdx> {
        self.lane_links[lane as usize]
            .iter()
            .copied()
            .find(|&l| self.links[l as usize].to_edge == to)
    }

    /// Whether a vehicle of class bits `class` may drive on `lane`.
    pub fn allows(&self, lane: LaneIdx, class: u8) -> bool {
        self.lanes[lane as usize].classes & class != 0
    }

    /// The link from `lane` to edge `to` onto a lane that class `class` may use.
    pub fn link_for(&self, lane: LaneIdx, to: EdgeId, class: u8) -> Option<LinkIdx> {
        self.lane_links[lane as usize].iter().copied().find(|&l| {
            let lk = &self.links[l as usize];
            lk.to_edge == to && self.allows(lk.to_lane, class)
        })
    }

    /// The link a vehicle on `lane` takes toward `rest[0]`, the rest of its route
    /// following: where the lane has several links to that edge (a lane that splits
    /// into a turn bay), the one whose target lane leads on along the route the
    /// farthest without a lane change, as SUMO's best lanes choose the continuation;
    /// the first in file order among equals. Only links onto lanes that class bits
    /// `class` may use count.
    pub fn route_link(&self, lane: LaneIdx, rest: &[EdgeId], class: u8) -> Option<LinkIdx> {
        let to = *rest.first()?;
        let mut links = self.lane_links[lane as usize].iter().copied().filter(|&l| {
            let lk = &self.links[l as usize];
            lk.to_edge == to && self.allows(lk.to_lane, class)
        });
        let first = links.next()?;
        let mut best = (first, None);
        for l in links {
            let reach_best = *best.1.get_or_insert_with(|| {
                self.reach(
                    self.links[first as usize].to_lane,
                    &rest[1..],
                    ROUTE_LOOKAHEAD,
                    class,
                )
            });
            let r = self.reach(
                self.links[l as usize].to_lane,
                &rest[1..],
                ROUTE_LOOKAHEAD,
                class,
            );
            if r.better_than(reach_best) {
                best = (l, Some(r));
            }
        }
        Some(best.0)
    }

    /// How far a vehicle on `lane` can follow `rest` (the route edges after the lane's)
    /// without changing lanes, looking `depth` steps ahead: SUMO's best-lanes length,
    /// over lanes that class bits `class` may use.
    pub fn reach(&self, lane: LaneIdx, rest: &[EdgeId], depth: usize, class: u8) -> Reach {
        let here = Reach {
            steps: 0,
            metres: self.lanes[lane as usize].length,
        };
        let Some(&to) = rest.first().filter(|_| depth > 0) else {
            return here;
        };
        let mut best = here;
        for &l in &self.lane_links[lane as usize] {
            let lk = &self.links[l as usize];
            if lk.to_edge != to || !self.allows(lk.to_lane, class) {
                continue;
            }
            let on = self.reach(lk.to_lane, &rest[1..], depth - 1, class);
            let r = Reach {
                steps: on.steps + 1,
                metres: here.metres + self.lanes[lk.via as usize].length + on.metres,
            };
            if r.better_than(best) {
                best = r;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vclight_core::testbed::NodeId;

    #[test]
    fn node9_links_and_conflicts() {
        let tb = Testbed::paper();
        let net = Network::build(&tb);
        let node9: Vec<&Link> = net
            .links
            .iter()
            .filter(|l| l.node == CONTROLLED_NODE.0 as u32)
            .collect();
        assert_eq!(node9.len(), 16);
        let find = |a: Approach, turn: Turn| {
            net.links
                .iter()
                .position(|l| {
                    l.node == CONTROLLED_NODE.0 as u32
                        && l.turn == turn
                        && net.lanes[l.from_lane as usize].edge == tb.approach_edge(a)
                })
                .unwrap() as LinkIdx
        };
        let n_left = find(Approach::N, Turn::Left);
        let s_through = find(Approach::S, Turn::Through);
        let s_left = find(Approach::S, Turn::Left);
        let n_right = find(Approach::N, Turn::Right);
        let e_through = find(Approach::E, Turn::Through);
        let foes = |l: LinkIdx| &net.links[l as usize].foes;
        // Left crosses the opposing through, not the opposing left.
        assert!(foes(n_left)
            .iter()
            .any(|f| f.link == s_through && f.kind == ConflictKind::Cross));
        assert!(!foes(n_left).iter().any(|f| f.link == s_left));
        // N right merges with E through (both into 9→8) and crosses nothing.
        assert!(foes(n_right)
            .iter()
            .any(|f| f.link == e_through && f.kind == ConflictKind::Merge));
        assert!(foes(n_right).iter().all(|f| f.kind == ConflictKind::Merge));
        // Turn speeds: rights slower than lefts slower than through.
        let sp = |l: LinkIdx| net.lanes[net.links[l as usize].via as usize].speed;
        assert!(sp(n_right) < sp(n_left) && sp(n_left) < sp(s_through));
        assert!(sp(n_right) > 4.0, "{}", sp(n_right));
    }

    #[test]
    fn priority_junction_right_of_way() {
        let tb = Testbed::paper();
        let net = Network::build(&tb);
        // Node 6: major road N–S (1→6, 9→6), minor E–W (5→6, 7→6).
        let link = |from: u8, to: u8| {
            let e_in = tb.edge_between(NodeId(from), NodeId(6)).unwrap();
            let e_out = tb.edge_between(NodeId(6), NodeId(to)).unwrap();
            net.links
                .iter()
                .position(|l| net.lanes[l.from_lane as usize].edge == e_in && l.to_edge == e_out)
                .unwrap()
        };
        let minor_through = link(5, 7);
        let major_through = link(1, 9);
        let f = net.links[minor_through]
            .foes
            .iter()
            .find(|f| f.link as usize == major_through)
            .unwrap();
        assert!(f.yields && f.kind == ConflictKind::Cross);
        let back = net.links[major_through]
            .foes
            .iter()
            .find(|f| f.link as usize == minor_through)
            .unwrap();
        assert!(!back.yields);
        // Major left (1→6→7, heading south turning east) yields to the opposing major through (9→6→1).
        let major_left = link(1, 7);
        let opp = link(9, 1);
        assert!(net.links[major_left]
            .foes
            .iter()
            .any(|f| f.link as usize == opp && f.yields));
    }
}
