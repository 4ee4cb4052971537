//! Runtime state and the step function of the native simulator.
//!
//! One step is 1 s and has SUMO's order of work, each sub-phase reading only what the
//! previous ones produced (fixed-step, two-phase updates as in CityFlow's `nextStep`):
//! 1. **approach**: every vehicle within its look-ahead of the next junction registers
//!    its approach (arrival and leave times) on the link, as SUMO's `setApproaching`;
//! 2. **plan**: every vehicle's next speed from the state at the start of the step
//!    (Krauss: lane limit, leaders across lanes and junctions, red/yellow, yielding at
//!    minor links, no entry without room behind the junction), then dawdling;
//! 3. **move**: all vehicles advance `pos += v` at once, landing on the target lane of
//!    the connection they take (as in SUMO); arrivals, stop-line crossings; waiting
//!    time, halting and fuel; then strategic lane changes toward a lane that leads to
//!    the next edge, where the gaps are secure; jam teleports;
//! 4. **insert**: pending trips enter their source edge where there is room.
//!
//! Static data ([`Network`]) is apart from this state. Nothing is allocated per step
//! once the buffers have grown; every random draw comes from one seeded ChaCha stream
//! in a fixed order, so the same seed gives the same run bit for bit.

use crate::fuel::fuel_ml_per_step;
use crate::krauss::{self, FastMinMax, Params};
use crate::network::{ConflictKind, Control, LaneIdx, LinkIdx, Network};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use vclight_core::backend::{Arrival, Crossing, Observation, VehicleObs, HALTING_SPEED_MPS};
use vclight_core::control::{steps_of, FixedTime};
use vclight_core::demand::Trip;
use vclight_core::guard::PhaseGuard;
use vclight_core::junction::{lane_signals, SignalState, N_INCOMING_LANES};
use vclight_core::testbed::{EdgeId, Testbed};

mod insert;
mod lanes;

const NONE: u32 = u32::MAX;

/// Behaviour parameters of the native simulator (SUMO's defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    /// A lane's front vehicle stuck this long (consecutive waiting) is teleported (s).
    pub time_to_teleport_s: f64,
    /// Where vehicles stop before a red or yellow signal (m before the line;
    /// SUMO's `jmStoplineGap`).
    pub stop_line_gap_m: f64,
    /// Distance from which a vehicle at a minor link can see the foes (m); farther
    /// away it approaches as if to stop (netconvert's default visibility).
    pub minor_visibility_m: f64,
    /// Gap a minor vehicle keeps to foes before and after them (s). SUMO's
    /// `jmTimegapMinor` is 1 s, but SUMO also lets a minor left turn wait inside the
    /// junction (its internal junction) so the lane behind it keeps flowing; the native
    /// model waits at the stop line instead, and 0.5 s gives the same node-9 throughput,
    /// waiting and travel times as SUMO 1.28 on the testbed (mean of seeds 1–3 at 1000
    /// and 2000 veh/h, fixed time: see the SUMO parity test).
    pub gap_acceptance_s: f64,
    /// Waiting time after which a minor vehicle is fully impatient (s).
    pub time_to_impatience_s: f64,
    /// Overrides every vehicle type's driver imperfection σ (0 makes runs free of
    /// dawdling, for scripted checks); `None` keeps the types' values.
    pub sigma: Option<f64>,
    /// Overrides the speed-factor deviation (0: every vehicle drives at the limit).
    pub speed_dev: Option<f64>,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            time_to_teleport_s: 300.0,
            stop_line_gap_m: 1.0,
            minor_visibility_m: 4.5,
            gap_acceptance_s: 0.5,
            time_to_impatience_s: 180.0,
            sigma: None,
            speed_dev: None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum VehState {
    NotYet,
    Pending,
    Running,
    Teleporting,
    Done,
}

#[derive(Debug, Clone)]
struct Veh {
    state: VehState,
    lane: LaneIdx,
    pos: f64,
    speed: f64,
    accel: f64,
    p: Params,
    length: f64,
    min_gap: f64,
    factor: f64,
    speed_dev: f64,
    route_start: u32,
    route_len: u16,
    route_idx: u16,
    next_link: LinkIdx,
    next_lane: LaneIdx,
    wait_consec: f64,
    wait_edge: f64,
    depart: f64,
    inserted: f64,
    junction_entry: f64,
    /// This step's lane limit (never below comfortable braking), set in phase 1.
    lmax: f64,
    /// This step's look-ahead distance, set in phase 1.
    look: f64,
}

#[derive(Debug, Clone, Copy)]
struct ApproachRec {
    arrival: f64,
    arrival_braking: f64,
    leave: f64,
}

/// A read-only view of a running vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleView {
    /// Current lane.
    pub lane: LaneIdx,
    /// Front position from the lane start (m).
    pub pos: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Speed change over the last step (m/s²).
    pub accel: f64,
    /// Length (m).
    pub length: f64,
    /// minGap (m).
    pub min_gap: f64,
    /// vclight's waiting time on the current edge (s).
    pub waiting_s: f64,
    /// SUMO's consecutive waiting time (s).
    pub consecutive_waiting_s: f64,
}

/// Per-edge totals over a run, as SUMO's edge data (`entered`, `left`, `waitingTime`,
/// `sampledSeconds`): for comparing the backends edge by edge.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct EdgeStats {
    /// Vehicles that entered the edge from a junction (insertions not counted).
    pub entered: u64,
    /// Vehicles that left it into a junction.
    pub left: u64,
    /// Σ steps vehicles on it had speed < 0.1 m/s.
    pub waiting_s: f64,
    /// Σ steps vehicles were on it.
    pub sampled_s: f64,
}

/// Totals over a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Totals {
    /// Vehicles inserted.
    pub departed: u64,
    /// Vehicles arrived (teleported ones that left the network included).
    pub arrived: u64,
    /// Jam teleports.
    pub teleports: u64,
    /// Σ over steps of running vehicles.
    pub vehicle_steps: u64,
    /// Pairs of vehicles that swapped lanes to resolve a mutual block.
    pub swaps: u64,
}

/// The simulation state.
#[derive(Debug, Clone)]
pub struct Engine {
    net: Network,
    cfg: SimConfig,
    vehs: Vec<Veh>,
    routes: Vec<EdgeId>,
    /// Vehicles of each lane, front (nearest the lane end) first.
    lane_q: Vec<Vec<u32>>,
    signals: [SignalState; N_INCOMING_LANES],
    time: f64,
    rng: ChaCha8Rng,
    next_trip: usize,
    /// Pending trips per source edge, FIFO.
    pending: Vec<(EdgeId, VecDeque<u32>)>,
    teleporting: Vec<u32>,
    approaches: Vec<Vec<ApproachRec>>,
    next_speed: Vec<f64>,
    transfers: Vec<(LaneIdx, f64, u32)>,
    obs: Observation,
    totals: Totals,
    edge_stats: Vec<EdgeStats>,
}

impl Engine {
    /// A fresh simulation of `trips` (sorted by departure) on `tb` with `seed`.
    pub fn new(tb: &Testbed, trips: &[Trip], seed: u64, cfg: SimConfig) -> Result<Self, String> {
        let net = Network::build(tb);
        let mut routes = Vec::new();
        let mut vehs = Vec::with_capacity(trips.len());
        let mut sources: Vec<EdgeId> = Vec::new();
        for (i, t) in trips.iter().enumerate() {
            if t.id as usize != i {
                return Err(format!(
                    "trip ids must be 0..n in order; trip {i} has id {}",
                    t.id
                ));
            }
            if i > 0 && trips[i - 1].depart_s > t.depart_s {
                return Err(format!("trips must be sorted by departure (trip {i})"));
            }
            let edges = tb
                .route_edges(&t.route)
                .ok_or_else(|| format!("trip {i}: route is not a path"))?;
            if edges.len() < 2 {
                return Err(format!("trip {i}: route needs at least two edges"));
            }
            if let Some((k, from, to)) = net.unconnected_step(&edges) {
                return Err(format!(
                    "trip {i}: no lane of edge {} leads to edge {} (step {k} of its route; \
                     U-turns are not allowed at the testbed's junctions)",
                    from.0, to.0
                ));
            }
            if !sources.contains(&edges[0]) {
                sources.push(edges[0]);
            }
            let vt = t.class.params();
            vehs.push(Veh {
                state: VehState::NotYet,
                lane: NONE,
                pos: 0.0,
                speed: 0.0,
                accel: 0.0,
                p: Params {
                    accel: vt.accel,
                    decel: vt.decel,
                    emergency_decel: vt.emergency_decel,
                    tau: vt.tau,
                    sigma: cfg.sigma.unwrap_or(vt.sigma),
                    max_speed: vt.max_speed,
                },
                length: vt.length_m,
                min_gap: vt.min_gap,
                factor: 1.0,
                speed_dev: vt.speed_dev,
                route_start: routes.len() as u32,
                route_len: edges.len() as u16,
                route_idx: 0,
                next_link: NONE,
                next_lane: NONE,
                wait_consec: 0.0,
                wait_edge: 0.0,
                depart: t.depart_s,
                inserted: f64::NAN,
                junction_entry: 0.0,
                lmax: 0.0,
                look: 0.0,
            });
            routes.extend(edges);
        }
        sources.sort();
        let n_lanes = net.lanes.len();
        let n_links = net.links.len();
        let mut e = Engine {
            net,
            cfg,
            next_speed: vec![0.0; vehs.len()],
            vehs,
            routes,
            lane_q: vec![Vec::new(); n_lanes],
            signals: [SignalState::Red; N_INCOMING_LANES],
            time: 0.0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            next_trip: 0,
            pending: sources.into_iter().map(|s| (s, VecDeque::new())).collect(),
            teleporting: Vec::new(),
            approaches: vec![Vec::new(); n_links],
            transfers: Vec::new(),
            obs: Observation::empty(),
            totals: Totals::default(),
            edge_stats: vec![EdgeStats::default(); tb.edges.len()],
        };
        // Right turns are never signalled; everything else starts red.
        for (k, s) in e.signals.iter_mut().enumerate() {
            if k % 4 == 0 {
                *s = SignalState::GreenYield;
            }
        }
        e.insert_pending();
        e.build_observation();
        Ok(e)
    }

    /// The static network.
    pub fn network(&self) -> &Network {
        &self.net
    }

    /// Simulation time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Totals so far.
    pub fn totals(&self) -> Totals {
        self.totals
    }

    /// Per-edge totals so far, by edge index.
    pub fn edge_stats(&self) -> &[EdgeStats] {
        &self.edge_stats
    }

    /// The last observation.
    pub fn observation(&self) -> &Observation {
        &self.obs
    }

    /// Sets node 9's 16 lane signals.
    pub fn set_signals(&mut self, s: &[SignalState; N_INCOMING_LANES]) {
        self.signals = *s;
    }

    /// Whether every trip has ended.
    pub fn finished(&self) -> bool {
        self.totals.arrived as usize == self.vehs.len()
    }

    /// Vehicles on each lane, front first, as `(trip id, front position, length)`:
    /// for invariant checks in tests.
    pub fn lane_contents(&self, lane: LaneIdx) -> Vec<(u32, f64, f64)> {
        self.lane_q[lane as usize]
            .iter()
            .map(|&v| {
                let x = &self.vehs[v as usize];
                (v, x.pos, x.length)
            })
            .collect()
    }

    /// One vehicle's kinematic state, or `None` when it is not on the network.
    pub fn vehicle(&self, id: u32) -> Option<VehicleView> {
        let x = self.vehs.get(id as usize)?;
        (x.state == VehState::Running).then_some(VehicleView {
            lane: x.lane,
            pos: x.pos,
            speed: x.speed,
            accel: x.accel,
            length: x.length,
            min_gap: x.min_gap,
            waiting_s: x.wait_edge,
            consecutive_waiting_s: x.wait_consec,
        })
    }

    /// Runs the paper's fixed-time plan (SPEC §8, through the core phase guard) until
    /// `until_s`, calling `on_step` after every step.
    pub fn run_fixed_time(&mut self, until_s: f64, mut on_step: impl FnMut(&Engine)) {
        let guard = PhaseGuard::new(Default::default()).expect("default guard");
        let mut ctl = FixedTime::paper(guard);
        while self.time < until_s {
            let plan = ctl.next_plan().expect("fixed plan");
            for iv in &plan.intervals {
                self.set_signals(&lane_signals(&iv.signals));
                for _ in 0..steps_of(iv.duration_s) {
                    if self.time >= until_s {
                        return;
                    }
                    self.step();
                    on_step(self);
                }
            }
        }
    }

    /// Vehicles in each state: `(not yet due, pending insertion, running, teleporting, done)`.
    pub fn state_counts(&self) -> (usize, usize, usize, usize, usize) {
        let mut c = (0, 0, 0, 0, 0);
        for v in &self.vehs {
            match v.state {
                VehState::NotYet => c.0 += 1,
                VehState::Pending => c.1 += 1,
                VehState::Running => c.2 += 1,
                VehState::Teleporting => c.3 += 1,
                VehState::Done => c.4 += 1,
            }
        }
        c
    }

    #[inline]
    fn route_edge(&self, v: &Veh, k: u16) -> Option<EdgeId> {
        (k < v.route_len).then(|| self.routes[(v.route_start + k as u32) as usize])
    }

    /// The lane of `edge` a vehicle heading next to `after` takes: among the lanes with a
    /// link to `after` (all lanes on the last edge), the one with the most free space at
    /// its start; ties go to the rightmost.
    fn choose_lane(&self, edge: EdgeId, after: Option<EdgeId>) -> LaneIdx {
        let mut best = NONE;
        let mut best_space = f64::NEG_INFINITY;
        for &l in &self.net.edge_lanes[edge.index()] {
            if let Some(a) = after {
                if self.net.link_to(l, a).is_none() {
                    continue;
                }
            }
            let space = self.free_space(l);
            if space > best_space + 1e-9 {
                best = l;
                best_space = space;
            }
        }
        assert!(best != NONE, "edge {edge:?} has no lane toward {after:?}");
        best
    }

    /// Back position of the last vehicle on a lane, or the lane length when empty.
    fn free_space(&self, l: LaneIdx) -> f64 {
        match self.lane_q[l as usize].last() {
            Some(&v) => {
                let x = &self.vehs[v as usize];
                x.pos - x.length
            }
            None => self.net.lanes[l as usize].length,
        }
    }

    /// Advances one second.
    pub fn step(&mut self) {
        let t_new = self.time + 1.0;
        self.obs.clear();
        self.register_approaches();
        self.plan();
        self.move_all(t_new);
        self.change_lanes();
        self.teleport_stuck(t_new);
        self.time = t_new;
        self.insert_pending();
        self.build_observation();
    }

    fn lane_max(&self, x: &Veh, lane: LaneIdx) -> f64 {
        (self.net.lanes[lane as usize].speed * x.factor).mn(x.p.max_speed)
    }

    /// Phase 1: target lanes after the junction and approach registrations.
    fn register_approaches(&mut self) {
        for a in &mut self.approaches {
            a.clear();
        }
        for lane in 0..self.lane_q.len() {
            let info = &self.net.lanes[lane];
            for qi in 0..self.lane_q[lane].len() {
                let v = self.lane_q[lane][qi] as usize;
                let x = &mut self.vehs[v];
                let lmax = (info.speed * x.factor)
                    .mn(x.p.max_speed)
                    .mx(krauss::min_next_speed(&x.p, x.speed));
                let max_v = krauss::max_next_speed(&x.p, x.speed).mn(lmax);
                x.lmax = lmax;
                x.look = max_v + krauss::brake_gap(max_v, x.p.decel, x.p.tau);
                let x = &self.vehs[v];
                if let Some(link) = info.internal {
                    // On the junction: committed, leaves when its back clears the path.
                    let rest = info.length - x.pos + x.length;
                    let leave = self.time + rest / x.speed.mx(0.5);
                    self.approaches[link as usize].push(ApproachRec {
                        arrival: x.junction_entry,
                        arrival_braking: x.junction_entry,
                        leave,
                    });
                    continue;
                }
                if x.next_link == NONE {
                    continue;
                }
                let seen = info.length - x.pos;
                let lane_max = x.lmax;
                if seen > x.look {
                    continue;
                }
                let link = x.next_link;
                let lk = &self.net.links[link as usize];
                let can_brake =
                    seen > krauss::brake_gap(x.speed, x.p.decel, 0.0) || x.speed < x.p.decel;
                let will_pass = match lk.control {
                    Control::Signal(k) => match self.signals[k as usize] {
                        SignalState::Red => false,
                        SignalState::Yellow => !can_brake,
                        _ => true,
                    },
                    Control::Priority(_) => true,
                };
                if !will_pass {
                    continue;
                }
                let via = &self.net.lanes[lk.via as usize];
                let v_link = lane_max.mn(via.speed * x.factor);
                let arrival = self.time + arrival_time(seen, x.speed, x.p.accel, v_link);
                let cross = arrival_time(
                    via.length + x.length,
                    v_link.mn(x.speed.mx(v_link)),
                    x.p.accel,
                    via.speed * x.factor,
                );
                self.approaches[link as usize].push(ApproachRec {
                    arrival,
                    arrival_braking: if can_brake { arrival + 30.0 } else { arrival },
                    leave: arrival + cross,
                });
            }
        }
    }

    /// Phase 2: every vehicle's next speed.
    fn plan(&mut self) {
        for lane in 0..self.lane_q.len() {
            let n = self.lane_q[lane].len();
            for qi in 0..n {
                let v = self.lane_q[lane][qi] as usize;
                let v_pos = self.safe_speed(lane as LaneIdx, qi, v);
                let r: f64 = self.rng.random();
                let x = &self.vehs[v];
                self.next_speed[v] = krauss::finalize(&x.p, x.speed, v_pos, r);
            }
        }
    }

    /// The Krauss safe speed of vehicle `v`, `qi`-th from the front of `lane`.
    fn safe_speed(&self, lane: LaneIdx, qi: usize, v: usize) -> f64 {
        let x = &self.vehs[v];
        let info = &self.net.lanes[lane as usize];
        let q = &self.lane_q[lane as usize];
        let lane_max = x.lmax;
        let mut v_pos = krauss::max_next_speed(&x.p, x.speed).mn(lane_max);
        let look = x.look;
        if qi > 0 {
            let l = &self.vehs[q[qi - 1] as usize];
            let gap = l.pos - l.length - x.pos - x.min_gap;
            // Beyond the look-ahead (SUMO's own horizon) a leader cannot bind.
            if gap < look {
                v_pos = v_pos.mn(krauss::follow_speed(&x.p, x.speed, gap, l.speed, l.p.decel));
            }
        }
        let seen = info.length - x.pos;
        if info.internal.is_some() {
            if qi == 0 {
                v_pos = v_pos.mn(self.beyond(x, x.next_lane, seen, v));
            }
            return v_pos;
        }
        if x.next_link == NONE {
            if x.route_idx + 1 < x.route_len {
                // On a lane that does not lead on: wait at its end for a lane change.
                v_pos = v_pos.mn(krauss::stop_speed(&x.p, x.speed, (seen - 0.1).mx(0.0)));
            }
            return v_pos;
        }
        if seen > look {
            return v_pos;
        }
        let lk = &self.net.links[x.next_link as usize];
        let can_brake = seen > krauss::brake_gap(x.speed, x.p.decel, 0.0) || x.speed < x.p.decel;
        let mut stop: Option<f64> = None;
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
        if stop.is_none() && can_brake {
            let offset = if minor {
                0.1
            } else {
                self.cfg.stop_line_gap_m.mn(seen)
            };
            if minor && seen > self.cfg.minor_visibility_m {
                stop = Some(0.1);
            } else if (minor && self.blocked_by_foes(x, lane_max, seen))
                || self.junction_occupied(x.next_link)
                || !self.room_behind(x)
            {
                stop = Some(offset);
            }
        }
        if let Some(off) = stop {
            return v_pos.mn(krauss::stop_speed(&x.p, x.speed, (seen - off).mx(0.0)));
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
        }
        v_pos
    }

    /// Safe speed toward the lane after a junction: its last vehicle and vehicles on
    /// other junction paths merging into it ahead of us. `dist` is our distance to the
    /// start of `target`.
    fn beyond(&self, x: &Veh, target: LaneIdx, dist: f64, me: usize) -> f64 {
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
        for &lk in &self.net.edge_incoming_links[edge.index()] {
            let via = self.net.links[lk as usize].via;
            let via_len = self.net.lanes[via as usize].length;
            for &u in &self.lane_q[via as usize] {
                if u as usize == me {
                    continue;
                }
                let l = &self.vehs[u as usize];
                if l.next_lane != target {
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

    /// Whether a foe this minor link yields to is due at the conflict too soon.
    fn blocked_by_foes(&self, x: &Veh, lane_max: f64, seen: f64) -> bool {
        let lk = &self.net.links[x.next_link as usize];
        let via = &self.net.lanes[lk.via as usize];
        let v_link = lane_max.mn(via.speed * x.factor);
        let arrival = self.time + arrival_time(seen, x.speed, x.p.accel, v_link);
        let leave = arrival
            + arrival_time(
                via.length + x.length,
                x.speed.mn(v_link),
                x.p.accel,
                via.speed * x.factor,
            );
        let impatience = (x.wait_consec / self.cfg.time_to_impatience_s).clamp(0.0, 1.0);
        let look = self.cfg.gap_acceptance_s;
        for f in &lk.foes {
            let yields = match (lk.control, self.net.links[f.link as usize].control) {
                (Control::Signal(_), Control::Signal(k)) => {
                    self.signals[k as usize] == SignalState::Green
                }
                _ => f.yields,
            };
            if !yields {
                continue;
            }
            for a in &self.approaches[f.link as usize] {
                let foe_arrival = (1.0 - impatience) * a.arrival + impatience * a.arrival_braking;
                let blocked = if a.leave < arrival {
                    f.kind == ConflictKind::Merge && arrival - a.leave < look
                } else {
                    foe_arrival <= leave + look
                };
                if blocked {
                    return true;
                }
            }
        }
        false
    }

    /// Whether a vehicle is on a path crossing this link's (it entered first).
    fn junction_occupied(&self, link: LinkIdx) -> bool {
        let lk = &self.net.links[link as usize];
        lk.foes.iter().any(|f| {
            f.kind == ConflictKind::Cross
                && !self.lane_q[self.net.links[f.link as usize].via as usize].is_empty()
        })
    }

    /// Whether the vehicle fits behind the junction (SUMO's junction blocking rule): the
    /// space on its target lane up to a (nearly) standing last vehicle, minus what the
    /// vehicles already on the junction toward it need, holds its length + minGap.
    fn room_behind(&self, x: &Veh) -> bool {
        let target = x.next_lane;
        if target == NONE {
            return true;
        }
        let mut space = match self.lane_q[target as usize].last() {
            Some(&u) => {
                let l = &self.vehs[u as usize];
                if l.speed < 1.0 {
                    l.pos - l.length
                } else {
                    f64::INFINITY
                }
            }
            None => f64::INFINITY,
        };
        let edge = self.net.lanes[target as usize].edge;
        for &lk in &self.net.edge_incoming_links[edge.index()] {
            for &u in &self.lane_q[self.net.links[lk as usize].via as usize] {
                let l = &self.vehs[u as usize];
                if l.next_lane == target {
                    space -= l.length + l.min_gap;
                }
            }
        }
        space >= x.length + x.min_gap
    }

    /// Phase 3: move everybody.
    fn move_all(&mut self, t_new: f64) {
        self.transfers.clear();
        let mut fuel = 0.0;
        for lane in 0..self.lane_q.len() {
            let len = self.net.lanes[lane].length;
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
                if x.pos >= len {
                    leaving += 1;
                }
                if nv <= HALTING_SPEED_MPS {
                    x.wait_consec += 1.0;
                } else {
                    x.wait_consec = 0.0;
                }
                if nv < HALTING_SPEED_MPS {
                    x.wait_edge += 1.0;
                    halting += 1;
                }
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
    fn enqueue(&mut self, lane: LaneIdx, v: u32) {
        let pos = self.vehs[v as usize].pos;
        let q = &mut self.lane_q[lane as usize];
        let mut at = q.len();
        while at > 0 && self.vehs[q[at - 1] as usize].pos < pos {
            at -= 1;
        }
        q.insert(at, v);
        self.vehs[v as usize].lane = lane;
    }

    /// Carries a vehicle whose front passed the end of its lane onto the next lanes,
    /// or ends its trip.
    fn advance(&mut self, v: u32, t_new: f64) {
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
                let after = self.route_edge(&self.vehs[vi], self.vehs[vi].route_idx + 1);
                let link = after.map_or(NONE, |a| self.net.link_to(next, a).unwrap_or(NONE));
                self.set_next_link(vi, link);
            }
        }
        let x = &self.vehs[vi];
        self.transfers.push((x.lane, x.pos, v));
    }

    /// Sets the link a vehicle takes at the end of its lane and the lane it then lands
    /// on (the connection's target lane, as in SUMO).
    fn set_next_link(&mut self, vi: usize, link: LinkIdx) {
        let x = &mut self.vehs[vi];
        x.next_link = link;
        x.next_lane = if link == NONE {
            NONE
        } else {
            self.net.links[link as usize].to_lane
        };
    }

    fn arrive(&mut self, vi: usize, t_new: f64) {
        let x = &mut self.vehs[vi];
        x.state = VehState::Done;
        x.lane = NONE;
        self.totals.arrived += 1;
        self.obs.arrived.push(Arrival {
            id: vi as u32,
            depart_s: x.depart,
            inserted_s: x.inserted,
            arrived_s: t_new,
        });
    }

    fn build_observation(&mut self) {
        self.obs.time_s = self.time;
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

/// Time to cover `d` metres from speed `v0`, accelerating at `a` up to `vmax`.
fn arrival_time(d: f64, v0: f64, a: f64, vmax: f64) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    let vmax = vmax.mx(0.1);
    if v0 >= vmax {
        return d / v0.mx(0.1);
    }
    let t_acc = (vmax - v0) / a;
    let d_acc = (v0 + vmax) / 2.0 * t_acc;
    if d <= d_acc {
        ((v0 * v0 + 2.0 * a * d).sqrt() - v0) / a
    } else {
        t_acc + (d - d_acc) / vmax
    }
}

use vclight_core::random::standard_normal as normal;
