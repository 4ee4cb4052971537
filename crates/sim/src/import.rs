//! The simulated network of any SUMO `.net.xml` (NETWORKS.md §7), built from
//! `vclight_net`'s model instead of the testbed's geometry.
//!
//! - **Lanes**: every normal lane with SUMO's own length and speed (edges in file
//!   order, lanes by index); `vclight_net` edges that are not roads (internal,
//!   connectors) get no lane of their own, and neither do lanes that no vehicle class
//!   of the native backend (passenger, truck, bus, delivery) may use (sidewalks,
//!   bicycle lanes: `allow`/`disallow`), nor edges made only of such lanes. The others
//!   record which of those classes may use them (a bus lane: buses only). A lane's
//!   index counts the edge's drivable lanes.
//! - **Links**: every connection from a normal lane to a normal lane. Its path across
//!   the junction is the chain of internal lanes SUMO built (`via`, then the internal
//!   connections after it), as one internal lane of the chain's total length at the
//!   first internal lane's speed. Where a chain passes an internal junction (`cont`:
//!   SUMO lets left turns wait inside the junction), the link records where
//!   ([`Cont::at_m`]: the first internal lane's length) and the links it yields to
//!   there, those through the internal junction's lanes; the engine uses them with
//!   `SimConfig::internal_junctions` (see `docs/native.md`).
//! - **Conflicts** come from each junction's `<request>` rows: `foes` says which links
//!   cross or merge (merge: both end on the same lane), `response` which ones a link
//!   yields to. A junction's link index is SUMO's: its incoming lanes in `incLanes`
//!   order, each lane's connections in file order (checked against the traffic lights'
//!   `linkIndex` by the tests).
//! - **Control**: a link with a traffic light reads slot `offset(tl) + linkIndex` of
//!   the engine's signal vector ([`Imported::tls`]); the others follow their
//!   junction's `response` (priority, right_before_left, priority_stop — the stop is
//!   not modelled —, unregulated and traffic_light_unregulated: no yielding).
//!
//! Junction types whose rule the native model does not have yet (allway_stop, zipper,
//! left_before_right, traffic_light_right_on_red, rail signals, …) are refused naming
//! the junction, so nothing runs under a rule it does not follow.

use crate::network::{
    class, ConflictKind, Cont, Control, Foe, Lane, LaneIdx, Link, LinkIdx, Network,
};
use std::collections::HashMap;
use vclight_core::junction::Turn;
use vclight_core::testbed::EdgeId;
use vclight_net::{EdgeFunction, JunctionKind, Network as NetModel};

/// How an imported network maps back onto the file's ids.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The simulated edge of each of the model's edges (`None` for internal ones).
    pub edge: Vec<Option<EdgeId>>,
    /// The model's edge of each simulated edge.
    pub edge_of: Vec<vclight_net::EdgeIdx>,
    /// The simulated lane of each of the model's lanes (`None` for internal ones).
    pub lane: Vec<Option<LaneIdx>>,
    /// Per traffic-light program of the model (by `TlsIdx`): its first slot in the
    /// engine's signal vector and its number of links.
    pub tls: Vec<(usize, usize)>,
    /// Length of the signal vector.
    pub signals: usize,
    /// Per junction of the model, the simulated link of each of its request indices
    /// (`None` where SUMO's link is not a road-to-road connection).
    pub junction_links: Vec<Vec<Option<LinkIdx>>>,
}

/// Why a network cannot be simulated natively.
fn refuse(net: &NetModel, j: usize, what: &str) -> String {
    format!(
        "junction {} ({what}): the native backend does not model this junction type yet; use --backend sumo",
        net.junctions[j].id
    )
}

/// The native vehicle classes ([`class`] bits) that may use `lane` (0: none, a
/// sidewalk or a bicycle lane).
fn classes_of(lane: &vclight_net::Lane) -> u8 {
    class::NAMES
        .iter()
        .filter(|(c, _)| lane.allows(c))
        .fold(0, |m, &(_, b)| m | b)
}

fn turn_of(dir: &str) -> Turn {
    match dir {
        "r" | "R" => Turn::Right,
        "l" | "L" | "t" => Turn::Left,
        _ => Turn::Through,
    }
}

impl Network {
    /// The simulated network of a SUMO network model, and how it maps back.
    pub fn from_net(net: &NetModel) -> Result<(Network, Imported), String> {
        let mut imp = Imported {
            edge: vec![None; net.edges.len()],
            edge_of: Vec::new(),
            lane: vec![None; net.lanes.len()],
            tls: Vec::new(),
            signals: 0,
            junction_links: Vec::new(),
        };
        for t in &net.tls {
            imp.tls.push((imp.signals, t.links()));
            imp.signals += t.links();
        }
        let mut lanes = Vec::new();
        let mut edge_lanes = Vec::new();
        for (ei, e) in net.edges.iter().enumerate() {
            if e.function != EdgeFunction::Normal {
                continue;
            }
            if e.lanes.iter().all(|l| classes_of(&net.lanes[l.ix()]) == 0) {
                // A footpath or cycle path: not part of the road network.
                continue;
            }
            if imp.edge_of.len() >= u16::MAX as usize {
                return Err(format!(
                    "{} edges: the native backend takes at most {}",
                    net.edges.len(),
                    u16::MAX
                ));
            }
            let id = EdgeId(imp.edge_of.len() as u16);
            imp.edge[ei] = Some(id);
            imp.edge_of.push(vclight_net::EdgeIdx(ei as u32));
            let mut mine = Vec::new();
            for &l in &e.lanes {
                let lane = &net.lanes[l.ix()];
                let classes = classes_of(lane);
                if classes == 0 {
                    // A sidewalk, a bicycle lane: no vehicle of the native backend may
                    // drive there, so it is no lane to insert on or change to.
                    continue;
                }
                let idx = lanes.len() as LaneIdx;
                imp.lane[l.ix()] = Some(idx);
                // The index among the edge's drivable lanes, right to left: what the
                // lane changer counts neighbours by.
                let index = mine.len().min(u8::MAX as usize) as u8;
                mine.push(idx);
                lanes.push(Lane {
                    edge: id,
                    index,
                    length: lane.length.max(0.1),
                    speed: lane.speed,
                    internal: None,
                    node9_incoming: None,
                    node9_exit: None,
                    classes,
                });
            }
            edge_lanes.push(mine);
        }
        let n_normal = lanes.len();
        let outgoing = net.outgoing();
        // The internal path of a connection: its via lane, then the internal
        // connections after it, up to the normal lane it ends on.
        let path = |c: &vclight_net::Connection| -> (f64, f64, Vec<vclight_net::LaneIdx>) {
            let Some(mut l) = c.via else {
                return (0.1, net.lanes[c.from.ix()].speed, Vec::new());
            };
            let speed = net.lanes[l.ix()].speed;
            let mut length = 0.0;
            let mut chain = Vec::new();
            for _ in 0..8 {
                length += net.lanes[l.ix()].length;
                chain.push(l);
                let next = outgoing[l.ix()]
                    .iter()
                    .map(|k| &net.connections[k.ix()])
                    .find(|k| net.edge_of(k.from).function == EdgeFunction::Internal);
                match next.and_then(|k| k.via) {
                    Some(v) => l = v,
                    None => break,
                }
            }
            (length.max(0.1), speed, chain)
        };
        // Per link, the internal lanes of its path.
        let mut chains: Vec<Vec<vclight_net::LaneIdx>> = Vec::new();
        let mut links: Vec<Link> = Vec::new();
        let mut lane_links = vec![Vec::new(); n_normal];
        let mut edge_incoming_links = vec![Vec::new(); imp.edge_of.len()];
        // Per junction, the simulated link of each junction-local index.
        let mut local: Vec<Vec<Option<LinkIdx>>> = Vec::with_capacity(net.junctions.len());
        for (ji, j) in net.junctions.iter().enumerate() {
            let mut mine: Vec<Option<LinkIdx>> = Vec::new();
            if j.kind == JunctionKind::Internal {
                // An internal junction lists the lanes whose vehicles a waiting left
                // turn watches, not links of its own.
                local.push(mine);
                continue;
            }
            let supported = match &j.kind {
                JunctionKind::Priority
                | JunctionKind::PriorityStop
                | JunctionKind::RightBeforeLeft
                | JunctionKind::Unregulated
                | JunctionKind::TrafficLight
                | JunctionKind::TrafficLightUnregulated
                | JunctionKind::DeadEnd
                | JunctionKind::Internal
                | JunctionKind::District => None,
                JunctionKind::AllwayStop => Some("allway_stop".to_string()),
                JunctionKind::Zipper => Some("zipper".to_string()),
                JunctionKind::LeftBeforeRight => Some("left_before_right".to_string()),
                JunctionKind::TrafficLightRightOnRed => {
                    Some("traffic_light_right_on_red".to_string())
                }
                JunctionKind::Other(k) => Some(k.clone()),
            };
            let has_links = j.inc_lanes.iter().any(|l| !outgoing[l.ix()].is_empty());
            if let (Some(kind), true) = (supported, has_links) {
                return Err(refuse(net, ji, &kind));
            }
            for &inc in &j.inc_lanes {
                if net.edge_of(inc).function != EdgeFunction::Normal {
                    continue;
                }
                for &ck in &outgoing[inc.ix()] {
                    let c = &net.connections[ck.ix()];
                    let (Some(from), Some(to)) = (imp.lane[c.from.ix()], imp.lane[c.to.ix()])
                    else {
                        mine.push(None);
                        continue;
                    };
                    let control = match (c.tl, c.link_index) {
                        (Some(t), Some(k)) => {
                            let (off, n) = imp.tls[t.ix()];
                            if k >= n {
                                return Err(format!(
                                    "connection {} → {}: linkIndex {k} beyond the {n} links of traffic light {}",
                                    net.lanes[c.from.ix()].id,
                                    net.lanes[c.to.ix()].id,
                                    net.tls[t.ix()].id
                                ));
                            }
                            Control::Signal((off + k) as u32)
                        }
                        _ => Control::Priority(true),
                    };
                    let (length, speed, chain) = path(c);
                    chains.push(chain);
                    let link = links.len() as LinkIdx;
                    let via = lanes.len() as LaneIdx;
                    let from_edge = lanes[from as usize].edge;
                    let to_edge = lanes[to as usize].edge;
                    lanes.push(Lane {
                        edge: from_edge,
                        index: 0,
                        length,
                        speed,
                        internal: Some(link),
                        node9_incoming: None,
                        node9_exit: None,
                        // The lane it enters says who may take the link.
                        classes: class::ALL,
                    });
                    lane_links[from as usize].push(link);
                    edge_incoming_links[to_edge.index()].push(link);
                    links.push(Link {
                        node: ji as u32,
                        from_lane: from,
                        via,
                        to_edge,
                        to_lane: to,
                        turn: turn_of(&c.dir),
                        control,
                        foes: Vec::new(),
                        cont: None,
                    });
                    mine.push(Some(link));
                }
            }
            local.push(mine);
        }
        // Conflicts and yielding from the requests.
        for (ji, j) in net.junctions.iter().enumerate() {
            let mine = &local[ji];
            let signalised = mine
                .iter()
                .flatten()
                .any(|&l| matches!(links[l as usize].control, Control::Signal(_)));
            let unregulated = matches!(
                j.kind,
                JunctionKind::Unregulated | JunctionKind::TrafficLightUnregulated
            );
            for r in &j.requests {
                let Some(Some(li)) = mine.get(r.index).copied() else {
                    continue;
                };
                let mut foes = Vec::new();
                for (k, &is_foe) in r.foes.iter().enumerate() {
                    let Some(Some(lj)) = mine.get(k).copied() else {
                        continue;
                    };
                    if !is_foe || lj == li || unregulated {
                        continue;
                    }
                    let kind = if links[li as usize].to_lane == links[lj as usize].to_lane {
                        ConflictKind::Merge
                    } else {
                        ConflictKind::Cross
                    };
                    let yields = !signalised && r.response.get(k).copied().unwrap_or(false);
                    foes.push(Foe {
                        link: lj,
                        kind,
                        yields,
                    });
                }
                let major = !foes.iter().any(|f| f.yields);
                let lk = &mut links[li as usize];
                lk.foes = foes;
                if let Control::Priority(_) = lk.control {
                    lk.control = Control::Priority(major);
                }
            }
        }
        // Internal junctions: a `cont` link's path waits where its second internal lane
        // starts (SUMO names the internal junction after that lane), for the links
        // through the junction's internal lanes.
        let mut through: HashMap<vclight_net::LaneIdx, Vec<LinkIdx>> = HashMap::new();
        for (k, ch) in chains.iter().enumerate() {
            for &l in ch {
                through.entry(l).or_default().push(k as LinkIdx);
            }
        }
        for (ji, j) in net.junctions.iter().enumerate() {
            for r in j.requests.iter().filter(|r| r.cont) {
                let Some(Some(li)) = local[ji].get(r.index).copied() else {
                    continue;
                };
                let ch = &chains[li as usize];
                let Some(&second) = ch.get(1) else {
                    continue;
                };
                let Some(ij) = net.junction(&net.lanes[second.ix()].id) else {
                    continue;
                };
                let ij = &net.junctions[ij.ix()];
                let mut foes: Vec<LinkIdx> = ij
                    .int_lanes
                    .iter()
                    .filter_map(|l| through.get(l))
                    .flatten()
                    .copied()
                    .filter(|&f| f != li)
                    .collect();
                foes.sort_unstable();
                foes.dedup();
                let after = polyline(net, &ch[1..]);
                let crossings = foes
                    .iter()
                    .map(|&f| first_crossing(&after, &polyline(net, &chains[f as usize])))
                    .collect();
                links[li as usize].cont = Some(Cont {
                    at_m: net.lanes[ch[0].ix()].length,
                    foes,
                    crossings,
                });
            }
        }
        let net = Network {
            lanes,
            links,
            edge_lanes,
            edge_incoming_links,
            lane_links,
            node9_incoming: [u32::MAX; vclight_core::junction::N_INCOMING_LANES],
            node9_exit: [u32::MAX; 8],
            signals: imp.signals,
            testbed: false,
        };
        imp.junction_links = local;
        Ok((net, imp))
    }
}

/// The centre line of a chain of lanes as points with their distance along the chain,
/// each lane's shape stretched to its own length (positions on a lane are in its
/// `length`, which may differ from its shape's).
fn polyline(net: &vclight_net::Network, chain: &[vclight_net::LaneIdx]) -> Vec<([f64; 2], f64)> {
    let mut out: Vec<([f64; 2], f64)> = Vec::new();
    let mut start = 0.0;
    for &l in chain {
        let lane = &net.lanes[l.ix()];
        let seg = |a: [f64; 2], b: [f64; 2]| ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let shape_len: f64 = lane.shape.windows(2).map(|w| seg(w[0], w[1])).sum();
        let scale = if shape_len > 0.0 {
            lane.length / shape_len
        } else {
            0.0
        };
        let mut at = 0.0;
        for (k, &p) in lane.shape.iter().enumerate() {
            if k > 0 {
                at += seg(lane.shape[k - 1], p) * scale;
            }
            out.push((p, start + at));
        }
        start += lane.length;
    }
    out
}

/// Where polyline `b` first crosses polyline `a` (in `a`'s order), as the distance
/// along `b`; `None` where they do not cross.
fn first_crossing(a: &[([f64; 2], f64)], b: &[([f64; 2], f64)]) -> Option<f64> {
    let mut best: Option<(f64, f64)> = None;
    for sa in a.windows(2) {
        for sb in b.windows(2) {
            let ((p, pd), (q, qd)) = (sa[0], sa[1]);
            let ((r, rd), (s, sd)) = (sb[0], sb[1]);
            let d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0]);
            if d.abs() < 1e-12 {
                continue;
            }
            let t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d;
            let u = ((r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0])) / d;
            if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
                let along_a = pd + t * (qd - pd);
                if best.is_none_or(|(x, _)| along_a < x) {
                    best = Some((along_a, rd + u * (sd - rd)));
                }
            }
        }
    }
    best.map(|(_, along_b)| along_b)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::network::ROUTE_LOOKAHEAD;
    use std::path::PathBuf;
    use vclight_net::Scenario;

    /// The T junction's network model with lanes' attributes added: each `(lane id,
    /// attribute)` gives that lane, say, `allow="bus"` (lane permissions by hand).
    pub(crate) fn tjunction_with(extra: &[(&str, &str)]) -> NetModel {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/tjunction/tjunction.net.xml");
        let mut text = std::fs::read_to_string(&p).unwrap();
        for (id, attr) in extra {
            let index = id.rsplit('_').next().unwrap();
            let tag = format!(r#"<lane id="{id}" index="{index}""#);
            assert!(text.contains(&tag), "no lane {id}");
            text = text.replace(&tag, &format!("{tag} {attr}"));
        }
        vclight_net::netxml::parse(&p, &text).unwrap()
    }

    fn scenario(name: &str) -> Scenario {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios")
            .join(name)
            .join(format!("{name}.net.xml"));
        Scenario::load(&p).unwrap()
    }

    const ALL: [&str; 7] = [
        "tjunction",
        "grid4",
        "spider",
        "rand",
        "arterial",
        "testbed",
        "testbed9",
    ];

    /// Where a lane splits into a turn bay, a vehicle takes the link whose target lane
    /// leads on along its route. grid4's `A3B3_0` has two links to `A3B3.150.00`
    /// (`toLane` 0 and 1, in that file order); from that bay, lane 0 leads straight to
    /// `B3C3` (and right to `B3B2`) and lane 1 left to `B3top1` (the net's
    /// `<connection from="A3B3.150.00" … fromLane="1" … dir="l"/>`). So a left turner
    /// takes the second link, a through vehicle the first, and a vehicle whose route
    /// ends on the bay edge the first (file order among equals).
    #[test]
    fn a_vehicle_takes_the_bay_lane_its_route_continues_from() {
        let s = scenario("grid4");
        let (sim, imp) = Network::from_net(&s.net).unwrap();
        let edge = |id: &str| imp.edge[s.net.edge(id).unwrap().ix()].unwrap();
        let lane = |id: &str| imp.lane[s.net.lane(id).unwrap().ix()].unwrap();
        let target = |rest: &[&str]| {
            let rest: Vec<EdgeId> = rest.iter().map(|e| edge(e)).collect();
            let link = sim.route_link(lane("A3B3_0"), &rest, class::ALL).unwrap();
            sim.links[link as usize].to_lane
        };
        assert_eq!(target(&["A3B3.150.00", "B3top1"]), lane("A3B3.150.00_1"));
        assert_eq!(target(&["A3B3.150.00", "B3C3"]), lane("A3B3.150.00_0"));
        assert_eq!(target(&["A3B3.150.00", "B3B2"]), lane("A3B3.150.00_0"));
        assert_eq!(target(&["A3B3.150.00"]), lane("A3B3.150.00_0"));
        // The first link in file order is the one a plain lookup gives.
        let first = sim.link_to(lane("A3B3_0"), edge("A3B3.150.00")).unwrap();
        assert_eq!(sim.links[first as usize].to_lane, lane("A3B3.150.00_0"));
        // How far each bay lane leads a left turner: lane 1 one more step than lane 0.
        let rest = [edge("B3top1")];
        let r0 = sim.reach(lane("A3B3.150.00_0"), &rest, ROUTE_LOOKAHEAD, class::ALL);
        let r1 = sim.reach(lane("A3B3.150.00_1"), &rest, ROUTE_LOOKAHEAD, class::ALL);
        assert_eq!((r0.steps, r1.steps), (0, 1));
        assert!((r0.metres - 37.2).abs() < 1e-9, "the bay's own length");
    }

    /// Lanes no native vehicle class may use are left out: with EC_0 a sidewalk
    /// (`allow="pedestrian"`), EC keeps one lane, EC_1, now the edge's lane 0 for the
    /// lane changer, and only its links; SC, all sidewalk, is no edge at all. The other
    /// links keep their junction indices.
    #[test]
    fn lanes_no_vehicle_may_use_are_left_out() {
        let (full, full_imp) = Network::from_net(&tjunction_with(&[])).unwrap();
        let net = tjunction_with(&[
            ("EC_0", r#"allow="pedestrian""#),
            ("SC_0", r#"disallow="all""#),
        ]);
        let (sim, imp) = Network::from_net(&net).unwrap();
        let lane = |id: &str| imp.lane[net.lane(id).unwrap().ix()];
        assert_eq!(lane("EC_0"), None);
        assert_eq!(lane("SC_0"), None);
        assert_eq!(imp.edge[net.edge("SC").unwrap().ix()], None);
        let ec = imp.edge[net.edge("EC").unwrap().ix()].unwrap();
        let ec1 = lane("EC_1").unwrap();
        assert_eq!(sim.edge_lanes[ec.index()], vec![ec1]);
        assert_eq!(sim.lanes[ec1 as usize].index, 0);
        // EC_0's link to CW and SC's two are gone; every other one is still there.
        assert_eq!(sim.links.len(), full.links.len() - 3);
        let cw = imp.edge[net.edge("CW").unwrap().ix()].unwrap();
        assert!(sim.link_to(ec1, cw).is_some());
        let junction = |i: &Imported| {
            i.junction_links
                .iter()
                .map(|j| j.iter().filter(|l| l.is_some()).count())
                .sum::<usize>()
        };
        assert_eq!(junction(&imp), junction(&full_imp) - 3);
    }

    /// The junction-local order assumed here (incoming lanes in `incLanes` order, each
    /// lane's connections in file order) is SUMO's: at every traffic-light junction it
    /// gives each connection the request index that netconvert wrote as its
    /// `linkIndex`, and every road-to-road connection becomes one link.
    #[test]
    fn request_indices_are_sumos_link_indices() {
        for name in ALL {
            let s = scenario(name);
            let (sim, imp) = Network::from_net(&s.net).unwrap();
            let roads = s
                .net
                .connections
                .iter()
                .filter(|c| imp.lane[c.from.ix()].is_some() && imp.lane[c.to.ix()].is_some())
                .count();
            assert_eq!(sim.links.len(), roads, "{name}");
            let mut checked = 0;
            for c in &s.net.connections {
                let (Some(t), Some(k)) = (c.tl, c.link_index) else {
                    continue;
                };
                let Some(from) = imp.lane[c.from.ix()] else {
                    continue;
                };
                let j = sim
                    .links
                    .iter()
                    .find(|l| l.from_lane == from && Some(l.to_lane) == imp.lane[c.to.ix()])
                    .unwrap()
                    .node as usize;
                let link = imp.junction_links[j][k].expect("a road link");
                assert_eq!(
                    sim.links[link as usize].control,
                    Control::Signal((imp.tls[t.ix()].0 + k) as u32),
                    "{name}: {} → {}",
                    s.net.lanes[c.from.ix()].id,
                    s.net.lanes[c.to.ix()].id
                );
                checked += 1;
            }
            assert!(checked > 0, "{name}");
        }
    }

    /// SUMO's foe matrix is symmetric; read back to front it would not be.
    #[test]
    fn foes_are_mutual() {
        for name in ALL {
            let (sim, _) = Network::from_net(&scenario(name).net).unwrap();
            for (i, l) in sim.links.iter().enumerate() {
                for f in &l.foes {
                    let back = sim.links[f.link as usize]
                        .foes
                        .iter()
                        .find(|g| g.link as usize == i);
                    assert_eq!(
                        back.map(|g| g.kind),
                        Some(f.kind),
                        "{name}: {i} ↔ {}",
                        f.link
                    );
                    // Never both yield to each other.
                    assert!(
                        !(f.yields && back.unwrap().yields),
                        "{name}: {i} ↔ {}",
                        f.link
                    );
                }
            }
        }
    }

    /// The T junction's permitted left (EC_1 → CS_0, link 2), from the file: foes
    /// "11110000" are links 4–7 (the bit of link 0 is last); it merges with WC's right
    /// turn into CS_0 (link 5) and crosses the others; its path is `:C_2_0` (3.71 m)
    /// then, past the internal junction, `:C_8_0` (13.14 m): 16.85 m at `:C_2_0`'s
    /// 8.67 m/s. Right of way at a traffic light is the signals' (no static yields).
    #[test]
    fn the_t_junctions_left_turn_by_hand() {
        let s = scenario("tjunction");
        let (sim, imp) = Network::from_net(&s.net).unwrap();
        let j = s.net.junction("C").unwrap().ix();
        let left = imp.junction_links[j][2].unwrap() as usize;
        let l = &sim.links[left];
        let lane = |id: &str| imp.lane[s.net.lane(id).unwrap().ix()].unwrap();
        assert_eq!((l.from_lane, l.to_lane), (lane("EC_1"), lane("CS_0")));
        let foes: Vec<(usize, ConflictKind)> = l
            .foes
            .iter()
            .map(|f| {
                let k = imp.junction_links[j]
                    .iter()
                    .position(|&x| x == Some(f.link))
                    .unwrap();
                (k, f.kind)
            })
            .collect();
        assert_eq!(
            foes,
            vec![
                (4, ConflictKind::Cross),
                (5, ConflictKind::Merge),
                (6, ConflictKind::Cross),
                (7, ConflictKind::Cross)
            ]
        );
        assert!(l.foes.iter().all(|f| !f.yields));
        let via = &sim.lanes[l.via as usize];
        let file = |id: &str| s.net.lanes[s.net.lane(id).unwrap().ix()].length;
        assert!((via.length - (file(":C_2_0") + file(":C_8_0"))).abs() < 1e-9);
        assert!((via.length - 16.85).abs() < 1e-9, "{}", via.length);
        assert!((via.speed - 8.67).abs() < 1e-9, "{}", via.speed);
        assert_eq!(imp.signals, 8);
        // Its request row has cont="1": it waits at the internal junction `:C_8_0`,
        // 3.71 m in (`:C_2_0`'s end), for the paths through that junction's internal
        // lanes `:C_4_0 :C_5_0 :C_6_0 :C_6_1` — links 4, 5, 6 and 7. No other link of
        // the junction has one.
        let c = l.cont.as_ref().expect("an internal junction");
        assert!((c.at_m - 3.71).abs() < 1e-9, "{}", c.at_m);
        let at = |k: usize| imp.junction_links[j][k].unwrap();
        assert_eq!(c.foes, vec![at(4), at(5), at(6), at(7)]);
        for k in [0, 1, 3, 4, 5, 6, 7] {
            assert!(sim.links[at(k) as usize].cont.is_none(), "link {k}");
        }
        // Where each foe's path crosses the left turn's beyond the internal junction
        // (`:C_8_0`), along the foe's path, from the centre lines. By hand for WC's
        // straight paths, which run east along y = 295.20 (`:C_6_0`) and y = 298.40
        // (`:C_6_1`) from x = 292.80: `:C_8_0`'s segment (300.60, 298.60) → (298.95,
        // 294.85) meets y = 295.20 at x = 300.60 − 1.65 · 3.40 / 3.75 = 299.104, 6.304 m
        // along `:C_6_0`, and y = 298.40 at x = 300.60 − 1.65 · 0.20 / 3.75 = 300.512,
        // 7.712 m along `:C_6_1`. SC's left turn (`:C_4_0`) crosses it 7.885 m in, and
        // WC's right turn, which merges with it into CS_0, at their common end (9.03 m).
        let want = [7.885, 9.03, 6.304, 7.712];
        assert_eq!(c.crossings.len(), 4);
        for (k, (got, want)) in c.crossings.iter().zip(want).enumerate() {
            let got = got.unwrap_or_else(|| panic!("foe {k} crosses"));
            assert!((got - want).abs() < 2e-3, "foe {k}: {got} against {want}");
        }
    }

    /// A right turn that runs beside a left turn into the same edge does not cross it:
    /// testbed9's node 6, the left turn from `1to6_1` waits at the internal junction
    /// `:6_16_0` for `9to6`'s paths; its second internal lane crosses the straight
    /// paths `:6_9_0` and `:6_9_1` (10.152 and 12.254 m along them), not the right turn
    /// `:6_8_0` into `6to7_0`, which ends beside it on `6to7`.
    #[test]
    fn paths_side_by_side_do_not_cross() {
        let s = scenario("testbed9");
        let (sim, imp) = Network::from_net(&s.net).unwrap();
        let j = s.net.junction("6").unwrap().ix();
        let at = |k: usize| imp.junction_links[j][k].unwrap();
        let c = sim.links[at(3) as usize]
            .cont
            .as_ref()
            .expect("an internal junction");
        let crossing = |k: usize| c.crossings[c.foes.iter().position(|&f| f == at(k)).unwrap()];
        assert_eq!(crossing(8), None);
        assert!((crossing(9).unwrap() - 10.152).abs() < 2e-3);
        assert!((crossing(10).unwrap() - 12.254).abs() < 2e-3);
    }

    /// At priority and right-before-left junctions a link yields exactly where the
    /// file's `response` says so (the testbed's minor roads; `rand`'s right before
    /// left junctions join two roads, no conflicts), and is major where it yields to
    /// none.
    #[test]
    fn unsignalised_junctions_yield_as_the_file_says() {
        for (name, kind, some_minor) in [
            ("testbed", JunctionKind::Priority, true),
            ("rand", JunctionKind::RightBeforeLeft, false),
        ] {
            let s = scenario(name);
            let (sim, imp) = Network::from_net(&s.net).unwrap();
            let mut minor = 0;
            for (ji, j) in s.net.junctions.iter().enumerate() {
                if j.kind != kind {
                    continue;
                }
                for r in &j.requests {
                    let Some(Some(l)) = imp.junction_links[ji].get(r.index).copied() else {
                        continue;
                    };
                    let link = &sim.links[l as usize];
                    let yields = link.foes.iter().any(|f| f.yields);
                    let file = r.response.iter().enumerate().any(|(k, &b)| {
                        b && imp.junction_links[ji].get(k).copied().flatten().is_some()
                    });
                    assert_eq!(yields, file, "junction {} link {}", j.id, r.index);
                    assert_eq!(link.control, Control::Priority(!yields));
                    minor += usize::from(yields);
                }
            }
            assert_eq!(minor > 0, some_minor, "{name}");
        }
    }

    /// A junction type the native model has no rule for is refused, naming it.
    #[test]
    fn an_unmodelled_junction_type_is_named() {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/arterial/arterial.net.xml");
        let text = std::fs::read_to_string(&p).unwrap();
        let at = text.find("type=\"priority\"").unwrap();
        let id_start = text[..at].rfind("id=\"").unwrap() + 4;
        let id = &text[id_start..text[id_start..].find('"').unwrap() + id_start];
        let bad = format!("{}type=\"zipper\"{}", &text[..at], &text[at + 15..]);
        let dir = std::env::temp_dir().join(format!("vclight-import-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("zipper.net.xml");
        std::fs::write(&f, bad).unwrap();
        let s = Scenario::load(&f).unwrap();
        let err = Network::from_net(&s.net).unwrap_err();
        let _ = std::fs::remove_dir_all(&dir);
        assert!(err.contains(&format!("junction {id} (zipper)")), "{err}");
        assert!(err.contains("--backend sumo"), "{err}");
    }
}
