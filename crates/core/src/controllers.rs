//! Classical signal controllers, the bars any learned policy must clear (SPEC §8).
//!
//! Every controller sees only what a deployed controller could see (a
//! [`ControllerView`]: detections within the range, stop-line halting counts, exit-lane
//! counts, its own running phase) and answers with a phase and a green duration, which
//! the environment turns into signals through the same phase guard as everything else.
//! Stage-based controllers cycle 0 → 1 → 2 → 3 (E–W through, E–W left, N–S through,
//! N–S left).
//!
//! - `fixed`: greens 25/15/25/15 s ([`FixedTimeController`], and [`FixedTime`], the
//!   same plan through the phase guard for running on a backend directly);
//! - `webster`: cycle `C0 = (1.5·L + 5)/(1 − Y)` from the critical flow ratios of the
//!   demand, greens in proportion to them;
//! - `actuated`: green = 2 s start-up + 2.0 s headway × the longest queue of the
//!   stage's lanes, bounded to [10, 60] s (the paper's "ratio" read as the product,
//!   the only reading with units of time);
//! - `max-pressure` (Varaiya): every 15 s after a 15 s minimum green, the phase of all 8
//!   maximising Σ over its movements (halting upstream − vehicles on the exit lanes)
//!   (a newly chosen phase gets `min_green_s`, keeping one extends it by `interval_s`);
//! - `sotl` (Gershenson): switch once the red lanes' accumulated demand reaches θ,
//!   unless a short platoon (fewer than μ vehicles within ω) is about to cross.
//!
//! These are SPEC §8's settings (the paper setup, [`ClassicalConfig::default`]); under
//! the comparison guard the controllers run with the values tuned for it
//! ([`ClassicalConfig::tuned`], [`ClassicalConfig::for_guard`]).

use crate::demand::Trip;
use crate::env::{ControllerView, Env};
use crate::guard::{GuardError, PhaseGuard, Running, SignalPlan};
use crate::junction::{Approach, IncomingLane, Movement, Phase, Turn};
use crate::testbed::{Testbed, CONTROLLED_NODE};
use serde::{Deserialize, Serialize};

mod settings;
pub use settings::{ActuatedConfig, ClassicalConfig, SotlConfig};

/// What a controller wants next.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Decision {
    /// Phase.
    pub phase: Phase,
    /// Green duration (s).
    pub green_s: f64,
}

/// A signal controller.
pub trait Controller: Send {
    /// Name as on the command line.
    fn name(&self) -> &str;
    /// Forgets its state (new run).
    fn reset(&mut self);
    /// The next decision.
    fn decide(&mut self, view: &ControllerView) -> Decision;
    /// The next decision, or why none could be made. Runs ([`run_controller`]) go
    /// through this, so a controller that fails (a trained model whose network cannot
    /// run) stops the run with its error instead of being reported as a result. The
    /// classical controllers cannot fail: the default is [`Controller::decide`].
    fn try_decide(&mut self, view: &ControllerView) -> Result<Decision, String> {
        Ok(self.decide(view))
    }
}

/// The four stages, in cycle order.
pub const STAGES: [usize; 4] = [0, 1, 2, 3];

fn stage_phase(k: usize) -> Phase {
    Phase::new(STAGES[k % 4]).expect("stage phase")
}

/// The names `--controller` accepts.
pub const NAMES: [&str; 5] = ["fixed", "webster", "actuated", "max-pressure", "sotl"];

/// The paper's fixed-time stages (SPEC §8): E–W through 25 s, E–W left 15 s, N–S
/// through 25 s, N–S left 15 s, with the guard's yellow between them.
pub const FIXED_STAGES: [(usize, f64); 4] = [(0, 25.0), (1, 15.0), (2, 25.0), (3, 15.0)];

/// The one fixed-time controller: cycles fixed stages (phase, green seconds) in order.
/// As a [`Controller`] it drives an environment; [`FixedTime`] adds the phase guard
/// for code that runs signal plans on a backend directly.
#[derive(Debug, Clone)]
pub struct FixedTimeController {
    name: String,
    stages: Vec<(Phase, f64)>,
    next: usize,
}

impl FixedTimeController {
    /// Stages 0–3 with the given greens.
    pub fn new(name: &str, greens: [f64; 4]) -> Self {
        let stages = (0..4).map(|k| (stage_phase(k), greens[k])).collect();
        Self::with_stages(name, stages)
    }

    /// Cycles `stages` (phase, green seconds) in order.
    pub fn with_stages(name: &str, stages: Vec<(Phase, f64)>) -> Self {
        assert!(!stages.is_empty(), "fixed-time plan needs a stage");
        Self {
            name: name.to_string(),
            stages,
            next: 0,
        }
    }

    /// SPEC §8's 25/15/25/15 s ([`FIXED_STAGES`]).
    pub fn paper() -> Self {
        let stages = FIXED_STAGES
            .iter()
            .map(|&(p, g)| (Phase::new(p).expect("phase"), g))
            .collect();
        Self::with_stages("fixed", stages)
    }

    /// The stages.
    pub fn stages(&self) -> &[(Phase, f64)] {
        &self.stages
    }

    /// The next stage (phase, green seconds), advancing the cycle.
    pub fn next_stage(&mut self) -> (Phase, f64) {
        let stage = self.stages[self.next];
        self.next = (self.next + 1) % self.stages.len();
        stage
    }
}

impl Controller for FixedTimeController {
    fn name(&self) -> &str {
        &self.name
    }
    fn reset(&mut self) {
        self.next = 0;
    }
    fn decide(&mut self, _view: &ControllerView) -> Decision {
        let (phase, green_s) = self.next_stage();
        Decision { phase, green_s }
    }
}

/// The fixed-time plan through the phase guard: each stage's timed signal sequence,
/// for running on a backend with [`crate::signals::run_plan`].
#[derive(Debug, Clone)]
pub struct FixedTime {
    guard: PhaseGuard,
    stages: FixedTimeController,
    running: Option<Running>,
}

impl FixedTime {
    /// Cycles `stages` (phase, green seconds) in order.
    pub fn new(guard: PhaseGuard, stages: Vec<(Phase, f64)>) -> Self {
        Self::of(guard, FixedTimeController::with_stages("fixed", stages))
    }

    /// The documented 4-stage plan of SPEC §8.
    pub fn paper(guard: PhaseGuard) -> Self {
        Self::of(guard, FixedTimeController::paper())
    }

    fn of(guard: PhaseGuard, stages: FixedTimeController) -> Self {
        Self {
            guard,
            stages,
            running: None,
        }
    }

    /// The stages.
    pub fn stages(&self) -> &[(Phase, f64)] {
        self.stages.stages()
    }

    /// The next stage's timed signal sequence.
    pub fn next_plan(&mut self) -> Result<SignalPlan, GuardError> {
        let (phase, green) = self.stages.next_stage();
        let plan = self.guard.plan(self.running, phase, green)?;
        self.running = Some(match self.running {
            Some(r) if !plan.switched && r.phase == plan.phase => Running {
                phase: r.phase,
                green_elapsed_s: r.green_elapsed_s + plan.green_s(),
            },
            _ => Running {
                phase: plan.phase,
                green_elapsed_s: plan.green_s(),
            },
        });
        Ok(plan)
    }
}

/// Hourly flow of each movement at node 9 (index [`Movement::index`]).
pub type MovementFlows = [f64; 12];

/// The node-9 movement flows (veh/h) of a demand spanning `duration_s`.
pub fn movement_flows(tb: &Testbed, trips: &[Trip], duration_s: f64) -> MovementFlows {
    let mut f = [0.0; 12];
    for t in trips {
        if let Some(i) = t.route.iter().position(|&n| n == CONTROLLED_NODE) {
            if i == 0 || i + 1 >= t.route.len() {
                continue;
            }
            let (from, to) = (t.route[i - 1], t.route[i + 1]);
            let approach = tb.side(CONTROLLED_NODE, from);
            let turn = tb.turn(from, CONTROLLED_NODE, to);
            f[Movement { approach, turn }.index()] += 1.0;
        }
    }
    let scale = 3600.0 / duration_s;
    f.map(|x| x * scale)
}

/// Webster's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WebsterConfig {
    /// Saturation flow per lane (veh/h).
    pub saturation_veh_h: f64,
    /// Lost time per stage (s): start-up plus the unused part of the yellow.
    pub lost_s_per_stage: f64,
    /// Shortest cycle (s).
    pub min_cycle_s: f64,
    /// Longest cycle (s), also used when the junction is oversaturated (Y ≥ 0.95).
    pub max_cycle_s: f64,
}

impl Default for WebsterConfig {
    fn default() -> Self {
        Self {
            saturation_veh_h: 1800.0,
            lost_s_per_stage: 4.0,
            min_cycle_s: 40.0,
            max_cycle_s: 180.0,
        }
    }
}

/// Webster's cycle and stage greens for `flows`: critical ratio of a stage = largest
/// `q / (s · lanes)` of its movements (lanes from the testbed layout: through movements
/// have two, left turns one); `L` = lost time × 4 stages; `C0 = (1.5L + 5)/(1 − Y)`; greens `(C0 − L)·y/Y`.
pub fn webster_timing(flows: &MovementFlows, cfg: &WebsterConfig) -> (f64, [f64; 4]) {
    let mut y = [0.0f64; 4];
    for (k, yk) in y.iter_mut().enumerate() {
        for m in stage_phase(k).green_movements() {
            let lanes = movement_lanes(m).len() as f64;
            *yk = yk.max(flows[m.index()] / (cfg.saturation_veh_h * lanes));
        }
    }
    let total: f64 = y.iter().sum();
    let lost = cfg.lost_s_per_stage * 4.0;
    let cycle = if total >= 0.95 {
        cfg.max_cycle_s
    } else {
        ((1.5 * lost + 5.0) / (1.0 - total)).clamp(cfg.min_cycle_s, cfg.max_cycle_s)
    };
    let greens = if total > 0.0 {
        y.map(|yk| (cycle - lost) * yk / total)
    } else {
        [(cycle - lost) / 4.0; 4]
    };
    (cycle, greens)
}

/// A Webster-timed fixed plan for the given flows.
pub fn webster(flows: &MovementFlows, cfg: &WebsterConfig) -> FixedTimeController {
    let (_, greens) = webster_timing(flows, cfg);
    FixedTimeController::new("webster", greens)
}

/// The incoming lanes ([`IncomingLane::index`]) serving a movement, from the testbed
/// layout.
fn movement_lanes(m: Movement) -> &'static [usize] {
    crate::testbed_layout::testbed_layout().movement_lanes(m)
}

/// Queue-proportional green, stages in cycle order.
#[derive(Debug, Clone)]
pub struct Actuated {
    /// Start-up lost time (s).
    pub startup_s: f64,
    /// Saturation headway (s per queued vehicle).
    pub headway_s: f64,
    /// Bounds of the green (s).
    pub min_green_s: f64,
    /// Upper bound (s).
    pub max_green_s: f64,
    next: usize,
}

impl Default for Actuated {
    fn default() -> Self {
        Self::new(ActuatedConfig::default())
    }
}

impl Actuated {
    /// Actuated control with settings `c`.
    pub fn new(c: ActuatedConfig) -> Self {
        Self {
            startup_s: c.startup_s,
            headway_s: c.headway_s,
            min_green_s: c.min_green_s,
            max_green_s: c.max_green_s,
            next: 0,
        }
    }

    /// The green for stage `k` given the halting counts.
    pub fn green_for(&self, k: usize, view: &ControllerView) -> f64 {
        let mut queue = 0u32;
        for m in stage_phase(k).green_movements() {
            for &l in movement_lanes(m) {
                queue = queue.max(view.halting[l]);
            }
        }
        (self.startup_s + self.headway_s * queue as f64).clamp(self.min_green_s, self.max_green_s)
    }
}

impl Controller for Actuated {
    fn name(&self) -> &str {
        "actuated"
    }
    fn reset(&mut self) {
        self.next = 0;
    }
    fn decide(&mut self, view: &ControllerView) -> Decision {
        let k = self.next;
        self.next = (k + 1) % 4;
        Decision {
            phase: stage_phase(k),
            green_s: self.green_for(k, view),
        }
    }
}

/// The exit side a movement leads to (N = 0, E = 1, S = 2, W = 3 clockwise: from side
/// `a`, right → a − 1, through → a + 2, left → a + 1).
pub fn exit_side(m: Movement) -> Approach {
    let a = m.approach.index();
    let e = match m.turn {
        Turn::Right => (a + 3) % 4,
        Turn::Through => (a + 2) % 4,
        Turn::Left => (a + 1) % 4,
    };
    Approach::ALL[e]
}

/// Varaiya's max-pressure over all 8 phases; its settings are the struct itself
/// (SPEC §8's in [`Default`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MaxPressure {
    /// Decision interval (s): keeping the running phase extends it by this much.
    pub interval_s: f64,
    /// Green of a newly chosen phase (s) before the next decision.
    pub min_green_s: f64,
}

impl Default for MaxPressure {
    fn default() -> Self {
        Self {
            interval_s: 15.0,
            min_green_s: 15.0,
        }
    }
}

impl MaxPressure {
    /// Pressure of `phase`: Σ over its movements of (halting on the movement's lanes −
    /// vehicles on its exit edge's lanes).
    pub fn pressure(phase: Phase, view: &ControllerView) -> f64 {
        phase
            .green_movements()
            .iter()
            .map(|&m| {
                let up: u32 = movement_lanes(m).iter().map(|&l| view.halting[l]).sum();
                let e = exit_side(m).index();
                let down = view.exit_vehicles[2 * e] + view.exit_vehicles[2 * e + 1];
                up as f64 - down as f64
            })
            .sum()
    }
}

impl Controller for MaxPressure {
    fn name(&self) -> &str {
        "max-pressure"
    }
    fn reset(&mut self) {}
    fn decide(&mut self, view: &ControllerView) -> Decision {
        let current = view.running.map(|r: Running| r.phase);
        let mut best = current.unwrap_or(Phase::ALL[0]);
        let mut best_p = Self::pressure(best, view);
        for p in Phase::ALL {
            let x = Self::pressure(p, view);
            if x > best_p + 1e-9 {
                best = p;
                best_p = x;
            }
        }
        let green_s = if Some(best) == current {
            self.interval_s
        } else {
            self.min_green_s
        };
        Decision {
            phase: best,
            green_s,
        }
    }
}

/// Self-organising traffic lights (Gershenson; Cools et al.), stages in cycle order,
/// deciding every second.
#[derive(Debug, Clone)]
pub struct Sotl {
    /// Demand threshold on red (veh·s).
    pub theta: f64,
    /// Platoon size that holds the green.
    pub mu: u32,
    /// Distance within which approaching vehicles count (m).
    pub omega_m: f64,
    /// Minimum green (s).
    pub min_green_s: f64,
    /// Σ over time of the vehicles on red since the last switch (veh·s).
    kappa: f64,
    /// Time of the previous decision (s): κ grows by the vehicles on red times the
    /// seconds since then.
    last_s: f64,
    stage: usize,
    started: bool,
}

impl Default for Sotl {
    fn default() -> Self {
        Self::new(SotlConfig::default())
    }
}

impl Sotl {
    /// SOTL with settings `c`.
    pub fn new(c: SotlConfig) -> Self {
        Self {
            theta: c.theta,
            mu: c.mu,
            omega_m: c.omega_m,
            min_green_s: c.min_green_s,
            kappa: 0.0,
            last_s: 0.0,
            stage: 0,
            started: false,
        }
    }

    fn lanes_of(k: usize) -> Vec<usize> {
        stage_phase(k)
            .green_movements()
            .iter()
            .flat_map(|&m| movement_lanes(m).iter().copied())
            .collect()
    }

    fn row_of(lane: usize) -> Option<usize> {
        IncomingLane::from_index(lane).controlled_row()
    }
}

impl Controller for Sotl {
    fn name(&self) -> &str {
        "sotl"
    }
    fn reset(&mut self) {
        self.kappa = 0.0;
        self.last_s = 0.0;
        self.stage = 0;
        self.started = false;
    }
    fn decide(&mut self, view: &ControllerView) -> Decision {
        if !self.started {
            self.started = true;
            self.last_s = view.time_s;
            return Decision {
                phase: stage_phase(0),
                green_s: self.min_green_s,
            };
        }
        let green_lanes = Self::lanes_of(self.stage);
        let mut on_red = 0usize;
        let mut near_green = 0u32;
        for (row, lane) in view.lanes.iter().enumerate() {
            let idx = crate::junction::controlled_lane(row).index();
            if green_lanes.contains(&idx) {
                near_green += lane.iter().filter(|d| d.distance_m <= self.omega_m).count() as u32;
            } else {
                on_red += lane.len();
            }
        }
        debug_assert!(green_lanes.iter().all(|&l| Self::row_of(l).is_some()));
        // κ in veh·s (SPEC §8): the vehicles on red, integrated over the seconds since
        // the previous decision (1 s while holding, longer after a switch).
        let dt = (view.time_s - self.last_s).max(0.0);
        self.last_s = view.time_s;
        self.kappa += on_red as f64 * dt;
        let elapsed = view.running.map_or(0.0, |r| r.green_elapsed_s);
        let platoon = near_green > 0 && near_green < self.mu;
        if elapsed >= self.min_green_s && self.kappa >= self.theta && !platoon {
            self.stage = (self.stage + 1) % 4;
            self.kappa = 0.0;
            return Decision {
                phase: stage_phase(self.stage),
                green_s: self.min_green_s,
            };
        }
        Decision {
            phase: stage_phase(self.stage),
            green_s: 1.0,
        }
    }
}

/// A controller by name with SPEC §8's settings; `webster` needs the demand's
/// movement flows.
pub fn by_name(name: &str, flows: Option<&MovementFlows>) -> Result<Box<dyn Controller>, String> {
    by_name_with(name, flows, &ClassicalConfig::default())
}

/// A controller by name with the settings `c`; `webster` needs the demand's movement
/// flows.
pub fn by_name_with(
    name: &str,
    flows: Option<&MovementFlows>,
    c: &ClassicalConfig,
) -> Result<Box<dyn Controller>, String> {
    Ok(match name {
        "fixed" => Box::new(FixedTimeController::paper()),
        "webster" => {
            let f = flows.ok_or("webster needs the demand's flows")?;
            Box::new(webster(f, &c.webster))
        }
        "actuated" => Box::new(Actuated::new(c.actuated)),
        "max-pressure" => Box::new(c.max_pressure),
        "sotl" => Box::new(Sotl::new(c.sotl)),
        other => {
            return Err(format!(
                "unknown controller {other:?} (one of {})",
                NAMES.join(", ")
            ))
        }
    })
}

/// Runs `controller` on `env` until the horizon.
pub fn run_controller<B: crate::backend::Backend>(
    env: &mut Env<B>,
    controller: &mut dyn Controller,
) -> Result<(), crate::Error> {
    controller.reset();
    while !env.done() {
        let view = env.view();
        let d = controller
            .try_decide(&view)
            .map_err(|message| crate::Error::Controller {
                name: controller.name().to_string(),
                time_s: view.time_s,
                message,
            })?;
        env.step_for(d.phase, d.green_s)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Detection;

    fn lane_index(approach: Approach, sumo_index: u8) -> usize {
        IncomingLane {
            approach,
            sumo_index,
        }
        .index()
    }

    /// An empty view of the 12 rows at a 500 m range (also the settings' tests').
    pub(super) fn view() -> ControllerView {
        ControllerView {
            lanes: vec![Vec::new(); 12],
            range_m: 500.0,
            ..Default::default()
        }
    }

    /// Flows per approach: E, W through 600; E, W left 180; N, S through 900; N, S left
    /// 270 veh/h. y = [600/3600, 180/1800, 900/3600, 270/1800] = [0.1667, 0.1, 0.25,
    /// 0.15], Y = 0.6667, L = 16 s, C0 = (1.5·16 + 5)/(1 − 0.6667) = 29/0.3333 = 87 s,
    /// greens = 71 · y / Y = [17.75, 10.65, 26.625, 15.975] s.
    #[test]
    fn webster_hand_example() {
        let mut f = [0.0; 12];
        let m = |a, t| {
            Movement {
                approach: a,
                turn: t,
            }
            .index()
        };
        for a in [Approach::E, Approach::W] {
            f[m(a, Turn::Through)] = 600.0;
            f[m(a, Turn::Left)] = 180.0;
        }
        for a in [Approach::N, Approach::S] {
            f[m(a, Turn::Through)] = 900.0;
            f[m(a, Turn::Left)] = 270.0;
        }
        let (c, g) = webster_timing(&f, &WebsterConfig::default());
        assert!((c - 87.0).abs() < 1e-9, "{c}");
        for (x, w) in g.iter().zip([17.75, 10.65, 26.625, 15.975]) {
            assert!((x - w).abs() < 1e-9, "{g:?}");
        }
        // Oversaturated: the longest cycle.
        let (c, _) = webster_timing(&f.map(|x| x * 2.0), &WebsterConfig::default());
        assert_eq!(c, 180.0);
    }

    #[test]
    fn max_pressure_picks_the_loaded_approach() {
        let mut v = view();
        // 12 halting on the south through lanes, 5 on the south left lane.
        v.halting[lane_index(Approach::S, 1)] = 6;
        v.halting[lane_index(Approach::S, 2)] = 6;
        v.halting[lane_index(Approach::S, 3)] = 5;
        v.halting[lane_index(Approach::E, 1)] = 3;
        let d = MaxPressure::default().decide(&v);
        assert_eq!(d.phase, Phase::new(5).unwrap(), "South through+left");
        // A blocked exit lowers the pressure: fill the north exit (S through's exit).
        v.exit_vehicles[0] = 40;
        v.exit_vehicles[1] = 40;
        let d = MaxPressure::default().decide(&v);
        assert_ne!(d.phase, Phase::new(5).unwrap());
        assert_eq!(
            exit_side(Movement {
                approach: Approach::N,
                turn: Turn::Left
            }),
            Approach::E
        );
    }

    #[test]
    fn actuated_green_grows_with_queue_and_is_bounded() {
        let a = Actuated::default();
        let mut v = view();
        assert_eq!(a.green_for(0, &v), 10.0);
        v.halting[lane_index(Approach::E, 1)] = 7; // 2 + 14 = 16 s
        assert_eq!(a.green_for(0, &v), 16.0);
        v.halting[lane_index(Approach::W, 2)] = 12; // 2 + 24 = 26 s
        assert_eq!(a.green_for(0, &v), 26.0);
        v.halting[lane_index(Approach::W, 2)] = 100;
        assert_eq!(a.green_for(0, &v), 60.0);
        // Stage 1 (E–W left) only looks at the left lanes.
        assert_eq!(a.green_for(1, &v), 10.0);
    }

    #[test]
    fn sotl_switches_on_demand_and_holds_for_platoons() {
        let mut s = Sotl::default();
        let mut v = view();
        assert_eq!(s.decide(&v).phase, Phase::new(0).unwrap());
        v.time_s = 12.0;
        v.running = Some(Running {
            phase: Phase::new(0).unwrap(),
            green_elapsed_s: 12.0,
        });
        assert_eq!(s.decide(&v).green_s, 1.0, "no vehicle on red: hold");
        // 30 vehicles on red (N through), one decision per second: κ = 30 veh·s after
        // one, 60 veh·s after two.
        v.lanes[1] = vec![
            Detection {
                distance_m: 50.0,
                speed_mps: 0.0,
                length_m: 5.0
            };
            30
        ];
        v.time_s += 1.0;
        assert_eq!(s.decide(&v).green_s, 1.0);
        // A 2-vehicle platoon within 25 m on green (E through 0 = row 4) holds the green.
        v.lanes[4] = vec![
            Detection {
                distance_m: 10.0,
                speed_mps: 8.0,
                length_m: 5.0
            };
            2
        ];
        v.time_s += 1.0;
        assert_eq!(s.decide(&v).phase, Phase::new(0).unwrap());
        v.lanes[4].clear();
        v.time_s += 1.0;
        let d = s.decide(&v);
        assert_eq!(d.phase, Phase::new(1).unwrap());
        assert_eq!(s.kappa, 0.0);
    }

    /// κ is in veh·s (SPEC §8: θ = 50 veh·s): 5 vehicles on red for 10 s reach θ in one
    /// decision (it used to add 5 per decision, whatever the interval).
    #[test]
    fn sotl_kappa_integrates_over_time() {
        let mut s = Sotl::default();
        let mut v = view();
        s.decide(&v);
        v.lanes[1] = vec![
            Detection {
                distance_m: 50.0,
                speed_mps: 0.0,
                length_m: 5.0
            };
            5
        ];
        v.time_s = 10.0;
        v.running = Some(Running {
            phase: Phase::new(0).unwrap(),
            green_elapsed_s: 10.0,
        });
        assert_eq!(
            s.decide(&v).phase,
            stage_phase(1),
            "5 veh × 10 s = 50 veh·s"
        );
        // Half the time, half the demand: 5 veh × 1 s per decision takes 10 decisions.
        v.running = Some(Running {
            phase: stage_phase(1),
            green_elapsed_s: 10.0,
        });
        v.lanes[1].clear();
        v.lanes[4] = v.lanes[1].clone();
        let mut switched_after = None;
        for k in 1..=12 {
            v.lanes[4] = vec![
                Detection {
                    distance_m: 50.0,
                    speed_mps: 0.0,
                    length_m: 5.0
                };
                5
            ];
            v.time_s += 1.0;
            if s.decide(&v).phase == stage_phase(2) {
                switched_after = Some(k);
                break;
            }
        }
        assert_eq!(switched_after, Some(10));
    }

    /// A newly chosen phase gets max-pressure's minimum green, keeping the running one
    /// extends it by the interval; SPEC §8's 15/15 s is the default.
    #[test]
    fn max_pressure_minimum_green_and_interval() {
        let mp = MaxPressure {
            interval_s: 5.0,
            min_green_s: 12.0,
        };
        let mut v = view();
        v.halting[lane_index(Approach::S, 1)] = 6;
        let d = { mp }.decide(&v);
        let chosen = d.phase;
        assert_eq!(d.green_s, 12.0);
        assert!(chosen
            .green_movements()
            .iter()
            .any(|m| m.approach == Approach::S));
        v.running = Some(Running {
            phase: chosen,
            green_elapsed_s: 12.0,
        });
        let d = { mp }.decide(&v);
        assert_eq!((d.phase, d.green_s), (chosen, 5.0));
        let p = MaxPressure::default();
        assert_eq!((p.interval_s, p.min_green_s), (15.0, 15.0));
    }

    #[test]
    fn names_build() {
        let f = [100.0; 12];
        for n in NAMES {
            assert_eq!(by_name(n, Some(&f)).unwrap().name(), n);
        }
        assert!(by_name("magic", None).is_err());
    }
}
