//! The paper's testbed as the native simulator runs it: its checked-in `.net.xml`
//! (`scenarios/testbed/testbed.net.xml`, netconvert's build of the export, the file the
//! SUMO backend runs) through the same import as every SUMO scenario
//! ([`crate::import`], NETWORKS §7), not a geometric builder of its own. So the
//! testbed's lanes, internal lanes, conflicts, yielding and internal junctions are
//! SUMO's, and its saturation behaves as SUMO's does.
//!
//! Three things make the imported network the testbed's:
//! - its edges are renumbered to the core [`Testbed`]'s ids, so the core's routes,
//!   edge statistics and every consumer keyed by [`EdgeId`] read it unchanged;
//! - node 9's incoming lanes (`approach·4 + lane`) and exit lanes (`approach·2 + lane`)
//!   are marked, and the engine reports the testbed's observation;
//! - the signal vector is node 9's 16 incoming lanes: each link at node 9 reads the slot
//!   of the lane it leaves from (the testbed signals lane by lane; on the checked-in file
//!   that is also its link index, which [`testbed_network`] checks).

use crate::network::{Control, LaneIdx, Network};
use std::sync::OnceLock;
use vclight_core::junction::{IncomingLane, N_INCOMING_LANES};
use vclight_core::testbed::{EdgeId, Testbed, CONTROLLED_NODE};

/// The native network of the paper's testbed (parsed and imported once per process,
/// then cloned). Any other geometry is refused: the native backend runs the testbed
/// from its checked-in `.net.xml`, which is the paper's.
pub fn testbed_network(tb: &Testbed) -> Result<Network, String> {
    static PAPER: OnceLock<Result<Network, String>> = OnceLock::new();
    if *tb != Testbed::paper() {
        return Err(
            "the native backend runs the paper's testbed from scenarios/testbed/testbed.net.xml; \
             another geometry runs as a SUMO scenario (export it, netconvert it, `--scenario`)"
                .to_string(),
        );
    }
    PAPER.get_or_init(|| import_testbed(tb)).clone()
}

fn import_testbed(tb: &Testbed) -> Result<Network, String> {
    let (model, _) = vclight_core::netinfo::testbed();
    let (mut net, imp) = Network::from_net(&model)?;
    // The core id of each imported edge, by name.
    let mut core_of = Vec::with_capacity(imp.edge_of.len());
    for &me in &imp.edge_of {
        let name = &model.edges[me.ix()].id;
        let id = tb
            .edges
            .iter()
            .find(|e| &e.name == name)
            .map(|e| e.id)
            .ok_or_else(|| format!("the testbed's .net.xml has edge {name}, the testbed none"))?;
        core_of.push(id);
    }
    if core_of.len() != tb.edges.len() {
        return Err(format!(
            "the testbed's .net.xml has {} road edges, the testbed {}",
            core_of.len(),
            tb.edges.len()
        ));
    }
    net.renumber_edges(&core_of);
    // Node 9's lanes.
    let mut incoming = [u32::MAX; N_INCOMING_LANES];
    let mut exit = [u32::MAX; 8];
    for (i, lane) in net.lanes.iter_mut().enumerate() {
        if lane.internal.is_some() {
            continue;
        }
        let e = tb.edge(lane.edge);
        if let Some(a) = tb.approach_of(e.id) {
            let k = IncomingLane {
                approach: a,
                sumo_index: lane.index,
            }
            .index();
            lane.node9_incoming = Some(k as u8);
            incoming[k] = i as LaneIdx;
        }
        if e.from == CONTROLLED_NODE {
            let k = tb.side(CONTROLLED_NODE, e.to).index() * 2 + lane.index as usize;
            lane.node9_exit = Some(k as u8);
            exit[k] = i as LaneIdx;
        }
    }
    if incoming.contains(&u32::MAX) || exit.contains(&u32::MAX) {
        return Err(
            "the testbed's .net.xml lacks one of node 9's 16 incoming or 8 exit lanes".into(),
        );
    }
    // Node 9's links read their incoming lane's slot: on the file that is their link
    // index, the slot the import gave them (node 9 is its only light).
    for link in &net.links {
        if let Control::Signal(slot) = link.control {
            let k = net.lanes[link.from_lane as usize]
                .node9_incoming
                .ok_or_else(|| {
                    "a traffic light outside node 9 in the testbed's .net.xml".to_string()
                })?;
            if slot != k as u32 {
                return Err(format!(
                    "node 9's link index {slot} leaves from incoming lane {k}: the testbed signals lane by lane"
                ));
            }
        }
    }
    net.node9_incoming = incoming;
    net.node9_exit = exit;
    net.signals = N_INCOMING_LANES;
    net.testbed = true;
    Ok(net)
}

impl Network {
    /// Renumbers the edges: edge `e` becomes `new_id[e]` (a permutation), in every lane,
    /// link and per-edge table.
    pub fn renumber_edges(&mut self, new_id: &[EdgeId]) {
        let n = self.edge_lanes.len();
        assert_eq!(new_id.len(), n, "one new id per edge");
        let mut seen = vec![false; n];
        for id in new_id {
            assert!(
                !std::mem::replace(&mut seen[id.index()], true),
                "a permutation"
            );
        }
        for l in &mut self.lanes {
            l.edge = new_id[l.edge.index()];
        }
        for k in &mut self.links {
            k.to_edge = new_id[k.to_edge.index()];
        }
        let permute = |v: &mut Vec<Vec<u32>>| {
            let mut out = vec![Vec::new(); n];
            for (e, x) in v.drain(..).enumerate() {
                out[new_id[e].index()] = x;
            }
            *v = out;
        };
        permute(&mut self.edge_lanes);
        permute(&mut self.edge_incoming_links);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::{ConflictKind, Link, LinkIdx};
    use vclight_core::junction::{Approach, Turn};
    use vclight_core::testbed::NodeId;

    /// The junction a link crosses (the core node its lane's edge ends at).
    fn node_of(net: &Network, tb: &Testbed, l: &Link) -> NodeId {
        tb.edge(net.lanes[l.from_lane as usize].edge).to
    }

    /// Edges keep the core's ids: each lane's edge is the core edge of the file's name,
    /// and the per-edge tables follow it.
    #[test]
    fn edges_carry_the_core_ids() {
        let tb = Testbed::paper();
        let net = testbed_network(&tb).unwrap();
        let (model, _) = vclight_core::netinfo::testbed();
        for e in &tb.edges {
            let lanes = &net.edge_lanes[e.id.index()];
            assert_eq!(lanes.len(), e.lanes.len(), "{}", e.name);
            for (i, &l) in lanes.iter().enumerate() {
                let lane = &net.lanes[l as usize];
                assert_eq!((lane.edge, lane.index as usize), (e.id, i));
                let file = model.lane(&format!("{}_{i}", e.name)).unwrap();
                assert_eq!(lane.length, model.lanes[file.ix()].length);
            }
            for &k in &net.edge_incoming_links[e.id.index()] {
                assert_eq!(net.links[k as usize].to_edge, e.id);
            }
        }
        assert!(
            testbed_network(&Testbed::build(vclight_core::testbed::TestbedConfig {
                spacing_m: 300.0,
                ..Default::default()
            }))
            .unwrap_err()
            .contains("paper's testbed")
        );
    }

    /// Node 9's 16 links, one per incoming lane, and SUMO's conflicts between them: a left
    /// turn crosses the opposing through and not the opposing left; the north's right
    /// turn into 9 → 8 conflicts only with the east's through into it. SUMO's turn
    /// speeds: right below left below through.
    #[test]
    fn node9_links_and_conflicts() {
        let tb = Testbed::paper();
        let net = testbed_network(&tb).unwrap();
        let node9: Vec<&Link> = net
            .links
            .iter()
            .filter(|l| node_of(&net, &tb, l) == CONTROLLED_NODE)
            .collect();
        assert_eq!(node9.len(), 16);
        let find = |a: Approach, turn: Turn| {
            net.links
                .iter()
                .position(|l| {
                    l.turn == turn && net.lanes[l.from_lane as usize].edge == tb.approach_edge(a)
                })
                .unwrap() as LinkIdx
        };
        let n_left = find(Approach::N, Turn::Left);
        let s_through = find(Approach::S, Turn::Through);
        let s_left = find(Approach::S, Turn::Left);
        let n_right = find(Approach::N, Turn::Right);
        let e_through = find(Approach::E, Turn::Through);
        let foes = |l: LinkIdx| &net.links[l as usize].foes;
        assert!(foes(n_left)
            .iter()
            .any(|f| f.link == s_through && f.kind == ConflictKind::Cross));
        assert!(!foes(n_left).iter().any(|f| f.link == s_left));
        assert!(foes(n_right)
            .iter()
            .any(|f| f.link == e_through && f.kind == ConflictKind::Merge));
        // Its only foes are the east's through lanes into the same edge (SUMO counts the
        // one onto the other lane a foe too: their paths touch inside the junction).
        assert!(foes(n_right).iter().all(|f| {
            let l = &net.links[f.link as usize];
            l.turn == Turn::Through
                && net.lanes[l.from_lane as usize].edge == tb.approach_edge(Approach::E)
                && l.to_edge == net.links[n_right as usize].to_edge
        }));
        let sp = |l: LinkIdx| net.lanes[net.links[l as usize].via as usize].speed;
        assert!(sp(n_right) < sp(n_left) && sp(n_left) < sp(s_through));
        for (k, &lane) in net.node9_incoming.iter().enumerate() {
            for &l in &net.lane_links[lane as usize] {
                assert_eq!(net.links[l as usize].control, Control::Signal(k as u32));
            }
        }
    }

    /// Node 6 as netconvert built it: the N–S road (1 → 6, 9 → 6) is major, the E–W one
    /// minor. The minor through yields to the major through, not the other way, and the
    /// major left turn (1 → 6 → 7) yields to the opposing major through (9 → 6 → 1).
    #[test]
    fn priority_junction_right_of_way() {
        let tb = Testbed::paper();
        let net = testbed_network(&tb).unwrap();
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
        let major_left = link(1, 7);
        let opp = link(9, 1);
        assert!(net.links[major_left]
            .foes
            .iter()
            .any(|f| f.link as usize == opp && f.yields));
    }
}
