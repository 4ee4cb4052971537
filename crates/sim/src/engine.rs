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
//! Each phase lives in its own file: `right_of_way` (1, and the junction checks of 2),
//! `planning` (2), `motion` (3), `lanes` (lane changes), `insert` (4 and teleports),
//! `observe` (what a step reports).
//!
//! Static data ([`Network`]) is apart from this state. Nothing is allocated per step
//! once the buffers have grown; every random draw comes from one seeded ChaCha stream
//! in a fixed order, so the same seed gives the same run bit for bit.

use crate::fuel::fuel_ml_per_step;
use crate::krauss::{self, FastMinMax, Params};
use crate::network::{ConflictKind, Control, LaneIdx, LinkIdx, Network, Reach, ROUTE_LOOKAHEAD};
pub use config::SimConfig;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use vclight_core::backend::{Arrival, Crossing, Observation, VehicleObs, HALTING_SPEED_MPS};
use vclight_core::demand::Trip;
use vclight_core::junction::{SignalState, N_INCOMING_LANES};
use vclight_core::testbed::{EdgeId, Testbed};

#[cfg(test)]
mod best_lanes_tests;
mod config;
mod insert;
#[cfg(test)]
mod inside_tests;
mod lane_set;
mod lanes;
mod motion;
mod observe;
mod planning;
mod right_of_way;
use lane_set::LaneSet;
#[cfg(test)]
mod tests;

const NONE: u32 = u32::MAX;
const NO_REACH: Reach = Reach {
    steps: 0,
    metres: 0.0,
};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum VehState {
    NotYet,
    Pending,
    Running,
    Teleporting,
    Done,
}

/// One vehicle's runtime state. Laid out hot first (`repr(C)`, cache-line aligned):
/// each phase walks every vehicle, so the fields every phase reads share the first
/// cache lines and the ones read on departure, arrival or a lane change come last.
#[derive(Debug, Clone)]
#[repr(C, align(64))]
struct Veh {
    // Line 0: where it is and where it goes (every phase).
    pos: f64,
    speed: f64,
    lane: LaneIdx,
    next_link: LinkIdx,
    next_lane: LaneIdx,
    route_idx: u16,
    route_len: u16,
    state: VehState,
    /// Whether, in the last step's plan, it stopped at the link ahead for its right of
    /// way (not for a light): then it does not register as approaching (SUMO's request).
    holds: bool,
    /// Its vehicle class bit: the lanes it may use.
    class: u8,
    length: f64,
    min_gap: f64,
    /// This step's lane limit (never below comfortable braking), set in phase 1.
    lmax: f64,
    // Line 1: car following (approach, plan).
    p: Params,
    /// This step's look-ahead distance, set in phase 1.
    look: f64,
    factor: f64,
    // Line 2: motion's counters and the lane-change model's per-step values.
    accel: f64,
    wait_consec: f64,
    /// SUMO's tripinfo `waitingTime` so far (s at ≤ 0.1 m/s).
    wait_total: f64,
    wait_edge: f64,
    /// SUMO's tripinfo `timeLoss` so far (s).
    time_loss: f64,
    /// The speed a blocked changer asked of it in the last lane-change pass, for this
    /// step (∞: none; [`SimConfig::sumo_cooperation`]).
    help_cap: f64,
    /// LC2013's look-ahead speed (m/s): its speed when rising, else 0.9 of the last
    /// value and 0.1 of its speed; sets how early a strategic change turns urgent.
    look_ahead_speed: f64,
    /// Simulation time of its last lane change (no vehicle changes twice in a step).
    changed_at: f64,
    // Line 3: the lane-change model's wishes and parameters.
    junction_entry: f64,
    /// LC2013's speed-gain wish: positive toward the left, negative toward the right.
    gain_wish: f64,
    /// LC2013's keep-right wish (negative: toward the right).
    keep_right_wish: f64,
    /// `lcSpeedGain` and `lcKeepRight` of its type (read by every step's lane-change
    /// pass).
    lc_speed_gain: f64,
    lc_keep_right: f64,
    // Cold: read when it departs, arrives, enters an edge or changes lanes.
    speed_mean: f64,
    speed_dev: f64,
    route_start: u32,
    depart: f64,
    inserted: f64,
    arrived: Option<f64>,
    /// Per lane of its current edge (by index, up to [`LC_LANES`]), how far that lane
    /// leads along its route: set when it enters the edge, for the lane-change model.
    edge_reach: [Reach; LC_LANES],
}

// The hot lines stay where the layout above puts them (a field added in the middle
// would silently push the others into the next cache line).
const _: () = {
    assert!(std::mem::offset_of!(Veh, p) == 64);
    assert!(std::mem::offset_of!(Veh, accel) == 128);
    assert!(std::mem::offset_of!(Veh, junction_entry) == 192);
    assert!(std::mem::offset_of!(Veh, lc_keep_right) == 224);
};

/// Lanes of an edge the lane-change model compares (wider edges: the first ones).
const LC_LANES: usize = 8;

#[derive(Debug, Clone, Copy)]
struct ApproachRec {
    arrival: f64,
    arrival_braking: f64,
    leave: f64,
    /// Speed leaving the link's path (m/s).
    leave_speed: f64,
    /// Speed at the link if it brakes now at its decel (0: it can stop before it).
    arrival_speed_braking: f64,
    /// Distance to the link when registered (m; 0 on the junction).
    dist: f64,
    /// Its deceleration (m/s²).
    decel: f64,
    /// Its speed when registered (m/s).
    speed: f64,
    /// Where its back is along the link's path (m; `NEG_INFINITY` while it approaches).
    back: f64,
}

/// One vehicle for [`Engine::with`]: when it departs, its edges, its type.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleSpec {
    /// Scheduled departure (s).
    pub depart_s: f64,
    /// Its edges (each step connected by some lane).
    pub route: Vec<EdgeId>,
    /// Krauss parameters (the vType's).
    pub params: Params,
    /// Length (m).
    pub length_m: f64,
    /// minGap (m).
    pub min_gap_m: f64,
    /// Mean speed factor.
    pub speed_factor: f64,
    /// Speed-factor deviation.
    pub speed_dev: f64,
    /// SUMO's `lcSpeedGain`: eagerness to change lanes for speed (0: never; SUMO's
    /// default 1).
    pub lc_speed_gain: f64,
    /// SUMO's `lcKeepRight`: eagerness to return to the right (0: never; SUMO's
    /// default 1).
    pub lc_keep_right: f64,
    /// Its vehicle class ([`crate::network::class`] bit): which lanes it may use.
    pub class: u8,
}

/// A vehicle's trip so far, as SUMO's tripinfo has it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TripState {
    /// Scheduled departure (s).
    pub scheduled_s: f64,
    /// Insertion (s).
    pub inserted_s: Option<f64>,
    /// Arrival (s).
    pub arrived_s: Option<f64>,
    /// Time lost below the ideal speed (s).
    pub time_loss_s: f64,
    /// Seconds at ≤ 0.1 m/s.
    pub waiting_s: f64,
}

/// A vehicle on a lane (see [`Engine::lane_vehicles`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneVehicle {
    /// Its index in the engine's vehicles.
    pub id: u32,
    /// Distance from its front to the lane end (m).
    pub to_end_m: f64,
    /// Speed (m/s).
    pub speed_mps: f64,
    /// Length (m).
    pub length_m: f64,
    /// Seconds below 0.1 m/s since entering the current edge.
    pub waiting_s: f64,
    /// Fuel this step (mL).
    pub fuel_ml: f64,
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
    /// Lane changes, every kind (a swap counts as two), as SUMO's
    /// `--lanechange-output` counts them.
    #[serde(default)]
    pub lane_changes: u64,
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
    /// The lanes that may hold vehicles (every lane a vehicle entered since it was
    /// last found empty): the step's phases visit only these, in lane order.
    occupied: LaneSet,
    /// One state per signal slot ([`Network::signals`]).
    signals: Vec<SignalState>,
    time: f64,
    rng: ChaCha8Rng,
    next_trip: usize,
    /// Pending trips per source edge, FIFO.
    pending: Vec<(EdgeId, VecDeque<u32>)>,
    teleporting: Vec<u32>,
    /// Vehicles whose jam teleport started this step.
    teleported: Vec<u32>,
    approaches: Vec<Vec<ApproachRec>>,
    /// Per link, whether another link's right of way reads its approaches (it is among
    /// some link's foes, or its internal junction's): phase 1 registers vehicles only
    /// on those, since no one asks about the others.
    watched: Vec<bool>,
    next_speed: Vec<f64>,
    transfers: Vec<(LaneIdx, f64, u32)>,
    obs: Observation,
    totals: Totals,
    edge_stats: Vec<EdgeStats>,
    /// Per lane, lane changes off it and onto it ([`Engine::lane_changes`]).
    lane_changes: Vec<[u32; 2]>,
}

impl Engine {
    /// A fresh simulation of `trips` (sorted by departure) on `tb` with `seed`: the
    /// testbed's checked-in `.net.xml` through the import ([`crate::testbed`]).
    pub fn new(tb: &Testbed, trips: &[Trip], seed: u64, cfg: SimConfig) -> Result<Self, String> {
        let net = crate::testbed::testbed_network(tb)?;
        let mut specs = Vec::with_capacity(trips.len());
        for (i, t) in trips.iter().enumerate() {
            if t.id as usize != i {
                return Err(format!(
                    "trip ids must be 0..n in order; trip {i} has id {}",
                    t.id
                ));
            }
            let edges = tb
                .route_edges(&t.route)
                .ok_or_else(|| format!("trip {i}: route is not a path"))?;
            if edges.len() < 2 {
                return Err(format!("trip {i}: route needs at least two edges"));
            }
            if i > 0 && trips[i - 1].depart_s > t.depart_s {
                return Err(format!("trips must be sorted by departure (trip {i})"));
            }
            if let Some((k, from, to)) = net.unconnected_step(&edges, crate::network::class::ALL) {
                return Err(format!(
                    "trip {i}: no lane of edge {} leads to edge {} (step {k} of its route; \
                     U-turns are not allowed at the testbed's junctions)",
                    from.0, to.0
                ));
            }
            let vt = t.class.params();
            specs.push(VehicleSpec {
                depart_s: t.depart_s,
                route: edges,
                params: Params {
                    accel: vt.accel,
                    decel: vt.decel,
                    emergency_decel: vt.emergency_decel,
                    tau: vt.tau,
                    sigma: vt.sigma,
                    max_speed: vt.max_speed,
                },
                length_m: vt.length_m,
                min_gap_m: vt.min_gap,
                speed_factor: 1.0,
                speed_dev: vt.speed_dev,
                // The testbed's vTypes switch speed gain and keep right off (SPEC §9).
                lc_speed_gain: 0.0,
                lc_keep_right: 0.0,
                // Every testbed lane is open to every class.
                class: crate::network::class::PASSENGER,
            });
        }
        let n_edges = tb.edges.len();
        let mut e = Self::with(net, n_edges, &specs, 0.0, seed, cfg)?;
        // Right turns are never signalled; everything else starts red.
        for (k, s) in e.signals.iter_mut().enumerate() {
            if k % 4 == 0 {
                *s = SignalState::GreenYield;
            }
        }
        e.build_observation();
        Ok(e)
    }

    /// A fresh simulation of `vehicles` (sorted by departure) on any network (an
    /// imported one: [`Network::from_net`]) from `begin_s`; every signal starts red.
    pub fn with(
        net: Network,
        n_edges: usize,
        vehicles: &[VehicleSpec],
        begin_s: f64,
        seed: u64,
        cfg: SimConfig,
    ) -> Result<Self, String> {
        let mut routes = Vec::new();
        let mut vehs = Vec::with_capacity(vehicles.len());
        let mut sources: Vec<EdgeId> = Vec::new();
        for (i, t) in vehicles.iter().enumerate() {
            if i > 0 && vehicles[i - 1].depart_s > t.depart_s {
                return Err(format!(
                    "vehicles must be sorted by departure (vehicle {i})"
                ));
            }
            let edges = &t.route;
            if edges.is_empty() {
                return Err(format!("vehicle {i}: empty route"));
            }
            if edges.len() > u16::MAX as usize {
                return Err(format!("vehicle {i}: a route of {} edges", edges.len()));
            }
            if let Some((k, from, to)) = net.unconnected_step(edges, t.class) {
                return Err(format!(
                    "vehicle {i}: no lane of edge {} that its class may use leads to edge {} (step {k} of its route)",
                    from.0, to.0
                ));
            }
            if !net.edge_lanes[edges[0].index()]
                .iter()
                .any(|&l| net.allows(l, t.class))
            {
                return Err(format!(
                    "vehicle {i}: no lane of its first edge {} is open to its class",
                    edges[0].0
                ));
            }
            if !sources.contains(&edges[0]) {
                sources.push(edges[0]);
            }
            let mut p = t.params;
            p.sigma = cfg.sigma.unwrap_or(p.sigma);
            vehs.push(Veh {
                state: VehState::NotYet,
                lane: NONE,
                pos: 0.0,
                speed: 0.0,
                accel: 0.0,
                p,
                length: t.length_m,
                min_gap: t.min_gap_m,
                class: t.class,
                factor: 1.0,
                speed_mean: t.speed_factor,
                speed_dev: t.speed_dev,
                route_start: routes.len() as u32,
                route_len: edges.len() as u16,
                route_idx: 0,
                next_link: NONE,
                next_lane: NONE,
                wait_consec: 0.0,
                wait_edge: 0.0,
                wait_total: 0.0,
                time_loss: 0.0,
                depart: t.depart_s,
                inserted: f64::NAN,
                arrived: None,
                junction_entry: 0.0,
                lmax: 0.0,
                look: 0.0,
                lc_speed_gain: t.lc_speed_gain,
                lc_keep_right: t.lc_keep_right,
                gain_wish: 0.0,
                keep_right_wish: 0.0,
                holds: false,
                changed_at: f64::NEG_INFINITY,
                look_ahead_speed: 0.0,
                help_cap: f64::INFINITY,
                edge_reach: [NO_REACH; LC_LANES],
            });
            routes.extend(edges.iter().copied());
        }
        sources.sort();
        let n_lanes = net.lanes.len();
        let n_links = net.links.len();
        let n_signals = net.signals;
        let watched = watched_links(&net);
        let mut e = Engine {
            net,
            cfg,
            next_speed: vec![0.0; vehs.len()],
            vehs,
            routes,
            lane_q: vec![Vec::new(); n_lanes],
            occupied: LaneSet::new(n_lanes),
            signals: vec![SignalState::Red; n_signals],
            time: begin_s,
            rng: ChaCha8Rng::seed_from_u64(seed),
            next_trip: 0,
            pending: sources.into_iter().map(|s| (s, VecDeque::new())).collect(),
            teleporting: Vec::new(),
            teleported: Vec::new(),
            approaches: vec![Vec::new(); n_links],
            watched,
            transfers: Vec::new(),
            obs: Observation::empty(),
            totals: Totals::default(),
            edge_stats: vec![EdgeStats::default(); n_edges],
            lane_changes: vec![[0; 2]; n_lanes],
        };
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
        self.signals[..N_INCOMING_LANES].copy_from_slice(s);
    }

    /// The vehicles whose jam teleport started in the last step.
    pub fn teleported_now(&self) -> &[u32] {
        &self.teleported
    }

    /// Sets the signal slots from `first` on (an imported traffic light's links), as
    /// many as `states` gives, up to the last slot.
    pub fn set_slots(&mut self, first: usize, states: impl IntoIterator<Item = SignalState>) {
        for (slot, s) in self.signals[first..].iter_mut().zip(states) {
            *slot = s;
        }
    }

    /// Every vehicle's trip as SUMO's tripinfo reports it at this time (running and
    /// never inserted vehicles included), in the order the engine was given them.
    pub fn trips(&self) -> impl Iterator<Item = TripState> + '_ {
        self.vehs.iter().map(|x| TripState {
            scheduled_s: x.depart,
            inserted_s: (!x.inserted.is_nan()).then_some(x.inserted),
            arrived_s: x.arrived,
            time_loss_s: x.time_loss,
            waiting_s: x.wait_total,
        })
    }

    /// The vehicles on a lane, front first, as `(vehicle, distance to the lane end,
    /// speed, length, waiting on this edge, fuel this step in mL)`.
    pub fn lane_vehicles(&self, lane: LaneIdx) -> impl Iterator<Item = LaneVehicle> + '_ {
        let len = self.net.lanes[lane as usize].length;
        self.lane_q[lane as usize].iter().map(move |&v| {
            let x = &self.vehs[v as usize];
            LaneVehicle {
                id: v,
                to_end_m: (len - x.pos).max(0.0),
                speed_mps: x.speed,
                length_m: x.length,
                waiting_s: x.wait_edge,
                fuel_ml: fuel_ml_per_step(x.speed, x.accel),
            }
        })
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

    /// The first lane from `from` on that holds vehicles, in lane order; lanes of the
    /// set found empty leave it. Visiting lanes this way is visiting every lane in
    /// order and skipping the empty ones, a lane filled during a phase included.
    #[inline]
    fn next_lane(&mut self, from: usize) -> Option<usize> {
        let mut at = from;
        loop {
            let lane = self.occupied.next_from(at)?;
            if !self.lane_q[lane].is_empty() {
                return Some(lane);
            }
            self.occupied.remove(lane);
            at = lane + 1;
        }
    }

    #[inline]
    fn route_edge(&self, v: &Veh, k: u16) -> Option<EdgeId> {
        (k < v.route_len).then(|| self.routes[(v.route_start + k as u32) as usize])
    }

    /// The route edges after vehicle `v`'s current one.
    fn route_rest(&self, v: &Veh) -> &[EdgeId] {
        let start = (v.route_start + v.route_idx as u32 + 1) as usize;
        let end = (v.route_start + v.route_len as u32) as usize;
        &self.routes[start.min(end)..end]
    }

    /// The link vehicle `vi` takes at the end of `lane` (on its current route edge), or
    /// [`NONE`] where that lane does not lead on: [`Network::route_link`].
    fn route_link(&self, vi: usize, lane: LaneIdx) -> LinkIdx {
        let x = &self.vehs[vi];
        self.net
            .route_link(lane, self.route_rest(x), x.class)
            .unwrap_or(NONE)
    }

    /// The lane of `edge` a vehicle with the route `rest` after it departs on (SUMO's
    /// `departLane="best"`, `MSEdge::getDepartLane` and `getFreeLane`): among the lanes
    /// that lead farthest along the route without a lane change ([`Network::reach`]; all
    /// lanes on the last edge; with [`SimConfig::sumo_best_lanes`] the longest by
    /// [`Network::best_lengths`]), the one with the most free space at its start; ties go
    /// to the rightmost.
    fn choose_lane(&self, edge: EdgeId, rest: &[EdgeId], class: u8) -> LaneIdx {
        let lanes = &self.net.edge_lanes[edge.index()];
        let lengths = (self.cfg.sumo_best_lanes && lanes.len() > 1)
            .then(|| self.net.best_lengths(edge, rest, class));
        let longest = lengths
            .as_ref()
            .map_or(0.0, |ls| ls.iter().copied().fold(0.0, f64::max));
        let far = |l: LaneIdx| self.net.reach(l, rest, ROUTE_LOOKAHEAD, class);
        let mut farthest = NO_REACH;
        if self.cfg.sumo_insertion && lanes.len() > 1 && lengths.is_none() {
            for &l in lanes.iter().filter(|&&l| self.net.allows(l, class)) {
                let r = far(l);
                if r.better_than(farthest) {
                    farthest = r;
                }
            }
        }
        let mut best = NONE;
        let mut best_space = f64::NEG_INFINITY;
        for (i, &l) in lanes
            .iter()
            .enumerate()
            .filter(|&(_, &l)| self.net.allows(l, class))
        {
            let leads_on = if let Some(ls) = &lengths {
                ls[i] > 0.0 && ls[i] >= longest - 1e-9
            } else if self.cfg.sumo_insertion {
                lanes.len() == 1 || !farthest.better_than(far(l))
            } else {
                rest.first()
                    .is_none_or(|&a| self.net.link_for(l, a, class).is_some())
            };
            if !leads_on {
                continue;
            }
            let space = self.free_space(l);
            if space > best_space + 1e-9 {
                best = l;
                best_space = space;
            }
        }
        assert!(best != NONE, "edge {edge:?} has no lane toward {rest:?}");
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

    /// Advances one second. Each phase is a function of its own that is never inlined
    /// (`#[inline(never)]`), so that a profile (`perf record`) shows what each phase
    /// costs; one call per phase and step costs nothing measurable.
    pub fn step(&mut self) {
        let t_new = self.time + 1.0;
        self.obs.clear();
        self.teleported.clear();
        self.register_approaches();
        self.plan();
        self.move_all(t_new);
        self.change_lanes();
        self.teleport_stuck(t_new);
        self.time = t_new;
        self.insert_pending();
        self.build_observation();
    }
}

use vclight_core::random::standard_normal as normal;

/// Per link, whether it is a foe of some link or of some internal junction: the links
/// whose approach registrations [`Engine::foe_due`] can read.
fn watched_links(net: &Network) -> Vec<bool> {
    let mut w = vec![false; net.links.len()];
    for lk in &net.links {
        for f in &lk.foes {
            w[f.link as usize] = true;
        }
        if let Some(c) = &lk.cont {
            for &f in &c.foes {
                w[f as usize] = true;
            }
        }
    }
    w
}

/// The engine shows plans like any backend, through the core's one plan loop.
impl vclight_core::signals::SignalTarget for Engine {
    type Error = std::convert::Infallible;
    fn now_s(&self) -> f64 {
        self.time
    }
    fn show(&mut self, lanes: &[SignalState; N_INCOMING_LANES]) -> Result<(), Self::Error> {
        self.set_signals(lanes);
        Ok(())
    }
    fn tick(&mut self) -> Result<(), Self::Error> {
        self.step();
        Ok(())
    }
}
