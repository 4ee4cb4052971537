//! Environments stepped from outside, one decision at a time (issue 20: the Python
//! package's Gymnasium and PettingZoo environments are these): the paper's testbed
//! as one agent ([`TestbedEnv`]), and any SUMO scenario with every chosen traffic
//! light an agent ([`ScenarioEnv`]), on either backend.
//!
//! Both run exactly what training runs: the same environments
//! ([`vclight_core::env::Env`], [`vclight_core::netenv::NetEnv`]), guard, rewards,
//! demand, seeds and normaliser, so a policy trained through them is one vclight's own
//! evaluation can judge. What they add is an observation a generic learner can take:
//!
//! - **Observation**: the VCL tensor `[3, rows, cells]` (channel-major, as the CNNs
//!   take it) normalised as training normalises it (the physical features' fixed
//!   normaliser, or the paper's historical maxima, kept per environment), then the
//!   phase features when `phase_obs` is set, flattened: every value in `[0, 1]`.
//! - **Episodes**: a time limit, never a terminal state: the end of the horizon (the
//!   testbed) or of the window (a scenario) is a truncation.
//! - **Seeds**: `reset(Some(seed))` starts a new stream; each later `reset(None)`
//!   takes the next episode of that stream (demand, scale and simulation seed all from
//!   it), so a seeded sequence of episodes repeats bit for bit on the native backend.
//!   An environment never seeded starts from the seed given at construction.

use crate::scenario::{
    episode_scenario, net_env_config, prepare, start_run, Prepared, ScenarioRun,
};
use crate::{mix, Error, Result, TrainConfig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;
use vclight_core::backend::Scenario as TestbedScenario;
use vclight_core::controllers::Controller;
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::env::{Env, EnvConfig};
use vclight_core::junction::Phase;
use vclight_core::metrics::Metrics;
use vclight_core::netenv::NetEnv;
use vclight_core::state::{Normaliser, StateTensor};
use vclight_core::testbed::Testbed;

/// Settings of a [`TestbedEnv`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TestbedEnvConfig {
    /// `native` or `sumo`.
    pub backend: String,
    /// Each episode's total flow is drawn uniformly from `[min, max]` (veh/h; equal
    /// bounds: that flow).
    pub flow_veh_h: [f64; 2],
    /// Probability that a trip is heavy.
    pub heavy_share: f64,
    /// The environment: partition, range, green step, horizon, guard, reward.
    pub env: EnvConfig,
    /// Whether the phase features follow the tensor.
    pub phase_obs: bool,
}

impl Default for TestbedEnvConfig {
    /// The vclight preset's environment and its training demand (500–3000 veh/h).
    fn default() -> Self {
        let t = TrainConfig::for_preset(crate::Preset::Vclight);
        Self {
            backend: "native".into(),
            flow_veh_h: [500.0, 3000.0],
            heavy_share: DemandConfig::default().heavy_share,
            env: t.env,
            phase_obs: t.phase_obs,
        }
    }
}

impl TestbedEnvConfig {
    /// Checks every setting, naming the one that is wrong.
    pub fn validate(&self) -> Result<()> {
        check_backend(&self.backend)?;
        let [lo, hi] = self.flow_veh_h;
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi && hi <= 20_000.0) {
            return Err(Error::Input(format!(
                "flow [{lo}, {hi}] veh/h: flows in (0, 20000], the first at most the second"
            )));
        }
        if !(0.0..=1.0).contains(&self.heavy_share) {
            return Err(Error::Input(format!(
                "heavy_share {} must be within [0, 1]",
                self.heavy_share
            )));
        }
        self.env
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
        Ok(())
    }
}

fn check_backend(name: &str) -> Result<()> {
    if crate::backend::NAMES.contains(&name) {
        Ok(())
    } else {
        Err(Error::Input(format!(
            "unknown backend {name:?} (native or sumo)"
        )))
    }
}

/// The seeds of successive episodes: a stream restarted by each seeded reset.
#[derive(Debug, Clone, Copy)]
struct Episodes {
    base: u64,
    next: u64,
}

impl Episodes {
    fn new(seed: u64) -> Self {
        Self {
            base: seed,
            next: 0,
        }
    }

    /// The next episode's seed (restarting the stream at `seed` when given).
    fn take(&mut self, seed: Option<u64>) -> u64 {
        if let Some(s) = seed {
            *self = Self::new(s);
        }
        let e = mix(self.base ^ mix(self.next));
        self.next += 1;
        e & !crate::EVAL_SEED_BIT
    }
}

/// One decision's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct GymStep {
    /// The observation after it.
    pub obs: Vec<f32>,
    /// Its reward.
    pub reward: f64,
    /// Whether the time limit was reached (the episode is over).
    pub truncated: bool,
    /// Named figures of the decision (`time_s`, …; each environment's own).
    pub info: Vec<(&'static str, f64)>,
}

/// Normalises `state` (observing it first, as training does) and appends `side`.
fn observation(norm: &mut Normaliser, state: &StateTensor, side: &[f32]) -> Vec<f32> {
    norm.observe(state);
    let mut x = vec![0.0f32; state.data.len() + side.len()];
    norm.normalise_parts(&state.data, side, &mut x);
    x
}

/// The paper's testbed as one agent: node 9's light, the other eight on their fixed
/// programs, the demand of SPEC §6 at a flow drawn per episode.
pub struct TestbedEnv {
    cfg: TestbedEnvConfig,
    env: Env<crate::BoxedBackend>,
    testbed: Arc<Testbed>,
    norm: Normaliser,
    episodes: Episodes,
    scenario: Option<TestbedScenario>,
    flow_veh_h: f64,
}

impl TestbedEnv {
    /// A testbed environment (not yet reset); episodes are drawn from `seed` until a
    /// reset gives another.
    pub fn new(cfg: TestbedEnvConfig, seed: u64) -> Result<Self> {
        cfg.validate()?;
        let backend = crate::make_backend(&cfg.backend, &Default::default())?;
        let env = Env::new(backend, cfg.env).map_err(|e| Error::Input(e.to_string()))?;
        let norm = Normaliser::for_features(cfg.env.partition.features);
        Ok(Self {
            cfg,
            env,
            testbed: Arc::new(Testbed::paper()),
            norm,
            episodes: Episodes::new(seed),
            scenario: None,
            flow_veh_h: 0.0,
        })
    }

    /// The settings.
    pub fn config(&self) -> &TestbedEnvConfig {
        &self.cfg
    }

    /// The tensor's shape `[3, rows, cells]`.
    pub fn state_shape(&self) -> [usize; 3] {
        [
            vclight_core::state::N_CHANNELS,
            vclight_core::junction::N_CONTROLLED_LANES,
            self.env.partition().n_cells(),
        ]
    }

    /// Phase features after the tensor (0 without them).
    pub fn side_len(&self) -> usize {
        vclight_core::phase_obs::side_inputs(self.cfg.phase_obs)
    }

    /// Values per observation.
    pub fn obs_len(&self) -> usize {
        self.state_shape().iter().product::<usize>() + self.side_len()
    }

    /// Actions (the eight phases of SPEC §4).
    pub fn n_actions(&self) -> usize {
        vclight_core::junction::N_PHASES
    }

    /// The episode now running (`None` before the first reset): its testbed, trips and
    /// seed, from which a classical controller is built.
    pub fn scenario(&self) -> Option<&TestbedScenario> {
        self.scenario.as_ref()
    }

    /// This episode's flow (veh/h).
    pub fn flow_veh_h(&self) -> f64 {
        self.flow_veh_h
    }

    /// Starts an episode (a new stream of episodes at `seed`, else the next of the
    /// stream) and returns its first observation.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        let e = self.episodes.take(seed);
        let [lo, hi] = self.cfg.flow_veh_h;
        let mut draw = ChaCha8Rng::seed_from_u64(mix(e ^ 1));
        let flow = if hi > lo {
            draw.random_range(lo..hi)
        } else {
            lo
        };
        let dc = DemandConfig {
            flow_veh_h: flow,
            duration_s: self.cfg.env.horizon_s,
            heavy_share: self.cfg.heavy_share,
            ..DemandConfig::default()
        };
        let d =
            generate(&self.testbed, &dc, mix(e ^ 2)).map_err(|x| Error::Input(x.to_string()))?;
        let sc = TestbedScenario {
            testbed: self.testbed.clone(),
            trips: Arc::new(d.trips),
            seed: mix(e ^ 3) & !crate::EVAL_SEED_BIT,
        };
        let state = self
            .env
            .reset(&sc)
            .map_err(|x| Error::Other(x.to_string()))?;
        self.scenario = Some(sc);
        self.flow_veh_h = flow;
        Ok(self.observe(&state))
    }

    fn observe(&mut self, state: &StateTensor) -> Vec<f32> {
        let side = if self.cfg.phase_obs {
            self.env.phase_features()
        } else {
            Vec::new()
        };
        observation(&mut self.norm, state, &side)
    }

    fn check_running(&self) -> Result<()> {
        if self.scenario.is_none() {
            return Err(Error::Input("step before reset: call reset first".into()));
        }
        if self.env.done() {
            return Err(Error::Input(
                "the episode is over (truncated at its horizon): call reset".into(),
            ));
        }
        Ok(())
    }

    /// Phase `action` through the guard for the green step (a switch shows yellow and
    /// all-red first); an action out of range is an [`Error::Input`].
    pub fn step(&mut self, action: usize) -> Result<GymStep> {
        self.check_running()?;
        let phase = Phase::new(action).ok_or_else(|| {
            Error::Input(format!(
                "action {action} out of range: the testbed has {} phases (0..{})",
                self.n_actions(),
                self.n_actions()
            ))
        })?;
        let t = self
            .env
            .step(phase)
            .map_err(|x| Error::Other(x.to_string()))?;
        Ok(self.outcome(t))
    }

    /// One decision of `controller` (a classical controller or a model, built for this
    /// episode: [`TestbedEnv::scenario`]) through the same guard.
    pub fn step_controller(&mut self, controller: &mut dyn Controller) -> Result<GymStep> {
        self.check_running()?;
        let view = self.env.view();
        let d = controller
            .try_decide(&view)
            .map_err(|m| Error::Other(format!("controller {}: {m}", controller.name())))?;
        let t = self
            .env
            .step_for(d.phase, d.green_s)
            .map_err(|x| Error::Other(x.to_string()))?;
        Ok(self.outcome(t))
    }

    fn outcome(&mut self, t: vclight_core::env::Transition) -> GymStep {
        let obs = self.observe(&t.state);
        let i = t.info;
        GymStep {
            obs,
            reward: t.reward,
            truncated: t.done,
            info: vec![
                ("time_s", i.time_s),
                ("phase", f64::from(i.phase)),
                ("switched", f64::from(u8::from(i.switched))),
                ("duration_s", i.duration_s),
                ("flow_veh_h", self.flow_veh_h),
                ("teleports", self.teleports() as f64),
            ],
        }
    }

    /// The metrics of the episode so far (SPEC §7, from the warm-up's end).
    pub fn metrics(&self) -> Metrics {
        self.env.metrics().metrics()
    }

    /// Teleports so far.
    pub fn teleports(&self) -> u64 {
        self.env.metrics().teleports
    }

    /// Simulation time (s).
    pub fn time_s(&self) -> f64 {
        self.env.time_s()
    }
}

/// Settings of a [`ScenarioEnv`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioEnvConfig {
    /// The scenario: file, lights (empty: every controllable one), window, scale.
    pub scenario: crate::scenario::ScenarioTraining,
    /// `native` or `sumo`.
    pub backend: String,
    /// The environment: partition, range, green step, guard, reward (its horizon and
    /// warm-up are the testbed's and unused here).
    pub env: EnvConfig,
    /// Whether the phase features follow the tensor.
    pub phase_obs: bool,
    /// Whether each agent's phase–row incidence follows its phase features (its
    /// padded `actions × rows`, 1 where an action gives a row a green): the input a
    /// phase-scoring model (`vclight_rl::scoring`) reads beside the state, so that such
    /// a model can act on the observation and a Python learner can train one.
    #[serde(default)]
    pub incidence: bool,
    /// Whether each agent's exit features (per action, how full the lanes it sends
    /// vehicles into are; `vclight_core::phase_obs::exit_features`) follow its phase
    /// features: the input of a phase-scoring model trained with `--exit-obs`.
    #[serde(default)]
    pub exit_obs: bool,
}

impl ScenarioEnvConfig {
    /// The vclight preset's environment on the scenario at `path`.
    pub fn new(path: impl Into<PathBuf>) -> Self {
        let t = TrainConfig::for_preset(crate::Preset::Vclight);
        Self {
            scenario: crate::scenario::ScenarioTraining {
                path: path.into(),
                tls: Vec::new(),
                begin: None,
                end: None,
                scale: [1.0, 1.0],
                also: Vec::new(),
                ranges: Default::default(),
                sim: Default::default(),
            },
            backend: "native".into(),
            env: t.env,
            phase_obs: t.phase_obs,
            incidence: false,
            exit_obs: false,
        }
    }

    /// Checks the settings that need no file.
    pub fn validate(&self) -> Result<()> {
        check_backend(&self.backend)?;
        self.scenario.validate()?;
        self.scenario
            .sim
            .only_native(&self.backend)
            .map_err(Error::Input)?;
        if !self.scenario.also.is_empty() {
            return Err(Error::Input(
                "an environment runs one scenario (make one per scenario)".into(),
            ));
        }
        self.env
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
        Ok(())
    }
}

/// One agent's outcome at a decision.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentOutcome {
    /// The agent (its index in [`ScenarioEnv::agents`]).
    pub agent: usize,
    /// Its reward since its last decision.
    pub reward: f64,
}

/// A SUMO scenario's traffic lights as agents, each padded to the shape every agent
/// shares (the most rows and actions among them, NETWORKS §6): its rows first, the
/// rest zero, its actions the first slots ([`ScenarioEnv::valid_actions`]).
pub struct ScenarioEnv {
    cfg: ScenarioEnvConfig,
    prep: Prepared,
    tools: Option<vclight_sumo::locate::SumoTools>,
    work: Option<tempfile::TempDir>,
    env: Option<NetEnv<ScenarioRun>>,
    norm: Normaliser,
    episodes: Episodes,
    obs: Vec<Vec<f32>>,
}

impl ScenarioEnv {
    /// Loads the scenario and its lights' layouts (a missing file, an unknown or
    /// uncontrollable light, a bad window are [`Error::Input`]s naming the problem);
    /// episodes are drawn from `seed` until a reset gives another.
    pub fn new(cfg: ScenarioEnvConfig, seed: u64) -> Result<Self> {
        cfg.validate()?;
        let mut preps = prepare(&cfg.scenario, cfg.env.range_m, cfg.phase_obs)?;
        if cfg.exit_obs {
            crate::scenario::with_exits(&mut preps);
        }
        if cfg.incidence {
            crate::scenario::with_incidence(&mut preps);
        }
        let prep = preps.remove(0);
        let tools = if cfg.backend == "sumo" {
            Some(vclight_sumo::locate::SumoTools::find().map_err(|e| Error::Input(e.to_string()))?)
        } else {
            prep.scenario
                .check_native()
                .map_err(|e| Error::Input(e.to_string()))?;
            None
        };
        let work = match tools {
            Some(_) => Some(
                tempfile::Builder::new()
                    .prefix("vclight-env-")
                    .tempdir()
                    .map_err(|e| Error::Other(format!("a temporary folder for SUMO: {e}")))?,
            ),
            None => None,
        };
        let norm = Normaliser::for_features(cfg.env.partition.features);
        Ok(Self {
            cfg,
            prep,
            tools,
            work,
            env: None,
            norm,
            episodes: Episodes::new(seed),
            obs: Vec::new(),
        })
    }

    /// The agents' SUMO traffic-light ids, in agent order.
    pub fn agents(&self) -> Vec<&str> {
        self.prep
            .agents
            .iter()
            .map(|&i| self.prep.layouts[i].id.as_str())
            .collect()
    }

    /// The tensor's shape `[3, rows, cells]` every agent's is padded to.
    pub fn state_shape(&self) -> [usize; 3] {
        [
            vclight_core::state::N_CHANNELS,
            self.prep.shape.lanes,
            self.cfg.env.partition.n_cells(),
        ]
    }

    /// Side inputs after each tensor: the phase features (or none), the exit features
    /// ([`ScenarioEnvConfig::exit_obs`]) and the incidence
    /// ([`ScenarioEnvConfig::incidence`]) when they are on.
    pub fn side_len(&self) -> usize {
        self.prep.shape.extra
    }

    /// Agent `k`'s padded phase–row incidence (`n_actions × rows`, row-major), what
    /// its observations end with when [`ScenarioEnvConfig::incidence`] is on; empty
    /// when it is off.
    pub fn incidence(&self, k: usize) -> &[f32] {
        self.prep.incidence.get(k).map_or(&[][..], Vec::as_slice)
    }

    /// Values per observation.
    pub fn obs_len(&self) -> usize {
        self.state_shape().iter().product::<usize>() + self.side_len()
    }

    /// Action slots every agent has (the most any agent has).
    pub fn n_actions(&self) -> usize {
        self.prep.shape.actions
    }

    /// Agent `k`'s own actions: slots `0..valid_actions(k)`.
    pub fn valid_actions(&self, k: usize) -> usize {
        self.prep.pads[k].actions
    }

    /// The run window `[begin, end)` (s).
    pub fn window(&self) -> (f64, f64) {
        self.prep.window
    }

    /// Starts an episode and returns every agent's first observation.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<Vec<Vec<f32>>> {
        // The previous run (and its SUMO) ends before the next starts.
        self.env = None;
        let e = self.episodes.take(seed);
        let s = episode_scenario(&self.prep, self.cfg.scenario.scale, e, mix(e ^ 4))?;
        let dir = match &self.work {
            Some(w) => w.path().join("run"),
            None => PathBuf::new(),
        };
        if self.work.is_some() {
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir)
                .map_err(|x| Error::Other(format!("{}: {x}", dir.display())))?;
        }
        let run = start_run(self.tools.as_ref(), &s, &self.prep, &dir)?;
        let env = NetEnv::new(
            run,
            &s,
            &self.prep.layouts,
            net_env_config(&self.cfg.env),
            self.prep.window.1,
        )
        .map_err(|x| Error::Input(x.to_string()))?;
        self.env = Some(env);
        self.obs = (0..self.prep.agents.len())
            .map(|k| self.observe(k))
            .collect();
        Ok(self.obs.clone())
    }

    fn observe(&mut self, k: usize) -> Vec<f32> {
        let env = self.env.as_mut().expect("running");
        let (state, side) = self.prep.input(env, k);
        observation(&mut self.norm, &state, &side)
    }

    /// The agents due for a decision now (every agent at the start).
    pub fn due(&self) -> Vec<usize> {
        self.env.as_ref().map(NetEnv::due).unwrap_or_default()
    }

    /// Every agent's latest observation.
    pub fn observations(&self) -> &[Vec<f32>] {
        &self.obs
    }

    /// Simulation time (s).
    pub fn time_s(&self) -> f64 {
        self.env.as_ref().map_or(0.0, NetEnv::time_s)
    }

    /// Whether the window's end has been reached.
    pub fn done(&self) -> bool {
        self.env.as_ref().is_none_or(NetEnv::done)
    }

    /// Per agent, the vehicles halting on its rows now.
    pub fn halting(&self) -> Vec<u32> {
        let Some(env) = &self.env else {
            return vec![0; self.prep.agents.len()];
        };
        let l = env.last();
        self.prep
            .agents
            .iter()
            .map(|&i| l.tls.get(i).map_or(0, |t| t.row_halting.iter().sum()))
            .collect()
    }

    /// Applies the actions `(agent, action)` of exactly the agents due, runs to the
    /// next time one is due (or the end), and returns the outcome of every agent due
    /// then (every agent at the end); their observations are updated. An action for an
    /// agent not due, a missing one, or one outside the agent's own actions is an
    /// [`Error::Input`].
    pub fn step(&mut self, actions: &[(usize, usize)]) -> Result<(Vec<AgentOutcome>, bool)> {
        let Some(env) = self.env.as_mut() else {
            return Err(Error::Input("step before reset: call reset first".into()));
        };
        if env.done() {
            return Err(Error::Input(
                "the episode is over (truncated at the window's end): call reset".into(),
            ));
        }
        for &(k, a) in actions {
            if k < self.prep.pads.len() && a >= self.prep.pads[k].actions {
                return Err(Error::Input(format!(
                    "agent {}: action {a} is padding; its actions are 0..{}",
                    self.prep.layouts[self.prep.agents[k]].id, self.prep.pads[k].actions
                )));
            }
        }
        let out = env.step(actions).map_err(|x| match x {
            vclight_core::netenv::NetEnvError::Backend(b) => Error::Other(b.to_string()),
            other => Error::Input(other.to_string()),
        })?;
        let done = out.iter().any(|o| o.done);
        let mut outcomes = Vec::with_capacity(out.len());
        for o in out {
            self.obs[o.agent] = self.observe(o.agent);
            outcomes.push(AgentOutcome {
                agent: o.agent,
                reward: o.reward,
            });
        }
        Ok((outcomes, done))
    }
}

/// One traffic light as the only agent: the testbed's node 9, or one light of a
/// scenario (the others on their programs) — what a single-agent learner steps.
pub enum SingleAgentEnv {
    /// The paper's testbed.
    Testbed(Box<TestbedEnv>),
    /// A scenario with exactly one agent.
    Scenario(Box<ScenarioEnv>),
}

impl SingleAgentEnv {
    /// A scenario environment with one agent (`cfg`'s one light, or the scenario's only
    /// controllable one); more agents are an [`Error::Input`] naming them.
    pub fn scenario(cfg: ScenarioEnvConfig, seed: u64) -> Result<Self> {
        let env = ScenarioEnv::new(cfg, seed)?;
        if env.agents().len() != 1 {
            return Err(Error::Input(format!(
                "a single-agent environment drives one traffic light, and {} has {}: {} (name one with tls, or use the multi-agent environment)",
                env.cfg.scenario.path.display(),
                env.agents().len(),
                env.agents().join(", ")
            )));
        }
        Ok(SingleAgentEnv::Scenario(Box::new(env)))
    }

    /// Values per observation.
    pub fn obs_len(&self) -> usize {
        match self {
            SingleAgentEnv::Testbed(e) => e.obs_len(),
            SingleAgentEnv::Scenario(e) => e.obs_len(),
        }
    }

    /// The tensor's shape `[3, rows, cells]`.
    pub fn state_shape(&self) -> [usize; 3] {
        match self {
            SingleAgentEnv::Testbed(e) => e.state_shape(),
            SingleAgentEnv::Scenario(e) => e.state_shape(),
        }
    }

    /// Phase features after the tensor.
    pub fn side_len(&self) -> usize {
        match self {
            SingleAgentEnv::Testbed(e) => e.side_len(),
            SingleAgentEnv::Scenario(e) => e.side_len(),
        }
    }

    /// Actions.
    pub fn n_actions(&self) -> usize {
        match self {
            SingleAgentEnv::Testbed(e) => e.n_actions(),
            SingleAgentEnv::Scenario(e) => e.valid_actions(0),
        }
    }

    /// Starts an episode; its first observation.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        match self {
            SingleAgentEnv::Testbed(e) => e.reset(seed),
            SingleAgentEnv::Scenario(e) => Ok(e.reset(seed)?.remove(0)),
        }
    }

    /// One decision.
    pub fn step(&mut self, action: usize) -> Result<GymStep> {
        match self {
            SingleAgentEnv::Testbed(e) => e.step(action),
            SingleAgentEnv::Scenario(e) => {
                if action >= e.valid_actions(0) {
                    return Err(Error::Input(format!(
                        "action {action} out of range: {} has {} actions",
                        e.agents()[0],
                        e.valid_actions(0)
                    )));
                }
                let (out, done) = e.step(&[(0, action)])?;
                Ok(GymStep {
                    obs: e.observations()[0].clone(),
                    reward: out.first().map_or(0.0, |o| o.reward),
                    truncated: done,
                    info: vec![
                        ("time_s", e.time_s()),
                        ("halting", f64::from(e.halting()[0])),
                    ],
                })
            }
        }
    }
}

#[cfg(test)]
mod tests;
