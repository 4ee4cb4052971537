//! Vehicles entering the network: jam teleports and insertion at the source edges.

use super::{normal, Engine, VehState, NONE};
use crate::krauss::{self, FastMinMax};

impl Engine {
    /// Jam teleport: a lane's front vehicle stuck longer than the threshold is taken off
    /// and re-inserted at the start of its next route edge when there is room.
    #[inline(never)]
    pub(super) fn teleport_stuck(&mut self, t_new: f64) {
        let mut at = 0;
        while let Some(lane) = self.next_lane(at) {
            at = lane + 1;
            if self.net.lanes[lane].internal.is_some() {
                continue;
            }
            let Some(&v) = self.lane_q[lane].first() else {
                continue;
            };
            if self.vehs[v as usize].wait_consec <= self.cfg.time_to_teleport_s {
                continue;
            }
            self.lane_q[lane].remove(0);
            self.totals.teleports += 1;
            self.teleported.push(v);
            self.obs.teleports += 1;
            let x = &mut self.vehs[v as usize];
            x.route_idx += 1;
            if x.route_idx >= x.route_len {
                self.arrive(v as usize, t_new);
            } else {
                x.state = VehState::Teleporting;
                x.lane = NONE;
                self.teleporting.push(v);
            }
        }
        let mut i = 0;
        while i < self.teleporting.len() {
            let v = self.teleporting[i];
            if self.place_at_start(v, false) {
                self.teleporting.swap_remove(i);
            } else {
                i += 1;
            }
        }
    }

    /// Phase 4: trips whose departure time has come enter their source edge, in order,
    /// each source edge stopping at its first trip that does not fit.
    #[inline(never)]
    pub(super) fn insert_pending(&mut self) {
        while self.next_trip < self.vehs.len() && self.vehs[self.next_trip].depart <= self.time {
            let v = self.next_trip;
            let src = self.routes[self.vehs[v].route_start as usize];
            // Speed factor ~ N(1, speedDev) truncated to [0.2, 2] by rejection, drawn once.
            let dev = self.cfg.speed_dev.unwrap_or(self.vehs[v].speed_dev);
            let mean = self.vehs[v].speed_mean;
            let f = if dev == 0.0 {
                mean
            } else {
                loop {
                    let f = mean + dev * normal(&mut self.rng);
                    if (0.2..=2.0).contains(&f) {
                        break f;
                    }
                }
            };
            self.vehs[v].factor = f;
            self.vehs[v].state = VehState::Pending;
            let q = self
                .pending
                .iter_mut()
                .find(|(e, _)| *e == src)
                .expect("source queue");
            q.1.push_back(v as u32);
            self.next_trip += 1;
        }
        // Oldest first; a lane that refused a vehicle this step is not tried again for
        // the ones after it, but they may still enter another lane of the edge (SUMO's
        // per-lane failed-insertion memory, without `--eager-insert`).
        for k in 0..self.pending.len() {
            let n_lanes = self.net.edge_lanes[self.pending[k].0.index()].len();
            let mut refused = 0u64;
            let mut i = 0;
            while i < self.pending[k].1.len() {
                let v = self.pending[k].1[i];
                let lane = self.depart_lane(v);
                let bit = 1u64 << self.net.lanes[lane as usize].index.min(63);
                if refused & bit == 0 {
                    if self.place_on(v, lane, true) {
                        self.pending[k].1.remove(i);
                        continue;
                    }
                    refused |= bit;
                    if !self.cfg.sumo_insertion || refused.count_ones() as usize >= n_lanes.min(64)
                    {
                        break;
                    }
                }
                i += 1;
            }
        }
    }

    /// The lane vehicle `v` enters its current route edge on ([`Engine::choose_lane`]).
    fn depart_lane(&self, v: u32) -> crate::network::LaneIdx {
        let x = &self.vehs[v as usize];
        let edge = self.route_edge(x, x.route_idx).expect("route edge");
        self.choose_lane(edge, self.route_rest(x), x.class)
    }

    /// Puts a vehicle at the start of its current route edge (front at length + 0.1 m,
    /// SUMO's `departPos="base"`) on the lane of its next movement with the most room,
    /// at the largest safe speed up to the lane limit (`departSpeed="max"`); fails when
    /// there is no physical room.
    fn place_at_start(&mut self, v: u32, insertion: bool) -> bool {
        let lane = self.depart_lane(v);
        self.place_on(v, lane, insertion)
    }

    /// [`Engine::place_at_start`] on a given lane of the vehicle's current route edge.
    fn place_on(&mut self, v: u32, lane: crate::network::LaneIdx, insertion: bool) -> bool {
        let x = &self.vehs[v as usize];
        let pos = x.length + 0.1;
        let lane_max = self.lane_max(x, lane);
        let speed = match self.lane_q[lane as usize].last() {
            Some(&u) => {
                let l = &self.vehs[u as usize];
                let gap = l.pos - l.length - pos - x.min_gap;
                if gap < 0.0 {
                    return false;
                }
                let safe = krauss::anticipated_follow_speed(&x.p, gap, l.speed, l.p.decel);
                lane_max.mn(safe)
            }
            None => lane_max,
        };
        let t = self.time;
        let x = &mut self.vehs[v as usize];
        x.state = VehState::Running;
        x.pos = pos;
        x.speed = speed;
        x.accel = 0.0;
        x.wait_consec = 0.0;
        x.wait_edge = 0.0;
        x.lane = lane;
        self.enter_edge(v as usize, lane);
        let x = &mut self.vehs[v as usize];
        self.lane_q[lane as usize].push(v);
        self.occupied.insert(lane as usize);
        if insertion {
            x.inserted = t;
            self.totals.departed += 1;
            self.obs.departed.push(v);
        }
        true
    }
}
