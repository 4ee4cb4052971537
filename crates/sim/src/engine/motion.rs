//! Motion (step phase 3): all vehicles advance at once; lane queues, link choice,
//! arrivals.

use super::*;

impl Engine {
    /// Phase 3: move everybody.
    #[inline(never)]
    pub(super) fn move_all(&mut self, t_new: f64) {
        self.transfers.clear();
        let mut fuel = 0.0;
        let mut at = 0;
        while let Some(lane) = self.next_lane(at) {
            at = lane + 1;
            let len = self.net.lanes[lane].length;
            let limit = self.net.lanes[lane].speed;
            let n = self.lane_q[lane].len();
            let mut leaving = 0;
            let mut halting = 0u32;
            for qi in 0..n {
                let v = self.lane_q[lane][qi] as usize;
                let nv = self.next_speed[v];
                let x = &mut self.vehs[v];
                x.accel = nv - x.speed;
                x.speed = nv;
                x.pos += nv;
                // Counted without branches: whether a vehicle halts or leaves is data
                // the branch predictor cannot guess (adding 0.0 leaves a count as is).
                leaving += (x.pos >= len) as usize;
                let vmax = (limit * x.factor).mn(x.p.max_speed);
                if vmax > 0.0 {
                    x.time_loss += (vmax - nv).mx(0.0) / vmax;
                }
                let halts = nv <= HALTING_SPEED_MPS;
                x.wait_consec = if halts { x.wait_consec + 1.0 } else { 0.0 };
                x.wait_total += f64::from(u8::from(halts));
                let halting_here = nv < HALTING_SPEED_MPS;
                x.wait_edge += f64::from(u8::from(halting_here));
                halting += u32::from(halting_here);
                fuel += fuel_ml_per_step(nv, x.accel);
            }
            self.totals.vehicle_steps += n as u64;
            if self.net.lanes[lane].internal.is_none() {
                let es = &mut self.edge_stats[self.net.lanes[lane].edge.index()];
                es.sampled_s += n as f64;
                es.waiting_s += halting as f64;
                es.left += leaving as u64;
            }
            for k in 0..leaving {
                let v = self.lane_q[lane][k];
                self.advance(v, t_new);
            }
            self.lane_q[lane].drain(..leaving);
        }
        // Enter the new lanes, keeping every lane ordered front first.
        let mut tr = std::mem::take(&mut self.transfers);
        tr.sort_by(|a, b| a.0.cmp(&b.0).then(b.1.total_cmp(&a.1)).then(a.2.cmp(&b.2)));
        for &(lane, pos, v) in &tr {
            self.vehs[v as usize].pos = pos;
            self.enqueue(lane, v);
        }
        self.transfers = tr;
        self.obs.network_fuel_ml += fuel;
    }

    /// Inserts `v` into `lane` at its position, keeping the lane sorted front first.
    pub(super) fn enqueue(&mut self, lane: LaneIdx, v: u32) {
        let pos = self.vehs[v as usize].pos;
        let q = &mut self.lane_q[lane as usize];
        let mut at = q.len();
        while at > 0 && self.vehs[q[at - 1] as usize].pos < pos {
            at -= 1;
        }
        q.insert(at, v);
        self.occupied.insert(lane as usize);
        self.vehs[v as usize].lane = lane;
    }

    /// Carries a vehicle whose front passed the end of its lane onto the next lanes,
    /// or ends its trip.
    pub(super) fn advance(&mut self, v: u32, t_new: f64) {
        let vi = v as usize;
        loop {
            let lane = self.vehs[vi].lane;
            let info = &self.net.lanes[lane as usize];
            let (len, internal, node9) = (info.length, info.internal, info.node9_incoming);
            if self.vehs[vi].pos < len {
                break;
            }
            if internal.is_none() {
                let x = &self.vehs[vi];
                if x.route_idx + 1 >= x.route_len || x.next_link == NONE {
                    self.arrive(vi, t_new);
                    return;
                }
                if let Some(k) = node9 {
                    self.obs.crossings.push(Crossing {
                        id: v,
                        lane: k,
                        waiting_s: x.wait_edge,
                    });
                }
                let link = x.next_link;
                let x = &mut self.vehs[vi];
                x.pos -= len;
                x.lane = self.net.links[link as usize].via;
                x.junction_entry = t_new;
            } else {
                let next = self.vehs[vi].next_lane;
                let x = &mut self.vehs[vi];
                x.pos -= len;
                x.lane = next;
                x.route_idx += 1;
                self.edge_stats[self.net.lanes[next as usize].edge.index()].entered += 1;
                x.wait_edge = 0.0;
                self.enter_edge(vi, next);
            }
        }
        let x = &self.vehs[vi];
        self.transfers.push((x.lane, x.pos, v));
    }

    /// Sets the link a vehicle takes at the end of its lane and the lane it then lands
    /// on (the connection's target lane, as in SUMO).
    pub(super) fn set_next_link(&mut self, vi: usize, link: LinkIdx) {
        let x = &mut self.vehs[vi];
        x.next_link = link;
        x.next_lane = if link == NONE {
            NONE
        } else {
            self.net.links[link as usize].to_lane
        };
    }

    pub(super) fn arrive(&mut self, vi: usize, t_new: f64) {
        let x = &mut self.vehs[vi];
        x.state = VehState::Done;
        x.lane = NONE;
        x.arrived = Some(t_new);
        self.totals.arrived += 1;
        self.obs.arrived.push(Arrival {
            id: vi as u32,
            depart_s: x.depart,
            inserted_s: x.inserted,
            arrived_s: t_new,
        });
    }
}
