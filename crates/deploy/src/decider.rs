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
//! (at a site, the site's next action; `mode: "fallback"`), reached through the guard — minimum green, then yellow — so the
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
//!
//! # Sites
//! A model trained at a SUMO scenario's traffic light (its checkpoint records the
//! layout) serves the intersections given a site file ([`Decider::load_sites`],
//! [`crate::site`]): their frames name lanes by SUMO lane id, their answers carry the
//! light's state strings, and the same timing rules above apply (one implementation
//! for both kinds of intersection).

use crate::frame::{DecisionOut, Frame, Naming};
use crate::node9::Node9;
use crate::site::{SiteSignals, SiteSpec};
use crate::track::{Due, Track};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};
use thiserror::Error;
use vclight_core::controllers::FixedTimeController;
use vclight_core::guard::{GuardConfig, LinkPlan, PhaseGuard, SignalPlan};
use vclight_core::junction::{
    controlled_lane, row_lane, Approach, Phase, N_CONTROLLED_LANES, N_MOVEMENTS, N_PHASES,
};
use vclight_core::partition::Partition;
use vclight_core::state::{Detection, StateTensor};
use vclight_rl::checkpoint::Meta;
use vclight_rl::policy::ModelPolicy;

/// The largest sensor time accepted (s): above Unix time for the next 250 years, far
/// below where an `f64` loses sub-millisecond resolution.
pub const MAX_TIME_S: f64 = 1e10;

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
    /// A site the model cannot serve, or two sites for one intersection.
    #[error("site {file} (intersection {intersection:?}): {message}")]
    Site {
        /// The intersection it was given for.
        intersection: String,
        /// The site file.
        file: String,
        /// What is wrong.
        message: String,
    },
}

pub(crate) fn bad(field: impl Into<String>, message: impl Into<String>) -> DeployError {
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

/// What the decider keeps of one intersection: its timing and its signals.
#[derive(Debug, Clone)]
struct Intersection {
    track: Track,
    signals: Signals,
}

/// An intersection's signals, by kind.
#[derive(Debug, Clone)]
enum Signals {
    /// The testbed's node 9 (12 movements, 8 phases).
    Testbed(Box<Node9>),
    /// A junction served with a site file.
    Site(SiteSignals),
}

/// A frame read for its intersection's kind.
enum Input {
    /// Node 9: per row, its detections and partition.
    Testbed(Vec<Vec<Detection>>, Vec<Partition>),
    /// A site's encoded state (raw).
    Site(Arc<SiteSpec>, StateTensor),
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
    pub(crate) model: ModelPolicy,
    pub(crate) guard: PhaseGuard,
    cfg: DeployConfig,
    partitions: BTreeMap<u64, Partition>,
    intersections: HashMap<String, Intersection>,
    /// The sites served, by intersection id (empty for a testbed model).
    sites: BTreeMap<String, Arc<SiteSpec>>,
    restarts: u64,
    evicted: u64,
    pub(crate) model_errors: u64,
}

impl Decider {
    /// Loads the model in `dir` (a training output folder or its checkpoint folder),
    /// checking that it is a 12-row, 8-action model whose weights are finite.
    pub fn load(dir: &Path, cfg: DeployConfig) -> Result<Self, DeployError> {
        Self::load_sites(dir, cfg, Vec::new())
    }

    /// Loads the model in `dir` to serve `sites` (each an intersection id and a site
    /// file's layout; [`crate::site`]). A testbed model (no layout in its checkpoint)
    /// serves node 9 and takes no site; a model trained at a traffic light's layout
    /// serves only sites whose layout maps onto it (the same rows, actions mapped by
    /// the movements they serve), a shared model over several layouts sites of any of
    /// them (each padded to the model; [`vclight_core::padding`]): another layout is
    /// refused here with [`Meta::map_layout`]'s message naming the first difference.
    pub fn load_sites(
        dir: &Path,
        cfg: DeployConfig,
        sites: Vec<SiteSpec>,
    ) -> Result<Self, DeployError> {
        cfg.validate()?;
        let model = ModelPolicy::load(dir).map_err(|e| DeployError::Model(e.to_string()))?;
        let meta = model.meta();
        if meta.layout.is_none() && meta.layouts.is_empty() && meta.lanes != N_CONTROLLED_LANES {
            return Err(DeployError::Model(format!(
                "the model has {} lane rows; the testbed junction has {N_CONTROLLED_LANES}",
                meta.lanes
            )));
        }
        let sites = crate::site::check_sites(meta, sites)?;
        let guard = PhaseGuard::new(cfg.guard).map_err(|e| DeployError::Config {
            field: "guard",
            message: e.to_string(),
        })?;
        // One forward on an empty state: the action head must score every action.
        let probe = model
            .policy()
            .greedy(&vec![0.0; meta.lanes * meta.cells * 3 + meta.extra()])
            .map_err(|e| DeployError::Model(format!("the model does not run: {e}")))?;
        let scores = &probe[0].1;
        let n = meta.actions();
        if scores.len() != n || scores.iter().any(|s| !s.is_finite()) {
            return Err(DeployError::Model(format!(
                "the model's action head gives {} scores ({:?}), expected {n} finite ones",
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
            sites,
            restarts: 0,
            evicted: 0,
            model_errors: 0,
        })
    }

    /// The sites served, sorted by intersection id.
    pub fn sites(&self) -> impl Iterator<Item = &SiteSpec> {
        self.sites.values().map(Arc::as_ref)
    }

    /// The sequence of the last answer to `intersection` (what its signal controller
    /// applies from that answer's frame time).
    pub fn last_plan(&self, intersection: &str) -> Option<&SignalPlan> {
        match &self.intersections.get(intersection)?.signals {
            Signals::Testbed(n) => Some(&n.answer),
            Signals::Site(_) => None,
        }
    }

    /// The sequence of the last answer to a site's `intersection`, as link states.
    pub fn last_link_plan(&self, intersection: &str) -> Option<&LinkPlan> {
        match &self.intersections.get(intersection)?.signals {
            Signals::Site(s) => Some(s.answer()),
            Signals::Testbed(_) => None,
        }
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
            .filter(|(_, s)| now.saturating_duration_since(s.track.last_seen) > w)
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
                .filter(|s| s.track.in_fallback)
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
            .retain(|_, s| now.saturating_duration_since(s.track.last_seen) <= age);
        let n = before - self.intersections.len();
        if n > 0 {
            tracing::info!("forgot {n} intersection(s) silent for over {age:?}");
        }
        self.evicted += n as u64;
        n
    }

    pub(crate) fn partition(&mut self, range: f64, field: &str) -> Result<Partition, DeployError> {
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

    /// Validates a node-9 frame into per-row detections and ranges.
    pub fn parse(
        &mut self,
        f: &Frame,
    ) -> Result<(Vec<Vec<Detection>>, Vec<Partition>), DeployError> {
        check_header(f)?;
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
            let (approach, movement, index) = match l.naming() {
                Ok(Naming::Testbed {
                    approach,
                    movement,
                    index,
                }) => (approach, movement, index),
                Ok(Naming::Lane(id)) => {
                    return Err(bad(
                        at("lane"),
                        format!(
                            "{id:?} is a SUMO lane id, which names a lane only at an \
                             intersection served with a site file (vclight serve --site); \
                             {:?} has none: name its lanes by approach, movement and index",
                            f.intersection
                        ),
                    ))
                }
                Err((field, message)) => return Err(bad(at(field), message)),
            };
            let a = Approach::parse(approach)
                .ok_or_else(|| bad(at("approach"), format!("{approach:?} is not N, E, S or W")))?;
            let known = (0..N_CONTROLLED_LANES).find(|&row| {
                let r = row_lane(row);
                controlled_lane(row).approach == a && r.movement == movement && r.index == index
            });
            let row = match (movement, known) {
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
                    format!("lane {approach}-{movement} {index} given twice"),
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
            rows[row] = Some((vehicles(i, row, &l.vehicles)?, p));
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

    /// A frame read for its intersection: a site's by its site, node 9's otherwise.
    fn read(&mut self, f: &Frame) -> Result<Input, DeployError> {
        if let Some(site) = self.sites.get(&f.intersection).cloned() {
            check_header(f)?;
            let range = site.range(f)?;
            let p = self.partition(range, "detection_range_m")?;
            let state = site.encode(f, p)?;
            return Ok(Input::Site(site, state));
        }
        if let Some(sig) = &self.model.meta().layout {
            let ids: Vec<&str> = self.sites.keys().map(String::as_str).take(8).collect();
            return Err(bad(
                "intersection",
                format!(
                    "{:?} has no site: the model (trained at traffic light {:?}) serves only \
                     the intersections given a site file ({})",
                    f.intersection,
                    sig.tls,
                    ids.join(", ")
                ),
            ));
        }
        let (dets, parts) = self.parse(f)?;
        Ok(Input::Testbed(dets, parts))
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
        let input = self.read(f)?;
        let id = f.intersection.as_str();
        let Some(mut st) = self.intersections.remove(id) else {
            return self.start(f, &input, now);
        };
        let (t, due, restarted) = st.track.arrive(id, f.time_s, now, &self.cfg);
        if restarted {
            self.restarts += 1;
        }
        let out = match (due, &mut st.signals) {
            (
                Due::Hold {
                    skip_s,
                    remaining_s,
                },
                Signals::Testbed(n),
            ) => Ok(n.hold(id, skip_s, remaining_s)),
            (
                Due::Hold {
                    skip_s,
                    remaining_s,
                },
                Signals::Site(s),
            ) => Ok(s.hold(id, skip_s, remaining_s)),
            (Due::Decide { green_elapsed_s }, _) => {
                self.next(id, &mut st, Some(green_elapsed_s), t, &input)
            }
        };
        self.intersections.insert(id.to_string(), st);
        out
    }

    /// The first frame of an intersection: a model decision from start-up (all red).
    fn start(
        &mut self,
        f: &Frame,
        input: &Input,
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
        let signals = match input {
            Input::Testbed(..) => {
                let placeholder = SignalPlan {
                    phase: Phase::ALL[0],
                    intervals: Vec::new(),
                    switched: false,
                    forced: false,
                };
                Signals::Testbed(Box::new(Node9 {
                    plan: placeholder.clone(),
                    fixed: FixedTimeController::paper(),
                    answer: placeholder,
                    green_end_s: [t; N_PHASES],
                    movement_green_end_s: [t; N_MOVEMENTS],
                }))
            }
            Input::Site(site, _) => Signals::Site(SiteSignals::new(site, t)),
        };
        let mut st = Intersection {
            track: Track::new(t, now),
            signals,
        };
        let out = self.next(&f.intersection, &mut st, None, t, input);
        if out.is_ok() {
            self.intersections.insert(f.intersection.clone(), st);
        }
        out
    }

    /// A new decision at `t`, the running green having lasted `elapsed` (`None` at
    /// start-up): the model's, or the fallback's after a restart or when the model
    /// fails (logged and counted).
    fn next(
        &mut self,
        id: &str,
        st: &mut Intersection,
        elapsed: Option<f64>,
        t: f64,
        input: &Input,
    ) -> Result<DecisionOut, DeployError> {
        match (&mut st.signals, input) {
            (Signals::Testbed(n), Input::Testbed(dets, parts)) => {
                self.next_node9(id, &mut st.track, n, elapsed, t, dets, parts)
            }
            (Signals::Site(s), Input::Site(site, state)) => {
                self.next_site(id, &mut st.track, s, elapsed, t, site, state)
            }
            // An id's kind is fixed by the sites given at start-up.
            _ => Err(DeployError::Model(format!(
                "intersection {id}: its frame and its state are of different kinds"
            ))),
        }
    }
}

/// Checks a frame's intersection id and time.
fn check_header(f: &Frame) -> Result<(), DeployError> {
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
    Ok(())
}

/// The vehicles of the frame's `lanes[i]` (read as row `row`), each checked.
pub(crate) fn vehicles(
    i: usize,
    row: usize,
    given: &[Detection],
) -> Result<Vec<Detection>, DeployError> {
    if given.len() > 1000 {
        return Err(bad(
            format!("lanes[{i}].vehicles"),
            "more than 1000 vehicles on one lane",
        ));
    }
    let mut dets = Vec::with_capacity(given.len());
    for (j, v) in given.iter().enumerate() {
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
    Ok(dets)
}
