//! Planning (step phase 2): every vehicle's safe next speed from the state at the start
//! of the step (Krauss, leaders across lanes and junctions).

use super::*;

impl Engine {
    pub(super) fn lane_max(&self, x: &Veh, lane: LaneIdx) -> f64 {
        (self.net.lanes[lane as usize].speed * x.factor).mn(x.p.max_speed)
    }

    /// Phase 2: every vehicle's next speed.
    #[inline(never)]
    pub(super) fn plan(&mut self) {
        let mut at = 0;
        while let Some(lane) = self.next_lane(at) {
            at = lane + 1;
            let n = self.lane_q[lane].len();
            for qi in 0..n {
                let v = self.lane_q[lane][qi] as usize;
                let (v_pos, holds) = self.safe_speed(lane as LaneIdx, qi, v);
                let r: f64 = self.rng.random();
                let x = &mut self.vehs[v];
                x.holds = holds;
                if self.cfg.sumo_cooperation || self.cfg.sumo_changer_waits {
                    // LC2013's look-ahead speed: its speed, or a memory of higher ones.
                    let la = x.look_ahead_speed;
                    x.look_ahead_speed = if x.speed > la {
                        x.speed
                    } else {
                        0.9 * la + 0.1 * x.speed
                    };
                }
                // A blocked changer's request, or its own fall-in-behind, applies
                // after dawdling (LC2013's `patchSpeed`, `lcCooperativeSpeed` 1).
                self.next_speed[v] = krauss::finalize(&x.p, x.speed, v_pos, r).mn(x.help_cap);
                x.help_cap = f64::INFINITY;
            }
        }
    }

    /// The Krauss safe speed of vehicle `v`, `qi`-th from the front of `lane`, and
    /// whether it stops at the link ahead for its right of way (a foe, an occupied
    /// junction, no room behind; not for a red or yellow light).
    pub(super) fn safe_speed(&self, lane: LaneIdx, qi: usize, v: usize) -> (f64, bool) {
        let x = &self.vehs[v];
        let info = &self.net.lanes[lane as usize];
        let q = &self.lane_q[lane as usize];
        let lane_max = x.lmax;
        let mut v_pos = krauss::max_next_speed(&x.p, x.speed).mn(lane_max);
        let look = x.look;
        // The speed that follows the vehicles ahead (no acceleration bound).
        let mut v_lead = f64::INFINITY;
        if qi > 0 {
            let l = &self.vehs[q[qi - 1] as usize];
            let gap = l.pos - l.length - x.pos - x.min_gap;
            // Beyond the look-ahead (SUMO's own horizon) a leader cannot bind.
            if gap < look {
                v_lead = krauss::follow_speed(&x.p, x.speed, gap, l.speed, l.p.decel);
                v_pos = v_pos.mn(v_lead);
            }
        }
        let seen = info.length - x.pos;
        if let Some(link) = info.internal {
            if qi == 0 {
                v_lead = self.beyond(x, x.next_lane, seen, v);
                v_pos = v_pos.mn(v_lead);
            }
            if self.cfg.internal_junctions {
                if let Some(c) = &self.net.links[link as usize].cont {
                    let to_wait = c.at_m - x.pos;
                    let can_brake =
                        to_wait > krauss::brake_gap(x.speed, x.p.decel, 0.0) || x.speed < x.p.decel;
                    if to_wait > 0.0 && can_brake && self.blocked_inside(x, link, to_wait, v_lead) {
                        v_pos =
                            v_pos.mn(krauss::stop_speed(&x.p, x.speed, (to_wait - 0.1).mx(0.0)));
                    }
                }
            }
            return (v_pos, false);
        }
        if x.next_link == NONE {
            if x.route_idx + 1 < x.route_len {
                // On a lane that does not lead on: wait at its end for a lane change.
                v_pos = v_pos.mn(krauss::stop_speed(&x.p, x.speed, (seen - 0.1).mx(0.0)));
            }
            return (v_pos, false);
        }
        if seen > look {
            return (v_pos, false);
        }
        let lk = &self.net.links[x.next_link as usize];
        let can_brake = seen > krauss::brake_gap(x.speed, x.p.decel, 0.0) || x.speed < x.p.decel;
        let mut stop: Option<f64> = None;
        // A link with an internal junction is open at the stop line (SUMO's `cont`):
        // its vehicles yield inside.
        let cont = self.cfg.internal_junctions && lk.cont.is_some();
        let minor = match lk.control {
            Control::Signal(k) => match self.signals[k as usize] {
                SignalState::Red => {
                    stop = Some(self.cfg.stop_line_gap_m);
                    false
                }
                SignalState::Yellow => {
                    if can_brake {
                        stop = Some(self.cfg.stop_line_gap_m);
                    }
                    false
                }
                SignalState::Green => false,
                SignalState::GreenYield => true,
            },
            Control::Priority(_) => lk.foes.iter().any(|f| f.yields),
        };
        let yields_here = minor && !cont;
        let mut holds = false;
        if stop.is_none() && can_brake {
            let offset = if minor {
                0.1
            } else {
                self.cfg.stop_line_gap_m.mn(seen)
            };
            if yields_here && seen > self.cfg.minor_visibility_m {
                stop = Some(0.1);
            } else if (yields_here && self.blocked_by_foes(x, lane_max, seen))
                || self.junction_occupied(x.next_link)
                || !self.room_behind(x)
            {
                stop = Some(offset);
                holds = true;
            }
        }
        if let Some(off) = stop {
            let v_stop = krauss::stop_speed(&x.p, x.speed, (seen - off).mx(0.0));
            return (v_pos.mn(v_stop), holds);
        }
        let via = &self.net.lanes[lk.via as usize];
        v_pos = v_pos.mn(krauss::free_speed(x.p.decel, seen, via.speed * x.factor)
            .mx(krauss::min_next_speed(&x.p, x.speed)));
        if qi == 0 {
            // Leaders on the junction path and beyond it.
            let vq = &self.lane_q[lk.via as usize];
            if let Some(&u) = vq.last() {
                let l = &self.vehs[u as usize];
                let gap = seen + l.pos - l.length - x.min_gap;
                v_pos = v_pos.mn(krauss::follow_speed(&x.p, x.speed, gap, l.speed, l.p.decel));
            } else if x.next_lane != NONE {
                v_pos = v_pos.mn(self.beyond(x, x.next_lane, seen + via.length, v));
            }
            if self.cfg.sumo_split_leaders {
                v_pos = v_pos.mn(self.split_leaders(x, lane, seen));
            }
        }
        (v_pos, false)
    }

    /// The safe speed of `x`, the front vehicle of `lane` `seen` m before its link,
    /// behind the vehicles on the lane's other paths ([`SimConfig::sumo_split_leaders`]):
    /// each path's upstream-most vehicle is a leader while its back is still on `lane`,
    /// or, where both paths are a plain split (no foes), until its back leaves the path.
    pub(super) fn split_leaders(&self, x: &Veh, lane: LaneIdx, seen: f64) -> f64 {
        let mine = &self.net.links[x.next_link as usize];
        let mut v_pos = f64::INFINITY;
        for &sl in &self.net.lane_links[lane as usize] {
            let sib = &self.net.links[sl as usize];
            if sl == x.next_link || sib.via == mine.via {
                continue;
            }
            let split = mine.foes.is_empty() && sib.foes.is_empty();
            let path = self.net.lanes[sib.via as usize].length;
            // Its back, in metres along the sibling path from its start.
            let back = if let Some(&u) = self.lane_q[sib.via as usize].last() {
                let l = &self.vehs[u as usize];
                Some((l.pos - l.length, l))
            } else {
                self.lane_q[sib.to_lane as usize].last().map(|&u| {
                    let l = &self.vehs[u as usize];
                    (path + l.pos - l.length, l)
                })
            };
            let Some((back, l)) = back else {
                continue;
            };
            if back < 0.0 || (split && back < path) {
                let gap = seen + back - x.min_gap;
                v_pos = v_pos.mn(krauss::follow_speed(&x.p, x.speed, gap, l.speed, l.p.decel));
            }
        }
        v_pos
    }

    /// Safe speed toward the lane after a junction: its last vehicle and vehicles on
    /// other junction paths merging into it ahead of us. `dist` is our distance to the
    /// start of `target`.
    pub(super) fn beyond(&self, x: &Veh, target: LaneIdx, dist: f64, me: usize) -> f64 {
        if target == NONE {
            return f64::INFINITY;
        }
        let mut v_pos = f64::INFINITY;
        if let Some(&u) = self.lane_q[target as usize].last() {
            let l = &self.vehs[u as usize];
            let gap = dist + l.pos - l.length - x.min_gap;
            v_pos = v_pos.mn(krauss::follow_speed(&x.p, x.speed, gap, l.speed, l.p.decel));
        }
        let edge = self.net.lanes[target as usize].edge;
        let mine = self.net.lanes[x.lane as usize]
            .internal
            .unwrap_or(x.next_link);
        for &lk in &self.net.edge_incoming_links[edge.index()] {
            let via = self.net.links[lk as usize].via;
            let via_len = self.net.lanes[via as usize].length;
            // A vehicle waiting at its internal junction for us (ours is one of the links
            // it yields to there) is not ahead of us.
            let waits_for_us = self.net.links[lk as usize]
                .cont
                .as_ref()
                .filter(|c| self.cfg.internal_junctions && c.foes.contains(&mine))
                .map(|c| c.at_m);
            for &u in &self.lane_q[via as usize] {
                if u as usize == me {
                    continue;
                }
                let l = &self.vehs[u as usize];
                if l.next_lane != target || waits_for_us.is_some_and(|at| l.pos <= at + 0.1) {
                    continue;
                }
                let rest = via_len - l.pos;
                if rest < dist - 1e-9 {
                    let gap = dist - rest - l.length - x.min_gap;
                    v_pos = v_pos.mn(krauss::follow_speed(&x.p, x.speed, gap, l.speed, l.p.decel));
                }
            }
        }
        v_pos
    }
}
