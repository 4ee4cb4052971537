//! Strategic lane changes of the engine: moving toward a lane that leads to the next
//! edge when the gaps are secure, urgent changes at the lane end, and mutual swaps.

use super::{Engine, NONE};
use crate::krauss::{self, FastMinMax};
use crate::network::LaneIdx;
use vclight_core::backend::HALTING_SPEED_MPS;

impl Engine {
    /// Strategic lane changes after the move: a vehicle on a lane without a link to its
    /// next edge moves one lane toward one that has it, when the gaps to the new leader
    /// and follower are secure (SUMO's `getSecureGap`). Speed-gain and keep-right
    /// changes are off (SPEC §9).
    pub(super) fn change_lanes(&mut self) {
        let mut at = 0;
        while let Some(lane) = self.next_lane(at) {
            at = lane + 1;
            if self.net.lanes[lane].internal.is_some() {
                continue;
            }
            let mut qi = 0;
            while qi < self.lane_q[lane].len() {
                let v = self.lane_q[lane][qi] as usize;
                let x = &self.vehs[v];
                if x.next_link != NONE || x.route_idx + 1 >= x.route_len {
                    qi += 1;
                    continue;
                }
                let after = self.route_edge(x, x.route_idx + 1).expect("next edge");
                let edge = self.net.lanes[lane].edge;
                let me = self.net.lanes[lane].index as i32;
                let wanted = self.net.edge_lanes[edge.index()]
                    .iter()
                    .filter(|&&l| self.net.link_to(l, after).is_some())
                    .map(|&l| self.net.lanes[l as usize].index as i32)
                    .min_by_key(|&i| (i - me).abs())
                    .expect("some lane continues");
                let target_index = if wanted > me { me + 1 } else { me - 1 };
                let target = self.net.edge_lanes[edge.index()][target_index as usize];
                if self.secure_on(target, v, None) {
                    self.lane_q[lane].remove(qi);
                    self.enqueue(target, v as u32);
                    let link = self.net.link_to(target, after).unwrap_or(NONE);
                    self.set_next_link(v, link);
                } else if let Some(u) = self.swap_partner(lane as LaneIdx, target, v) {
                    // Both want each other's lane and block each other: swap them, as
                    // SUMO's lane changer does, instead of a deadlock at the lane end.
                    let ui = self.lane_q[target as usize]
                        .iter()
                        .position(|&w| w == u)
                        .expect("partner");
                    self.lane_q[target as usize].remove(ui);
                    self.lane_q[lane].remove(qi);
                    self.enqueue(target, v as u32);
                    self.enqueue(lane as LaneIdx, u);
                    let link = self.net.link_to(target, after).unwrap_or(NONE);
                    self.set_next_link(v, link);
                    let ux = &self.vehs[u as usize];
                    let u_after = self
                        .route_edge(ux, ux.route_idx + 1)
                        .expect("partner's next edge");
                    let link = self.net.link_to(lane as LaneIdx, u_after).unwrap_or(NONE);
                    self.set_next_link(u as usize, link);
                    self.totals.swaps += 1;
                } else {
                    qi += 1;
                }
            }
        }
    }

    /// A vehicle beside `v` on `target` that wants to change into `v`'s lane `lane`,
    /// such that the two fit once swapped.
    fn swap_partner(&self, lane: LaneIdx, target: LaneIdx, v: usize) -> Option<u32> {
        let x = &self.vehs[v];
        let my_index = self.net.lanes[lane as usize].index as i32;
        let t_index = self.net.lanes[target as usize].index as i32;
        let edge = self.net.lanes[lane as usize].edge;
        self.lane_q[target as usize].iter().copied().find(|&u| {
            let o = &self.vehs[u as usize];
            if o.next_link != NONE
                || o.route_idx + 1 >= o.route_len
                || (o.pos - x.pos).abs() > x.length + o.length
            {
                return false;
            }
            let after = self.route_edge(o, o.route_idx + 1).expect("next edge");
            let wanted = self.net.edge_lanes[edge.index()]
                .iter()
                .filter(|&&l| self.net.link_to(l, after).is_some())
                .map(|&l| self.net.lanes[l as usize].index as i32)
                .min_by_key(|&i| (i - t_index).abs());
            let toward_me =
                wanted.is_some_and(|w| (w - t_index).signum() == (my_index - t_index).signum());
            toward_me
                && self.secure_on(target, v, Some(u))
                && self.secure_on(lane, u as usize, Some(v as u32))
        })
    }

    /// Whether vehicle `v` fits on lane `target` at its position with secure gaps,
    /// ignoring vehicle `exclude`.
    fn secure_on(&self, target: LaneIdx, v: usize, exclude: Option<u32>) -> bool {
        let x = &self.vehs[v];
        for &u in &self.lane_q[target as usize] {
            if Some(u) == exclude {
                continue;
            }
            let o = &self.vehs[u as usize];
            if o.pos >= x.pos {
                // A leader: its back must be a secure gap ahead of our front.
                let gap = o.pos - o.length - x.pos;
                let need = (krauss::brake_gap(x.speed, x.p.decel, x.p.tau)
                    - krauss::brake_gap(o.speed, x.p.decel.mx(o.p.decel), 0.0))
                .mx(0.0)
                    + x.min_gap;
                if gap < need {
                    return false;
                }
            } else {
                // A follower: our back must be a secure gap ahead of its front. A vehicle
                // waiting at the lane end for this change (urgent, as SUMO's strategic
                // changes) only needs the follower to be able to stop in time.
                let gap = x.pos - x.length - o.pos;
                let urgent = x.speed < HALTING_SPEED_MPS
                    && self.net.lanes[x.lane as usize].length - x.pos < 2.0 * x.length;
                let need = if urgent {
                    krauss::brake_gap(o.speed, o.p.emergency_decel, 0.0) + o.min_gap
                } else {
                    (krauss::brake_gap(o.speed, o.p.decel, o.p.tau)
                        - krauss::brake_gap(x.speed, o.p.decel.mx(x.p.decel), 0.0))
                    .mx(0.0)
                        + o.min_gap
                };
                if gap < need {
                    return false;
                }
            }
        }
        true
    }
}
