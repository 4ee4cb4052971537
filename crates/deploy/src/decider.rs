//! Frames → decisions: the deployment path of a trained model.
//!
//! A [`Frame`] carries, per controlled lane, the raw detections of a sensor and its
//! detection range. The [`Decider`] recomputes the partition for each range with the
//! model's `n` and `l1` (cached; the paper's transfer property), encodes the state with
//! the core encoder, normalises it with the model's frozen normaliser, takes the greedy
//! action and turns it into a timed signal sequence through the same phase guard as
//! simulation, with the maximum green on. It keeps each intersection's running phase,
//! so one service serves many intersections. A decision asked for before the running
//! green has ended answers with the remaining time instead of cutting it. An
//! intersection whose frames stopped for longer than the watchdog period has been on
//! the fixed-time plan meanwhile; its next answer says so (`mode: "fallback"`), follows
//! the fixed-time cycle for that one decision, and the model takes over again after.

use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use thiserror::Error;
use vclight_core::controllers::{Controller, FixedTimeController};
use vclight_core::env::ControllerView;
use vclight_core::guard::{GuardConfig, PhaseGuard, Running, SignalPlan};
use vclight_core::junction::{Approach, Movement, Phase, N_CONTROLLED_LANES};
use vclight_core::partition::Partition;
use vclight_core::state::{encode_lane, Detection, Normaliser, StateTensor};
use vclight_rl::checkpoint::{self, Meta};
use vclight_rl::infer::Policy;

/// A frame or model the decider refuses.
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

impl Frame {
    /// A frame from a simulator's observation of node 9: the vehicles within `range`
    /// on each controlled lane (what a radar-video sensor of that range would report).
    pub fn from_observation(
        o: &vclight_core::backend::Observation,
        intersection: &str,
        time_s: f64,
        range: f64,
    ) -> Self {
        let lanes = o
            .controlled_detections(range)
            .into_iter()
            .enumerate()
            .map(|(row, dets)| {
                let l = vclight_core::junction::controlled_lane(row);
                let (movement, index) = match l.sumo_index {
                    3 => ("left", 0),
                    2 => ("through", 0),
                    _ => ("through", 1),
                };
                let vehicles = dets
                    .into_iter()
                    .map(|v| VehicleIn {
                        distance_m: v.distance_m,
                        speed_mps: v.speed_mps,
                        length_m: v.length_m,
                    })
                    .collect();
                LaneIn {
                    approach: l.approach.name().to_string(),
                    movement: movement.to_string(),
                    index,
                    detection_range_m: None,
                    vehicles,
                }
            })
            .collect();
        Frame {
            intersection: intersection.to_string(),
            time_s,
            detection_range_m: Some(range),
            lanes,
        }
    }
}

/// One detected vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleIn {
    /// Front bumper's distance upstream of the stop line (m).
    pub distance_m: f64,
    /// Speed (m/s).
    pub speed_mps: f64,
    /// Length (m).
    pub length_m: f64,
}

/// One controlled lane of a frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaneIn {
    /// `N`, `E`, `S` or `W`: the side vehicles arrive from.
    pub approach: String,
    /// `left` or `through`.
    pub movement: String,
    /// 0 for the left lane; 0 (next to the left lane) or 1 for through lanes.
    pub index: u8,
    /// Overrides the frame's detection range for this lane (m).
    #[serde(default)]
    pub detection_range_m: Option<f64>,
    /// Detections.
    #[serde(default)]
    pub vehicles: Vec<VehicleIn>,
}

/// A frame of raw detections.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    /// Intersection id.
    pub intersection: String,
    /// Sensor time (s), non-decreasing per intersection.
    pub time_s: f64,
    /// Detection range of the sensor (m).
    #[serde(default)]
    pub detection_range_m: Option<f64>,
    /// The 12 controlled lanes.
    pub lanes: Vec<LaneIn>,
}

/// One interval of the answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntervalOut {
    /// Duration (s).
    pub duration_s: f64,
    /// `green`, `yellow`, `all-red` or `hold`.
    pub kind: String,
    /// Every movement's state, e.g. `"N-left": "red"`.
    pub movements: BTreeMap<String, String>,
}

/// The answer to a frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionOut {
    /// Intersection id.
    pub intersection: String,
    /// Phase green at the end of the sequence.
    pub phase: u8,
    /// Its name.
    pub phase_name: String,
    /// The timed signal sequence.
    pub signal: Vec<IntervalOut>,
    /// The model's action probabilities (PPO) or Q-values (DQN); empty in fallback.
    pub probabilities: Vec<f32>,
    /// `model`, `hold` (the running green has not ended) or `fallback`.
    pub mode: String,
    /// Seconds left of the running green when `mode` is `hold`.
    pub remaining_s: Option<f64>,
}

#[derive(Debug, Clone)]
struct Intersection {
    running: Option<Running>,
    green_start_s: f64,
    plan_end_s: f64,
    last_time_s: f64,
    fixed: FixedTimeController,
}

/// Settings of the decider.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DeployConfig {
    /// The guard (deployment: maximum green on).
    pub guard: GuardConfig,
    /// Seconds without frames after which an intersection is on the fixed-time plan.
    pub watchdog_s: f64,
}

impl Default for DeployConfig {
    fn default() -> Self {
        Self {
            guard: GuardConfig::deployment(),
            watchdog_s: 30.0,
        }
    }
}

/// A trained model serving decisions.
pub struct Decider {
    /// The frozen greedy policy (plain-slice forward; see `vclight_rl::infer`).
    policy: Policy,
    meta: Meta,
    norm: Normaliser,
    guard: PhaseGuard,
    cfg: DeployConfig,
    partitions: BTreeMap<u64, Partition>,
    intersections: HashMap<String, Intersection>,
    last_plan: Option<SignalPlan>,
}

fn movement_name(m: Movement) -> String {
    m.name()
}

fn render(plan: &SignalPlan, skip_s: f64) -> Vec<IntervalOut> {
    let mut out = Vec::new();
    let mut skip = skip_s;
    for iv in &plan.intervals {
        let d = iv.duration_s - skip;
        skip = (skip - iv.duration_s).max(0.0);
        if d <= 1e-9 {
            continue;
        }
        let movements = Movement::all()
            .map(|m| (movement_name(m), iv.signals[m.index()].name().to_string()))
            .collect();
        let kind = serde_json::to_value(iv.kind)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default();
        out.push(IntervalOut {
            duration_s: d,
            kind,
            movements,
        });
    }
    out
}

impl Decider {
    /// Loads the model in `dir` (a training output folder or its checkpoint folder).
    pub fn load(dir: &Path, cfg: DeployConfig) -> Result<Self, DeployError> {
        let ck = if dir.join("checkpoint").join("checkpoint.json").is_file() {
            dir.join("checkpoint")
        } else {
            dir.to_path_buf()
        };
        let (agent, meta) = checkpoint::load(&ck).map_err(|e| DeployError::Model(e.to_string()))?;
        let policy = agent
            .freeze()
            .map_err(|e| DeployError::Model(e.to_string()))?;
        let guard = PhaseGuard::new(cfg.guard).map_err(|e| DeployError::Model(e.to_string()))?;
        let mut norm = meta.normaliser.clone();
        norm.frozen = true;
        if !(cfg.watchdog_s.is_finite() && cfg.watchdog_s > 0.0) {
            return Err(DeployError::Model(format!(
                "watchdog must be positive, got {}",
                cfg.watchdog_s
            )));
        }
        Ok(Self {
            policy,
            meta,
            norm,
            guard,
            cfg,
            partitions: BTreeMap::new(),
            intersections: HashMap::new(),
            last_plan: None,
        })
    }

    /// The timed signal sequence of the last answer (what a signal controller applies).
    pub fn last_plan(&self) -> Option<&SignalPlan> {
        self.last_plan.as_ref()
    }

    /// The model's metadata.
    pub fn meta(&self) -> &Meta {
        &self.meta
    }

    /// Settings.
    pub fn config(&self) -> &DeployConfig {
        &self.cfg
    }

    /// Intersections whose last frame (sensor time) is older than the watchdog at `now_s`.
    pub fn stale(&self, now_s: &HashMap<String, f64>) -> Vec<String> {
        let mut v: Vec<String> = self
            .intersections
            .iter()
            .filter(|(id, st)| {
                now_s
                    .get(*id)
                    .is_some_and(|&t| t - st.last_time_s > self.cfg.watchdog_s)
            })
            .map(|(id, _)| id.clone())
            .collect();
        v.sort();
        v
    }

    /// Known intersection ids.
    pub fn intersections(&self) -> Vec<String> {
        let mut v: Vec<String> = self.intersections.keys().cloned().collect();
        v.sort();
        v
    }

    fn partition(&mut self, range: f64, field: &str) -> Result<Partition, DeployError> {
        let key = range.to_bits();
        if let Some(p) = self.partitions.get(&key) {
            return Ok(p.clone());
        }
        let p = self
            .meta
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
        if !(f.time_s.is_finite() && f.time_s >= 0.0) {
            return Err(bad(
                "time_s",
                format!("must be finite and non-negative, got {}", f.time_s),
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
            let k = match (l.movement.as_str(), l.index) {
                ("left", 0) => 0,
                ("through", 0) => 1,
                ("through", 1) => 2,
                ("left", _) => return Err(bad(at("index"), "a left lane has index 0")),
                ("through", _) => return Err(bad(at("index"), "through lanes have index 0 or 1")),
                (m, _) => {
                    return Err(bad(
                        at("movement"),
                        format!("{m:?} is not left or through (right turns are not controlled)"),
                    ))
                }
            };
            let row = a.index() * 3 + k;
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
            if !(range.is_finite() && range > 0.0) {
                return Err(bad(
                    at("detection_range_m"),
                    format!("must be positive and finite, got {range}"),
                ));
            }
            let field = if l.detection_range_m.is_some() {
                at("detection_range_m")
            } else {
                "detection_range_m".to_string()
            };
            let p = self.partition(range, &field)?;
            if l.vehicles.len() > 1000 {
                return Err(bad(at("vehicles"), "more than 1000 vehicles on one lane"));
            }
            let mut dets = Vec::with_capacity(l.vehicles.len());
            for (j, v) in l.vehicles.iter().enumerate() {
                let d = Detection {
                    distance_m: v.distance_m,
                    speed_mps: v.speed_mps,
                    length_m: v.length_m,
                };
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
    ) -> Result<(u32, Vec<f32>), DeployError> {
        let mut t = StateTensor::zeros(self.meta.lanes, self.meta.cells);
        for (row, (d, p)) in dets.iter().zip(parts).enumerate() {
            encode_lane(&mut t, row, d, p);
        }
        let mut x = vec![0.0f32; t.data.len()];
        self.norm.normalise_slice(&t.data, &mut x);
        let mut out = self
            .policy
            .greedy(&x)
            .map_err(|e| DeployError::Model(e.to_string()))?;
        Ok(out.remove(0))
    }

    /// The decision for a frame.
    pub fn decide(&mut self, f: &Frame) -> Result<DecisionOut, DeployError> {
        let (dets, parts) = self.parse(f)?;
        let t = f.time_s;
        let watchdog = self.cfg.watchdog_s;
        let st = self
            .intersections
            .entry(f.intersection.clone())
            .or_insert_with(|| Intersection {
                running: None,
                green_start_s: t,
                plan_end_s: f64::NEG_INFINITY,
                last_time_s: t,
                fixed: FixedTimeController::paper(),
            });
        if t + 1e-9 < st.last_time_s {
            return Err(bad(
                "time_s",
                format!("went back in time ({t} < {})", st.last_time_s),
            ));
        }
        let gap = t - st.last_time_s;
        st.last_time_s = t;
        let fallback = gap > watchdog;
        if !fallback && t < st.plan_end_s - 1e-9 {
            // The running plan has not finished: answer with what is left of it.
            let phase = st.running.map_or(Phase::ALL[0], |r| r.phase);
            let remaining = st.plan_end_s - t;
            let plan = self
                .guard
                .plan(None, phase, remaining)
                .map_err(|e| DeployError::Model(e.to_string()))?;
            let signal = render(&plan, 0.0);
            self.last_plan = Some(plan);
            return Ok(DecisionOut {
                intersection: f.intersection.clone(),
                phase: phase.index() as u8,
                phase_name: phase.name().to_string(),
                signal,
                probabilities: Vec::new(),
                mode: "hold".into(),
                remaining_s: Some(remaining),
            });
        }
        let (phase, green, probs, mode) = if fallback {
            tracing::warn!(
                "intersection {}: no frame for {gap:.0} s (watchdog {watchdog} s): fixed-time fallback",
                f.intersection
            );
            let d = st.fixed.decide(&ControllerView::default());
            (d.phase, d.green_s, Vec::new(), "fallback")
        } else {
            let (action, scores) = self.act(&dets, &parts)?;
            (
                Phase::new(action as usize).expect("action < 8"),
                self.meta.green_s,
                scores,
                "model",
            )
        };
        let st = self
            .intersections
            .get_mut(&f.intersection)
            .expect("intersection state");
        let running = st.running.map(|r| Running {
            phase: r.phase,
            green_elapsed_s: (t - st.green_start_s).max(0.0),
        });
        let plan = self
            .guard
            .plan(running, phase, green)
            .map_err(|e| DeployError::Model(e.to_string()))?;
        if plan.switched || running.is_none() {
            st.green_start_s = t + plan.duration_s() - plan.green_s();
        }
        st.running = Some(Running {
            phase: plan.phase,
            green_elapsed_s: 0.0,
        });
        st.plan_end_s = t + plan.duration_s();
        let out = DecisionOut {
            intersection: f.intersection.clone(),
            phase: plan.phase.index() as u8,
            phase_name: plan.phase.name().to_string(),
            signal: render(&plan, 0.0),
            probabilities: probs,
            mode: mode.into(),
            remaining_s: None,
        };
        self.last_plan = Some(plan);
        Ok(out)
    }
}
