//! Routing trips once, so both backends run the same routes (NETWORKS.md §2).
//!
//! The fastest path on free-flow travel times — an edge costs its length over its
//! speed limit (its fastest lane) — from the trip's first edge, through its `via`
//! edges, to its last, over the network's connections (vehicles of `vclass` only on
//! lanes that allow it). Ties are broken by edge id: among equally fast paths the one
//! whose edges, compared from the destination back, have the smaller ids wins, which a
//! Dijkstra that keeps the smaller-id predecessor on equal cost yields. A trip with no
//! path is an error naming it.

use crate::model::{EdgeFunction, EdgeIdx, Network};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// The network's edge graph for routing.
#[derive(Debug, Clone)]
pub struct Router {
    /// Successor edges of each edge (normal edges only), sorted by id.
    next: Vec<Vec<EdgeIdx>>,
    /// Free-flow time of each edge (s).
    cost: Vec<f64>,
    ids: Vec<String>,
}

impl Router {
    /// The routing graph of `net` for vehicles of `vclass` (`None`: every lane).
    pub fn new(net: &Network, vclass: Option<&str>) -> Self {
        let n = net.edges.len();
        let mut next: Vec<Vec<EdgeIdx>> = vec![Vec::new(); n];
        for c in &net.connections {
            let (a, b) = (&net.lanes[c.from.ix()], &net.lanes[c.to.ix()]);
            let (ea, eb) = (&net.edges[a.edge.ix()], &net.edges[b.edge.ix()]);
            if ea.function == EdgeFunction::Internal || eb.function == EdgeFunction::Internal {
                continue;
            }
            let ok = |l: &crate::model::Lane| vclass.is_none_or(|v| l.allows(v));
            if c.dir == "invalid" || !ok(a) || !ok(b) {
                continue;
            }
            if !next[a.edge.ix()].contains(&b.edge) {
                next[a.edge.ix()].push(b.edge);
            }
        }
        let ids: Vec<String> = net.edges.iter().map(|e| e.id.clone()).collect();
        for v in &mut next {
            v.sort_by(|x, y| ids[x.ix()].cmp(&ids[y.ix()]));
        }
        let cost = net
            .edges
            .iter()
            .map(|e| {
                e.lanes
                    .iter()
                    .map(|&l| {
                        let l = &net.lanes[l.ix()];
                        l.length / l.speed
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        Self { next, cost, ids }
    }

    /// The fastest path from `from` to `to` (both included), or `None`.
    pub fn path(&self, from: EdgeIdx, to: EdgeIdx) -> Option<Vec<EdgeIdx>> {
        if from == to {
            return Some(vec![from]);
        }
        let n = self.next.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev: Vec<Option<EdgeIdx>> = vec![None; n];
        let mut done = vec![false; n];
        // Cost of reaching the *end* of an edge; costs are non-negative, so their bit
        // patterns order as the numbers do.
        let mut heap = BinaryHeap::new();
        dist[from.ix()] = self.cost[from.ix()];
        heap.push(Reverse((dist[from.ix()].to_bits(), from.0)));
        while let Some(Reverse((bits, e))) = heap.pop() {
            let e = EdgeIdx(e);
            if done[e.ix()] || f64::from_bits(bits) > dist[e.ix()] {
                continue;
            }
            done[e.ix()] = true;
            if e == to {
                break;
            }
            for &s in &self.next[e.ix()] {
                let d = dist[e.ix()] + self.cost[s.ix()];
                if d < dist[s.ix()] - 1e-9 {
                    dist[s.ix()] = d;
                    prev[s.ix()] = Some(e);
                    heap.push(Reverse((d.to_bits(), s.0)));
                } else if (d - dist[s.ix()]).abs() <= 1e-9
                    && prev[s.ix()].is_some_and(|p| self.ids[e.ix()] < self.ids[p.ix()])
                {
                    // An equally fast path through a smaller edge id.
                    prev[s.ix()] = Some(e);
                }
            }
        }
        if !done[to.ix()] {
            return None;
        }
        let mut path = vec![to];
        let mut at = to;
        while let Some(p) = prev[at.ix()] {
            path.push(p);
            at = p;
        }
        path.reverse();
        (path[0] == from).then_some(path)
    }

    /// A trip's route: `from`, through each of `via` in order, to `to`.
    pub fn route(&self, from: EdgeIdx, via: &[EdgeIdx], to: EdgeIdx) -> Option<Vec<EdgeIdx>> {
        let mut stops = vec![from];
        stops.extend_from_slice(via);
        stops.push(to);
        let mut out = vec![from];
        for w in stops.windows(2) {
            let p = self.path(w[0], w[1])?;
            out.extend_from_slice(&p[1..]);
        }
        Some(out)
    }

    /// Whether consecutive edges of `edges` are connected.
    pub fn connected(&self, edges: &[EdgeIdx]) -> Result<(), (EdgeIdx, EdgeIdx)> {
        for w in edges.windows(2) {
            if !self.next[w[0].ix()].contains(&w[1]) {
                return Err((w[0], w[1]));
            }
        }
        Ok(())
    }

    /// Free-flow time of a route (s).
    pub fn time(&self, edges: &[EdgeIdx]) -> f64 {
        edges.iter().map(|e| self.cost[e.ix()]).sum()
    }
}
