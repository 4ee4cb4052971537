//! The rewards of NETWORKS.md §4, for any junction, from what a backend reports of its
//! scoring lanes at the end of a decision interval:
//! - `paper`: SPEC §5 ([`crate::reward::reward`]) over the scoring lanes;
//! - `diff-waiting`: (W_before − W_after) / 100, W the total accumulated waiting of the
//!   vehicles there (vclight's unbounded count; sumo-rl's default reward uses SUMO's
//!   100-s-memory value);
//! - `queue`: −(halting vehicles there; speed < 0.1 m/s);
//! - `pressure`: vehicles on the outgoing lanes − vehicles on the incoming lanes (as
//!   sumo-rl defines it);
//! - `delay`: −Σ over the vehicles there of (1 − speed / lane speed limit);
//! - `throughput` (the testbed's): vehicles that crossed the junction's stop lines
//!   during the interval — what a long green gains and a switch's yellow loses;
//! - `network` (the testbed's): −(vehicles on the whole network + vehicles waiting to
//!   be inserted) / 100 at the end of the interval: summed over an episode, minus the
//!   vehicle-seconds every trip spends (Little's law), the network's travel time rather
//!   than the junction's;
//! - a weighted sum of them, written `0.5*queue+0.5*diff-waiting`.

use crate::reward::{reward, RewardConfig, RewardInputs};
use serde::{Deserialize, Serialize};
use std::fmt;
use thiserror::Error;

/// How many reward terms there are.
pub const N_KINDS: usize = 7;

/// SUMO's halting threshold (m/s).
pub const HALTING_MPS: f64 = 0.1;

/// One reward term.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RewardKind {
    /// SPEC §5.
    Paper,
    /// Decrease of the total accumulated waiting, / 100.
    DiffWaiting,
    /// Minus the halting vehicles.
    Queue,
    /// Outgoing minus incoming vehicles.
    Pressure,
    /// Minus the summed relative speed deficit.
    Delay,
    /// Vehicles that crossed the stop lines during the interval (at a scenario's
    /// light: that left its scoring lanes into the junction).
    Throughput,
    /// Minus the vehicles on (and waiting to enter) the network, / 100: every vehicle
    /// scheduled to depart before now that has not arrived. The same for every agent
    /// of a network; what its mean delay sums over time.
    Network,
}

impl RewardKind {
    /// Every kind, by name.
    pub const ALL: [(&'static str, RewardKind); N_KINDS] = [
        ("paper", RewardKind::Paper),
        ("diff-waiting", RewardKind::DiffWaiting),
        ("queue", RewardKind::Queue),
        ("pressure", RewardKind::Pressure),
        ("delay", RewardKind::Delay),
        ("throughput", RewardKind::Throughput),
        ("network", RewardKind::Network),
    ];

    /// Its position in [`RewardKind::ALL`].
    pub fn index(self) -> usize {
        Self::ALL
            .iter()
            .position(|(_, k)| *k == self)
            .expect("listed")
    }

    /// Its name.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, k)| *k == self)
            .expect("listed")
            .0
    }
}

/// A reward specification that cannot be parsed.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("reward {spec:?}: {message} (terms: paper, diff-waiting, queue, pressure, delay, throughput, network; e.g. 0.5*queue+0.5*diff-waiting)")]
pub struct RewardSpecError {
    /// What was given.
    pub spec: String,
    /// What is wrong.
    pub message: String,
}

/// A weighted sum of reward terms (one term of weight 1 for a plain name): one weight
/// per [`RewardKind`], in [`RewardKind::ALL`]'s order, so that the spec is `Copy` and
/// sits in every environment configuration; a term named twice adds its weights.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct RewardSpec {
    /// Weight of each kind, in [`RewardKind::ALL`]'s order (0: not used).
    pub weights: [f64; N_KINDS],
}

impl Default for RewardSpec {
    fn default() -> Self {
        Self::paper()
    }
}

impl RewardSpec {
    /// The paper's reward alone.
    pub fn paper() -> Self {
        Self::only(RewardKind::Paper)
    }

    /// One term of weight 1.
    pub fn only(kind: RewardKind) -> Self {
        let mut weights = [0.0; N_KINDS];
        weights[kind.index()] = 1.0;
        Self { weights }
    }

    /// Whether this is the paper's reward alone (left out of saved files).
    pub fn is_paper(&self) -> bool {
        *self == Self::paper()
    }

    /// The terms used, as (weight, kind), in [`RewardKind::ALL`]'s order.
    pub fn terms(&self) -> impl Iterator<Item = (f64, RewardKind)> + '_ {
        RewardKind::ALL
            .iter()
            .zip(self.weights)
            .filter(|(_, w)| *w != 0.0)
            .map(|((_, k), w)| (w, *k))
    }

    /// Parses `name` or `w*name+w*name…`.
    pub fn parse(s: &str) -> Result<Self, RewardSpecError> {
        let err = |message: String| RewardSpecError {
            spec: s.to_string(),
            message,
        };
        let mut weights = [0.0; N_KINDS];
        for part in s.split('+').map(str::trim) {
            let (w, name) = match part.split_once('*') {
                Some((w, n)) => (
                    w.trim()
                        .parse::<f64>()
                        .map_err(|_| err(format!("weight {w:?} is not a number")))?,
                    n.trim(),
                ),
                None => (1.0, part),
            };
            if !w.is_finite() {
                return Err(err(format!("weight {w} is not finite")));
            }
            let kind = RewardKind::ALL
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, k)| *k)
                .ok_or_else(|| err(format!("unknown term {name:?}")))?;
            weights[kind.index()] += w;
        }
        if weights.iter().all(|w| *w == 0.0) {
            return Err(err("every weight is zero".into()));
        }
        Ok(Self { weights })
    }
}

impl fmt::Display for RewardSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self
            .terms()
            .map(|(w, k)| {
                if w == 1.0 {
                    k.name().to_string()
                } else {
                    format!("{w}*{}", k.name())
                }
            })
            .collect();
        f.write_str(&parts.join("+"))
    }
}

impl TryFrom<String> for RewardSpec {
    type Error = RewardSpecError;
    fn try_from(s: String) -> Result<Self, Self::Error> {
        Self::parse(&s)
    }
}

impl From<RewardSpec> for String {
    fn from(r: RewardSpec) -> String {
        r.to_string()
    }
}

/// A vehicle on a scoring lane at the end of an interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ScoredVehicle {
    /// Speed (m/s).
    pub speed_mps: f64,
    /// Accumulated waiting (s, vclight's unbounded count).
    pub waiting_s: f64,
    /// Fuel burnt during the interval (mL).
    pub fuel_ml: f64,
    /// Speed limit of its lane (m/s).
    pub lane_speed_mps: f64,
}

/// What the rewards need of one junction at the end of an interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JunctionSample<'a> {
    /// Vehicles on the scoring (incoming) lanes.
    pub incoming: &'a [ScoredVehicle],
    /// Vehicles on the outgoing lanes.
    pub outgoing: usize,
    /// The paper term's inputs where the caller measures them its own way (the
    /// testbed's SPEC §5: fuel over the distinct vehicles seen during the interval);
    /// `None`: from `incoming`.
    pub paper: Option<RewardInputs>,
    /// Vehicles that crossed the stop lines during the interval (the testbed's).
    pub crossed: usize,
    /// Vehicles on the network and waiting to be inserted at the end of the interval
    /// (the testbed's).
    pub network: usize,
}

/// What a reward remembers between intervals (the previous total waiting).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RewardMemory {
    total_waiting_s: Option<f64>,
}

/// The reward of `spec` for `s`, updating `memory` (`diff-waiting`'s first interval
/// scores from zero waiting).
pub fn score(
    spec: &RewardSpec,
    cfg: &RewardConfig,
    s: &JunctionSample<'_>,
    memory: &mut RewardMemory,
) -> f64 {
    let n = s.incoming.len();
    let total_wait: f64 = s.incoming.iter().map(|v| v.waiting_s).sum();
    let before = memory.total_waiting_s.unwrap_or(0.0);
    memory.total_waiting_s = Some(total_wait);
    spec.terms()
        .map(|(w, k)| {
            w * match k {
                RewardKind::Paper if s.paper.is_some() => reward(&s.paper.expect("checked"), cfg),
                RewardKind::Paper => {
                    let mean = |f: fn(&ScoredVehicle) -> f64| {
                        if n == 0 {
                            0.0
                        } else {
                            s.incoming.iter().map(f).sum::<f64>() / n as f64
                        }
                    };
                    reward(
                        &RewardInputs {
                            mean_waiting_s: mean(|v| v.waiting_s),
                            mean_speed_mps: (n > 0).then(|| mean(|v| v.speed_mps)),
                            mean_fuel_ml: mean(|v| v.fuel_ml),
                        },
                        cfg,
                    )
                }
                RewardKind::DiffWaiting => (before - total_wait) / 100.0,
                RewardKind::Queue => {
                    -(s.incoming
                        .iter()
                        .filter(|v| v.speed_mps < HALTING_MPS)
                        .count() as f64)
                }
                RewardKind::Pressure => s.outgoing as f64 - n as f64,
                RewardKind::Delay => -s
                    .incoming
                    .iter()
                    .map(|v| {
                        if v.lane_speed_mps > 0.0 {
                            (1.0 - v.speed_mps / v.lane_speed_mps).max(0.0)
                        } else {
                            0.0
                        }
                    })
                    .sum::<f64>(),
                RewardKind::Throughput => s.crossed as f64,
                RewardKind::Network => -(s.network as f64) / 100.0,
            }
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(speed: f64, waiting: f64, fuel: f64) -> ScoredVehicle {
        ScoredVehicle {
            speed_mps: speed,
            waiting_s: waiting,
            fuel_ml: fuel,
            lane_speed_mps: 10.0,
        }
    }

    /// Three vehicles: two halted (0 and 0.05 m/s, waiting 30 and 10 s), one at 5 m/s on
    /// 10 m/s lanes;
    /// 4 vehicles downstream. By hand: queue −2; pressure 4 − 3 = 1; delay −(1 + 0.995 +
    /// 0.5) = −2.495; diff-waiting from 60 s before: (60 − 40)/100 = 0.2; paper: W = 40/3,
    /// V = 5.05/3, F = 2 → −0.7·(40/3)/200 + 0.2·(5.05/3)/20 − 0.1·2/100.
    #[test]
    fn every_term_by_hand() {
        let cars = [v(0.0, 30.0, 3.0), v(0.05, 10.0, 1.0), v(5.0, 0.0, 2.0)];
        let s = JunctionSample {
            incoming: &cars,
            outgoing: 4,
            paper: None,
            crossed: 5,
            network: 250,
        };
        let cfg = RewardConfig::default();
        let one = |name: &str, before: Option<f64>| {
            let mut m = RewardMemory {
                total_waiting_s: before,
            };
            score(&RewardSpec::parse(name).unwrap(), &cfg, &s, &mut m)
        };
        assert_eq!(one("queue", None), -2.0);
        assert_eq!(one("pressure", None), 1.0);
        // 5 crossed; 250 vehicles on the network: −2.5.
        assert_eq!(one("throughput", None), 5.0);
        assert_eq!(one("network", None), -2.5);
        assert_eq!(one("0.1*throughput+network", None), -2.0);
        assert!((one("delay", None) - -2.495).abs() < 1e-12);
        assert!((one("diff-waiting", Some(60.0)) - 0.2).abs() < 1e-12);
        let paper = -0.7 * (40.0 / 3.0) / 200.0 + 0.2 * (5.05 / 3.0) / 20.0 - 0.1 * 2.0 / 100.0;
        assert!((one("paper", None) - paper).abs() < 1e-12);
        assert!((one("0.5*queue+2*pressure", None) - 1.0).abs() < 1e-12);
        // The memory carries the total waiting to the next interval.
        let mut m = RewardMemory::default();
        let spec = RewardSpec::parse("diff-waiting").unwrap();
        assert_eq!(score(&spec, &cfg, &s, &mut m), -0.4);
        assert_eq!(score(&spec, &cfg, &s, &mut m), 0.0);
        // An empty junction: the paper's +0.2.
        let empty = JunctionSample {
            incoming: &[],
            outgoing: 0,
            paper: None,
            crossed: 0,
            network: 0,
        };
        assert!((score(&RewardSpec::paper(), &cfg, &empty, &mut m) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn specs_parse_print_and_refuse() {
        let s = RewardSpec::parse("0.5*queue + 0.5*diff-waiting").unwrap();
        // Printed in the order of RewardKind::ALL.
        assert_eq!(s.to_string(), "0.5*diff-waiting+0.5*queue");
        assert_eq!(RewardSpec::parse(&s.to_string()).unwrap(), s);
        let e = RewardSpec::parse("speed").unwrap_err().to_string();
        assert!(
            e.contains("unknown term \"speed\"") && e.contains("diff-waiting"),
            "{e}"
        );
        assert!(RewardSpec::parse("x*queue").is_err());
        let j: RewardSpec = serde_json::from_str("\"pressure\"").unwrap();
        assert_eq!(j, RewardSpec::only(RewardKind::Pressure));
        // A term named twice adds up; all-zero weights are refused.
        let twice = RewardSpec::parse("queue+0.5*queue").unwrap();
        assert_eq!(twice.to_string(), "1.5*queue");
        assert!(RewardSpec::parse("0*queue").is_err());
    }
}
