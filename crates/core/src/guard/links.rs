//! The guard on per-link state vectors of any length (NETWORKS.md §3): what every
//! traffic light of any network runs, and what [`PhaseGuard::plan`] runs for the
//! testbed's 12 movements.
//!
//! States are SUMO's characters, one per link: `G`/`g` green, `y`/`u` transition,
//! `r`/`s` red, `o`/`O` off. A plan from the running action to the requested one is:
//! hold the running green up to the minimum green; yellow for the links losing green
//! (`G`/`g` → `r`/`s`; `G` → `g` is no loss), then all-red for them (if set); then the
//! new green. Re-choosing the running action extends it (up to the maximum green;
//! at the maximum, the next action is forced). With a **maximum red** set, a link red
//! for at least that long, that some action serves, is served next whatever was asked:
//! the action serving it (and, among those, the most links red that long; ties by
//! index) replaces the request.

use super::{GuardError, IntervalKind, PhaseGuard};
use serde::{Deserialize, Serialize};

/// A validated set of actions: state strings of one length.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ActionSet {
    states: Vec<Vec<char>>,
}

/// Whether a link state lets vehicles in (`G`, `g`).
pub(crate) fn green(c: char) -> bool {
    matches!(c, 'G' | 'g')
}

/// Whether a link state is red (`r`, `s`).
pub(crate) fn red(c: char) -> bool {
    matches!(c, 'r' | 's')
}

impl ActionSet {
    /// Checks `states`: at least one, all of one length, only SUMO's state characters,
    /// pairwise distinct (so the forced successor is a real change).
    pub fn new<S: AsRef<str>>(states: &[S]) -> Result<Self, GuardError> {
        let bad = |message: String| Err(GuardError::BadActions { message });
        let v: Vec<Vec<char>> = states
            .iter()
            .map(|s| s.as_ref().chars().collect())
            .collect();
        let Some(first) = v.first() else {
            return bad("no actions".into());
        };
        for (i, s) in v.iter().enumerate() {
            if s.len() != first.len() {
                return bad(format!(
                    "action {i} has {} links, action 0 has {}",
                    s.len(),
                    first.len()
                ));
            }
            if let Some(c) = s.iter().find(|c| !"GgyursoO".contains(**c)) {
                return bad(format!("action {i} has {c:?}; expected G g y u r s o O"));
            }
            if v[..i].contains(s) {
                return bad(format!("action {i} repeats an earlier one"));
            }
        }
        Ok(Self { states: v })
    }

    /// Number of actions.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether there are none (never, once built).
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    /// Links per state.
    pub fn links(&self) -> usize {
        self.states[0].len()
    }

    /// Action `i`'s state.
    pub fn state(&self, i: usize) -> &[char] {
        &self.states[i]
    }
}

/// What the guard needs to know of the running action.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinkRunning {
    /// The action now green.
    pub action: usize,
    /// Seconds it has been green (extensions included).
    pub green_elapsed_s: f64,
    /// Per link, seconds since it was last green; empty when not tracked (then the
    /// maximum red is not applied).
    pub red_s: Vec<f64>,
}

impl LinkRunning {
    /// Advances the red times by `dt` seconds of `state`.
    pub fn advance_red(&mut self, state: &[char], dt: f64) {
        if self.red_s.len() != state.len() {
            self.red_s = vec![0.0; state.len()];
        }
        for (r, &c) in self.red_s.iter_mut().zip(state) {
            *r = if green(c) { 0.0 } else { *r + dt };
        }
    }
}

/// Why the guard changed a request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Forced {
    /// The running action reached the maximum green.
    MaxGreen,
    /// This link had been red for the maximum red.
    MaxRed {
        /// The link.
        link: usize,
    },
}

/// One interval of a link plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinkInterval {
    /// Why it exists.
    pub kind: IntervalKind,
    /// How long (s, > 0).
    pub duration_s: f64,
    /// Every link's state.
    pub state: String,
}

/// The timed states that serve a request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinkPlan {
    /// The action green at the end.
    pub action: usize,
    /// Intervals; the last is that action's green.
    pub intervals: Vec<LinkInterval>,
    /// Whether it changes action.
    pub switched: bool,
    /// Whether, and why, the guard overrode the request.
    pub forced: Option<Forced>,
}

impl LinkPlan {
    /// Total duration (s).
    pub fn duration_s(&self) -> f64 {
        self.intervals.iter().map(|i| i.duration_s).sum()
    }

    /// Length of the final green (s).
    pub fn green_s(&self) -> f64 {
        self.intervals.last().map_or(0.0, |i| i.duration_s)
    }
}

/// One light's running plan: where a decision becomes the states shown, second by
/// second — the one implementation the classical-control loop and the environment run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LinkSchedule {
    /// What the guard knows of the running action (red times included).
    pub running: Option<LinkRunning>,
    plan: Option<(LinkPlan, f64)>,
    green_start: f64,
}

impl LinkSchedule {
    /// Whether a decision is due at `t`: nothing planned yet, or the plan has run out.
    pub fn due(&self, t: f64) -> bool {
        self.plan
            .as_ref()
            .is_none_or(|(p, start)| t >= start + p.duration_s() - 1e-9)
    }

    /// When the running plan ends (s); `None` before the first decision.
    pub fn end_s(&self) -> Option<f64> {
        self.plan.as_ref().map(|(p, start)| start + p.duration_s())
    }

    /// The running action as of `t` (its green counted up to `t`): what a controller
    /// deciding at `t` sees.
    pub fn running_at(&mut self, t: f64) -> Option<&LinkRunning> {
        if let Some(r) = self.running.as_mut() {
            r.green_elapsed_s = (t - self.green_start).max(0.0);
        }
        self.running.as_ref()
    }

    /// Plans `action` of `actions` for `green_s` at `t` through `guard`.
    pub fn decide(
        &mut self,
        guard: &PhaseGuard,
        actions: &ActionSet,
        t: f64,
        action: usize,
        green_s: f64,
    ) -> Result<&LinkPlan, GuardError> {
        self.running_at(t);
        let plan = guard.plan_links(actions, self.running.as_ref(), action, green_s)?;
        if plan.switched || self.running.is_none() {
            self.green_start = t + plan.duration_s() - plan.green_s();
        }
        let red = self.running.take().map(|r| r.red_s).unwrap_or_default();
        self.running = Some(LinkRunning {
            action: plan.action,
            green_elapsed_s: 0.0,
            red_s: red,
        });
        self.plan = Some((plan, t));
        Ok(&self.plan.as_ref().expect("just planned").0)
    }

    /// The state shown during the second from `t` (the plan's last green after its
    /// end), counting that second into the red times.
    pub fn show(&mut self, t: f64) -> String {
        let (plan, start) = self.plan.as_ref().expect("a decision comes first");
        let mut at = t - start;
        let mut state = &plan.intervals.last().expect("a plan ends green").state;
        for iv in &plan.intervals {
            if at < iv.duration_s - 1e-9 {
                state = &iv.state;
                break;
            }
            at -= iv.duration_s;
        }
        let state = state.clone();
        if let Some(r) = self.running.as_mut() {
            let chars: Vec<char> = state.chars().collect();
            r.advance_red(&chars, 1.0);
        }
        state
    }
}

/// The clearance states from `a` to `b`: the links losing green show `lost` (`y`, or
/// `r` in the all-red); links green in both keep `a`'s; the rest are red unless off.
fn clearing(a: &[char], b: &[char], lost: char) -> String {
    a.iter()
        .zip(b)
        .map(|(&x, &y)| match (green(x), green(y)) {
            (true, true) => x,
            (true, false) if red(y) => lost,
            (true, false) => y,
            _ if red(x) || red(y) => 'r',
            _ => x,
        })
        .collect()
}

/// Whether some link goes from green to red between `a` and `b`.
pub fn loses_green(a: &[char], b: &[char]) -> bool {
    a.iter().zip(b).any(|(&x, &y)| green(x) && red(y))
}

/// The clearance intervals from state `a` to state `b`: yellow for the links losing
/// green for `yellow_s`, then all-red for them for `all_red_s` (when positive); none
/// when no link loses green.
pub fn clearance(a: &[char], b: &[char], yellow_s: f64, all_red_s: f64) -> Vec<LinkInterval> {
    let mut out = Vec::with_capacity(2);
    if loses_green(a, b) {
        out.push(LinkInterval {
            kind: IntervalKind::Yellow,
            duration_s: yellow_s,
            state: clearing(a, b, 'y'),
        });
        if all_red_s > 0.0 {
            out.push(LinkInterval {
                kind: IntervalKind::AllRed,
                duration_s: all_red_s,
                state: clearing(a, b, 'r'),
            });
        }
    }
    out
}

impl PhaseGuard {
    /// The plan serving action `requested` of `actions` for `green_s` seconds, from
    /// `running` (`None` at start-up, every link red). See the module doc.
    pub fn plan_links(
        &self,
        actions: &ActionSet,
        running: Option<&LinkRunning>,
        requested: usize,
        green_s: f64,
    ) -> Result<LinkPlan, GuardError> {
        let n = actions.len();
        if requested >= n {
            return Err(GuardError::BadActions {
                message: format!("requested action {requested} of {n}"),
            });
        }
        if !(green_s.is_finite() && green_s > 0.0) {
            return Err(GuardError::BadRequest {
                what: "green duration",
                expect: "positive",
                value: green_s,
            });
        }
        let c = self.config();
        let state = |i: usize| actions.state(i).iter().collect::<String>();
        let green_iv = |i: usize, d: f64| LinkInterval {
            kind: IntervalKind::Green,
            duration_s: d,
            state: state(i),
        };
        let Some(run) = running else {
            return Ok(LinkPlan {
                action: requested,
                intervals: vec![green_iv(requested, self.clamp_green(green_s))],
                switched: false,
                forced: None,
            });
        };
        let elapsed = run.green_elapsed_s;
        if !(elapsed.is_finite() && elapsed >= 0.0) || run.action >= n {
            return Err(GuardError::BadRequest {
                what: "green elapsed",
                expect: "non-negative",
                value: elapsed,
            });
        }
        let mut target = requested;
        let mut forced = None;
        // Maximum red: serve the longest-starved link that the request leaves red.
        if let (Some(max_red), false) = (c.max_red_s, run.red_s.is_empty()) {
            let served = |k: usize, a: usize| green(actions.state(a)[k]);
            let starved: Vec<usize> = (0..actions.links().min(run.red_s.len()))
                .filter(|&k| run.red_s[k] >= max_red - 1e-9 && (0..n).any(|a| served(k, a)))
                .collect();
            if let Some(&k) = starved
                .iter()
                .filter(|&&k| !served(k, requested))
                .max_by(|&&a, &&b| run.red_s[a].total_cmp(&run.red_s[b]).then(b.cmp(&a)))
            {
                let score = |a: usize| starved.iter().filter(|&&j| served(j, a)).count();
                target = (0..n)
                    .filter(|&a| served(k, a))
                    .max_by(|&a, &b| score(a).cmp(&score(b)).then(b.cmp(&a)))
                    .expect("a starved link is served by some action");
                forced = Some(Forced::MaxRed { link: k });
            }
        }
        if target == run.action {
            let ext = match c.max_green_s {
                Some(max) => green_s.min(max - elapsed),
                None => green_s,
            };
            if ext > 1e-9 {
                return Ok(LinkPlan {
                    action: run.action,
                    intervals: vec![green_iv(run.action, ext)],
                    switched: false,
                    forced,
                });
            }
            target = (run.action + 1) % n;
            forced = Some(Forced::MaxGreen);
        }
        let (old, new) = (actions.state(run.action), actions.state(target));
        let mut intervals = Vec::with_capacity(4);
        let hold = (c.min_green_s - elapsed).max(0.0);
        if hold > 1e-9 {
            intervals.push(LinkInterval {
                kind: IntervalKind::Hold,
                duration_s: hold,
                state: state(run.action),
            });
        }
        intervals.extend(clearance(old, new, c.yellow_s, c.all_red_s));
        intervals.push(green_iv(target, self.clamp_green(green_s)));
        Ok(LinkPlan {
            action: target,
            intervals,
            switched: true,
            forced,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guard::GuardConfig;

    fn guard(max_green: Option<f64>, max_red: Option<f64>, all_red: f64) -> PhaseGuard {
        PhaseGuard::new(GuardConfig {
            max_green_s: max_green,
            max_red_s: max_red,
            all_red_s: all_red,
            ..Default::default()
        })
        .unwrap()
    }

    /// The T junction's two stages (8 links): worked by hand.
    #[test]
    fn t_junction_switch_by_hand() {
        let a = ActionSet::new(&["GGgrrGGG", "rrrGGGrr"]).unwrap();
        let g = guard(None, None, 2.0);
        let run = LinkRunning {
            action: 0,
            green_elapsed_s: 3.0,
            red_s: vec![],
        };
        let p = g.plan_links(&a, Some(&run), 1, 20.0).unwrap();
        let got: Vec<(IntervalKind, f64, &str)> = p
            .intervals
            .iter()
            .map(|i| (i.kind, i.duration_s, i.state.as_str()))
            .collect();
        // Hold 5 - 3 = 2 s; yellow 3 s on links 0,1,2,6,7 (5 is G in both); all-red 2 s.
        assert_eq!(
            got,
            [
                (IntervalKind::Hold, 2.0, "GGgrrGGG"),
                (IntervalKind::Yellow, 3.0, "yyyrrGyy"),
                (IntervalKind::AllRed, 2.0, "rrrrrGrr"),
                (IntervalKind::Green, 20.0, "rrrGGGrr"),
            ]
        );
        assert!(p.switched && p.forced.is_none());
        // No link loses green (r -> G only): no yellow.
        let b = ActionSet::new(&["GGr", "GGG"]).unwrap();
        let run = LinkRunning {
            action: 0,
            green_elapsed_s: 10.0,
            red_s: vec![],
        };
        let p = g.plan_links(&b, Some(&run), 1, 5.0).unwrap();
        assert_eq!(p.intervals.len(), 1);
    }

    /// Maximum red: link 4 (the side road's left turn) red for 120 s is served next,
    /// whatever was asked; below the maximum the request stands.
    #[test]
    fn maximum_red_serves_the_starved_link() {
        let a = ActionSet::new(&["GGgrrGGG", "rrrGGGrr", "GGgrrrrr"]).unwrap();
        let g = guard(Some(60.0), Some(120.0), 0.0);
        let mut run = LinkRunning {
            action: 0,
            green_elapsed_s: 30.0,
            red_s: vec![],
        };
        // 119 s of action 0: links 3, 4 red 119 s.
        run.advance_red(a.state(0), 119.0);
        assert_eq!(run.red_s[3], 119.0);
        let p = g.plan_links(&a, Some(&run), 0, 15.0).unwrap();
        assert_eq!((p.action, p.forced), (0, None));
        run.advance_red(a.state(0), 1.0);
        for req in [0, 2] {
            let p = g.plan_links(&a, Some(&run), req, 15.0).unwrap();
            assert_eq!(p.action, 1, "request {req}");
            assert_eq!(p.forced, Some(Forced::MaxRed { link: 3 }));
            assert!(p.switched);
        }
        // Asking for the action that serves it is no override.
        assert_eq!(g.plan_links(&a, Some(&run), 1, 15.0).unwrap().forced, None);
    }

    #[test]
    fn bad_action_sets_and_requests() {
        assert!(ActionSet::new::<&str>(&[]).is_err());
        assert!(ActionSet::new(&["GGr", "GG"]).is_err());
        assert!(ActionSet::new(&["GGr", "GGX"]).is_err());
        assert!(ActionSet::new(&["GGr", "GGr"]).is_err());
        let a = ActionSet::new(&["GGr", "rrG"]).unwrap();
        assert!(guard(None, None, 0.0).plan_links(&a, None, 2, 5.0).is_err());
    }
}
