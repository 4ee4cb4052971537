//! Frames → decisions: the deployment path of a trained model.
//!
//! A [`Frame`] carries, per controlled lane, the raw detections of a sensor and its
//! detection range. The [`Decider`] recomputes the partition for each range with the
//! model's `n` and `l1` (cached; the paper's transfer property), encodes the state with
//! the core encoder, normalises it with the model's frozen normaliser, takes the greedy
//! action and turns it into a timed signal sequence through the same phase guard as
//! simulation, with the maximum green on, and the maximum red per movement when the
//! guard sets one (each intersection's red times tracked from the plans it was
//! answered, as the environment tracks them). A model trained with the phase features
//! gets them computed the same way, from the ends of each phase's greens.
//!
//! # The sequence each intersection runs
//! Every intersection has its own running sequence (the last plan answered with mode
//! `model` or `fallback`, and when it started). An answer is always a continuation of
//! what that intersection shows at the frame's time, under the assumption that the
//! client applied every earlier answer as told and keeps the last interval's signals
//! after a sequence ends:
//! - a frame before the running sequence has ended gets `mode: "hold"` and what is left
//!   of that sequence, from its current point (mid-yellow it is the rest of the yellow,
//!   then the new green), with `remaining_s` its length;
//! - a frame at or after its end gets a new decision through the guard, from the phase
//!   green then and the seconds it has been green.
//!
//! # Restarts
//! A sensor clock that goes back by more than `clock_tolerance_s`, or a silence longer
//! than `watchdog_s` (sensor time), is a **restart** of that intersection: it is
//! logged, the running sequence is taken as finished (the client has run it to its end
//! and still shows its last green), and the next decision is the fixed-time plan's
//! (`mode: "fallback"`), reached through the guard — minimum green, then yellow — so the
//! fallback never skips a yellow. The model takes over again at the decision after it.
//! A clock that goes back by less than the tolerance is read as the last frame's time.
//! Times above [`MAX_TIME_S`] are refused as malformed.
//!
//! # Bounded state
//! At most `max_intersections` intersections are tracked. Those silent (wall clock) for
//! longer than `evict_after_s` are forgotten ([`Decider::evict_idle`]; also tried before
//! refusing a new one with [`DeployError::Full`]). A forgotten intersection that sends
//! frames again starts afresh, as a new one: its first answer assumes start-up (every
//! controlled movement red).

use crate::frame::{remainder, render, DecisionOut, Frame};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::time::{Duration, Instant};
use thiserror::Error;
use vclight_core::controllers::{Controller, FixedTimeController};
use vclight_core::env::ControllerView;
use vclight_core::guard::{GuardConfig, IntervalKind, PhaseGuard, Running, SignalPlan};
use vclight_core::junction::{
    controlled_lane, row_lane, Approach, Phase, N_CONTROLLED_LANES, N_MOVEMENTS, N_PHASES,
};
use vclight_core::partition::Partition;
use vclight_core::state::Detection;
use vclight_rl::checkpoint::Meta;
use vclight_rl::policy::ModelPolicy;

/// The largest sensor time accepted (s): above Unix time for the next 250 years, far
/// below where an `f64` loses sub-millisecond resolution.
pub const MAX_TIME_S: f64 = 1e10;

/// Durations below this are rounding slivers (s).
const SLIVER_S: f64 = 1e-6;

/// A frame, setting or model the decider refuses.
#[derive(Debug, Error)]
pub enum DeployError {
    /// A field of the frame is missing, duplicated or out of its domain.
    #[error("{field}: {message}")]
    BadFrame {
        /// The JSON path of the offending field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A setting of [`DeployConfig`] is out of its domain.
    #[error("setting {field}: {message}")]
    Config {
        /// The setting.
        field: &'static str,
        /// What is wrong.
        message: String,
    },
    /// A new intersection while `max_intersections` are tracked and none is idle.
    #[error("already serving the maximum of {max} intersections (setting max_intersections); none has been silent for {evict_after_s} s")]
    Full {
        /// The cap.
        max: usize,
        /// The eviction age (s).
        evict_after_s: f64,
    },
    /// The model could not be loaded or run.
    #[error("model: {0}")]
    Model(String),
}

fn bad(field: impl Into<String>, message: impl Into<String>) -> DeployError {
    DeployError::BadFrame {
        field: field.into(),
        message: message.into(),
    }
}

/// Settings of the decider.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DeployConfig {
    /// The guard (deployment: maximum green on).
    pub guard: GuardConfig,
    /// Seconds (sensor time) without frames after which an intersection restarts on
    /// the fixed-time plan.
    pub watchdog_s: f64,
    /// A sensor clock going back by at most this is read as the last frame's time (s);
    /// further back is a restart.
    pub clock_tolerance_s: f64,
    /// Most intersections tracked at once.
    pub max_intersections: usize,
    /// Seconds (wall clock) of silence after which an intersection is forgotten.
    pub evict_after_s: f64,
}

impl Default for DeployConfig {
    fn default() -> Self {
        Self {
            guard: GuardConfig::deployment(),
            watchdog_s: 30.0,
            clock_tolerance_s: 1.0,
            max_intersections: 1000,
            evict_after_s: 3600.0,
        }
    }
}

impl DeployConfig {
    /// Checks every setting's domain (the guard's included).
    pub fn validate(&self) -> Result<(), DeployError> {
        let cfg = |field, message: String| Err(DeployError::Config { field, message });
        if let Err(e) = self.guard.validate() {
            return cfg("guard", e.to_string());
        }
        if !(self.watchdog_s.is_finite() && self.watchdog_s > 0.0) {
            return cfg(
                "watchdog_s",
                format!("must be positive and finite, got {}", self.watchdog_s),
            );
        }
        if !(self.clock_tolerance_s.is_finite() && self.clock_tolerance_s >= 0.0) {
            return cfg(
                "clock_tolerance_s",
                format!(
                    "must be non-negative and finite, got {}",
                    self.clock_tolerance_s
                ),
            );
        }
        if self.max_intersections == 0 {
            return cfg("max_intersections", "must be at least 1".into());
        }
        if !(self.evict_after_s.is_finite() && self.evict_after_s > self.watchdog_s) {
            return cfg(
                "evict_after_s",
                format!(
                    "must be finite and longer than watchdog_s ({}), got {}",
                    self.watchdog_s, self.evict_after_s
                ),
            );
        }
        Ok(())
    }
}

/// What the decider keeps of one intersection.
#[derive(Debug, Clone)]
struct Intersection {
    /// The running sequence (last answered with mode `model` or `fallback`).
    plan: SignalPlan,
    /// When it started (sensor time).
    plan_start_s: f64,
    /// When the phase green at its end started (sensor time).
    green_start_s: f64,
    /// The last frame's time (sensor time).
    last_time_s: f64,
    /// A restart happened: the next decision is the fixed-time plan's.
    restart_pending: bool,
    /// Whether the last decision was a fallback.
    in_fallback: bool,
    /// The fixed-time plan used in fallback.
    fixed: FixedTimeController,
    /// The sequence of the last answer, from its frame's time.
    answer: SignalPlan,
    /// When the last frame arrived (wall clock).
    last_seen: Instant,
    /// Per phase, when its green last ended (sensor time; planned greens included):
    /// the phase features' time since served, as the environment counts it.
    green_end_s: [f64; N_PHASES],
    /// Per movement, when its green last ended: the guard's maximum red, as the
    /// environment tracks it in training and evaluation.
    movement_green_end_s: [f64; N_MOVEMENTS],
}

impl Intersection {
    fn plan_end_s(&self) -> f64 {
        self.plan_start_s + self.plan.duration_s()
    }

    /// Records the greens of `plan`, started at `t` after `running`.
    fn record_greens(&mut self, plan: &SignalPlan, running: Option<Running>, t: f64) {
        let mut end = t;
        for iv in &plan.intervals {
            end += iv.duration_s;
            for (e, sig) in self.movement_green_end_s.iter_mut().zip(&iv.signals) {
                if sig.is_green() {
                    *e = end;
                }
            }
            match iv.kind {
                IntervalKind::Green => self.green_end_s[plan.phase.index()] = end,
                IntervalKind::Hold => {
                    if let Some(r) = running {
                        self.green_end_s[r.phase.index()] = end;
                    }
                }
                IntervalKind::Yellow | IntervalKind::AllRed => {}
            }
        }
    }

    /// Per movement, seconds since it was last green at `t`.
    fn red_s(&self, t: f64) -> [f64; N_MOVEMENTS] {
        since(self.movement_green_end_s, t)
    }

    /// The phase features at `t` (empty unless the model takes them).
    fn phase_features(&self, running: Option<Running>, t: f64, wanted: bool) -> Vec<f32> {
        let mut out = Vec::new();
        if wanted {
            let s = since(self.green_end_s, t);
            vclight_core::phase_obs::phase_features(running, &s, &mut out);
        }
        out
    }
}

/// Seconds from each green's end to `t` (0 for a green still running then).
fn since<const N: usize>(green_ends: [f64; N], t: f64) -> [f64; N] {
    green_ends.map(|e| (t - e).max(0.0))
}

/// A bounded summary of the tracked intersections (`GET /v1/health`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Health {
    /// Intersections tracked.
    pub known: usize,
    /// Of them, with a frame within the watchdog period (wall clock).
    pub live: usize,
    /// Of them, silent for longer than the watchdog period.
    pub stale: usize,
    /// Whose last decision was the fixed-time fallback.
    pub in_fallback: usize,
    /// The live ids, sorted, at most `limit`.
    pub live_ids: Vec<String>,
    /// The stale ids, sorted, at most `limit`.
    pub stale_ids: Vec<String>,
    /// Restarts (clock jumps and silences) since start.
    pub restarts: u64,
    /// Intersections forgotten after `evict_after_s` of silence since start.
    pub evicted: u64,
    /// Decisions where the model failed and the fixed-time plan answered instead.
    pub model_errors: u64,
}

/// A trained model serving decisions.
pub struct Decider {
    /// The trained model (the policy evaluation runs too).
    model: ModelPolicy,
    guard: PhaseGuard,
    cfg: DeployConfig,
    partitions: BTreeMap<u64, Partition>,
    intersections: HashMap<String, Intersection>,
    restarts: u64,
    evicted: u64,
    model_errors: u64,
}

impl Decider {
    /// Loads the model in `dir` (a training output folder or its checkpoint folder),
    /// checking that it is a 12-row, 8-action model whose weights are finite.
    pub fn load(dir: &Path, cfg: DeployConfig) -> Result<Self, DeployError> {
        cfg.validate()?;
        let model = ModelPolicy::load(dir).map_err(|e| DeployError::Model(e.to_string()))?;
        let meta = model.meta();
        if meta.lanes != N_CONTROLLED_LANES {
            return Err(DeployError::Model(format!(
                "the model has {} lane rows; the testbed junction has {N_CONTROLLED_LANES}",
                meta.lanes
            )));
        }
        let guard = PhaseGuard::new(cfg.guard).map_err(|e| DeployError::Config {
            field: "guard",
            message: e.to_string(),
        })?;
        // One forward on an empty state: the action head must score the 8 phases.
        let probe = model
            .policy()
            .greedy(&vec![0.0; meta.lanes * meta.cells * 3 + meta.extra()])
            .map_err(|e| DeployError::Model(format!("the model does not run: {e}")))?;
        let scores = &probe[0].1;
        if scores.len() != N_PHASES || scores.iter().any(|s| !s.is_finite()) {
            return Err(DeployError::Model(format!(
                "the model's action head gives {} scores ({:?}), expected {N_PHASES} finite ones",
                scores.len(),
                scores
            )));
        }
        Ok(Self {
            model,
            guard,
            cfg,
            partitions: BTreeMap::new(),
            intersections: HashMap::new(),
            restarts: 0,
            evicted: 0,
            model_errors: 0,
        })
    }

    /// The sequence of the last answer to `intersection` (what its signal controller
    /// applies from that answer's frame time).
    pub fn last_plan(&self, intersection: &str) -> Option<&SignalPlan> {
        self.intersections.get(intersection).map(|s| &s.answer)
    }

    /// The model's metadata.
    pub fn meta(&self) -> &Meta {
        self.model.meta()
    }

    /// Settings.
    pub fn config(&self) -> &DeployConfig {
        &self.cfg
    }

    /// Known intersection ids, sorted.
    pub fn intersections(&self) -> Vec<String> {
        let mut v: Vec<String> = self.intersections.keys().cloned().collect();
        v.sort();
        v
    }

    /// The ids silent (wall clock) for longer than the watchdog at `now`, sorted.
    pub fn stale(&self, now: Instant) -> Vec<String> {
        let w = Duration::from_secs_f64(self.cfg.watchdog_s);
        let mut v: Vec<String> = self
            .intersections
            .iter()
            .filter(|(_, s)| now.saturating_duration_since(s.last_seen) > w)
            .map(|(id, _)| id.clone())
            .collect();
        v.sort();
        v
    }

    /// A summary with at most `limit` ids of each kind.
    pub fn health(&self, now: Instant, limit: usize) -> Health {
        let stale = self.stale(now);
        let mut live: Vec<String> = self
            .intersections
            .keys()
            .filter(|id| stale.binary_search(id).is_err())
            .cloned()
            .collect();
        live.sort();
        Health {
            known: self.intersections.len(),
            live: live.len(),
            stale: stale.len(),
            in_fallback: self
                .intersections
                .values()
                .filter(|s| s.in_fallback)
                .count(),
            live_ids: live.into_iter().take(limit).collect(),
            stale_ids: stale.into_iter().take(limit).collect(),
            restarts: self.restarts,
            evicted: self.evicted,
            model_errors: self.model_errors,
        }
    }

    /// Forgets the intersections silent (wall clock) for longer than `evict_after_s`;
    /// returns how many.
    pub fn evict_idle(&mut self, now: Instant) -> usize {
        let age = Duration::from_secs_f64(self.cfg.evict_after_s);
        let before = self.intersections.len();
        self.intersections
            .retain(|_, s| now.saturating_duration_since(s.last_seen) <= age);
        let n = before - self.intersections.len();
        if n > 0 {
            tracing::info!("forgot {n} intersection(s) silent for over {age:?}");
        }
        self.evicted += n as u64;
        n
    }

    fn partition(&mut self, range: f64, field: &str) -> Result<Partition, DeployError> {
        let key = range.to_bits();
        if let Some(p) = self.partitions.get(&key) {
            return Ok(p.clone());
        }
        let p = self
            .model
            .meta()
            .partition
            .build(range)
            .map_err(|e| bad(field, e.to_string()))?;
        if self.partitions.len() > 64 {
            self.partitions.clear();
        }
        self.partitions.insert(key, p.clone());
        Ok(p)
    }

    /// Validates a frame into per-row detections and ranges.
    pub fn parse(
        &mut self,
        f: &Frame,
    ) -> Result<(Vec<Vec<Detection>>, Vec<Partition>), DeployError> {
        if f.intersection.is_empty() || f.intersection.len() > 128 {
            return Err(bad("intersection", "must be 1 to 128 characters"));
        }
        if !(f.time_s.is_finite() && (0.0..=MAX_TIME_S).contains(&f.time_s)) {
            return Err(bad(
                "time_s",
                format!(
                    "must be finite, from 0 to {MAX_TIME_S:e} s, got {}",
                    f.time_s
                ),
            ));
        }
        if f.lanes.len() != N_CONTROLLED_LANES {
            return Err(bad(
                "lanes",
                format!(
                    "needs one entry per controlled lane ({N_CONTROLLED_LANES}), got {}",
                    f.lanes.len()
                ),
            ));
        }
        let mut rows: Vec<Option<(Vec<Detection>, Partition)>> = vec![None; N_CONTROLLED_LANES];
        for (i, l) in f.lanes.iter().enumerate() {
            let at = |k: &str| format!("lanes[{i}].{k}");
            let a = Approach::parse(&l.approach).ok_or_else(|| {
                bad(
                    at("approach"),
                    format!("{:?} is not N, E, S or W", l.approach),
                )
            })?;
            let known = (0..N_CONTROLLED_LANES).find(|&row| {
                let r = row_lane(row);
                controlled_lane(row).approach == a && r.movement == l.movement && r.index == l.index
            });
            let row = match (l.movement.as_str(), known) {
                (_, Some(row)) => row,
                ("left", _) => return Err(bad(at("index"), "a left lane has index 0")),
                ("through", _) => return Err(bad(at("index"), "through lanes have index 0 or 1")),
                (m, _) => {
                    return Err(bad(
                        at("movement"),
                        format!("{m:?} is not left or through (right turns are not controlled)"),
                    ))
                }
            };
            if rows[row].is_some() {
                return Err(bad(
                    at("approach"),
                    format!("lane {}-{} {} given twice", l.approach, l.movement, l.index),
                ));
            }
            let range = l.detection_range_m.or(f.detection_range_m).ok_or_else(|| {
                bad(
                    at("detection_range_m"),
                    "no detection range (give it per frame or per lane)",
                )
            })?;
            // A frame-level range is reported as the frame's field, a lane's as the lane's.
            let field = if l.detection_range_m.is_some() {
                at("detection_range_m")
            } else {
                "detection_range_m".to_string()
            };
            if !(range.is_finite() && range > 0.0) {
                return Err(bad(
                    field,
                    format!("must be positive and finite, got {range}"),
                ));
            }
            let p = self.partition(range, &field)?;
            if l.vehicles.len() > 1000 {
                return Err(bad(at("vehicles"), "more than 1000 vehicles on one lane"));
            }
            let mut dets = Vec::with_capacity(l.vehicles.len());
            for (j, v) in l.vehicles.iter().enumerate() {
                let d = *v;
                d.validate(row, j).map_err(|e| {
                    let name = e.to_string();
                    let which = ["distance_m", "speed_mps", "length_m"]
                        .into_iter()
                        .find(|n| name.contains(n))
                        .unwrap_or("vehicle");
                    bad(format!("lanes[{i}].vehicles[{j}].{which}"), name)
                })?;
                dets.push(d);
            }
            rows[row] = Some((dets, p));
        }
        let mut dets = Vec::with_capacity(N_CONTROLLED_LANES);
        let mut parts = Vec::with_capacity(N_CONTROLLED_LANES);
        for r in rows {
            let (d, p) = r.expect("12 distinct rows");
            dets.push(d);
            parts.push(p);
        }
        Ok((dets, parts))
    }

    /// The model's greedy action and scores for parsed detections.
    pub fn act(
        &self,
        dets: &[Vec<Detection>],
        parts: &[Partition],
        phase: &[f32],
    ) -> Result<(u32, Vec<f32>), DeployError> {
        let rows = dets.iter().map(Vec::as_slice).zip(parts);
        let (a, scores) = self
            .model
            .act(rows, phase, &mut Vec::new())
            .map_err(|e| DeployError::Model(e.to_string()))?;
        if a as usize >= N_PHASES || scores.iter().any(|s| !s.is_finite()) {
            return Err(DeployError::Model(format!(
                "non-finite scores or action {a} out of range: {scores:?}"
            )));
        }
        Ok((a, scores))
    }

    /// The decision for a frame, arrived now.
    pub fn decide(&mut self, f: &Frame) -> Result<DecisionOut, DeployError> {
        self.decide_at(f, Instant::now())
    }

    /// The decision for a frame that arrived at `now` (wall clock, for eviction and
    /// health only; every signal time is the frame's sensor time).
    pub fn decide_at(&mut self, f: &Frame, now: Instant) -> Result<DecisionOut, DeployError> {
        let (dets, parts) = self.parse(f)?;
        let id = f.intersection.as_str();
        let Some(mut st) = self.intersections.remove(id) else {
            return self.start(f, &dets, &parts, now);
        };
        let mut t = f.time_s;
        if t < st.last_time_s - self.cfg.clock_tolerance_s {
            tracing::warn!(
                "intersection {id}: sensor clock went back ({t} s after {} s): restart, fixed-time fallback through yellow",
                st.last_time_s
            );
            self.restarts += 1;
            // The running sequence is taken as run to its end; the green it ended on
            // counts only the seconds known to have passed (never cut short).
            let known_green = (st.last_time_s - st.green_start_s).max(0.0);
            st.plan_start_s = t - st.plan.duration_s();
            st.green_start_s = t - known_green;
            st.restart_pending = true;
        } else if t < st.last_time_s {
            t = st.last_time_s;
        } else if t - st.last_time_s > self.cfg.watchdog_s {
            tracing::warn!(
                "intersection {id}: no frame for {:.0} s (watchdog {} s): restart, fixed-time fallback through yellow",
                t - st.last_time_s,
                self.cfg.watchdog_s
            );
            self.restarts += 1;
            st.restart_pending = true;
        }
        st.last_time_s = t;
        st.last_seen = now;
        let out = if t < st.plan_end_s() - SLIVER_S {
            // The running sequence has not ended: answer with what is left of it.
            st.answer = remainder(&st.plan, t - st.plan_start_s);
            Ok(DecisionOut {
                intersection: id.to_string(),
                phase: st.plan.phase.index() as u8,
                phase_name: st.plan.phase.name().to_string(),
                signal: render(&st.answer),
                probabilities: Vec::new(),
                mode: "hold".into(),
                remaining_s: Some(st.plan_end_s() - t),
            })
        } else {
            let running = Running {
                phase: st.plan.phase,
                green_elapsed_s: (t - st.green_start_s).max(0.0),
            };
            self.next(id, &mut st, Some(running), t, &dets, &parts)
        };
        self.intersections.insert(id.to_string(), st);
        out
    }

    /// The first frame of an intersection: a model decision from start-up (all red).
    fn start(
        &mut self,
        f: &Frame,
        dets: &[Vec<Detection>],
        parts: &[Partition],
        now: Instant,
    ) -> Result<DecisionOut, DeployError> {
        if self.intersections.len() >= self.cfg.max_intersections {
            self.evict_idle(now);
        }
        if self.intersections.len() >= self.cfg.max_intersections {
            return Err(DeployError::Full {
                max: self.cfg.max_intersections,
                evict_after_s: self.cfg.evict_after_s,
            });
        }
        let t = f.time_s;
        let placeholder = SignalPlan {
            phase: Phase::ALL[0],
            intervals: Vec::new(),
            switched: false,
            forced: false,
        };
        let mut st = Intersection {
            plan: placeholder.clone(),
            plan_start_s: t,
            green_start_s: t,
            last_time_s: t,
            restart_pending: false,
            in_fallback: false,
            fixed: FixedTimeController::paper(),
            answer: placeholder,
            last_seen: now,
            green_end_s: [t; N_PHASES],
            movement_green_end_s: [t; N_MOVEMENTS],
        };
        let out = self.next(&f.intersection, &mut st, None, t, dets, parts);
        if out.is_ok() {
            self.intersections.insert(f.intersection.clone(), st);
        }
        out
    }

    /// A new decision at `t` from `running`: the model's, or the fixed-time plan's
    /// after a restart or when the model fails (logged and counted).
    fn next(
        &mut self,
        id: &str,
        st: &mut Intersection,
        running: Option<Running>,
        t: f64,
        dets: &[Vec<Detection>],
        parts: &[Partition],
    ) -> Result<DecisionOut, DeployError> {
        let model = if st.restart_pending {
            None
        } else {
            let phase = st.phase_features(running, t, self.model.meta().phase_obs);
            match self.act(dets, parts, &phase) {
                Ok(a) => Some(a),
                Err(e) => {
                    tracing::error!(
                        "intersection {id}: decision at {t} s: {e}; fixed-time plan instead"
                    );
                    self.model_errors += 1;
                    None
                }
            }
        };
        let (phase, green, probs, mode) = match model {
            Some((action, scores)) => (
                Phase::new(action as usize).expect("action checked < 8"),
                self.model.meta().green_s,
                scores,
                "model",
            ),
            None => {
                let d = st.fixed.decide(&ControllerView::default());
                (d.phase, d.green_s, Vec::new(), "fallback")
            }
        };
        let plan = self
            .guard
            .plan_tracked(running, phase, green, &st.red_s(t))
            .map_err(|e| DeployError::Model(e.to_string()))?;
        if plan.switched || running.is_none() {
            st.green_start_s = t + plan.duration_s() - plan.green_s();
        }
        st.record_greens(&plan, running, t);
        st.restart_pending = false;
        st.in_fallback = mode == "fallback";
        st.plan_start_s = t;
        st.plan = plan.clone();
        st.answer = plan;
        Ok(DecisionOut {
            intersection: id.to_string(),
            phase: st.plan.phase.index() as u8,
            phase_name: st.plan.phase.name().to_string(),
            signal: render(&st.plan),
            probabilities: probs,
            mode: mode.into(),
            remaining_s: None,
        })
    }
}
