//! Training at the traffic lights of any SUMO scenario (issues 17 and 19; NETWORKS.md
//! §3, §4, §6): the scenario's own network, vTypes and routed demand, run in SUMO
//! ([`vclight_sumo::driven::DrivenRun`]) under the network environment
//! ([`vclight_core::netenv::NetEnv`]). The policy's rows and actions come from the
//! junction's layout and are recorded in the checkpoint, so the model runs only at
//! junctions of that layout.
//!
//! - **Lights**: one, or several under one shared policy (independent learners with
//!   shared parameters: every light is an agent with its own decision times, its
//!   decisions batched with the others' in one forward pass, its transitions a
//!   trajectory of its own in the same update). Lights of different layouts share one
//!   PPO model padded to the most rows and actions (NETWORKS §6,
//!   [`vclight_core::padding`]): each light's rows first, the rest zero, its actions
//!   the first slots, the rest masked in sampling and in the loss; the checkpoint
//!   records every layout. The DQN's ε-greedy choice and its targets' maximum
//!   (Double DQN's argmax included) run over each junction's own actions. The other
//!   lights replay their programs.
//! - **Several scenarios at once** (`--scenario A,B,…`): episodes take them in turn,
//!   one model shaped over every agent of every scenario.
//! - **Episodes**: the scenario's window `[begin, end)`; each episode's demand is the
//!   scenario's scaled by a factor drawn uniformly from `scale` (the scale's thinning
//!   and SUMO's seed from the episode's own training seed, so no evaluation seed of
//!   `vclight evaluate --scenario`, which start at 10 000, is reused; SUMO maps both
//!   through `sumo_seed`).
//! - **Rounds**: `envs` episodes run in parallel (one SUMO each) with the weights and
//!   normaliser of the round's start, each sampling actions from its own seeded RNG, so
//!   a round's outcome does not depend on thread timing; their transitions then feed
//!   one update in episode order (PPO: the horizon's cut bootstrapped from the last
//!   state's value; DQN: the replay, truncated at the horizon).
//! - **Nothing lost**: checkpoints, learning curve and `config.toml` are written as on
//!   the testbed ([`crate::trainer`]); `--resume` continues from the last one.

pub use crate::trainer::ModelShape;
use crate::trainer::{dqn_episode, resume_from, round_done, save_all, Run};
use crate::{
    check_loss, train_seed, Context, CurveRow, Error, Observer, Result, Timing, TrainConfig,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;
use vclight_core::fsio::write_atomic;
use vclight_core::layout::{JunctionLayout, LayoutConfig};
use vclight_core::netenv::{NetEnv, NetEnvConfig};
use vclight_core::padding::Padding;
use vclight_core::state::Normaliser;
use vclight_net::Scenario;
use vclight_rl::checkpoint::{Agent, Algo};
use vclight_rl::dqn::{DqnAgent, Ending};
use vclight_rl::ppo::{PpoAgent, Step};

/// Where a run trains when it trains on a SUMO scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioTraining {
    /// The `.sumocfg`.
    pub path: PathBuf,
    /// The traffic lights the policy drives (empty: every controllable one); lights of
    /// different layouts share one padded model (PPO only).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tls: Vec<String>,
    /// Begin (s; `None`: the file's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub begin: Option<f64>,
    /// End (s; `None`: the file's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end: Option<f64>,
    /// Each episode's demand scale is drawn uniformly from `[min, max]`.
    pub scale: [f64; 2],
    /// Further scenarios trained on at once (`--scenario A,B,…`): episode `e` runs
    /// scenario `e mod (1 + also.len())` — `path` first — every controllable light of
    /// each an agent of the one shared model, the window (`begin`, `end`) and `scale`
    /// applied to each.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub also: Vec<PathBuf>,
    /// Per traffic light, its sensors' range (m; `--tls-range ID=M,…`), the others
    /// the run's `range_m`: each light's rows get the partition of its own range.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub ranges: std::collections::BTreeMap<String, f64>,
    /// The native simulator's settings (`--sim name=value,…`; its defaults and the
    /// rules measured in `docs/native.md`), recorded so a model names the simulator it
    /// was trained on. A SUMO run does not read them.
    #[serde(default)]
    pub sim: vclight_sim::SimConfig,
}

impl ScenarioTraining {
    /// Checks the settings that need no file.
    pub fn validate(&self) -> Result<()> {
        let [lo, hi] = self.scale;
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi && hi <= 20.0) {
            return Err(Error::Input(format!(
                "scenario scale [{lo}, {hi}]: factors in (0, 20], the first at most the second"
            )));
        }
        if !self.also.is_empty() && !self.tls.is_empty() {
            return Err(Error::Input(
                "--tls names lights of one scenario; with several scenarios every controllable light of each is an agent".into(),
            ));
        }
        if !self.also.is_empty() && !self.ranges.is_empty() {
            return Err(Error::Input(
                "--tls-range names lights of one scenario; with several scenarios every light has the run's --range".into(),
            ));
        }
        self.sim.validate().map_err(Error::Input)?;
        Ok(())
    }

    /// The scenarios, `path` first.
    pub fn paths(&self) -> impl Iterator<Item = &PathBuf> {
        std::iter::once(&self.path).chain(&self.also)
    }
}

mod prepare;
pub use prepare::{fit_to_model, prepare, with_exits, with_incidence, Prepared};

/// A DQN transition: raw state + side features, action, reward, the next ones.
type Transition = (Vec<f32>, u32, f32, Vec<f32>);

/// One episode's outcome, merged into the update in episode order, each agent's
/// sequence a trajectory of its own.
struct Episode {
    /// Per agent, PPO steps (normalised states).
    steps: Vec<Vec<Step>>,
    /// Per agent, DQN transitions.
    transitions: Vec<Vec<Transition>>,
    /// Raw states seen (for the normaliser).
    raw: Vec<vclight_core::state::StateTensor>,
    /// Per agent, the value of its last state (PPO's bootstrap).
    last_values: Vec<f32>,
    /// Per agent, its valid actions (the first ones; all of them without padding).
    valid: Vec<u32>,
    reward_sum: f64,
    decisions: usize,
    flow_veh_h: f64,
}

/// What an agent sees at a decision: raw state, side features, normalised input.
struct Obs {
    state: vclight_core::state::StateTensor,
    side: Vec<f32>,
    x: Vec<f32>,
}

/// The frozen networks a round acts with.
enum Frozen {
    Ppo(vclight_rl::infer::ActorCritic),
    Dqn(vclight_rl::infer::Frozen),
}

/// Trains `cfg` (whose `scenario` is set) into `out`, reporting to `observer`; with
/// `resume`, continues the run in `out` from its last checkpoint.
pub fn train_scenario(
    cfg: &TrainConfig,
    out: &Path,
    resume: bool,
    observer: &mut dyn Observer,
) -> Result<Vec<CurveRow>> {
    cfg.validate()?;
    let Some(st) = &cfg.scenario else {
        return Err(Error::Other("train_scenario without a scenario".into()));
    };
    let mut preps = prepare(st, cfg.env.range_m, cfg.phase_obs)?;
    // SUMO's tools only where SUMO runs the episodes.
    let tools = if cfg.backend == "sumo" {
        Some(vclight_sumo::locate::SumoTools::find().map_err(|e| Error::Input(e.to_string()))?)
    } else {
        None
    };
    observer.begin(cfg);
    std::fs::create_dir_all(out).ctx(|| format!("creating {}", out.display()))?;
    let resume = if resume && !crate::config::has_checkpoint(out) {
        observer.notice(&format!(
            "{}: the run never reached a checkpoint; starting it from the beginning",
            out.display()
        ));
        false
    } else {
        resume
    };
    // The model the run starts from reads each junction in its own order and shape.
    let model = if resume {
        Some((out.join("checkpoint"), "--resume"))
    } else {
        cfg.init
            .as_ref()
            .map(|d| (crate::checkpoint_dir(d), "--init"))
    };
    if let Some((dir, flag)) = model {
        let meta = vclight_rl::checkpoint::load_meta(&dir)
            .map_err(|e| Error::Input(format!("{flag} {}: {}", dir.display(), crate::chain(&e))))?;
        for line in fit_to_model(&mut preps, &meta)? {
            observer.notice(&line);
        }
    }
    if cfg.exit_obs {
        with_exits(&mut preps);
    }
    if cfg.ppo.design == vclight_rl::ppo::Design::PhaseScoring {
        with_incidence(&mut preps);
    }
    let shape = &preps[0].shape;
    let mut earlier = Timing::default();
    let (mut agent, mut norm, mut rng, mut curve, start) = if resume {
        let r = resume_from(cfg, out, shape)?;
        earlier = r.earlier;
        (r.agent, r.norm, r.rng, r.curve, r.episode)
    } else {
        let (agent, norm) = crate::trainer::initial_agent_for(cfg, shape)?;
        let rng = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 3, 0));
        (agent, norm, rng, Vec::new(), 0)
    };
    write_atomic(
        &out.join("config.toml"),
        toml::to_string_pretty(cfg)?.as_bytes(),
    )?;
    let env_cfg = net_env_config(&cfg.env);
    observer.start(start);
    let mut timing = Timing::default();
    let t_start = Instant::now();
    let mut last_save = Instant::now();
    let mut last_saved: Option<usize> = resume.then_some(start);
    let mut e0 = start;
    while e0 < cfg.episodes {
        let n = cfg.envs.min(cfg.episodes - e0);
        let frozen = match &agent {
            Agent::Ppo(a) => Frozen::Ppo(a.freeze()?),
            Agent::Dqn(a) => Frozen::Dqn(a.freeze()?),
        };
        let ts = Instant::now();
        let round: Vec<Result<Episode>> = (0..n)
            .into_par_iter()
            .map(|k| {
                let e = e0 + k;
                let eps = cfg.dqn.epsilon_at(e, cfg.episodes, cfg.regenerate_every);
                let dir = out.join("sumo-runs").join(format!("episode-{e}"));
                let prep = &preps[e % preps.len()];
                let r = episode(
                    cfg,
                    prep,
                    tools.as_ref(),
                    &env_cfg,
                    &frozen,
                    &norm,
                    e,
                    eps,
                    &dir,
                );
                let _ = std::fs::remove_dir_all(&dir);
                r
            })
            .collect();
        timing.simulation_s += ts.elapsed().as_secs_f64();
        let round: Vec<Episode> = round.into_iter().collect::<Result<_>>()?;
        let tl = Instant::now();
        for ep in &round {
            for s in &ep.raw {
                norm.observe(s);
            }
            timing.decisions += ep.decisions as u64;
        }
        match &mut agent {
            Agent::Ppo(a) => {
                let traj: Vec<Vec<Step>> = round
                    .iter()
                    .flat_map(|ep| ep.steps.iter().cloned())
                    .collect();
                let last: Vec<f32> = round
                    .iter()
                    .flat_map(|ep| ep.last_values.iter().copied())
                    .collect();
                let st = a.update(&traj, &last, &mut rng)?;
                check_loss(st.loss, e0 + n, out, last_saved)?;
                timing.gradient_steps += st.steps as u64;
            }
            Agent::Dqn(a) => {
                for ep in &round {
                    for (agent, &valid) in ep.transitions.iter().zip(&ep.valid) {
                        let m = agent.len();
                        // A padded model's junction: its next state's actions are its
                        // own (the target's maximum is over them); unpadded, all.
                        let valid = if shape.layouts.len() > 1 {
                            valid
                        } else {
                            vclight_rl::dqn::ALL_VALID
                        };
                        for (i, (s, act, r, s2)) in agent.iter().enumerate() {
                            let end = if i + 1 == m {
                                Ending::Truncated
                            } else {
                                Ending::Continues
                            };
                            a.replay.push_valid(s, *act, *r, s2, end, valid);
                        }
                    }
                    dqn_episode(a, &norm, &mut rng, &mut timing, (e0 + n, out, last_saved))?;
                }
            }
        }
        timing.learning_s += tl.elapsed().as_secs_f64();
        for (k, ep) in round.iter().enumerate() {
            let e = e0 + k;
            curve.push(CurveRow {
                episode: e,
                flow: ep.flow_veh_h,
                heavy_share: 0.0,
                reward_sum: ep.reward_sum,
                reward_mean: ep.reward_sum / ep.decisions.max(1) as f64,
                decisions: ep.decisions,
                epsilon: if cfg.algo == Algo::Dqn {
                    cfg.dqn.epsilon_at(e, cfg.episodes, cfg.regenerate_every)
                } else {
                    0.0
                },
            });
        }
        timing.episodes += n as u64;
        e0 += n;
        if round_done(
            cfg,
            &curve,
            (e0, n),
            &timing,
            (t_start, last_save),
            observer,
        ) {
            timing.total_s = t_start.elapsed().as_secs_f64();
            let run = Run {
                out,
                cfg,
                agent: &agent,
                norm: &norm,
                rng: &rng,
                layouts: &shape.layouts,
            };
            save_all(&run, e0, &curve, &timing, &earlier, observer)?;
            last_save = Instant::now();
            last_saved = Some(e0);
        }
    }
    let _ = std::fs::remove_dir(out.join("sumo-runs"));
    observer.finish();
    Ok(curve)
}

/// Runs episode `e` with the round's frozen networks and normaliser: in SUMO (in
/// `dir`) when `tools` are given, else on the native simulator.
#[allow(clippy::too_many_arguments)]
fn episode(
    cfg: &TrainConfig,
    prep: &Prepared,
    tools: Option<&vclight_sumo::locate::SumoTools>,
    env_cfg: &NetEnvConfig,
    frozen: &Frozen,
    norm: &Normaliser,
    e: usize,
    eps: f64,
    dir: &Path,
) -> Result<Episode> {
    let st = cfg.scenario.as_ref().expect("a scenario run");
    let seed = train_seed(cfg.seed, 5, e as u64);
    let s = episode_scenario(prep, st.scale, seed, train_seed(cfg.seed, 4, e as u64))?;
    let (begin, end) = prep.window;
    let scheduled = s
        .vehicles
        .iter()
        .filter(|v| v.depart >= begin && v.depart < end)
        .count();
    let flow_veh_h = scheduled as f64 * 3600.0 / (end - begin);
    let sim = start_run(tools, &s, prep, dir).map_err(|x| x.context(format!("episode {e}")))?;
    let mut env = NetEnv::new(sim, &s, &prep.layouts, env_cfg.clone(), end)
        .map_err(|x| Error::Other(format!("episode {e}: {x}")))?;
    let mut act_rng = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 7, e as u64));
    let n = prep.agents.len();
    let mut out = Episode {
        steps: vec![Vec::new(); n],
        transitions: vec![Vec::new(); n],
        raw: Vec::new(),
        last_values: vec![0.0; n],
        valid: prep.pads.iter().map(|p| p.actions as u32).collect(),
        reward_sum: 0.0,
        decisions: 0,
        flow_veh_h,
    };
    // The episode's own copy of the normaliser, updated before each normalisation as
    // on the testbed (the paper features' historical maxima; the physical ones are
    // fixed); the run's observes every state of the round after it, in episode order.
    let mut local = norm.clone();
    // What agent `k` sees now: raw state, side features, normalised input.
    let mut observe = |env: &mut NetEnv<_>, k: usize| {
        let (state, side) = prep.input(env, k);
        local.observe(&state);
        let mut x = vec![0.0f32; state.data.len() + side.len()];
        local.normalise_parts(&state.data, &side, &mut x);
        Obs { state, side, x }
    };
    let mut now: Vec<Option<Obs>> = (0..n).map(|k| Some(observe(&mut env, k))).collect();
    // Per agent, the decision whose reward is still to come: what it saw and did.
    let mut pending: Vec<Option<(Obs, u32, f32, f32)>> = (0..n).map(|_| None).collect();
    let mut due = env.due();
    loop {
        // One batched forward pass over the agents due, in agent order.
        let seen: Vec<Obs> = due
            .iter()
            .map(|&k| now[k].take().expect("an agent due has been observed"))
            .collect();
        let batch: Vec<f32> = seen.iter().flat_map(|o| o.x.iter().copied()).collect();
        let mut actions = Vec::with_capacity(due.len());
        match frozen {
            Frozen::Ppo(a) => {
                let valid: Vec<usize> = due.iter().map(|&k| prep.pads[k].actions).collect();
                let (probs, values) = a.policy_valid(&batch, &valid)?;
                for (j, &k) in due.iter().enumerate() {
                    let (act, lp) = PpoAgent::sample(&probs[j], &mut act_rng);
                    actions.push((k, act, lp, values[j]));
                }
            }
            Frozen::Dqn(a) => {
                let q = vclight_rl::infer::rows(a, &batch)?;
                for (j, &k) in due.iter().enumerate() {
                    let q = &q[j][..prep.pads[k].actions];
                    actions.push((k, DqnAgent::act(q, eps, &mut act_rng), 0.0, 0.0));
                }
            }
        }
        let chosen: Vec<(usize, usize)> = actions.iter().map(|a| (a.0, a.1 as usize)).collect();
        for ((k, act, lp, v), seen) in actions.into_iter().zip(seen) {
            pending[k] = Some((seen, act, lp, v));
        }
        let outcomes = env
            .step(&chosen)
            .map_err(|x| Error::Other(format!("episode {e}: {x}")))?;
        let done = outcomes.iter().any(|o| o.done);
        due.clear();
        for o in outcomes {
            let k = o.agent;
            let next = observe(&mut env, k);
            if let Some((seen, action, log_prob, value)) = pending[k].take() {
                out.reward_sum += o.reward;
                out.decisions += 1;
                match frozen {
                    Frozen::Ppo(_) => out.steps[k].push(Step {
                        state: seen.x,
                        action,
                        log_prob,
                        value,
                        reward: o.reward as f32,
                        done: false,
                        valid: prep.pads[k].actions as u32,
                    }),
                    Frozen::Dqn(_) => out.transitions[k].push((
                        [seen.state.data.as_slice(), &seen.side].concat(),
                        action,
                        o.reward as f32,
                        [next.state.data.as_slice(), &next.side].concat(),
                    )),
                }
                out.raw.push(seen.state);
            }
            now[k] = Some(next);
            due.push(k);
        }
        if done {
            break;
        }
    }
    if let Frozen::Ppo(a) = frozen {
        // At the end every agent has been observed once more (the last outcomes are
        // everyone's).
        let batch: Vec<f32> = now
            .iter()
            .flatten()
            .flat_map(|o| o.x.iter().copied())
            .collect();
        out.last_values = a.policy(&batch)?.1;
    }
    out.raw.extend(now.into_iter().flatten().map(|o| o.state));
    // The run's end: SUMO's tripinfo is not needed for training.
    drop(env);
    Ok(out)
}

/// The settings of the network environment from the testbed's environment settings
/// (the one configuration a run saves, whichever it trains on; its range is the
/// layouts', [`prepare`]).
pub fn net_env_config(env: &vclight_core::env::EnvConfig) -> NetEnvConfig {
    NetEnvConfig {
        green_s: env.green_s,
        guard: env.guard,
        reward: env.reward_spec,
        reward_constants: env.reward,
        partition: env.partition,
    }
}

/// One episode's scenario: `prep`'s, its demand scaled by a factor drawn uniformly
/// from `scale` with the stream `draw_seed` (thinned with `seed`), run with `seed`.
pub fn episode_scenario(
    prep: &Prepared,
    scale: [f64; 2],
    seed: u64,
    draw_seed: u64,
) -> Result<Scenario> {
    let mut draw = ChaCha8Rng::seed_from_u64(draw_seed);
    let [lo, hi] = scale;
    let factor = if hi > lo {
        draw.random_range(lo..hi)
    } else {
        lo
    };
    let mut s = prep.scenario.clone();
    s.seed = seed;
    if factor != 1.0 {
        s = s
            .scaled(factor, seed)
            .map_err(|e| Error::Input(format!("scenario scale: {e}")))?;
    }
    Ok(s)
}

/// A scenario running on either backend, for the network environment.
pub enum ScenarioRun {
    /// On the native simulator.
    Native(Box<vclight_sim::NativeRun>),
    /// In SUMO.
    Sumo(Box<vclight_sumo::driven::DrivenRun>),
}

impl vclight_core::netbackend::NetworkBackend for ScenarioRun {
    type Error = vclight_sumo::SumoError;
    fn time_s(&self) -> f64 {
        match self {
            ScenarioRun::Native(r) => r.time_s(),
            ScenarioRun::Sumo(r) => r.time_s(),
        }
    }
    fn set_state(&mut self, k: usize, state: &str) {
        match self {
            ScenarioRun::Native(r) => r.set_state(k, state),
            ScenarioRun::Sumo(r) => r.set_state(k, state),
        }
    }
    fn step(&mut self) -> Result<vclight_core::netbackend::NetStep, Self::Error> {
        match self {
            ScenarioRun::Native(r) => Ok(match r.step() {
                Ok(s) => s,
                Err(never) => match never {},
            }),
            ScenarioRun::Sumo(r) => r.step(),
        }
    }
}

/// Starts `s` (an episode of `prep`) over `prep`'s window: in SUMO (its files in
/// `dir`) when `tools` are given, else on the native simulator with `prep`'s settings
/// ([`Prepared::sim`]).
pub fn start_run(
    tools: Option<&vclight_sumo::locate::SumoTools>,
    s: &Scenario,
    prep: &Prepared,
    dir: &Path,
) -> Result<ScenarioRun> {
    let (begin, end) = prep.window;
    match tools {
        Some(tools) => {
            // A SUMO that fails while starting is started once more (a parallel run can
            // take the free port it was given between the check and SUMO's bind); a
            // second failure stops the run with SUMO's words.
            let start = || {
                vclight_sumo::driven::DrivenRun::start(
                    tools,
                    s,
                    &prep.layouts,
                    dir,
                    begin,
                    end,
                    0.0,
                )
            };
            let sim = start()
                .or_else(|_| start())
                .map_err(|x| Error::Other(x.to_string()))?;
            Ok(ScenarioRun::Sumo(Box::new(sim)))
        }
        None => {
            vclight_sim::NativeRun::start(s, &prep.layouts, (begin, end, 0.0), s.seed, prep.sim)
                // Only the agents' views are read (the other lights replay their programs).
                .map(|r| {
                    let agents: Vec<bool> = prep.layouts.iter().map(|l| l.controllable).collect();
                    ScenarioRun::Native(Box::new(r.watching(&agents)))
                })
                .map_err(|x| Error::Input(format!("{}: {x}", s.path.display())))
        }
    }
}
