//! The static network model: what a `.net.xml` says, with typed indices.

use serde::Serialize;
use std::collections::HashMap;

macro_rules! index {
    ($(#[$m:meta])* $name:ident) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
        pub struct $name(pub u32);
        impl $name {
            /// As a `usize` index.
            pub fn ix(self) -> usize {
                self.0 as usize
            }
        }
    };
}

index!(
    /// An edge of [`Network::edges`].
    EdgeIdx
);
index!(
    /// A lane of [`Network::lanes`].
    LaneIdx
);
index!(
    /// A junction of [`Network::junctions`].
    JunctionIdx
);
index!(
    /// A connection of [`Network::connections`].
    ConnIdx
);
index!(
    /// A traffic-light program of [`Network::tls`].
    TlsIdx
);

/// What an edge is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum EdgeFunction {
    /// A road.
    Normal,
    /// Inside a junction (id starts with `:`).
    Internal,
    /// A connector of a district.
    Connector,
}

/// A directed road between two junctions, or a junction's internal edge.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Edge {
    /// SUMO id.
    pub id: String,
    /// Junction it leaves (none for internal edges).
    pub from: Option<JunctionIdx>,
    /// Junction it enters.
    pub to: Option<JunctionIdx>,
    /// SUMO priority (higher has right of way at priority junctions).
    pub priority: i32,
    /// Normal, internal or connector.
    pub function: EdgeFunction,
    /// Its lanes, by index (0 = rightmost).
    pub lanes: Vec<LaneIdx>,
}

/// One lane.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lane {
    /// SUMO id (`edge_index`).
    pub id: String,
    /// Its edge.
    pub edge: EdgeIdx,
    /// Index on the edge (0 = rightmost).
    pub index: usize,
    /// Length (m).
    pub length: f64,
    /// Speed limit (m/s).
    pub speed: f64,
    /// Centre line, net coordinates (m).
    pub shape: Vec<[f64; 2]>,
    /// `allow` vClasses (empty: all not disallowed).
    pub allow: Vec<String>,
    /// `disallow` vClasses.
    pub disallow: Vec<String>,
}

impl Lane {
    /// Compass bearing of travel on the last shape segment (degrees, 0 = north,
    /// clockwise): `atan2(dx, dy)`.
    pub fn end_bearing_deg(&self) -> f64 {
        let n = self.shape.len();
        if n < 2 {
            return 0.0;
        }
        let (a, b) = (self.shape[n - 2], self.shape[n - 1]);
        let d = (b[0] - a[0]).atan2(b[1] - a[1]).to_degrees();
        (d + 360.0) % 360.0
    }

    /// Whether a vehicle of class `vclass` may use it.
    pub fn allows(&self, vclass: &str) -> bool {
        if !self.allow.is_empty() {
            return self.allow.iter().any(|c| c == vclass || c == "all");
        }
        !self.disallow.iter().any(|c| c == vclass || c == "all")
    }
}

/// A junction's type, as SUMO names it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JunctionKind {
    /// `priority`.
    Priority,
    /// `priority_stop`.
    PriorityStop,
    /// `traffic_light`.
    TrafficLight,
    /// `traffic_light_right_on_red`.
    TrafficLightRightOnRed,
    /// `traffic_light_unregulated`.
    TrafficLightUnregulated,
    /// `right_before_left`.
    RightBeforeLeft,
    /// `left_before_right`.
    LeftBeforeRight,
    /// `allway_stop`.
    AllwayStop,
    /// `zipper`.
    Zipper,
    /// `dead_end`.
    DeadEnd,
    /// `internal` (an internal junction, where left turns wait).
    Internal,
    /// `unregulated`.
    Unregulated,
    /// `district`.
    District,
    /// Any other type (`rail_signal`, …), named.
    Other(String),
}

impl JunctionKind {
    /// From SUMO's name.
    pub fn parse(s: &str) -> Self {
        match s {
            "priority" => Self::Priority,
            "priority_stop" => Self::PriorityStop,
            "traffic_light" => Self::TrafficLight,
            "traffic_light_right_on_red" => Self::TrafficLightRightOnRed,
            "traffic_light_unregulated" => Self::TrafficLightUnregulated,
            "right_before_left" => Self::RightBeforeLeft,
            "left_before_right" => Self::LeftBeforeRight,
            "allway_stop" => Self::AllwayStop,
            "zipper" => Self::Zipper,
            "dead_end" => Self::DeadEnd,
            "internal" => Self::Internal,
            "unregulated" => Self::Unregulated,
            "district" => Self::District,
            other => Self::Other(other.to_string()),
        }
    }
}

/// One `<request>` row of a junction: which links link `index` must yield to
/// (`response`) and conflicts with (`foes`), indexed by link (SUMO writes the bit of
/// link 0 last; here `response[j]` is link j's bit).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Request {
    /// The link (junction-local index).
    pub index: usize,
    /// Links this one must yield to.
    pub response: Vec<bool>,
    /// Links it conflicts with.
    pub foes: Vec<bool>,
    /// Whether it has an internal junction (vehicles may wait inside).
    pub cont: bool,
}

/// A junction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Junction {
    /// SUMO id.
    pub id: String,
    /// Type.
    pub kind: JunctionKind,
    /// Position (m).
    pub x: f64,
    /// Position (m).
    pub y: f64,
    /// Incoming lanes.
    pub inc_lanes: Vec<LaneIdx>,
    /// Internal lanes.
    pub int_lanes: Vec<LaneIdx>,
    /// Right-of-way rows, by link index.
    pub requests: Vec<Request>,
}

/// A connection: a lane-to-lane movement across a junction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Connection {
    /// Lane it leaves.
    pub from: LaneIdx,
    /// Lane it enters.
    pub to: LaneIdx,
    /// The first internal lane it drives through.
    pub via: Option<LaneIdx>,
    /// The traffic light controlling it.
    pub tl: Option<TlsIdx>,
    /// Its index in that traffic light's state string.
    pub link_index: Option<usize>,
    /// Direction: `s`, `l`, `r`, `L`, `R`, `t` (turnaround), `invalid`.
    pub dir: String,
    /// State in the net file (`M`, `m`, `o`, `O`, `=`, …).
    pub state: String,
}

impl Connection {
    /// Whether it goes from a normal edge to a normal edge (not within a junction).
    pub fn is_internal(&self, net: &Network) -> bool {
        net.edge_of(self.from).function == EdgeFunction::Internal
    }
}

/// One phase of a program.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TlPhase {
    /// Duration (s).
    pub duration: f64,
    /// One character per link: `G g y u r s o O`.
    pub state: String,
    /// Minimum duration (actuated programs).
    pub min_dur: Option<f64>,
    /// Maximum duration (actuated programs).
    pub max_dur: Option<f64>,
}

/// A traffic-light program (`tlLogic`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TlLogic {
    /// SUMO id.
    pub id: String,
    /// `static`, `actuated`, `delay_based`, …
    pub kind: String,
    /// Program id.
    pub program_id: String,
    /// Offset (s).
    pub offset: f64,
    /// Phases.
    pub phases: Vec<TlPhase>,
    /// Where it was defined (file:line), for messages.
    pub source: String,
}

impl TlLogic {
    /// An error at the element that defined it (its `source`).
    pub fn error(&self, message: impl Into<String>) -> crate::NetError {
        let (file, line) = self
            .source
            .rsplit_once(':')
            .map(|(f, l)| (f.to_string(), l.parse().unwrap_or(0)))
            .unwrap_or_default();
        crate::NetError::Parse {
            file,
            line,
            message: format!("<tlLogic> {}: {}", self.id, message.into()),
        }
    }

    /// Number of links its states cover.
    pub fn links(&self) -> usize {
        self.phases.first().map_or(0, |p| p.state.chars().count())
    }
}

/// A whole network.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Network {
    /// Edges, normal and internal.
    pub edges: Vec<Edge>,
    /// Lanes.
    pub lanes: Vec<Lane>,
    /// Junctions.
    pub junctions: Vec<Junction>,
    /// Connections, normal and internal.
    pub connections: Vec<Connection>,
    /// Traffic-light programs (one per id: a later one replaces an earlier one).
    pub tls: Vec<TlLogic>,
    #[serde(skip)]
    edge_ids: HashMap<String, EdgeIdx>,
    #[serde(skip)]
    lane_ids: HashMap<String, LaneIdx>,
    #[serde(skip)]
    junction_ids: HashMap<String, JunctionIdx>,
    #[serde(skip)]
    tls_ids: HashMap<String, TlsIdx>,
}

impl Network {
    /// An edge by id.
    pub fn edge(&self, id: &str) -> Option<EdgeIdx> {
        self.edge_ids.get(id).copied()
    }
    /// A lane by id.
    pub fn lane(&self, id: &str) -> Option<LaneIdx> {
        self.lane_ids.get(id).copied()
    }
    /// A junction by id.
    pub fn junction(&self, id: &str) -> Option<JunctionIdx> {
        self.junction_ids.get(id).copied()
    }
    /// A traffic light by id.
    pub fn tl(&self, id: &str) -> Option<TlsIdx> {
        self.tls_ids.get(id).copied()
    }
    /// The edge of a lane.
    pub fn edge_of(&self, l: LaneIdx) -> &Edge {
        &self.edges[self.lanes[l.ix()].edge.ix()]
    }

    pub(crate) fn add_edge(&mut self, e: Edge) -> EdgeIdx {
        let i = EdgeIdx(self.edges.len() as u32);
        self.edge_ids.insert(e.id.clone(), i);
        self.edges.push(e);
        i
    }
    pub(crate) fn add_lane(&mut self, l: Lane) -> LaneIdx {
        let i = LaneIdx(self.lanes.len() as u32);
        self.lane_ids.insert(l.id.clone(), i);
        self.lanes.push(l);
        i
    }
    pub(crate) fn add_junction(&mut self, j: Junction) -> JunctionIdx {
        let i = JunctionIdx(self.junctions.len() as u32);
        self.junction_ids.insert(j.id.clone(), i);
        self.junctions.push(j);
        i
    }

    /// Adds a program, replacing one of the same id (as a program loaded later does in
    /// SUMO).
    pub fn put_tl(&mut self, t: TlLogic) -> TlsIdx {
        if let Some(&i) = self.tls_ids.get(&t.id) {
            self.tls[i.ix()] = t;
            return i;
        }
        let i = TlsIdx(self.tls.len() as u32);
        self.tls_ids.insert(t.id.clone(), i);
        self.tls.push(t);
        i
    }

    /// The connections of traffic light `t`, by link index (a link index may be shared
    /// by several connections).
    pub fn tl_links(&self, t: TlsIdx) -> Vec<Vec<ConnIdx>> {
        let n = self.tls[t.ix()].links();
        let mut v = vec![Vec::new(); n];
        for (i, c) in self.connections.iter().enumerate() {
            if c.tl == Some(t) {
                if let Some(k) = c.link_index {
                    if k < n {
                        v[k].push(ConnIdx(i as u32));
                    }
                }
            }
        }
        v
    }

    /// Connections leaving each lane (normal and internal), by lane.
    pub fn outgoing(&self) -> Vec<Vec<ConnIdx>> {
        let mut v = vec![Vec::new(); self.lanes.len()];
        for (i, c) in self.connections.iter().enumerate() {
            v[c.from.ix()].push(ConnIdx(i as u32));
        }
        v
    }
}
