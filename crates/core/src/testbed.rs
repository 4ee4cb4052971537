//! The paper's 13-node testbed (§4, Fig. 3; SPEC §6) as plain data both simulation
//! backends build from.
//!
//! A 3×3 grid of junctions 500 m apart, numbered row by row from the north-west
//! (5 6 7 / 8 9 10 / 11 12 13), plus four boundary nodes that are sources and sinks:
//! 1 north of 6, 2 west of 8, 3 east of 10, 4 south of 12. Every link is two-way with a
//! 20 m/s limit and 3.5 m lanes. The four approaches into node 9 have four lanes (0
//! right-turn only, 1–2 through, 3 left-turn only); every other link has two lanes. On
//! those, lane 0 carries right turns and through traffic and lane 1 through traffic and
//! left turns (a lane with none of these carries whatever movements exist there). No
//! U-turns. Node 9 is the only signalised junction; the others are priority junctions
//! where the two arterials through node 9 (1–6–9–12–4 and 2–8–9–10–3) are the major
//! roads.
//!
//! Edge lengths are the node spacing minus the junction clearance at both ends: half the
//! width of the widest other road meeting there. Both backends use these lengths (the
//! SUMO export writes them as each edge's `length`).
//!
//! Coordinates: x east, y north, metres, node 11 (south-west) at the origin.

use crate::junction::{Approach, Turn};
use serde::{Deserialize, Serialize};

/// A node number as in the paper (1..=13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct NodeId(pub u8);

/// Index of an edge in [`Testbed::edges`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct EdgeId(pub u16);

impl EdgeId {
    /// As a `usize` index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// What kind of junction a node is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NodeKind {
    /// A source and sink at the network's edge (dead end).
    Boundary,
    /// An unsignalised priority junction.
    Priority,
    /// The signalised junction driven by vclight.
    TrafficLight,
}

/// A node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Node {
    /// Paper's number.
    pub id: NodeId,
    /// East coordinate (m).
    pub x: f64,
    /// North coordinate (m).
    pub y: f64,
    /// Junction kind.
    pub kind: NodeKind,
}

/// The movements a lane may make at the downstream junction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct LaneUse {
    /// May turn right.
    pub right: bool,
    /// May go straight.
    pub through: bool,
    /// May turn left.
    pub left: bool,
}

impl LaneUse {
    /// Whether `turn` is allowed.
    pub fn allows(&self, turn: Turn) -> bool {
        match turn {
            Turn::Right => self.right,
            Turn::Through => self.through,
            Turn::Left => self.left,
        }
    }

    fn only(turns: &[Turn]) -> Self {
        let mut u = LaneUse::default();
        for t in turns {
            match t {
                Turn::Right => u.right = true,
                Turn::Through => u.through = true,
                Turn::Left => u.left = true,
            }
        }
        u
    }

    fn is_empty(&self) -> bool {
        !(self.right || self.through || self.left)
    }
}

/// A directed link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Edge {
    /// Its index.
    pub id: EdgeId,
    /// Name, `"<from>to<to>"` (as in the SUMO export).
    pub name: String,
    /// Upstream node.
    pub from: NodeId,
    /// Downstream node.
    pub to: NodeId,
    /// Lanes, SUMO numbering (0 = rightmost), with what each may do at `to`.
    pub lanes: Vec<LaneUse>,
    /// Speed limit (m/s).
    pub speed_mps: f64,
    /// Priority at unsignalised junctions (higher = major road).
    pub priority: i32,
    /// Lane length (m): the node spacing minus both offsets.
    pub length_m: f64,
    /// Distance from the upstream node's centre to where the lanes start (m).
    pub start_offset_m: f64,
    /// Distance from where the lanes end to the downstream node's centre (m).
    pub end_offset_m: f64,
}

/// A lane-to-lane connection through a junction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Connection {
    /// Incoming edge.
    pub from_edge: EdgeId,
    /// Incoming lane.
    pub from_lane: u8,
    /// Outgoing edge.
    pub to_edge: EdgeId,
    /// Lane the connection ends on.
    pub to_lane: u8,
    /// The movement.
    pub turn: Turn,
}

/// Parameters of the testbed's geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TestbedConfig {
    /// Distance between adjacent nodes (m).
    pub spacing_m: f64,
    /// Speed limit of every link (m/s).
    pub speed_mps: f64,
    /// Lane width (m).
    pub lane_width_m: f64,
}

impl Default for TestbedConfig {
    fn default() -> Self {
        Self {
            spacing_m: 500.0,
            speed_mps: 20.0,
            lane_width_m: 3.5,
        }
    }
}

/// The static network description.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Testbed {
    /// Geometry parameters it was built from.
    pub config: TestbedConfig,
    /// Nodes in id order (`nodes[i].id == NodeId(i + 1)`).
    pub nodes: Vec<Node>,
    /// Edges; `edges[i].id == EdgeId(i)`.
    pub edges: Vec<Edge>,
    /// Every lane-to-lane connection at every junction.
    pub connections: Vec<Connection>,
}

/// The signalised node.
pub const CONTROLLED_NODE: NodeId = NodeId(9);
/// The boundary nodes (sources and sinks).
pub const BOUNDARY_NODES: [NodeId; 4] = [NodeId(1), NodeId(2), NodeId(3), NodeId(4)];

/// The undirected links of the paper's Fig. 3.
const LINKS: [(u8, u8); 16] = [
    (5, 6),
    (6, 7),
    (8, 9),
    (9, 10),
    (11, 12),
    (12, 13),
    (5, 8),
    (8, 11),
    (6, 9),
    (9, 12),
    (7, 10),
    (10, 13),
    (1, 6),
    (2, 8),
    (3, 10),
    (4, 12),
];

fn is_arterial(a: u8, b: u8) -> bool {
    const NS: [u8; 5] = [1, 6, 9, 12, 4];
    const EW: [u8; 5] = [2, 8, 9, 10, 3];
    let on = |line: &[u8]| {
        line.windows(2)
            .any(|w| (w[0], w[1]) == (a, b) || (w[1], w[0]) == (a, b))
    };
    on(&NS) || on(&EW)
}

impl Testbed {
    /// The paper's testbed with the default geometry.
    pub fn paper() -> Self {
        Self::build(TestbedConfig::default())
    }

    /// The testbed with the given geometry.
    pub fn build(config: TestbedConfig) -> Self {
        let s = config.spacing_m;
        let coords: [(f64, f64); 13] = [
            (s, 3.0 * s),   // 1
            (-s, s),        // 2
            (3.0 * s, s),   // 3
            (s, -s),        // 4
            (0.0, 2.0 * s), // 5
            (s, 2.0 * s),   // 6
            (2.0 * s, 2.0 * s),
            (0.0, s), // 8
            (s, s),   // 9
            (2.0 * s, s),
            (0.0, 0.0), // 11
            (s, 0.0),
            (2.0 * s, 0.0),
        ];
        let nodes: Vec<Node> = coords
            .iter()
            .enumerate()
            .map(|(i, &(x, y))| {
                let id = NodeId(i as u8 + 1);
                let kind = if i < 4 {
                    NodeKind::Boundary
                } else if id == CONTROLLED_NODE {
                    NodeKind::TrafficLight
                } else {
                    NodeKind::Priority
                };
                Node { id, x, y, kind }
            })
            .collect();
        let mut tb = Testbed {
            config,
            nodes,
            edges: Vec::new(),
            connections: Vec::new(),
        };
        // Directed edges, in a fixed order: each undirected link both ways.
        let mut directed = Vec::new();
        for &(a, b) in &LINKS {
            directed.push((NodeId(a), NodeId(b)));
            directed.push((NodeId(b), NodeId(a)));
        }
        for (i, &(from, to)) in directed.iter().enumerate() {
            let n_lanes = if to == CONTROLLED_NODE { 4 } else { 2 };
            tb.edges.push(Edge {
                id: EdgeId(i as u16),
                name: format!("{}to{}", from.0, to.0),
                from,
                to,
                lanes: vec![LaneUse::default(); n_lanes],
                speed_mps: config.speed_mps,
                priority: if is_arterial(from.0, to.0) { 3 } else { 1 },
                length_m: 0.0,
                start_offset_m: 0.0,
                end_offset_m: 0.0,
            });
        }
        for i in 0..tb.edges.len() {
            let (from, to) = (tb.edges[i].from, tb.edges[i].to);
            let (c0, c1) = (tb.clearance(from, i), tb.clearance(to, i));
            tb.edges[i].start_offset_m = c0;
            tb.edges[i].end_offset_m = c1;
            tb.edges[i].length_m = s - c0 - c1;
            let lanes = tb.lane_use(i);
            tb.edges[i].lanes = lanes;
        }
        tb.connections = tb.make_connections();
        tb
    }

    /// Width of the two-way road between `a` and `b` (m).
    fn road_width(&self, a: NodeId, b: NodeId) -> f64 {
        let lanes = |t: NodeId| if t == CONTROLLED_NODE { 4 } else { 2 };
        (lanes(b) + lanes(a)) as f64 * self.config.lane_width_m
    }

    /// Half the width of the widest other road meeting edge `e` at `node`.
    fn clearance(&self, node: NodeId, e: usize) -> f64 {
        let edge = &self.edges[e];
        let other_end = if edge.from == node {
            edge.to
        } else {
            edge.from
        };
        self.neighbours(node)
            .into_iter()
            .filter(|&n| n != other_end)
            .map(|n| self.road_width(node, n))
            .fold(0.0, f64::max)
            / 2.0
    }

    fn lane_use(&self, e: usize) -> Vec<LaneUse> {
        let edge = &self.edges[e];
        let n = if edge.to == CONTROLLED_NODE { 4 } else { 2 };
        let turns: Vec<Turn> = self
            .neighbours(edge.to)
            .into_iter()
            .filter(|&nb| nb != edge.from)
            .map(|nb| self.turn(edge.from, edge.to, nb))
            .collect();
        if turns.is_empty() {
            return vec![LaneUse::default(); n];
        }
        let all = LaneUse::only(&turns);
        let keep = |wanted: &[Turn]| {
            let u = LaneUse::only(
                &wanted
                    .iter()
                    .copied()
                    .filter(|t| turns.contains(t))
                    .collect::<Vec<_>>(),
            );
            if u.is_empty() {
                all
            } else {
                u
            }
        };
        if n == 4 {
            vec![
                keep(&[Turn::Right]),
                keep(&[Turn::Through]),
                keep(&[Turn::Through]),
                keep(&[Turn::Left]),
            ]
        } else {
            vec![
                keep(&[Turn::Right, Turn::Through]),
                keep(&[Turn::Through, Turn::Left]),
            ]
        }
    }

    fn make_connections(&self) -> Vec<Connection> {
        let mut out = Vec::new();
        for e in &self.edges {
            for nb in self.neighbours(e.to) {
                if nb == e.from {
                    continue; // no U-turns
                }
                let turn = self.turn(e.from, e.to, nb);
                let to = self.edge_between(e.to, nb).expect("neighbour has an edge");
                let n_out = self.edges[to.index()].lanes.len();
                let from_lanes: Vec<u8> = (0..e.lanes.len() as u8)
                    .filter(|&l| e.lanes[l as usize].allows(turn))
                    .collect();
                let k = from_lanes.len();
                for (i, &fl) in from_lanes.iter().enumerate() {
                    let to_lane = match turn {
                        Turn::Right => i.min(n_out - 1),
                        Turn::Left => (n_out - k.min(n_out) + i).min(n_out - 1),
                        Turn::Through => (i + n_out.saturating_sub(k) / 2).min(n_out - 1),
                    };
                    out.push(Connection {
                        from_edge: e.id,
                        from_lane: fl,
                        to_edge: to,
                        to_lane: to_lane as u8,
                        turn,
                    });
                }
            }
        }
        out
    }

    /// Node `id`.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.0 as usize - 1]
    }

    /// Edge `id`.
    pub fn edge(&self, id: EdgeId) -> &Edge {
        &self.edges[id.index()]
    }

    /// The edge from `a` to `b`, if they are adjacent.
    pub fn edge_between(&self, a: NodeId, b: NodeId) -> Option<EdgeId> {
        self.edges
            .iter()
            .find(|e| e.from == a && e.to == b)
            .map(|e| e.id)
    }

    /// Nodes adjacent to `n`, in ascending id order.
    pub fn neighbours(&self, n: NodeId) -> Vec<NodeId> {
        let mut v: Vec<NodeId> = LINKS
            .iter()
            .filter_map(|&(a, b)| {
                if NodeId(a) == n {
                    Some(NodeId(b))
                } else if NodeId(b) == n {
                    Some(NodeId(a))
                } else {
                    None
                }
            })
            .collect();
        v.sort();
        v
    }

    /// Whether `n` is a source/sink.
    pub fn is_boundary(&self, n: NodeId) -> bool {
        self.node(n).kind == NodeKind::Boundary
    }

    /// The movement of a vehicle going `from → via → to` at `via`.
    /// Panics on a U-turn (the testbed has none).
    pub fn turn(&self, from: NodeId, via: NodeId, to: NodeId) -> Turn {
        let (a, b, c) = (self.node(from), self.node(via), self.node(to));
        let (ix, iy) = (b.x - a.x, b.y - a.y);
        let (ox, oy) = (c.x - b.x, c.y - b.y);
        let cross = ix * oy - iy * ox;
        let dot = ix * ox + iy * oy;
        let eps = 1e-9 * (ix.hypot(iy) * ox.hypot(oy)).max(1.0);
        if cross > eps {
            Turn::Left
        } else if cross < -eps {
            Turn::Right
        } else {
            assert!(dot > 0.0, "U-turn {from:?} -> {via:?} -> {to:?}");
            Turn::Through
        }
    }

    /// The incoming edge of node 9 for an approach (N: 6→9, E: 10→9, S: 12→9, W: 8→9).
    pub fn approach_edge(&self, a: Approach) -> EdgeId {
        let from = match a {
            Approach::N => 6,
            Approach::E => 10,
            Approach::S => 12,
            Approach::W => 8,
        };
        self.edge_between(NodeId(from), CONTROLLED_NODE)
            .expect("approach edge")
    }

    /// The outgoing edge of node 9 toward the side `a` (N: 9→6, E: 9→10, …).
    pub fn exit_edge(&self, a: Approach) -> EdgeId {
        let to = match a {
            Approach::N => 6,
            Approach::E => 10,
            Approach::S => 12,
            Approach::W => 8,
        };
        self.edge_between(CONTROLLED_NODE, NodeId(to))
            .expect("exit edge")
    }

    /// The approach an edge into node 9 is, if it is one.
    pub fn approach_of(&self, e: EdgeId) -> Option<Approach> {
        Approach::ALL
            .into_iter()
            .find(|&a| self.approach_edge(a) == e)
    }

    /// The connections leaving edge `e`.
    pub fn connections_from(&self, e: EdgeId) -> impl Iterator<Item = &Connection> {
        self.connections.iter().filter(move |c| c.from_edge == e)
    }

    /// The compass side of `to` as seen from `from` (N when it lies north, …).
    pub fn side(&self, from: NodeId, to: NodeId) -> Approach {
        let (a, b) = (self.node(from), self.node(to));
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        if dy.abs() >= dx.abs() {
            if dy > 0.0 {
                Approach::N
            } else {
                Approach::S
            }
        } else if dx > 0.0 {
            Approach::E
        } else {
            Approach::W
        }
    }

    /// Length of a pedestrian crossing over the road of approach `a` at node 9: all
    /// its lanes, in and out (SPEC §4): 6 × 3.5 = 21 m on the testbed.
    pub fn crossing_length_m(&self, a: Approach) -> f64 {
        let lanes =
            self.edge(self.approach_edge(a)).lanes.len() + self.edge(self.exit_edge(a)).lanes.len();
        lanes as f64 * self.config.lane_width_m
    }

    /// The edges of a node route (consecutive nodes must be adjacent).
    pub fn route_edges(&self, nodes: &[NodeId]) -> Option<Vec<EdgeId>> {
        nodes
            .windows(2)
            .map(|w| self.edge_between(w[0], w[1]))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_of_the_paper_network() {
        let tb = Testbed::paper();
        assert_eq!(tb.nodes.len(), 13);
        assert_eq!(tb.edges.len(), 32);
        assert_eq!(
            tb.neighbours(NodeId(9)),
            vec![NodeId(6), NodeId(8), NodeId(10), NodeId(12)]
        );
        assert_eq!(tb.neighbours(NodeId(1)), vec![NodeId(6)]);
        for a in Approach::ALL {
            let e = tb.edge(tb.approach_edge(a));
            assert_eq!(e.lanes.len(), 4);
            assert!(e.lanes[0].right && !e.lanes[0].through && !e.lanes[0].left);
            assert!(e.lanes[1].through && e.lanes[2].through && !e.lanes[1].left);
            assert!(e.lanes[3].left && !e.lanes[3].through);
            assert_eq!(tb.approach_of(e.id), Some(a));
            assert_eq!(tb.edge(tb.exit_edge(a)).lanes.len(), 2);
        }
        assert_eq!(tb.edge(tb.approach_edge(Approach::N)).name, "6to9");
        // All other edges have 2 lanes; arterials outrank the ring roads.
        let e = tb.edge(tb.edge_between(NodeId(5), NodeId(6)).unwrap());
        assert_eq!(e.lanes.len(), 2);
        assert_eq!(e.priority, 1);
        assert_eq!(
            tb.edge(tb.edge_between(NodeId(1), NodeId(6)).unwrap())
                .priority,
            3
        );
        assert!(tb.edges.iter().all(|e| e.speed_mps == 20.0));
        assert_eq!(tb.crossing_length_m(Approach::N), 21.0);
    }

    #[test]
    fn turns_and_node_9_connections() {
        let tb = Testbed::paper();
        // Heading south 6 → 9, then east to 10 is a left turn; west to 8 a right turn.
        assert_eq!(tb.turn(NodeId(6), NodeId(9), NodeId(10)), Turn::Left);
        assert_eq!(tb.turn(NodeId(6), NodeId(9), NodeId(8)), Turn::Right);
        assert_eq!(tb.turn(NodeId(6), NodeId(9), NodeId(12)), Turn::Through);
        let n = tb.approach_edge(Approach::N);
        let mut c: Vec<(u8, String, u8)> = tb
            .connections_from(n)
            .map(|c| (c.from_lane, tb.edge(c.to_edge).name.clone(), c.to_lane))
            .collect();
        c.sort();
        // lane 0 → right exit, lanes 1–2 → through exit, lane 3 → left exit (SPEC App. B).
        assert_eq!(
            c,
            vec![
                (0, "9to8".into(), 0),
                (1, "9to12".into(), 0),
                (2, "9to12".into(), 1),
                (3, "9to10".into(), 1)
            ]
        );
    }

    #[test]
    fn lengths_and_corner_lane_use() {
        let tb = Testbed::paper();
        // 6→9: at 6 the crossing road 5–6–7 is 14 m wide (7 m clearance); at 9 the
        // crossing road 8–9–10 is 21 m wide (10.5 m): 500 − 7 − 10.5 = 482.5.
        let e = tb.edge(tb.edge_between(NodeId(6), NodeId(9)).unwrap());
        assert!((e.length_m - 482.5).abs() < 1e-9);
        // 1→6 starts at a dead end: 500 − 0 − 10.5 (road 6–9 is 21 m wide).
        let e = tb.edge(tb.edge_between(NodeId(1), NodeId(6)).unwrap());
        assert!((e.length_m - 489.5).abs() < 1e-9);
        // 6→5 ends at corner 5 where the only movement is a left turn (heading west,
        // then south to 8): both lanes carry it.
        let e = tb.edge(tb.edge_between(NodeId(6), NodeId(5)).unwrap());
        assert!(e.lanes.iter().all(|u| u.left && !u.right && !u.through));
        // Every edge that is not into a sink has a connection from every lane.
        for e in &tb.edges {
            if tb.is_boundary(e.to) {
                assert_eq!(tb.connections_from(e.id).count(), 0);
                continue;
            }
            for l in 0..e.lanes.len() as u8 {
                assert!(
                    tb.connections_from(e.id).any(|c| c.from_lane == l),
                    "{} lane {l}",
                    e.name
                );
            }
        }
    }
}
