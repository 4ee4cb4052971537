//! The static network the native simulator runs on, imported once from a SUMO
//! `.net.xml` ([`crate::import`]; the paper's testbed from its checked-in file,
//! [`crate::testbed`]) and never mutated while simulating (runtime state lives in
//! [`crate::engine`]).
//!
//! Every edge lane is a [`Lane`]; every connection becomes a [`Link`] with its own
//! internal lane (the path across the junction, SUMO's `:node_k_i` lanes as one), its
//! foes and whether it yields to each ([`Foe`]), and where it waits inside the junction
//! ([`Cont`]). Routing helpers ([`Network::route_link`], [`Network::reach`]) pick the
//! link and lane a route continues on.

use vclight_core::junction::{Turn, N_INCOMING_LANES};
use vclight_core::testbed::EdgeId;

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
    /// Per foe, where the foe's path crosses this one beyond the internal junction, as a
    /// distance along the foe's path (m), from the lanes' centre lines; `None` where
    /// they do not cross (paths side by side into one edge). A vehicle already on the
    /// foe's path holds the waiting one only until its back has passed that point
    /// ([`crate::SimConfig::sumo_inside_crossings`]).
    pub crossings: Vec<Option<f64>>,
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

impl Network {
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

    /// SUMO's best-lanes lengths (`MSVehicle::updateBestLanes`) of the lanes of `edge`
    /// for a vehicle of class bits `class` whose route goes on with `rest`: per lane (by
    /// index), how far it leads along the route, looking up to 3 000 m or 8 edges ahead.
    /// Worked backwards from the last edge looked at (each lane its own length): a lane
    /// adds what the best lane it reaches on the next edge adds (the longest, then the
    /// one fewest lanes from that edge's best), and where that lane is one of the
    /// longest this edge reaches and at most one lane change from the next edge's best
    /// lane, the next edge's best length, as if on it. So of two lanes that both lead on
    /// to the same edge, the one a lane change nearer to the lane needed further on leads
    /// farther; [`Network::reach`] counts them level. A lane the class may not use is 0.
    pub fn best_lengths(&self, edge: EdgeId, rest: &[EdgeId], class: u8) -> Vec<f64> {
        const LOOKAHEAD_M: f64 = 3000.0;
        const MAX_EDGES: usize = 8;
        let mut window = vec![edge];
        let mut seen = self.lanes[self.edge_lanes[edge.index()][0] as usize].length;
        for &e in rest {
            if seen >= LOOKAHEAD_M || window.len() >= MAX_EDGES {
                break;
            }
            seen += self.lanes[self.edge_lanes[e.index()][0] as usize].length;
            window.push(e);
        }
        let own = |e: EdgeId| -> Vec<f64> {
            self.edge_lanes[e.index()]
                .iter()
                .map(|&l| {
                    if self.allows(l, class) {
                        self.lanes[l as usize].length
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        // Per lane of an edge: (length, offset to the nearest of its longest lanes).
        let with_offsets = |lengths: Vec<f64>| -> Vec<(f64, i32)> {
            let best = lengths.iter().copied().fold(0.0, f64::max);
            let longest: Vec<i32> = (0..lengths.len() as i32)
                .filter(|&k| lengths[k as usize] >= best - 1e-9)
                .collect();
            lengths
                .iter()
                .enumerate()
                .map(|(i, &len)| {
                    let i = i as i32;
                    let to = longest
                        .iter()
                        .copied()
                        .min_by_key(|&k| (k - i).abs())
                        .unwrap_or(i);
                    (len, to - i)
                })
                .collect()
        };
        let mut next = with_offsets(own(*window.last().expect("the edge itself")));
        for w in window.windows(2).rev() {
            let (e, to) = (w[0], w[1]);
            let index = |l: LaneIdx| self.lanes[l as usize].index as usize;
            let best_len = next.iter().map(|q| q.0).fold(0.0, f64::max);
            let reached = |l: LaneIdx| {
                self.lane_links[l as usize]
                    .iter()
                    .map(|&k| &self.links[k as usize])
                    .filter(|lk| lk.to_edge == to && self.allows(lk.to_lane, class))
                    .map(|lk| next[index(lk.to_lane)])
            };
            let lanes = &self.edge_lanes[e.index()];
            let connected = lanes
                .iter()
                .flat_map(|&l| reached(l))
                .map(|q| q.0)
                .fold(0.0, f64::max);
            let lengths = lanes
                .iter()
                .zip(own(e))
                .map(|(&l, here)| {
                    if !self.allows(l, class) {
                        return 0.0;
                    }
                    let bcn = reached(l).reduce(|a, b| {
                        if b.0 > a.0 + 1e-9 || (b.0 >= a.0 - 1e-9 && b.1.abs() < a.1.abs()) {
                            b
                        } else {
                            a
                        }
                    });
                    match bcn {
                        Some(q) if q.0 >= connected - 1e-9 && q.1.abs() < 2 => here + best_len,
                        Some(q) => here + q.0,
                        None => here,
                    }
                })
                .collect();
            next = with_offsets(lengths);
        }
        next.into_iter().map(|q| q.0).collect()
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
