//! Training at one traffic light of any SUMO scenario (issue 17; NETWORKS.md §3, §4):
//! the scenario's own network, vTypes and routed demand, run in SUMO
//! ([`vclight_sumo::driven::DrivenRun`]) under the network environment
//! ([`vclight_core::netenv::NetEnv`]); the agent's rows and actions come from the
//! junction's layout and are recorded in the checkpoint, so the model runs only at a
//! junction of that layout. The other traffic lights replay their programs. One policy
//! over many lights is a later issue.
//!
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

use crate::trainer::{dqn_episode, resume_from, round_done, save_all, ModelShape, Run};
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
    /// The traffic light (`None`: the scenario's only controllable one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tls: Option<String>,
    /// Begin (s; `None`: the file's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub begin: Option<f64>,
    /// End (s; `None`: the file's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end: Option<f64>,
    /// Each episode's demand scale is drawn uniformly from `[min, max]`.
    pub scale: [f64; 2],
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
        Ok(())
    }
}

/// A scenario loaded for training: the network, the window, every light's layout (only
/// the agent's controllable) and the agent's.
pub struct Prepared {
    /// The scenario as the file gives it.
    pub scenario: Scenario,
    /// Every traffic light's layout, the agent's the only controllable one.
    pub layouts: Vec<JunctionLayout>,
    /// The agent's index in `layouts`.
    pub agent: usize,
    /// Begin and end (s).
    pub window: (f64, f64),
}

/// Loads `t`'s scenario with sensors of range `range_m` and picks the agent's light; a
/// missing file, a bad window, an unknown or uncontrollable light, or several lights
/// without `--tls` are [`Error::Input`]s naming the problem.
pub fn prepare(t: &ScenarioTraining, range_m: f64) -> Result<Prepared> {
    let s = Scenario::load(&t.path).map_err(|e| Error::Input(e.to_string()))?;
    let (begin, end) = s.window(t.begin, t.end).map_err(Error::Input)?;
    let cfg = LayoutConfig::from_names(None, range_m, false).map_err(Error::Input)?;
    let mut layouts = JunctionLayout::all(&s.net, &cfg, &Default::default())
        .map_err(|e| Error::Input(e.to_string()))?;
    let ids: Vec<String> = match &t.tls {
        Some(id) => vec![id.clone()],
        None => {
            let controllable: Vec<&str> = layouts
                .iter()
                .filter(|l| l.controllable)
                .map(|l| l.id.as_str())
                .collect();
            if controllable.len() != 1 {
                return Err(Error::Input(format!(
                    "{}: {} controllable traffic lights ({}); name the one to train at with --tls (one policy over many lights is not built yet)",
                    t.path.display(),
                    controllable.len(),
                    controllable.iter().take(8).copied().collect::<Vec<_>>().join(", ")
                )));
            }
            vec![controllable[0].to_string()]
        }
    };
    JunctionLayout::select(&mut layouts, &ids).map_err(Error::Input)?;
    let agent = layouts
        .iter()
        .position(|l| l.id == ids[0])
        .expect("selected above");
    Ok(Prepared {
        scenario: s,
        layouts,
        agent,
        window: (begin, end),
    })
}

/// One episode's outcome, merged into the update in episode order.
struct Episode {
    /// PPO steps (normalised states).
    steps: Vec<Step>,
    /// DQN transitions: raw state+side, action, reward, next raw state+side.
    transitions: Vec<(Vec<f32>, u32, f32, Vec<f32>)>,
    /// Raw states seen (for the normaliser).
    raw: Vec<vclight_core::state::StateTensor>,
    /// The value of the last state (PPO's bootstrap).
    last_value: f32,
    reward_sum: f64,
    decisions: usize,
    flow_veh_h: f64,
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
    let prep = prepare(st, cfg.env.range_m)?;
    let tools = vclight_sumo::locate::SumoTools::find().map_err(|e| Error::Input(e.to_string()))?;
    let layout = &prep.layouts[prep.agent];
    let shape = ModelShape::of_layout(layout, cfg.phase_obs);
    observer.begin(cfg);
    std::fs::create_dir_all(out).ctx(|| format!("creating {}", out.display()))?;
    let resume = resume && crate::config::has_checkpoint(out);
    let mut earlier = Timing::default();
    let (mut agent, mut norm, mut rng, mut curve, start) = if resume {
        let r = resume_from(cfg, out, &shape)?;
        earlier = r.earlier;
        (r.agent, r.norm, r.rng, r.curve, r.episode)
    } else {
        let (agent, norm) = crate::trainer::initial_agent_for(cfg, &shape)?;
        let rng = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 3, 0));
        (agent, norm, rng, Vec::new(), 0)
    };
    write_atomic(
        &out.join("config.toml"),
        toml::to_string_pretty(cfg)?.as_bytes(),
    )?;
    let env_cfg = NetEnvConfig {
        green_s: cfg.env.green_s,
        guard: cfg.env.guard,
        reward: cfg.env.reward_spec,
        reward_constants: cfg.env.reward,
        partition: cfg.env.partition,
        range_m: cfg.env.range_m,
    };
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
                let r = episode(cfg, &prep, &tools, &env_cfg, &frozen, &norm, e, eps, &dir);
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
                let traj: Vec<Vec<Step>> = round.iter().map(|ep| ep.steps.clone()).collect();
                let last: Vec<f32> = round.iter().map(|ep| ep.last_value).collect();
                let st = a.update(&traj, &last, &mut rng)?;
                check_loss(st.loss, e0 + n, out, last_saved)?;
                timing.gradient_steps += st.steps as u64;
            }
            Agent::Dqn(a) => {
                for ep in &round {
                    let m = ep.transitions.len();
                    for (i, (s, act, r, s2)) in ep.transitions.iter().enumerate() {
                        let end = if i + 1 == m {
                            Ending::Truncated
                        } else {
                            Ending::Continues
                        };
                        a.replay.push(s, *act, *r, s2, end);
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
                layout: shape.layout.as_ref(),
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

/// Runs episode `e` in SUMO in `dir` with the round's frozen networks and normaliser.
#[allow(clippy::too_many_arguments)]
fn episode(
    cfg: &TrainConfig,
    prep: &Prepared,
    tools: &vclight_sumo::locate::SumoTools,
    env_cfg: &NetEnvConfig,
    frozen: &Frozen,
    norm: &Normaliser,
    e: usize,
    eps: f64,
    dir: &Path,
) -> Result<Episode> {
    let st = cfg.scenario.as_ref().expect("a scenario run");
    let seed = train_seed(cfg.seed, 5, e as u64);
    let mut draw = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 4, e as u64));
    let [lo, hi] = st.scale;
    let scale = if hi > lo {
        draw.random_range(lo..hi)
    } else {
        lo
    };
    let mut s = prep.scenario.clone();
    s.seed = seed;
    if scale != 1.0 {
        s = s
            .scaled(scale, seed)
            .map_err(|e| Error::Input(format!("scenario scale: {e}")))?;
    }
    let (begin, end) = prep.window;
    let scheduled = s
        .vehicles
        .iter()
        .filter(|v| v.depart >= begin && v.depart < end)
        .count();
    let flow_veh_h = scheduled as f64 * 3600.0 / (end - begin);
    // A SUMO that fails while starting is started once more (a parallel run can take
    // the free port it was given between the check and SUMO's bind); a second failure
    // stops the run with SUMO's words.
    let start =
        || vclight_sumo::driven::DrivenRun::start(tools, &s, &prep.layouts, dir, begin, end, 0.0);
    let sim = start()
        .or_else(|_| start())
        .map_err(|x| Error::Other(format!("episode {e}: {x}")))?;
    let mut env = NetEnv::new(sim, &s, &prep.layouts, env_cfg.clone(), end)
        .map_err(|x| Error::Other(format!("episode {e}: {x}")))?;
    let mut act_rng = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 7, e as u64));
    let mut out = Episode {
        steps: Vec::new(),
        transitions: Vec::new(),
        raw: Vec::new(),
        last_value: 0.0,
        reward_sum: 0.0,
        decisions: 0,
        flow_veh_h,
    };
    let input = |env: &mut NetEnv<'_, _>| {
        let state = env.state(0);
        let side = if cfg.phase_obs {
            env.phase_features(0)
        } else {
            Vec::new()
        };
        let mut x = vec![0.0f32; state.data.len() + side.len()];
        norm.normalise_parts(&state.data, &side, &mut x);
        (state, side, x)
    };
    let (mut state, mut side, mut x) = input(&mut env);
    while !env.done() {
        let (action, log_prob, value) = match frozen {
            Frozen::Ppo(a) => {
                let (probs, values) = a.policy(&x)?;
                let (act, lp) = PpoAgent::sample(&probs[0], &mut act_rng);
                (act, lp, values[0])
            }
            Frozen::Dqn(a) => {
                let q = vclight_rl::infer::rows(a, &x)?;
                (DqnAgent::act(&q[0], eps, &mut act_rng), 0.0, 0.0)
            }
        };
        let outcome = env
            .step(&[(0, action as usize)])
            .map_err(|x| Error::Other(format!("episode {e}: {x}")))?;
        let reward = outcome.first().map_or(0.0, |o| o.reward);
        out.reward_sum += reward;
        out.decisions += 1;
        let (s2, side2, x2) = input(&mut env);
        match frozen {
            Frozen::Ppo(_) => out.steps.push(Step {
                state: std::mem::take(&mut x),
                action,
                log_prob,
                value,
                reward: reward as f32,
                done: false,
            }),
            Frozen::Dqn(_) => out.transitions.push((
                [state.data.as_slice(), &side].concat(),
                action,
                reward as f32,
                [s2.data.as_slice(), &side2].concat(),
            )),
        }
        out.raw.push(std::mem::replace(&mut state, s2));
        (side, x) = (side2, x2);
    }
    if let Frozen::Ppo(a) = frozen {
        out.last_value = a.policy(&x)?.1[0];
    }
    // The run's end: SUMO's tripinfo is not needed for training.
    drop(env);
    Ok(out)
}
