//! The wire types of deployment: a [`Frame`] of raw detections in, a [`DecisionOut`]
//! out, and the rendering of a guard's [`SignalPlan`] into the answer's intervals. A
//! frame's lanes are named by approach, movement and index (the testbed's node 9) or
//! by SUMO lane id (a site, [`crate::site`]); node 9's answers name every movement's
//! signal, a site's give the light's state string.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use vclight_core::guard::{SignalInterval, SignalPlan};
use vclight_core::junction::Movement;
use vclight_core::state::Detection;

/// One detected vehicle: the core's [`Detection`], the same type the encoder reads (a
/// frame's vehicle has no field besides distance, speed and length).
pub type VehicleIn = Detection;

/// One controlled lane of a frame, named in one of two styles: by approach, movement
/// and index (the testbed's node 9, SPEC §3), or by SUMO lane id (`lane`: a junction
/// served with a site file, NETWORKS.md §8). Exactly one style per entry
/// ([`LaneIn::naming`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaneIn {
    /// The SUMO lane id (a site's detection lane); its vehicles' `distance_m` is to
    /// that lane's downstream end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lane: Option<String>,
    /// `N`, `E`, `S` or `W`: the side vehicles arrive from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub approach: Option<String>,
    /// `left` or `through`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub movement: Option<String>,
    /// 0 for the left lane; 0 (next to the left lane) or 1 for through lanes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub index: Option<u8>,
    /// Overrides the frame's detection range for this lane (m; testbed frames only).
    #[serde(default)]
    pub detection_range_m: Option<f64>,
    /// Detections.
    #[serde(default)]
    pub vehicles: Vec<VehicleIn>,
}

/// How a lane entry names its lane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Naming<'a> {
    /// The testbed's style: approach, movement, index.
    Testbed {
        /// `N`, `E`, `S` or `W`.
        approach: &'a str,
        /// `left` or `through`.
        movement: &'a str,
        /// Lane index within the movement.
        index: u8,
    },
    /// A SUMO lane id.
    Lane(&'a str),
}

impl LaneIn {
    /// The entry's naming style; an entry with both styles, or with neither complete,
    /// is an error `(field, message)` for the frame's `lanes[i]`.
    pub fn naming(&self) -> Result<Naming<'_>, (&'static str, String)> {
        let testbed = [
            ("approach", self.approach.is_some()),
            ("movement", self.movement.is_some()),
            ("index", self.index.is_some()),
        ];
        let given: Vec<&str> = testbed.iter().filter(|g| g.1).map(|g| g.0).collect();
        match (&self.lane, &self.approach, &self.movement, self.index) {
            (Some(_), ..) if !given.is_empty() => Err((
                "lane",
                format!(
                    "names its lane twice (lane and {}): give either lane (a SUMO lane id, \
                     at a site) or approach, movement and index (the testbed)",
                    given.join(", ")
                ),
            )),
            (Some(id), ..) => Ok(Naming::Lane(id)),
            (None, Some(a), Some(m), Some(i)) => Ok(Naming::Testbed {
                approach: a,
                movement: m,
                index: i,
            }),
            (None, ..) => {
                let missing = testbed.iter().find(|g| !g.1).map_or("approach", |g| g.0);
                Err((
                    missing,
                    format!(
                        "missing: name the lane by approach, movement and index (the \
                         testbed), or by lane (a SUMO lane id, at a site){}",
                        if given.is_empty() {
                            String::new()
                        } else {
                            format!("; only {} given", given.join(", "))
                        }
                    ),
                ))
            }
        }
    }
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
    /// Detection range of the sensor (m); at a site, left out, the site's.
    #[serde(default)]
    pub detection_range_m: Option<f64>,
    /// The controlled lanes: the testbed's 12, or at a site every row's lane (and any
    /// of the upstream lanes its sensors cover).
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
                    lane: None,
                    approach: Some(l.approach.name().to_string()),
                    movement: Some(movement.to_string()),
                    index: Some(index),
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
    /// Every movement's state, e.g. `"N-left": "red"` (the testbed; empty and left out
    /// at a site).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub movements: BTreeMap<String, String>,
    /// The traffic light's SUMO state string, one character per link (at a site; left
    /// out on the testbed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub state: Option<String>,
}

/// The answer to a frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionOut {
    /// Intersection id.
    pub intersection: String,
    /// Phase green at the end of the sequence (0–7, SPEC §4's numbering; at a site the
    /// index of the site's action).
    pub phase: u8,
    /// Its name (at a site the action's state string).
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

/// What is left of `intervals` after their first `skip_s` seconds: the interval
/// running at `skip_s` shortened (`shorten` sets its duration), the earlier ones
/// dropped; the one cut of a testbed and of a site plan.
pub(crate) fn cut<I: Clone>(
    intervals: &[I],
    skip_s: f64,
    duration: impl Fn(&I) -> f64,
    shorten: impl Fn(&I, f64) -> I,
) -> Vec<I> {
    let mut skip = skip_s.max(0.0);
    let mut out = Vec::with_capacity(intervals.len());
    for iv in intervals {
        let d = duration(iv) - skip;
        skip = (skip - duration(iv)).max(0.0);
        if d > SLIVER_S {
            out.push(shorten(iv, d));
        }
    }
    out
}

/// What is left of `plan` after its first `skip_s` seconds: the interval running at
/// `skip_s` shortened, the earlier ones dropped. `switched` says whether what is left
/// still contains a yellow.
pub fn remainder(plan: &SignalPlan, skip_s: f64) -> SignalPlan {
    let intervals: Vec<SignalInterval> = cut(
        &plan.intervals,
        skip_s,
        |iv| iv.duration_s,
        |iv, d| SignalInterval {
            duration_s: d,
            ..*iv
        },
    );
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

/// An interval's kind as the answer names it (`green`, `yellow`, `all-red`, `hold`).
pub(crate) fn kind_name(kind: vclight_core::guard::IntervalKind) -> String {
    serde_json::to_value(kind)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// A plan as the answer's intervals, every movement named.
pub fn render(plan: &SignalPlan) -> Vec<IntervalOut> {
    plan.intervals
        .iter()
        .map(|iv| {
            let movements = Movement::all()
                .map(|m| (m.name(), iv.signals[m.index()].name().to_string()))
                .collect();
            IntervalOut {
                duration_s: iv.duration_s,
                kind: kind_name(iv.kind),
                movements,
                state: None,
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

    /// A lane entry names its lane in exactly one style: the field of the error is the
    /// first testbed field missing, or `lane` when both styles are given.
    #[test]
    fn a_lane_is_named_one_way() {
        let lane = |v: serde_json::Value| serde_json::from_value::<LaneIn>(v).unwrap();
        let l = lane(serde_json::json!({"lane": "EC_0"}));
        assert_eq!(l.naming().unwrap(), Naming::Lane("EC_0"));
        let l = lane(serde_json::json!({"approach": "N", "movement": "left", "index": 0}));
        assert_eq!(
            l.naming().unwrap(),
            Naming::Testbed {
                approach: "N",
                movement: "left",
                index: 0
            }
        );
        let (field, m) = lane(serde_json::json!({})).naming().unwrap_err();
        assert!(field == "approach" && m.contains("SUMO lane id"), "{m}");
        let (field, m) = lane(serde_json::json!({"approach": "N", "movement": "left"}))
            .naming()
            .unwrap_err();
        assert!(
            field == "index" && m.contains("only approach, movement given"),
            "{m}"
        );
        let (field, m) = lane(serde_json::json!({"lane": "EC_0", "index": 1}))
            .naming()
            .unwrap_err();
        assert!(field == "lane" && m.contains("lane and index"), "{m}");
        assert!(serde_json::from_value::<LaneIn>(serde_json::json!({"lanes": "x"})).is_err());
    }
}
