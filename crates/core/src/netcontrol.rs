//! The classical controllers on any junction (NETWORKS.md §5), each deciding through the
//! one guard ([`crate::guard::PhaseGuard::plan_links`]), and the loop that runs a
//! controller at every traffic light of a network ([`run`]).
//!
//! - `fixed`: the program replayed exactly ([`crate::program::program_at`], offsets,
//!   yellows and all-reds included); no guard decision.
//! - `webster`: SPEC §8's formula over the stages, from the routed demand's flow per
//!   link (every vehicle whose route takes a link's movement, shared by the links of
//!   that movement); lost time per stage = yellow + all-red; the cycle capped at
//!   `max_cycle_s` (default 120 s, also used when Y ≥ 0.9).
//! - `actuated`: green = start-up lost time + headway × the largest halting count on
//!   the stage's rows, bounded.
//! - `max-pressure`: every `interval_s`, the action maximising Σ over its green links of
//!   (halting on the incoming lane − vehicles on the outgoing lane).
//! - `sotl`: SPEC §8's self-organising lights over the stages, deciding every second:
//!   κ (veh·s) integrates the vehicles on the rows the stage leaves red; after the
//!   minimum green, κ ≥ θ switches to the next stage unless a platoon of fewer than μ
//!   vehicles is within ω of a green row's stop line.
//!
//! Stages drive `fixed`, `webster` and `actuated`; the actions drive `max-pressure`.

use crate::guard::{ActionSet, GuardError, LinkRunning, LinkSchedule, PhaseGuard};
use crate::layout::JunctionLayout;
use crate::netbackend::{NetStep, NetworkBackend, TlsView};
use crate::program::program_at;
use serde::{Deserialize, Serialize};
use thiserror::Error;
use vclight_net::{EdgeIdx, Network, Scenario};

/// What a controller sees when it decides.
#[derive(Debug, Clone, Copy)]
pub struct LinkView<'a> {
    /// Simulation time (s).
    pub time_s: f64,
    /// The junction.
    pub layout: &'a JunctionLayout,
    /// The latest observation.
    pub view: &'a TlsView,
    /// The running action, if any.
    pub running: Option<&'a LinkRunning>,
}

/// A controller on any junction: an action index of its set and a green.
pub trait LinkController: Send {
    /// Its name.
    fn name(&self) -> &str;
    /// The choice set it decides over (stages or actions).
    fn actions(&self) -> &ActionSet;
    /// The next action and its green (s).
    fn decide(&mut self, v: &LinkView<'_>) -> (usize, f64);
    /// [`LinkController::decide`] for a controller that can fail (a model's forward
    /// pass): the run stops with the error instead of recording a result.
    fn try_decide(&mut self, v: &LinkView<'_>) -> Result<(usize, f64), String> {
        Ok(self.decide(v))
    }
}

/// Webster's settings on any junction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NetWebsterConfig {
    /// Saturation flow per lane (veh/h).
    pub saturation_veh_h: f64,
    /// Longest cycle (s), also used when Y ≥ 0.9.
    pub max_cycle_s: f64,
    /// Shortest cycle (s).
    pub min_cycle_s: f64,
}

impl Default for NetWebsterConfig {
    fn default() -> Self {
        Self {
            saturation_veh_h: 1800.0,
            max_cycle_s: 120.0,
            min_cycle_s: 30.0,
        }
    }
}

/// Flow per link (veh/h) of junction `layout` from the routed vehicles departing in
/// `[from, to)`.
pub fn link_flows(s: &Scenario, layout: &JunctionLayout, from: f64, to: f64) -> Vec<f64> {
    let net: &Network = &s.net;
    let links = net.tl_links(layout.tls);
    // Movement (from edge, to edge) → its links.
    let mut by_move: std::collections::HashMap<(EdgeIdx, EdgeIdx), Vec<usize>> = Default::default();
    for (k, cs) in links.iter().enumerate() {
        for c in cs {
            let c = &net.connections[c.ix()];
            let m = (net.lanes[c.from.ix()].edge, net.lanes[c.to.ix()].edge);
            let v = by_move.entry(m).or_default();
            if !v.contains(&k) {
                v.push(k);
            }
        }
    }
    let mut f = vec![0.0; links.len()];
    for v in s
        .vehicles
        .iter()
        .filter(|v| v.depart >= from && v.depart < to)
    {
        for w in v.route.windows(2) {
            if let Some(ks) = by_move.get(&(w[0], w[1])) {
                for &k in ks {
                    f[k] += 1.0 / ks.len() as f64;
                }
            }
        }
    }
    let scale = 3600.0 / (to - from).max(1.0);
    f.iter().map(|x| x * scale).collect()
}

/// Webster's cycle and greens over `stages` for link flows `flows` (SPEC §8 with
/// NETWORKS §5's lost time): y of a stage = largest flow / saturation of its green
/// links; L = stages × (yellow + all-red); C0 = (1.5L + 5) / (1 − Y).
pub fn webster_greens(
    stages: &ActionSet,
    flows: &[f64],
    guard: &PhaseGuard,
    cfg: &NetWebsterConfig,
) -> (f64, Vec<f64>) {
    let n = stages.len();
    let y: Vec<f64> = (0..n)
        .map(|k| {
            stages
                .state(k)
                .iter()
                .zip(flows)
                .filter(|(c, _)| matches!(c, 'G' | 'g'))
                .map(|(_, f)| f / cfg.saturation_veh_h)
                .fold(0.0, f64::max)
        })
        .collect();
    let total: f64 = y.iter().sum();
    let g = guard.config();
    let lost = n as f64 * (g.yellow_s + g.all_red_s);
    let cycle = if total >= 0.9 {
        cfg.max_cycle_s
    } else {
        ((1.5 * lost + 5.0) / (1.0 - total)).clamp(cfg.min_cycle_s, cfg.max_cycle_s)
    };
    let greens = if total > 0.0 {
        y.iter()
            .map(|yk| ((cycle - lost) * yk / total).max(g.min_green_s))
            .collect()
    } else {
        vec![((cycle - lost) / n as f64).max(g.min_green_s); n]
    };
    (cycle, greens)
}

/// Stages in cycle order with given greens (Webster, or any fixed split).
#[derive(Debug, Clone)]
pub struct StageCycle {
    name: String,
    stages: ActionSet,
    greens: Vec<f64>,
    next: usize,
}

impl StageCycle {
    /// The stages of `layout` with `greens`.
    pub fn new(name: &str, layout: &JunctionLayout, greens: Vec<f64>) -> Result<Self, GuardError> {
        Ok(Self {
            name: name.into(),
            stages: ActionSet::new(&layout.stages)?,
            greens,
            next: 0,
        })
    }
}

impl LinkController for StageCycle {
    fn name(&self) -> &str {
        &self.name
    }
    fn actions(&self) -> &ActionSet {
        &self.stages
    }
    fn decide(&mut self, _v: &LinkView<'_>) -> (usize, f64) {
        let k = self.next;
        self.next = (k + 1) % self.stages.len();
        (k, self.greens[k])
    }
}

/// Queue-proportional greens over the stages.
#[derive(Debug, Clone)]
pub struct NetActuated {
    stages: ActionSet,
    /// Start-up lost time (s).
    pub startup_s: f64,
    /// Headway per queued vehicle (s).
    pub headway_s: f64,
    /// Bounds of the green (s).
    pub min_green_s: f64,
    /// Upper bound (s).
    pub max_green_s: f64,
    next: usize,
}

impl NetActuated {
    /// SPEC §8's defaults over `layout`'s stages.
    pub fn new(layout: &JunctionLayout) -> Result<Self, GuardError> {
        Self::with(layout, &crate::controllers::ActuatedConfig::default())
    }

    /// The testbed controller's settings `c` over `layout`'s stages.
    pub fn with(
        layout: &JunctionLayout,
        c: &crate::controllers::ActuatedConfig,
    ) -> Result<Self, GuardError> {
        Ok(Self {
            stages: ActionSet::new(&layout.stages)?,
            startup_s: c.startup_s,
            headway_s: c.headway_s,
            min_green_s: c.min_green_s,
            max_green_s: c.max_green_s,
            next: 0,
        })
    }
}

impl LinkController for NetActuated {
    fn name(&self) -> &str {
        "actuated"
    }
    fn actions(&self) -> &ActionSet {
        &self.stages
    }
    fn decide(&mut self, v: &LinkView<'_>) -> (usize, f64) {
        let k = self.next;
        self.next = (k + 1) % self.stages.len();
        let state = self.stages.state(k);
        let queue = v
            .layout
            .rows
            .iter()
            .zip(&v.view.row_halting)
            .filter(|(r, _)| r.links.iter().any(|&l| matches!(state[l], 'G' | 'g')))
            .map(|(_, &h)| h)
            .max()
            .unwrap_or(0);
        let g = (self.startup_s + self.headway_s * queue as f64)
            .clamp(self.min_green_s, self.max_green_s);
        (k, g)
    }
}

/// Max-pressure over the actions.
#[derive(Debug, Clone)]
pub struct NetMaxPressure {
    actions: ActionSet,
    /// Decision interval (s): keeping the running action extends it by this much.
    pub interval_s: f64,
    /// Green of a newly chosen action (s) before the next decision.
    pub min_green_s: f64,
}

impl NetMaxPressure {
    /// Over `layout`'s actions, SPEC §8's defaults (every 15 s).
    pub fn new(layout: &JunctionLayout) -> Result<Self, GuardError> {
        Self::with(layout, &crate::controllers::MaxPressure::default())
    }

    /// The testbed controller's settings `c` over `layout`'s actions.
    pub fn with(
        layout: &JunctionLayout,
        c: &crate::controllers::MaxPressure,
    ) -> Result<Self, GuardError> {
        Ok(Self {
            actions: ActionSet::new(&layout.actions)?,
            interval_s: c.interval_s,
            min_green_s: c.min_green_s,
        })
    }

    /// Σ over the green links of action `a` of (halting in − vehicles out).
    pub fn pressure(&self, a: usize, view: &TlsView) -> f64 {
        self.actions
            .state(a)
            .iter()
            .enumerate()
            .filter(|(_, c)| matches!(c, 'G' | 'g'))
            .map(|(k, _)| {
                view.link_in_halting.get(k).copied().unwrap_or(0) as f64
                    - view.link_out_vehicles.get(k).copied().unwrap_or(0) as f64
            })
            .sum()
    }
}

impl LinkController for NetMaxPressure {
    fn name(&self) -> &str {
        "max-pressure"
    }
    fn actions(&self) -> &ActionSet {
        &self.actions
    }
    fn decide(&mut self, v: &LinkView<'_>) -> (usize, f64) {
        let mut best = v.running.map_or(0, |r| r.action);
        let mut best_p = self.pressure(best, v.view);
        for a in 0..self.actions.len() {
            let p = self.pressure(a, v.view);
            if p > best_p + 1e-9 {
                best = a;
                best_p = p;
            }
        }
        let keep = v.running.is_some_and(|r| r.action == best);
        (
            best,
            if keep {
                self.interval_s
            } else {
                self.min_green_s
            },
        )
    }
}

/// Self-organising lights over the stages.
#[derive(Debug, Clone)]
pub struct NetSotl {
    stages: ActionSet,
    /// Demand threshold on red (veh·s).
    pub theta: f64,
    /// Platoon size that holds the green.
    pub mu: usize,
    /// Distance within which approaching vehicles count (m).
    pub omega_m: f64,
    /// Minimum green (s).
    pub min_green_s: f64,
    kappa: f64,
    last_s: Option<f64>,
    stage: usize,
}

impl NetSotl {
    /// SPEC §8's defaults (θ = 50 veh·s, μ = 3, ω = 25 m, minimum green 10 s).
    pub fn new(layout: &JunctionLayout) -> Result<Self, GuardError> {
        Self::with(layout, &crate::controllers::SotlConfig::default())
    }

    /// The testbed controller's settings `c` over `layout`'s stages.
    pub fn with(
        layout: &JunctionLayout,
        c: &crate::controllers::SotlConfig,
    ) -> Result<Self, GuardError> {
        Ok(Self {
            stages: ActionSet::new(&layout.stages)?,
            theta: c.theta,
            mu: c.mu as usize,
            omega_m: c.omega_m,
            min_green_s: c.min_green_s,
            kappa: 0.0,
            last_s: None,
            stage: 0,
        })
    }
}

impl LinkController for NetSotl {
    fn name(&self) -> &str {
        "sotl"
    }
    fn actions(&self) -> &ActionSet {
        &self.stages
    }
    fn decide(&mut self, v: &LinkView<'_>) -> (usize, f64) {
        let Some(last) = self.last_s else {
            self.last_s = Some(v.time_s);
            return (0, self.min_green_s);
        };
        let state = self.stages.state(self.stage);
        let (mut on_red, mut near_green) = (0usize, 0usize);
        for (r, row) in v.layout.rows.iter().enumerate() {
            let dets = v.view.rows.get(r).map(Vec::as_slice).unwrap_or(&[]);
            if row.links.iter().any(|&l| matches!(state[l], 'G' | 'g')) {
                near_green += dets.iter().filter(|d| d.distance_m <= self.omega_m).count();
            } else {
                on_red += dets.len();
            }
        }
        self.kappa += on_red as f64 * (v.time_s - last).max(0.0);
        self.last_s = Some(v.time_s);
        let elapsed = v.running.map_or(0.0, |r| r.green_elapsed_s);
        let platoon = near_green > 0 && near_green < self.mu;
        if elapsed >= self.min_green_s && self.kappa >= self.theta && !platoon {
            self.stage = (self.stage + 1) % self.stages.len();
            self.kappa = 0.0;
            return (self.stage, self.min_green_s);
        }
        (self.stage, 1.0)
    }
}

/// How one traffic light is run.
pub enum Control {
    /// Its own program, replayed.
    Program,
    /// A controller through the guard.
    Guarded(Box<dyn LinkController>),
}

/// A failed run.
#[derive(Debug, Error)]
pub enum RunError<E: std::error::Error + 'static> {
    /// The backend failed.
    #[error(transparent)]
    Backend(E),
    /// The guard refused a plan (a broken controller).
    #[error("traffic light {tls}: {source}")]
    Guard {
        /// Which.
        tls: String,
        /// Why.
        source: GuardError,
    },
    /// A controller could not decide (a model that failed).
    #[error("traffic light {tls}: {message}")]
    Controller {
        /// Which.
        tls: String,
        /// Why.
        message: String,
    },
}

struct Light {
    control: Control,
    schedule: LinkSchedule,
    shown: String,
}

/// Runs every traffic light of `layouts` with its `controls` until `end` (s); calls
/// `observe` after every step.
pub fn run<B: NetworkBackend>(
    backend: &mut B,
    s: &Scenario,
    layouts: &[JunctionLayout],
    controls: Vec<Control>,
    guard: &PhaseGuard,
    end: f64,
    mut observe: impl FnMut(&NetStep),
) -> Result<(), RunError<B::Error>> {
    let mut lights: Vec<Light> = controls
        .into_iter()
        .map(|control| Light {
            control,
            schedule: LinkSchedule::default(),
            shown: String::new(),
        })
        .collect();
    let mut last = NetStep {
        tls: vec![TlsView::default(); layouts.len()],
        ..Default::default()
    };
    while backend.time_s() < end {
        let t = backend.time_s();
        for (k, (light, layout)) in lights.iter_mut().zip(layouts).enumerate() {
            let state: std::borrow::Cow<'_, str> = match &mut light.control {
                Control::Program => program_at(&s.net.tls[layout.tls.ix()], t).state.into(),
                Control::Guarded(c) => {
                    if light.schedule.due(t) {
                        let v = LinkView {
                            time_s: t,
                            layout,
                            view: &last.tls[k],
                            running: light.schedule.running_at(t),
                        };
                        let (a, g) = c.try_decide(&v).map_err(|message| RunError::Controller {
                            tls: layout.id.clone(),
                            message,
                        })?;
                        light
                            .schedule
                            .decide(guard, c.actions(), t, a, g)
                            .map_err(|source| RunError::Guard {
                                tls: layout.id.clone(),
                                source,
                            })?;
                    }
                    light.schedule.show(t).into()
                }
            };
            if *state != light.shown {
                backend.set_state(k, &state);
                light.shown = state.into_owned();
            }
        }
        last = backend.step().map_err(RunError::Backend)?;
        observe(&last);
    }
    Ok(())
}

/// The controller called `name` at `layout` (`webster` timed from the scenario's
/// demand in `[from, to)`), or `None` for `fixed` (the program replayed), with the
/// settings the testbed's controllers take under the same guard
/// ([`crate::controllers::ClassicalConfig::for_guard`]: tuned under the comparison
/// guard, SPEC §8's otherwise) — so a learned controller on a scenario meets the same
/// versions of them as on the testbed. Webster keeps NETWORKS §5's own settings
/// ([`NetWebsterConfig`]: its lost time is each stage's yellow and all-red).
pub fn controller(
    name: &str,
    s: &Scenario,
    layout: &JunctionLayout,
    guard: &PhaseGuard,
    from: f64,
    to: f64,
) -> Result<Control, String> {
    let c = crate::controllers::ClassicalConfig::for_guard(guard.config());
    controller_with(name, s, layout, guard, (from, to), &c)
}

/// [`controller`] with the settings `c` (a tuning search's candidate).
pub fn controller_with(
    name: &str,
    s: &Scenario,
    layout: &JunctionLayout,
    guard: &PhaseGuard,
    (from, to): (f64, f64),
    c: &crate::controllers::ClassicalConfig,
) -> Result<Control, String> {
    let g = |e: GuardError| format!("traffic light {}: {e}", layout.id);
    Ok(match name {
        "fixed" => Control::Program,
        _ if !layout.controllable => Control::Program,
        "webster" => {
            let stages = ActionSet::new(&layout.stages).map_err(g)?;
            let flows = link_flows(s, layout, from, to);
            let (_, greens) = webster_greens(&stages, &flows, guard, &NetWebsterConfig::default());
            Control::Guarded(Box::new(
                StageCycle::new("webster", layout, greens).map_err(g)?,
            ))
        }
        "actuated" => {
            Control::Guarded(Box::new(NetActuated::with(layout, &c.actuated).map_err(g)?))
        }
        "max-pressure" => Control::Guarded(Box::new(
            NetMaxPressure::with(layout, &c.max_pressure).map_err(g)?,
        )),
        "sotl" => Control::Guarded(Box::new(NetSotl::with(layout, &c.sotl).map_err(g)?)),
        other => {
            return Err(format!(
                "controller {other:?} on a scenario: fixed, webster, actuated, max-pressure or sotl"
            ))
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guard::GuardConfig;

    /// The T junction's two stages (8 links), flows by hand: stage 0 serves links
    /// 0,1,2,5,6,7 (max 540 veh/h → y = 0.3), stage 1 links 3,4,5 (max 360 → 0.2).
    /// Y = 0.5; L = 2 × (3 + 0) = 6 s; C0 = (1.5·6 + 5)/(1 − 0.5) = 28 → min 30 s;
    /// greens (30 − 6)·0.3/0.5 = 14.4 and 9.6 s.
    #[test]
    fn webster_by_hand() {
        let stages = ActionSet::new(&["GGgrrGGG", "rrrGGGrr"]).unwrap();
        let flows = [540.0, 100.0, 50.0, 360.0, 200.0, 300.0, 400.0, 10.0];
        let guard = PhaseGuard::new(GuardConfig::default()).unwrap();
        let (c, g) = webster_greens(&stages, &flows, &guard, &NetWebsterConfig::default());
        assert_eq!(c, 30.0);
        assert!(
            (g[0] - 14.4).abs() < 1e-9 && (g[1] - 9.6).abs() < 1e-9,
            "{g:?}"
        );
        // Oversaturated (Y ≥ 0.9): the 120 s cap.
        let heavy = flows.map(|f| f * 3.0);
        assert_eq!(
            webster_greens(&stages, &heavy, &guard, &NetWebsterConfig::default()).0,
            120.0
        );
    }

    /// A backend with 5 vehicles standing on every row, seen by the controllers.
    struct Queued {
        t: f64,
        rows: usize,
        links: usize,
        told: Vec<(f64, String)>,
    }

    impl NetworkBackend for Queued {
        type Error = std::io::Error;
        fn time_s(&self) -> f64 {
            self.t
        }
        fn set_state(&mut self, _k: usize, state: &str) {
            self.told.push((self.t, state.to_string()));
        }
        fn step(&mut self) -> Result<NetStep, std::io::Error> {
            self.t += 1.0;
            let det = crate::state::Detection {
                distance_m: 40.0,
                speed_mps: 0.0,
                length_m: 5.0,
            };
            Ok(NetStep {
                time_s: self.t,
                tls: vec![TlsView {
                    rows: vec![vec![det; 5]; self.rows],
                    row_halting: vec![5; self.rows],
                    link_in_halting: vec![5; self.links],
                    link_out_vehicles: vec![0; self.links],
                    ..Default::default()
                }],
                ..Default::default()
            })
        }
    }

    /// The checked-in T junction and its layouts (upstream detection, 500 m).
    fn tjunction() -> (Scenario, Vec<JunctionLayout>) {
        let s = Scenario::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../scenarios/tjunction/tjunction.sumocfg"),
        )
        .unwrap();
        let layouts =
            JunctionLayout::all(&s.net, &Default::default(), &Default::default()).unwrap();
        (s, layouts)
    }

    /// Max-pressure with the tuned settings' shape (keep: `interval_s`, switch:
    /// `min_green_s`), on the T junction's two actions (links 0–7; action 0 greens
    /// 0,1,2,5,6,7, action 1 greens 3,4,5). 4 halting on link 3 and 1 on link 0, none
    /// out: pressures 1 and 4 → action 1. Running action 1: keep it for 5 s; running
    /// action 0: switch, 12 s.
    #[test]
    fn max_pressure_keeps_for_the_interval_and_switches_for_the_minimum_green() {
        let (_, layouts) = tjunction();
        let c = crate::controllers::MaxPressure {
            interval_s: 5.0,
            min_green_s: 12.0,
        };
        let mut mp = NetMaxPressure::with(&layouts[0], &c).unwrap();
        assert_eq!(mp.actions.state(1).iter().collect::<String>(), "rrrGGGrr");
        let mut halting = vec![0; 8];
        halting[3] = 4;
        halting[0] = 1;
        let view = TlsView {
            link_in_halting: halting,
            link_out_vehicles: vec![0; 8],
            ..Default::default()
        };
        let running = |action| LinkRunning {
            action,
            green_elapsed_s: 20.0,
            red_s: Vec::new(),
        };
        for (now, want) in [(1, (1, 5.0)), (0, (1, 12.0))] {
            let r = running(now);
            let v = LinkView {
                time_s: 100.0,
                layout: &layouts[0],
                view: &view,
                running: Some(&r),
            };
            assert_eq!(mp.decide(&v), want);
        }
    }

    /// SOTL with 5 vehicles on every red row: κ grows by ≥ 5 veh·s a second, so it
    /// reaches θ = 50 within the 10 s minimum green; the first switch's yellow starts at
    /// 10 s (the controller sees its green's elapsed time grow). By hand for the T
    /// junction: stage 0 green from 0, yellow at 10, stage 1 green at 13.
    #[test]
    fn sotl_switches_after_its_minimum_green() {
        let (s, layouts) = tjunction();
        let guard = PhaseGuard::new(GuardConfig::default()).unwrap();
        let mut b = Queued {
            t: 0.0,
            rows: layouts[0].rows.len(),
            links: layouts[0].links,
            told: Vec::new(),
        };
        let ctl = controller("sotl", &s, &layouts[0], &guard, 0.0, 60.0).unwrap();
        run(&mut b, &s, &layouts, vec![ctl], &guard, 30.0, |_| {}).unwrap();
        assert_eq!(
            &b.told[..3],
            [
                (0.0, "GGgrrGGG".to_string()),
                (10.0, "yyyrrGyy".to_string()),
                (13.0, "rrrGGGrr".to_string()),
            ]
        );
    }
}
