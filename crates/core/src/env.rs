//! The signal-control environment: the one contract between simulators and
//! controllers (RL agents and classical controllers alike).
//!
//! Generic over any [`Backend`]. [`Env::reset`] loads a scenario; [`Env::step`] runs
//! the phase guard's timed signal sequence for a phase with the configured fixed green
//! (the RL action, yellow first when the phase changes) and [`Env::step_for`] with a
//! green the caller chooses (classical controllers). Each returns the next state (the
//! core encoder's `[3, 12, cells]` raw features for the configured partition and
//! detection range), the reward (SPEC §5 by default, or any of [`crate::rewards`]' terms
//! by `reward_spec`; measured at the end of the interval over all 16 incoming lanes,
//! full length) and an info record; [`Env::phase_features`] gives the signal's own
//! state beside it ([`crate::phase_obs`]). Plain Rust types only.
//!
//! Reward inputs: W is the mean of vclight's waiting times of the vehicles on the
//! incoming lanes at the end of the interval, V their mean speed, and F the fuel burnt
//! on the incoming lanes during the interval divided by the number of distinct vehicles
//! seen there during it.

use crate::backend::{Backend, BackendError, Observation, Scenario, N_EXIT_LANES};
use crate::guard::{GuardConfig, IntervalKind, PhaseGuard, Running};
use crate::junction::{
    controlled_lane, Phase, N_CONTROLLED_LANES, N_INCOMING_LANES, N_MOVEMENTS, N_PHASES,
};
use crate::metrics::MetricsAccumulator;
use crate::partition::{Partition, PartitionSpec};
use crate::phase_obs::{n_phase_features, phase_features, ServedClock};
use crate::reward::{RewardConfig, RewardInputs};
use crate::rewards::{score, JunctionSample, RewardMemory, RewardSpec, ScoredVehicle};
use crate::state::{encode_lane, Detection, StateTensor};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Environment settings (saved beside every model and result).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvConfig {
    /// How the detection range is cut into cells.
    pub partition: PartitionSpec,
    /// Sensor detection range upstream of the stop line (m).
    pub range_m: f64,
    /// Fixed green of an RL action (s; the paper's 15).
    pub green_s: f64,
    /// Episode length (s of simulated time).
    pub horizon_s: f64,
    /// Measurement starts after this (s); the warm-up runs under the same controller.
    pub warmup_s: f64,
    /// Yellow, minimum and maximum green.
    pub guard: GuardConfig,
    /// The reward's constants.
    pub reward: RewardConfig,
    /// The reward: the paper's (SPEC §5, the default) or another of NETWORKS §4's
    /// terms or a weighted sum of them, e.g. `diff-waiting` or `0.5*queue+paper`
    /// (left out of saved files when it is the paper's).
    #[serde(default, skip_serializing_if = "RewardSpec::is_paper")]
    pub reward_spec: RewardSpec,
    /// Degradation of the detections controllers see (none by default).
    pub sensor_noise: SensorNoise,
}

/// How a real sensor degrades detections (applied to what controllers see in
/// [`Env::view`]: the detections and the queue counts of the 12 controlled lanes, which
/// come from the same sensor; the RL state of training, the reward, the metrics and the
/// right-turn and exit-lane counts are not affected).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorNoise {
    /// Standard deviation of the distance error (m).
    pub position_sigma_m: f64,
    /// Standard deviation of the speed error (m/s).
    pub speed_sigma_mps: f64,
    /// Probability that a vehicle is missed in a frame.
    pub miss_prob: f64,
}

impl SensorNoise {
    /// Whether it changes anything.
    pub fn is_none(&self) -> bool {
        self.position_sigma_m == 0.0 && self.speed_sigma_mps == 0.0 && self.miss_prob == 0.0
    }

    /// Parses `position=σ,speed=σ,miss=p` (any subset).
    pub fn parse(s: &str) -> Result<Self, String> {
        let mut n = SensorNoise::default();
        for part in s.split(',').filter(|p| !p.trim().is_empty()) {
            let (k, v) = part
                .split_once('=')
                .ok_or_else(|| format!("{part:?} is not key=value"))?;
            let x: f64 = v
                .trim()
                .parse()
                .map_err(|_| format!("{k}: {v:?} is not a number"))?;
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!("{k} must be non-negative, got {x}"));
            }
            match k.trim() {
                "position" => n.position_sigma_m = x,
                "speed" => n.speed_sigma_mps = x,
                "miss" if x <= 1.0 => n.miss_prob = x,
                "miss" => return Err(format!("miss is a probability, got {x}")),
                other => {
                    return Err(format!(
                        "unknown sensor-noise key {other:?} (position, speed, miss)"
                    ))
                }
            }
        }
        Ok(n)
    }
}

impl Default for EnvConfig {
    fn default() -> Self {
        Self {
            partition: PartitionSpec::default(),
            range_m: 500.0,
            green_s: 15.0,
            horizon_s: 3600.0,
            warmup_s: 0.0,
            guard: GuardConfig::default(),
            reward: RewardConfig::default(),
            reward_spec: RewardSpec::paper(),
            sensor_noise: SensorNoise::default(),
        }
    }
}

impl EnvConfig {
    /// Checks every setting; also builds the partition once to refuse infeasible ones.
    pub fn validate(&self) -> Result<Partition, crate::Error> {
        self.guard.validate()?;
        self.reward.validate()?;
        let p = self.partition.build(self.range_m)?;
        let bad = |what: &str, v: f64| {
            crate::Error::Config(format!(
                "{what} must be positive and finite, got {}",
                crate::Num(v)
            ))
        };
        if !(self.green_s.is_finite() && self.green_s > 0.0) {
            return Err(bad("green_s", self.green_s));
        }
        if !(self.horizon_s.is_finite() && self.horizon_s > 0.0) {
            return Err(bad("horizon_s", self.horizon_s));
        }
        if self.horizon_s > crate::demand::MAX_DURATION_S {
            return Err(crate::Error::Config(format!(
                "horizon_s must be at most {} s (7 days), got {}",
                crate::demand::MAX_DURATION_S,
                crate::Num(self.horizon_s)
            )));
        }
        if !(self.warmup_s.is_finite() && self.warmup_s >= 0.0 && self.warmup_s < self.horizon_s) {
            return Err(crate::Error::Config(format!(
                "warmup_s must be within [0, horizon_s), got {}",
                self.warmup_s
            )));
        }
        Ok(p)
    }
}

/// What a deployed controller could see: detections on the 12 controlled lanes (within
/// the detection range), halting counts on all 16 incoming lanes (stop-line loops),
/// exit-lane counts, and the signal's own state.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ControllerView {
    /// Simulation time (s).
    pub time_s: f64,
    /// Detections per controlled lane, state-tensor row order, nearest first.
    pub lanes: Vec<Vec<Detection>>,
    /// Halting vehicles per incoming lane (`approach·4 + lane`) within the range.
    pub halting: [u32; N_INCOMING_LANES],
    /// Vehicles per exit lane (`approach·2 + lane`).
    pub exit_vehicles: [u32; N_EXIT_LANES],
    /// Halting vehicles per exit lane.
    pub exit_halting: [u32; N_EXIT_LANES],
    /// The phase now green and for how long, if any.
    pub running: Option<Running>,
    /// Per phase, seconds since it was last green (the controller's own record).
    pub since_served_s: [f64; crate::junction::N_PHASES],
    /// Detection range (m).
    pub range_m: f64,
}

/// One signal interval in a run's timeline.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimelineEntry {
    /// The phase served (for yellow: the phase being switched to).
    pub phase: u8,
    /// `green`, `yellow`, `all-red` or `hold`.
    pub kind: IntervalKind,
    /// Start (s).
    pub start_s: f64,
    /// End (s).
    pub end_s: f64,
}

/// What one decision produced.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// The next state (raw features).
    pub state: StateTensor,
    /// The reward for the interval.
    pub reward: f64,
    /// Whether the horizon was reached.
    pub done: bool,
    /// Details.
    pub info: StepInfo,
}

/// Details of one decision.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepInfo {
    /// Time at the end of the interval (s).
    pub time_s: f64,
    /// Phase green at its end.
    pub phase: u8,
    /// Whether the phase changed (a yellow was shown).
    pub switched: bool,
    /// Seconds simulated.
    pub duration_s: f64,
    /// The reward's inputs.
    pub reward_inputs: RewardInputs,
}

/// The environment.
pub struct Env<B: Backend> {
    backend: B,
    cfg: EnvConfig,
    partition: Partition,
    guard: PhaseGuard,
    running: Option<Running>,
    metrics: MetricsAccumulator,
    timeline: Vec<TimelineEntry>,
    seen: Vec<u32>,
    fuel_ml: f64,
    crossing_m: f64,
    noise_rng: ChaCha8Rng,
    /// Per movement, seconds since it was last green (the guard's maximum red).
    red: ServedClock<N_MOVEMENTS>,
    /// What the reward remembers between intervals (`diff-waiting`).
    memory: RewardMemory,
    /// Speed limit of each incoming lane (`approach·4 + lane`; the `delay` term).
    lane_speed_mps: [f64; N_INCOMING_LANES],
    /// Scratch list of the scored vehicles.
    scored: Vec<ScoredVehicle>,
    /// Seconds since each phase was last green (the phase features).
    served: ServedClock,
}

impl<B: Backend> Env<B> {
    /// An environment over `backend`; refuses an invalid configuration.
    pub fn new(backend: B, cfg: EnvConfig) -> Result<Self, crate::Error> {
        let partition = cfg.validate()?;
        let guard = PhaseGuard::new(cfg.guard)?;
        Ok(Self {
            backend,
            cfg,
            partition,
            guard,
            running: None,
            metrics: MetricsAccumulator::new(cfg.warmup_s),
            timeline: Vec::new(),
            seen: Vec::new(),
            fuel_ml: 0.0,
            crossing_m: 21.0,
            noise_rng: noise_rng(0),
            red: ServedClock::default(),
            memory: RewardMemory::default(),
            lane_speed_mps: [0.0; N_INCOMING_LANES],
            scored: Vec::new(),
            served: ServedClock::default(),
        })
    }

    /// The signal's own state as features ([`crate::phase_obs`]): what a model trained
    /// with them sees beside the state tensor.
    pub fn phase_features(&self) -> Vec<f32> {
        let mut out = Vec::with_capacity(n_phase_features(N_PHASES));
        phase_features(self.running, &self.served.since_s, &mut out);
        out
    }

    /// Changes the detection range (the next state is encoded with the partition
    /// recomputed for it, as a sensor of that range would see): range-randomised
    /// training draws one per episode. Refuses a range the partition cannot cut.
    pub fn set_range(&mut self, range_m: f64) -> Result<(), crate::Error> {
        let cfg = EnvConfig {
            range_m,
            ..self.cfg
        };
        self.partition = cfg.validate()?;
        self.cfg = cfg;
        Ok(())
    }

    /// Its configuration.
    pub fn config(&self) -> &EnvConfig {
        &self.cfg
    }

    /// The partition in use.
    pub fn partition(&self) -> &Partition {
        &self.partition
    }

    /// The backend.
    pub fn backend(&self) -> &B {
        &self.backend
    }

    /// The backend, mutably (e.g. to reconfigure it between episodes).
    pub fn backend_mut(&mut self) -> &mut B {
        &mut self.backend
    }

    /// Metrics over the measurement window so far.
    pub fn metrics(&self) -> &MetricsAccumulator {
        &self.metrics
    }

    /// The signal timeline so far.
    pub fn timeline(&self) -> &[TimelineEntry] {
        &self.timeline
    }

    /// Simulation time (s).
    pub fn time_s(&self) -> f64 {
        self.backend.time_s()
    }

    /// Whether the horizon has been reached.
    pub fn done(&self) -> bool {
        self.backend.time_s() >= self.cfg.horizon_s - 1e-9
    }

    /// Loads `scenario` and returns the initial state.
    pub fn reset(&mut self, scenario: &Scenario) -> Result<StateTensor, BackendError> {
        self.backend.load(scenario)?;
        self.crossing_m = scenario
            .testbed
            .crossing_length_m(crate::junction::Approach::N);
        self.running = None;
        self.metrics = MetricsAccumulator::new(self.cfg.warmup_s);
        self.timeline.clear();
        self.noise_rng = noise_rng(scenario.seed);
        self.red = ServedClock::default();
        self.memory = RewardMemory::default();
        self.served = ServedClock::default();
        for a in crate::junction::Approach::ALL {
            let speed = scenario
                .testbed
                .edge(scenario.testbed.approach_edge(a))
                .speed_mps;
            self.lane_speed_mps[a.index() * 4..a.index() * 4 + 4].fill(speed);
        }
        Ok(self.state())
    }

    /// The current state: raw features of the controlled lanes.
    pub fn state(&self) -> StateTensor {
        let o = self.backend.observation();
        let mut t = StateTensor::zeros(N_CONTROLLED_LANES, self.partition.n_cells());
        let mut buf = Vec::new();
        for row in 0..N_CONTROLLED_LANES {
            let lane = controlled_lane(row).index();
            buf.clear();
            if let Some(vs) = o.incoming.get(lane) {
                buf.extend(vs.iter().map(|v| Detection {
                    distance_m: v.distance_m,
                    speed_mps: v.speed_mps,
                    length_m: v.length_m,
                }));
            }
            encode_lane(&mut t, row, &buf, &self.partition);
        }
        t
    }

    /// What a deployed controller could see now (detections degraded by the configured
    /// sensor noise, drawn from a stream seeded by the scenario).
    pub fn view(&mut self) -> ControllerView {
        let mut v = self.exact_view();
        let n = self.cfg.sensor_noise;
        if !n.is_none() {
            let rng = &mut self.noise_rng;
            for lane in &mut v.lanes {
                lane.retain(|_| !(n.miss_prob > 0.0 && rng.random::<f64>() < n.miss_prob));
                for d in lane.iter_mut() {
                    d.distance_m = (d.distance_m + n.position_sigma_m * normal(rng)).max(0.0);
                    d.speed_mps = (d.speed_mps + n.speed_sigma_mps * normal(rng)).max(0.0);
                }
                lane.retain(|d| d.distance_m < v.range_m);
                lane.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
            }
            // The queues of the controlled lanes come from the same sensor.
            for (row, lane) in v.lanes.iter().enumerate() {
                let k = controlled_lane(row).index();
                v.halting[k] = lane
                    .iter()
                    .filter(|d| d.speed_mps < crate::backend::HALTING_SPEED_MPS)
                    .count() as u32;
            }
        }
        v
    }

    /// The view without sensor noise.
    pub fn exact_view(&self) -> ControllerView {
        let o = self.backend.observation();
        let range = self.cfg.range_m;
        let lanes = o.controlled_detections(range);
        let mut halting = [0u32; N_INCOMING_LANES];
        for (k, h) in halting.iter_mut().enumerate() {
            if let Some(vs) = o.incoming.get(k) {
                *h = vs
                    .iter()
                    .filter(|v| {
                        v.distance_m < range && v.speed_mps < crate::backend::HALTING_SPEED_MPS
                    })
                    .count() as u32;
            }
        }
        let mut ev = [0u32; N_EXIT_LANES];
        let mut eh = [0u32; N_EXIT_LANES];
        for k in 0..N_EXIT_LANES {
            ev[k] = o.exit_vehicles.get(k).copied().unwrap_or(0);
            eh[k] = o.exit_halting.get(k).copied().unwrap_or(0);
        }
        ControllerView {
            time_s: o.time_s,
            lanes,
            halting,
            exit_vehicles: ev,
            exit_halting: eh,
            running: self.running,
            since_served_s: self.served.since_s,
            range_m: range,
        }
    }

    /// The RL action: phase `action` with the configured fixed green (warns once when
    /// that green is below the pedestrian minimum, as the paper's 15 s is).
    pub fn step(&mut self, action: Phase) -> Result<Transition, crate::Error> {
        crate::junction::warn_pedestrian_once(self.cfg.green_s, self.crossing_m);
        self.step_for(action, self.cfg.green_s)
    }

    /// Phase `action` for `green_s` seconds (yellow first when it changes), through
    /// the guard. Stops early at the horizon.
    pub fn step_for(&mut self, action: Phase, green_s: f64) -> Result<Transition, crate::Error> {
        let plan = self
            .guard
            .plan_tracked(self.running, action, green_s, &self.red.since_s)?;
        let start = self.backend.time_s();
        self.seen.clear();
        self.fuel_ml = 0.0;
        let mut crossed = 0usize;
        let (metrics, fuel, seen, timeline, red, served) = (
            &mut self.metrics,
            &mut self.fuel_ml,
            &mut self.seen,
            &mut self.timeline,
            &mut self.red,
            &mut self.served,
        );
        let before = self.running.map(|r| r.phase.index());
        // Up to the horizon as `done` reads it.
        crate::signals::apply_plan(
            &mut self.backend,
            &plan,
            self.cfg.horizon_s - 1e-9,
            |b| {
                let o = b.observation();
                metrics.observe(o);
                crossed += o.crossings.len();
                for lane in &o.incoming {
                    for v in lane {
                        *fuel += v.fuel_ml;
                        seen.push(v.id);
                    }
                }
            },
            |b, iv, t0| {
                push_timeline(timeline, plan.phase, iv.kind, t0, b.time_s());
                let green = match iv.kind {
                    IntervalKind::Green => Some(plan.phase.index()),
                    IntervalKind::Hold => before,
                    IntervalKind::Yellow | IntervalKind::AllRed => None,
                };
                served.advance(green, b.time_s() - t0);
                // Seconds since each movement was last green, for the maximum red.
                red.advance_where(|m| iv.signals[m].is_green(), b.time_s() - t0);
            },
        )?;
        // Track the running phase and its green time.
        let elapsed = match self.running {
            Some(r) if !plan.switched && r.phase == plan.phase => {
                r.green_elapsed_s + plan.green_s()
            }
            _ => plan.green_s(),
        };
        self.running = Some(Running {
            phase: plan.phase,
            green_elapsed_s: elapsed,
        });
        self.seen.sort_unstable();
        self.seen.dedup();
        let o = self.backend.observation();
        let inputs = reward_inputs(o, self.fuel_ml, self.seen.len());
        // The vehicles one by one only where a term other than the paper's needs them.
        self.scored.clear();
        if !self.cfg.reward_spec.is_paper() {
            for (lane, vs) in o.incoming.iter().enumerate() {
                self.scored.extend(vs.iter().map(|v| ScoredVehicle {
                    speed_mps: v.speed_mps,
                    waiting_s: v.waiting_s,
                    fuel_ml: v.fuel_ml,
                    lane_speed_mps: self.lane_speed_mps[lane],
                }));
            }
        }
        let sample = JunctionSample {
            incoming: &self.scored,
            outgoing: o.exit_vehicles.iter().map(|&x| x as usize).sum(),
            paper: Some(inputs),
            crossed,
            network: (o.running + o.waiting_to_insert) as usize,
        };
        let r = score(
            &self.cfg.reward_spec,
            &self.cfg.reward,
            &sample,
            &mut self.memory,
        );
        let now = self.backend.time_s();
        Ok(Transition {
            state: self.state(),
            reward: r,
            done: self.done(),
            info: StepInfo {
                time_s: now,
                phase: plan.phase.index() as u8,
                switched: plan.switched,
                duration_s: now - start,
                reward_inputs: inputs,
            },
        })
    }
}

/// Adds an interval `[t0, t1)` of `phase` to a timeline, merging a green that extends the
/// previous green of the same phase.
fn push_timeline(
    timeline: &mut Vec<TimelineEntry>,
    phase: Phase,
    kind: IntervalKind,
    t0: f64,
    t1: f64,
) {
    if t1 <= t0 {
        return;
    }
    if let Some(last) = timeline.last_mut() {
        if last.kind == kind
            && last.phase as usize == phase.index()
            && (last.end_s - t0).abs() < 1e-9
            && kind == IntervalKind::Green
        {
            last.end_s = t1;
            return;
        }
    }
    timeline.push(TimelineEntry {
        phase: phase.index() as u8,
        kind,
        start_s: t0,
        end_s: t1,
    });
}

/// The sensor-noise stream of a run: seeded from the run's seed (SplitMix64-mixed with
/// a tag, so it is independent of the simulator's own stream of the same seed), and
/// reseeded at every reset, so each run draws its own noise and a rerun the same.
fn noise_rng(seed: u64) -> ChaCha8Rng {
    let mut z = (seed ^ 0x5EA5_0A15_E000_0001).wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ChaCha8Rng::seed_from_u64(z ^ (z >> 31))
}

use crate::random::standard_normal as normal;

/// The reward's inputs from the last observation of an interval, the fuel burnt on the
/// incoming lanes during it and the number of distinct vehicles seen there.
pub fn reward_inputs(o: &Observation, fuel_ml: f64, distinct: usize) -> RewardInputs {
    let (mut n, mut w, mut v) = (0usize, 0.0, 0.0);
    for lane in &o.incoming {
        for x in lane {
            n += 1;
            w += x.waiting_s;
            v += x.speed_mps;
        }
    }
    RewardInputs {
        mean_waiting_s: if n > 0 { w / n as f64 } else { 0.0 },
        mean_speed_mps: (n > 0).then(|| v / n as f64),
        mean_fuel_ml: if distinct > 0 {
            fuel_ml / distinct as f64
        } else {
            0.0
        },
    }
}
