//! The phase guard: the one place where signal safety is decided.
//!
//! Training, evaluation, the classical controllers and the deployment service all turn
//! "I want phase p for g seconds" into signals through [`PhaseGuard::plan`], a pure
//! function of (running phase, seconds it has been green, requested phase, green
//! duration). It guarantees:
//! - no movement goes from green to red without a yellow of exactly `yellow_s`;
//! - a yellow is always followed by red (never back to green);
//! - the running phase has been green at least `min_green_s` before it is cut (it is
//!   held for the remainder first), and a new green lasts at least `min_green_s`;
//! - with `max_green_s` set (deployment), no phase stays green longer than that:
//!   an extension is shortened, and a phase already at its maximum is switched to its
//!   successor `(p + 1) mod 8` (every phase differs from its successor in some
//!   movement, so that is always a real change);
//! - requesting the running phase again extends it with no yellow.
//!
//! An optional all-red clearance (`all_red_s`, default 0: the paper is silent) follows
//! the yellow, and an optional maximum red (`max_red_s`) serves a link red for that long
//! next, whatever was asked.
//!
//! The logic lives once, on per-link state vectors of any length ([`links`]:
//! [`PhaseGuard::plan_links`]); [`PhaseGuard::plan`] is that logic on node 9's 16 links
//! and the testbed layout's 8 phases ([`crate::testbed_layout`]), read back as the 12
//! movements' signals.

mod links;
pub(crate) use links::green;
pub use links::{
    clearance, loses_green, ActionSet, Forced, LinkInterval, LinkPlan, LinkRunning, LinkSchedule,
};

use crate::junction::{MovementSignals, Phase, SignalState, N_MOVEMENTS};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A guard configuration or request that cannot be honoured.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GuardError {
    /// A configured duration is out of its domain.
    #[error("phase guard: {field} must be {expect}, got {value}")]
    BadConfig {
        /// Field name.
        field: &'static str,
        /// What it must be.
        expect: &'static str,
        /// What it is.
        value: f64,
    },
    /// An action set or a requested action that cannot be.
    #[error("phase guard: {message}")]
    BadActions {
        /// What is wrong.
        message: String,
    },
    /// A requested green or elapsed time is not a finite non-negative number.
    #[error("phase guard: {what} must be finite and {expect}, got {value}")]
    BadRequest {
        /// Which argument.
        what: &'static str,
        /// What it must be.
        expect: &'static str,
        /// What it is.
        value: f64,
    },
}

/// Timing rules the guard enforces.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GuardConfig {
    /// Yellow for the movements that lose green (s). The paper is silent; 3 s.
    pub yellow_s: f64,
    /// All-red clearance after the yellow (s); 0 disables it.
    pub all_red_s: f64,
    /// Minimum green of any phase (s).
    pub min_green_s: f64,
    /// Maximum green of any phase (s); `None` (training, as the paper) disables it.
    pub max_green_s: Option<f64>,
    /// Maximum red of any link (s): a link red this long is served next. `None` (the
    /// paper) disables it; applied where the caller tracks red times
    /// ([`LinkRunning::red_s`]).
    pub max_red_s: Option<f64>,
}

impl Default for GuardConfig {
    fn default() -> Self {
        Self {
            yellow_s: 3.0,
            all_red_s: 0.0,
            min_green_s: 5.0,
            max_green_s: None,
            max_red_s: None,
        }
    }
}

impl GuardConfig {
    /// The deployment default: as [`Default`] with a 120 s maximum green.
    pub fn deployment() -> Self {
        Self {
            max_green_s: Some(120.0),
            ..Self::default()
        }
    }

    /// The comparison guard every controller runs under when controllers are compared
    /// on a scenario: minimum green 5 s, yellow 3 s, no all-red, maximum green 60 s,
    /// maximum red 120 s.
    pub fn comparison() -> Self {
        Self {
            yellow_s: 3.0,
            all_red_s: 0.0,
            min_green_s: 5.0,
            max_green_s: Some(60.0),
            max_red_s: Some(120.0),
        }
    }

    /// A guard by name: `comparison` ([`GuardConfig::comparison`]) or `paper`
    /// ([`Default`]: the paper's, no maximum green or red).
    pub fn by_name(name: &str) -> Option<Self> {
        match name {
            "comparison" => Some(Self::comparison()),
            "paper" => Some(Self::default()),
            _ => None,
        }
    }

    /// The settings in words, as reports state them (`min green 5 s, yellow 3 s,
    /// all-red 0 s, max green 60 s, max red 120 s`).
    pub fn describe(&self) -> String {
        let opt = |x: Option<f64>| x.map_or("none".to_string(), |m| format!("{} s", crate::Num(m)));
        format!(
            "min green {} s, yellow {} s, all-red {} s, max green {}, max red {}",
            crate::Num(self.min_green_s),
            crate::Num(self.yellow_s),
            crate::Num(self.all_red_s),
            opt(self.max_green_s),
            opt(self.max_red_s)
        )
    }

    /// Checks every duration's domain.
    pub fn validate(&self) -> Result<(), GuardError> {
        let bad = |field, expect, value| {
            Err(GuardError::BadConfig {
                field,
                expect,
                value,
            })
        };
        if !(self.yellow_s.is_finite() && self.yellow_s > 0.0) {
            return bad("yellow_s", "positive and finite", self.yellow_s);
        }
        if !(self.all_red_s.is_finite() && self.all_red_s >= 0.0) {
            return bad("all_red_s", "non-negative and finite", self.all_red_s);
        }
        if !(self.min_green_s.is_finite() && self.min_green_s >= 0.0) {
            return bad("min_green_s", "non-negative and finite", self.min_green_s);
        }
        if let Some(m) = self.max_green_s {
            if !(m.is_finite() && m > 0.0 && m >= self.min_green_s) {
                return bad("max_green_s", "finite and at least min_green_s", m);
            }
        }
        if let Some(m) = self.max_red_s {
            if !(m.is_finite() && m > self.yellow_s + self.all_red_s) {
                return bad(
                    "max_red_s",
                    "finite and longer than yellow_s + all_red_s",
                    m,
                );
            }
        }
        Ok(())
    }
}

/// What an interval of a plan is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntervalKind {
    /// The running phase held to reach its minimum green.
    Hold,
    /// Yellow for the movements that lose green.
    Yellow,
    /// All-red clearance.
    AllRed,
    /// The (new or extended) phase's green.
    Green,
}

/// One interval of constant signals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SignalInterval {
    /// Why it exists.
    pub kind: IntervalKind,
    /// How long it lasts (s, > 0).
    pub duration_s: f64,
    /// Every movement's signal during it.
    pub signals: MovementSignals,
}

/// The timed signal sequence that serves a request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SignalPlan {
    /// The phase that is green at the end of the plan.
    pub phase: Phase,
    /// Intervals in order; the last is always the green of `phase`.
    pub intervals: Vec<SignalInterval>,
    /// Whether the plan changes phase (and so contains a yellow).
    pub switched: bool,
    /// Whether the maximum green forced a change the request did not ask for.
    pub forced: bool,
}

impl SignalPlan {
    /// Total duration (s).
    pub fn duration_s(&self) -> f64 {
        self.intervals.iter().map(|i| i.duration_s).sum()
    }

    /// Length of the final green (s).
    pub fn green_s(&self) -> f64 {
        self.intervals.last().map_or(0.0, |i| i.duration_s)
    }
}

/// The running phase and how long it has been green, as the guard needs to know it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Running {
    /// Phase now green.
    pub phase: Phase,
    /// Seconds it has been green continuously (including extensions).
    pub green_elapsed_s: f64,
}

/// The phase guard. Cheap to copy; holds only its configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseGuard {
    cfg: GuardConfig,
}

impl PhaseGuard {
    /// A guard with a validated configuration.
    pub fn new(cfg: GuardConfig) -> Result<Self, GuardError> {
        cfg.validate()?;
        Ok(Self { cfg })
    }

    /// Its configuration.
    pub fn config(&self) -> &GuardConfig {
        &self.cfg
    }

    /// The timed signal sequence serving `requested` for `green_s` seconds, given the
    /// running phase (`None` at start-up, when every controlled movement is red): the
    /// per-link guard ([`PhaseGuard::plan_links`]) on the testbed layout's link states,
    /// answered as the 12 movements' signals.
    pub fn plan(
        &self,
        running: Option<Running>,
        requested: Phase,
        green_s: f64,
    ) -> Result<SignalPlan, GuardError> {
        self.plan_tracked(running, requested, green_s, &[])
    }

    /// [`PhaseGuard::plan`] knowing each movement's seconds since it was last green
    /// (`red_s`, in movement order; empty: not tracked), so that the maximum red
    /// (`max_red_s`) serves a movement red that long whatever was requested.
    pub fn plan_tracked(
        &self,
        running: Option<Running>,
        requested: Phase,
        green_s: f64,
        red_s: &[f64],
    ) -> Result<SignalPlan, GuardError> {
        let actions = testbed_actions();
        let layout = crate::testbed_layout::testbed_layout();
        // Per link, its movement's red time (the links are the incoming lanes).
        let mut link_red = vec![0.0; if red_s.is_empty() { 0 } else { actions.links() }];
        for (m, &r) in red_s.iter().enumerate() {
            for &lane in layout.movement_lanes(crate::junction::Movement::from_index(m)) {
                link_red[layout.link(crate::junction::IncomingLane::from_index(lane))] = r;
            }
        }
        let run = running.map(|r| LinkRunning {
            action: r.phase.index(),
            green_elapsed_s: r.green_elapsed_s,
            red_s: link_red,
        });
        let p = self.plan_links(actions, run.as_ref(), requested.index(), green_s)?;
        let signals = |state: &str| -> MovementSignals {
            layout
                .movement_signals(state)
                .unwrap_or_else(|e| panic!("the guard's plan of the testbed's phases: {e}"))
        };
        Ok(SignalPlan {
            phase: Phase::new(p.action).expect("one of the 8 phases"),
            intervals: p
                .intervals
                .iter()
                .map(|i| SignalInterval {
                    kind: i.kind,
                    duration_s: i.duration_s,
                    signals: signals(&i.state),
                })
                .collect(),
            switched: p.switched,
            forced: p.forced.is_some(),
        })
    }

    fn clamp_green(&self, g: f64) -> f64 {
        let g = g.max(self.cfg.min_green_s);
        match self.cfg.max_green_s {
            Some(max) => g.min(max),
            None => g,
        }
    }
}

/// The 8 phases as node 9's link states: the testbed layout's actions, built once.
fn testbed_actions() -> &'static ActionSet {
    static SET: std::sync::OnceLock<ActionSet> = std::sync::OnceLock::new();
    SET.get_or_init(|| {
        let layout = crate::testbed_layout::testbed_layout();
        ActionSet::new(&layout.layout.actions).expect("the 8 phases are distinct link states")
    })
}

/// Checks a signal sequence against the guard's safety rules: no green→red without
/// yellow, no yellow→green, and every yellow run exactly `yellow_s` long. Used by the
/// guard's tests and by backends' debug assertions; returns the first violation.
pub fn check_sequence(
    start: &MovementSignals,
    intervals: &[SignalInterval],
    yellow_s: f64,
) -> Result<(), String> {
    let mut prev = *start;
    let mut yellow_run = [0.0f64; N_MOVEMENTS];
    for (k, iv) in intervals.iter().enumerate() {
        if iv.duration_s <= 0.0 {
            return Err(format!("interval {k} has non-positive duration"));
        }
        for m in 0..N_MOVEMENTS {
            let (a, b) = (prev[m], iv.signals[m]);
            if a.is_green() && b == SignalState::Red {
                return Err(format!(
                    "movement {m}: green -> red without yellow at interval {k}"
                ));
            }
            if a == SignalState::Yellow && b.is_green() {
                return Err(format!("movement {m}: yellow -> green at interval {k}"));
            }
            if b == SignalState::Yellow {
                yellow_run[m] += iv.duration_s;
            } else if a == SignalState::Yellow {
                if (yellow_run[m] - yellow_s).abs() > 1e-9 {
                    return Err(format!("movement {m}: yellow lasted {}", yellow_run[m]));
                }
                yellow_run[m] = 0.0;
            }
        }
        prev = iv.signals;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all_red() -> MovementSignals {
        [SignalState::Red; N_MOVEMENTS]
    }

    /// Every pair of (running or none, requested) phases, elapsed greens and requested
    /// greens, with and without a maximum green and all-red.
    #[test]
    fn exhaustive_safety() {
        let elapsed = [0.0, 2.0, 4.999, 5.0, 15.0, 60.0, 119.0, 120.0, 300.0];
        let greens = [0.5, 1.0, 5.0, 15.0, 60.0, 119.5, 500.0];
        let configs = [
            GuardConfig::default(),
            GuardConfig::deployment(),
            GuardConfig {
                all_red_s: 2.0,
                min_green_s: 10.0,
                max_green_s: Some(60.0),
                ..Default::default()
            },
            GuardConfig {
                min_green_s: 0.0,
                ..Default::default()
            },
        ];
        let mut checked = 0usize;
        for cfg in configs {
            let guard = PhaseGuard::new(cfg).unwrap();
            for running in std::iter::once(None).chain(Phase::ALL.map(Some)) {
                for req in Phase::ALL {
                    for &e in &elapsed {
                        for &g in &greens {
                            let run = running.map(|phase| Running {
                                phase,
                                green_elapsed_s: e,
                            });
                            let plan = guard.plan(run, req, g).unwrap();
                            let start = running.map_or_else(all_red, |p| p.signals());
                            check_sequence(&start, &plan.intervals, cfg.yellow_s).unwrap_or_else(
                                |err| panic!("{cfg:?} {running:?} {e} {req:?} {g}: {err}"),
                            );
                            let last = plan.intervals.last().unwrap();
                            assert_eq!(last.kind, IntervalKind::Green);
                            assert_eq!(last.signals, plan.phase.signals());
                            let yellows = plan
                                .intervals
                                .iter()
                                .filter(|i| i.kind == IntervalKind::Yellow)
                                .count();
                            assert_eq!(yellows, usize::from(plan.switched));
                            match running {
                                Some(p) if p == req && !plan.forced => {
                                    assert!(!plan.switched);
                                    assert_eq!(plan.intervals.len(), 1);
                                    if let Some(max) = cfg.max_green_s {
                                        assert!(e + plan.green_s() <= max + 1e-9);
                                    } else {
                                        assert_eq!(plan.green_s(), g);
                                    }
                                }
                                Some(p) => {
                                    assert!(plan.switched);
                                    assert_ne!(plan.phase, p);
                                    if plan.forced {
                                        assert_eq!(req, p);
                                        assert!(e >= cfg.max_green_s.unwrap() - 1e-9);
                                        assert_eq!(plan.phase.index(), (p.index() + 1) % 8);
                                    } else {
                                        assert_eq!(plan.phase, req);
                                    }
                                    // The old phase reaches its minimum green before yellow.
                                    let hold: f64 = plan
                                        .intervals
                                        .iter()
                                        .filter(|i| i.kind == IntervalKind::Hold)
                                        .map(|i| i.duration_s)
                                        .sum();
                                    assert!(e + hold >= cfg.min_green_s - 1e-9);
                                    assert!(plan.green_s() >= cfg.min_green_s - 1e-9);
                                    if let Some(max) = cfg.max_green_s {
                                        assert!(plan.green_s() <= max + 1e-9);
                                    }
                                }
                                None => {
                                    assert!(!plan.switched);
                                    assert_eq!(plan.phase, req);
                                }
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 4 * 9 * 8 * 9 * 7);
    }

    #[test]
    fn switch_from_ew_through_to_ew_left_worked_example() {
        // Running phase 0 (E, W through green) for 15 s; request phase 1 for 15 s.
        // Expect: yellow 3 s on E/W through (lefts stay red), then 15 s E/W left green.
        let guard = PhaseGuard::new(GuardConfig::default()).unwrap();
        let p0 = Phase::new(0).unwrap();
        let p1 = Phase::new(1).unwrap();
        let plan = guard
            .plan(
                Some(Running {
                    phase: p0,
                    green_elapsed_s: 15.0,
                }),
                p1,
                15.0,
            )
            .unwrap();
        assert_eq!(plan.intervals.len(), 2);
        let y = &plan.intervals[0];
        assert_eq!(y.duration_s, 3.0);
        let st: String = y.signals.iter().map(|s| s.sumo_char()).collect();
        // Movement order per approach: right, through, left; approaches N E S W.
        assert_eq!(st, "grrgyrgrrgyr");
        assert_eq!(plan.duration_s(), 18.0);
    }

    #[test]
    fn phase_4_to_0_keeps_east_through_green() {
        let guard = PhaseGuard::new(GuardConfig::default()).unwrap();
        let plan = guard
            .plan(
                Some(Running {
                    phase: Phase::new(4).unwrap(),
                    green_elapsed_s: 20.0,
                }),
                Phase::new(0).unwrap(),
                15.0,
            )
            .unwrap();
        let y: String = plan.intervals[0]
            .signals
            .iter()
            .map(|s| s.sumo_char())
            .collect();
        // E through stays G through the yellow, E left turns yellow, W through waits red.
        assert_eq!(y, "grrgGygrrgrr");
    }

    #[test]
    fn bad_config_and_requests() {
        assert!(PhaseGuard::new(GuardConfig {
            yellow_s: 0.0,
            ..Default::default()
        })
        .is_err());
        assert!(PhaseGuard::new(GuardConfig {
            max_green_s: Some(2.0),
            ..Default::default()
        })
        .is_err());
        assert!(PhaseGuard::new(GuardConfig {
            all_red_s: f64::NAN,
            ..Default::default()
        })
        .is_err());
        let g = PhaseGuard::new(GuardConfig::default()).unwrap();
        assert!(g.plan(None, Phase::new(0).unwrap(), f64::INFINITY).is_err());
        assert!(g.plan(None, Phase::new(0).unwrap(), 0.0).is_err());
        let run = Running {
            phase: Phase::new(0).unwrap(),
            green_elapsed_s: -1.0,
        };
        assert!(g.plan(Some(run), Phase::new(1).unwrap(), 10.0).is_err());
    }
}
