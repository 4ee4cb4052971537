//! Observation (end of a step): what the backend reports about node 9 and the network.

use super::*;

impl Engine {
    #[inline(never)]
    pub(super) fn build_observation(&mut self) {
        self.obs.time_s = self.time;
        if !self.net.testbed {
            // Every inserted vehicle not arrived is on a lane but those teleporting.
            self.obs.running =
                (self.totals.departed - self.totals.arrived) as u32 - self.teleporting.len() as u32;
            self.obs.waiting_to_insert = self.pending.iter().map(|(_, q)| q.len() as u32).sum();
            return;
        }
        for k in 0..N_INCOMING_LANES {
            let lane = self.net.node9_incoming[k];
            let len = self.net.lanes[lane as usize].length;
            let out = &mut self.obs.incoming[k];
            out.clear();
            let mut halting = 0;
            for &v in &self.lane_q[lane as usize] {
                let x = &self.vehs[v as usize];
                if x.speed < HALTING_SPEED_MPS {
                    halting += 1;
                }
                out.push(VehicleObs {
                    id: v,
                    distance_m: (len - x.pos).mx(0.0),
                    speed_mps: x.speed,
                    length_m: x.length,
                    waiting_s: x.wait_edge,
                    fuel_ml: fuel_ml_per_step(x.speed, x.accel),
                });
            }
            self.obs.incoming_halting[k] = halting;
        }
        for k in 0..self.net.node9_exit.len() {
            let lane = self.net.node9_exit[k];
            let q = &self.lane_q[lane as usize];
            self.obs.exit_vehicles[k] = q.len() as u32;
            self.obs.exit_halting[k] = q
                .iter()
                .filter(|&&v| self.vehs[v as usize].speed < HALTING_SPEED_MPS)
                .count() as u32;
        }
        let running = self.lane_q.iter().map(|q| q.len()).sum::<usize>();
        self.obs.running = running as u32;
        self.obs.waiting_to_insert = self.pending.iter().map(|(_, q)| q.len() as u32).sum();
    }
}
