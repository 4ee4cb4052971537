//! The wire types of deployment: a [`Frame`] of raw detections in, a [`DecisionOut`]
//! out, and the rendering of a guard's [`SignalPlan`] into the answer's intervals.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use vclight_core::guard::{SignalInterval, SignalPlan};
use vclight_core::junction::Movement;
use vclight_core::state::Detection;

/// One detected vehicle: the core's [`Detection`], the same type the encoder reads (a
/// frame's vehicle has no field besides distance, speed and length).
pub type VehicleIn = Detection;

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
    /// Sensor time (s), non-decreasing per intersection; at most
    /// [`crate::decider::MAX_TIME_S`] (Unix time fits).
    pub time_s: f64,
    /// Detection range of the sensor (m).
    #[serde(default)]
    pub detection_range_m: Option<f64>,
    /// The 12 controlled lanes.
    pub lanes: Vec<LaneIn>,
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
                let r = vclight_core::junction::row_lane(row);
                let (movement, index) = (r.movement, r.index);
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

/// One interval of the answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntervalOut {
    /// Duration (s).
    pub duration_s: f64,
    /// `green`, `yellow`, `all-red` or `hold` (the running green held to its minimum).
    pub kind: String,
    /// Every movement's state, e.g. `"N-left": "red"`.
    pub movements: BTreeMap<String, String>,
}

/// The answer to a frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionOut {
    /// Intersection id.
    pub intersection: String,
    /// Phase green at the end of the sequence (0–7, SPEC §4's numbering).
    pub phase: u8,
    /// Its name.
    pub phase_name: String,
    /// The timed signal sequence, from the frame's time on; after its end the last
    /// interval's signals stay until the next answer.
    pub signal: Vec<IntervalOut>,
    /// The model's action probabilities (PPO) or Q-values (DQN); empty in hold and
    /// fallback.
    pub probabilities: Vec<f32>,
    /// `model`, `hold` (the sequence of the previous answer is still running; `signal`
    /// is what is left of it) or `fallback` (the fixed-time plan after a restart).
    pub mode: String,
    /// Seconds left of the running sequence when `mode` is `hold`.
    pub remaining_s: Option<f64>,
}

/// Durations below this are rounding slivers, not intervals (s).
const SLIVER_S: f64 = 1e-6;

/// What is left of `plan` after its first `skip_s` seconds: the interval running at
/// `skip_s` shortened, the earlier ones dropped. `switched` says whether what is left
/// still contains a yellow.
pub fn remainder(plan: &SignalPlan, skip_s: f64) -> SignalPlan {
    let mut skip = skip_s.max(0.0);
    let mut intervals: Vec<SignalInterval> = Vec::with_capacity(plan.intervals.len());
    for iv in &plan.intervals {
        let d = iv.duration_s - skip;
        skip = (skip - iv.duration_s).max(0.0);
        if d > SLIVER_S {
            intervals.push(SignalInterval {
                duration_s: d,
                ..*iv
            });
        }
    }
    let switched = intervals
        .iter()
        .any(|i| i.kind == vclight_core::guard::IntervalKind::Yellow);
    SignalPlan {
        phase: plan.phase,
        intervals,
        switched,
        forced: plan.forced && switched,
    }
}

/// A plan as the answer's intervals, every movement named.
pub fn render(plan: &SignalPlan) -> Vec<IntervalOut> {
    plan.intervals
        .iter()
        .map(|iv| {
            let movements = Movement::all()
                .map(|m| (m.name(), iv.signals[m.index()].name().to_string()))
                .collect();
            let kind = serde_json::to_value(iv.kind)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default();
            IntervalOut {
                duration_s: iv.duration_s,
                kind,
                movements,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use vclight_core::guard::{GuardConfig, PhaseGuard, Running};
    use vclight_core::junction::Phase;

    /// Phase 0 green 15 s, switch to 1 (hold 5 - 2 = 3 s, yellow 3 s, green 15 s):
    /// the remainder after 4 s starts 2 s into the yellow.
    #[test]
    fn remainder_cuts_inside_an_interval() {
        let g = PhaseGuard::new(GuardConfig::default()).unwrap();
        let plan = g
            .plan(
                Some(Running {
                    phase: Phase::new(0).unwrap(),
                    green_elapsed_s: 2.0,
                }),
                Phase::new(1).unwrap(),
                15.0,
            )
            .unwrap();
        assert_eq!(
            plan.intervals
                .iter()
                .map(|i| i.duration_s)
                .collect::<Vec<_>>(),
            [3.0, 3.0, 15.0]
        );
        let r = remainder(&plan, 4.0);
        assert_eq!(
            r.intervals.iter().map(|i| i.duration_s).collect::<Vec<_>>(),
            [2.0, 15.0]
        );
        assert!(r.switched);
        assert_eq!(r.intervals[0].signals, plan.intervals[1].signals);
        let r = remainder(&plan, 7.0);
        assert_eq!(r.intervals.len(), 1);
        assert!(!r.switched);
        assert!((r.duration_s() - 14.0).abs() < 1e-12);
        assert!(remainder(&plan, 100.0).intervals.is_empty());
        assert_eq!(render(&plan)[1].kind, "yellow");
        assert_eq!(render(&plan)[0].movements.len(), 12);
    }
}
