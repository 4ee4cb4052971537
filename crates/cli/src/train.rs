//! The training loop behind `vclight train`: parallel environments stepped in lock
//! step on worker threads with batched inference, demand regenerated every 25
//! episodes, the state normaliser updated as it goes, learning curves, and atomic
//! checkpoints from which `--resume` continues exactly.
//!
//! Nothing lost: a checkpoint is written every `checkpoint_every` episodes and at
//! least every `checkpoint_every_s` seconds of wall time (default 60), atomically, so
//! a killed run loses at most a minute; `--resume` on a folder whose run never reached
//! a checkpoint starts it from the beginning (and says so). A non-finite loss stops the
//! run with an error before anything else is written, so the last checkpoint is the
//! last good model.
//!
//! Episodes end only at the horizon, which truncates them: PPO bootstraps the cut with
//! the value of the last state, and the DQN stores these transitions as non-terminal
//! so its target bootstraps from the next state too (`r + γ·max Q(s')`).
//!
//! Determinism (SPEC §7): the same seed, number of environments and thread count give
//! the same model. Environments are merged in index order, every random draw comes
//! from seeded host RNGs (the agent's RNG for actions, minibatches and dropout; demand
//! and simulator seeds derived from the run seed), and no hash-map order is involved.
//! Training seeds have the top bit clear, evaluation seeds set (see `eval`).

use crate::plot;
use anyhow::{Context, Result};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::demand::{generate, DemandConfig, Trip};
use vclight_core::env::{Env, EnvConfig};
use vclight_core::junction::Phase;
use vclight_core::state::{Normaliser, StateTensor};
use vclight_core::testbed::Testbed;
use vclight_rl::checkpoint::{self, Agent, Algo, Meta, RngState};
use vclight_rl::dqn::{DqnAgent, DqnConfig};
use vclight_rl::ppo::{PpoAgent, PpoConfig, Step};

/// Where the demand of each episode comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum DemandSchedule {
    /// The paper's: Q = 400·U{3..6} veh/h and heavy share U[0, 0.2], regenerated every
    /// `regenerate_every` episodes.
    Paper,
    /// A fixed flow (veh/h), e.g. the paper's 1600 for the transfer study.
    Fixed {
        /// Flow (veh/h).
        flow: f64,
    },
    /// The paper's stochastic-demand study: 400·U{3..5} for 30 episodes, then
    /// 400·U{2..7}.
    Stochastic,
}

/// Everything a training run is (saved as `config.toml` beside its results).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// PPO or DQN.
    pub algo: Algo,
    /// Episodes (one simulated horizon each).
    pub episodes: usize,
    /// Run seed.
    pub seed: u64,
    /// Parallel environments (a setting, not the core count, so runs reproduce).
    pub envs: usize,
    /// Simulation backend.
    pub backend: String,
    /// Demand of the episodes.
    pub demand: DemandSchedule,
    /// Episodes per demand draw.
    pub regenerate_every: usize,
    /// Checkpoint every this many episodes (and at the end).
    pub checkpoint_every: usize,
    /// Also checkpoint whenever this many seconds of wall time have passed since the
    /// last checkpoint, so a killed run loses at most that much.
    pub checkpoint_every_s: f64,
    /// Environment: partition, range, green, horizon, guard, reward.
    pub env: EnvConfig,
    /// PPO settings.
    pub ppo: PpoConfig,
    /// DQN settings.
    pub dqn: DqnConfig,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            algo: Algo::Ppo,
            episodes: 3000,
            seed: 0,
            envs: 2,
            backend: "native".into(),
            demand: DemandSchedule::Paper,
            regenerate_every: 25,
            checkpoint_every: 50,
            checkpoint_every_s: 60.0,
            env: EnvConfig::default(),
            ppo: PpoConfig::default(),
            dqn: DqnConfig::default(),
        }
    }
}

impl TrainConfig {
    /// Checks the settings.
    pub fn validate(&self) -> Result<()> {
        self.env
            .validate()
            .map_err(|e| crate::InputError(e.to_string()))?;
        let bad = |m: &str| Err(crate::InputError(m.to_string()).into());
        if self.episodes == 0 {
            return bad("episodes must be at least 1");
        }
        if self.envs == 0 {
            return bad("envs must be at least 1");
        }
        if self.regenerate_every == 0 || self.checkpoint_every == 0 {
            return bad("regenerate_every and checkpoint_every must be at least 1");
        }
        if let DemandSchedule::Fixed { flow } = self.demand {
            if !(flow.is_finite() && flow > 0.0 && flow <= vclight_core::demand::MAX_FLOW_VEH_H) {
                return bad("demand flow must be positive and at most 20000 veh/h");
            }
        }
        if !(self.checkpoint_every_s.is_finite() && self.checkpoint_every_s > 0.0) {
            return bad("checkpoint_every_s must be a positive number of seconds");
        }
        self.ppo
            .validate()
            .map_err(|e| crate::InputError(e.to_string()))?;
        self.dqn
            .validate()
            .map_err(|e| crate::InputError(e.to_string()))?;
        Ok(())
    }
}

/// One row of `learning_curve.csv`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CurveRow {
    /// Episode (0-based).
    pub episode: usize,
    /// Its demand (veh/h).
    pub flow: f64,
    /// Its heavy share.
    pub heavy_share: f64,
    /// Σ rewards.
    pub reward_sum: f64,
    /// Mean reward per decision.
    pub reward_mean: f64,
    /// Decisions.
    pub decisions: usize,
    /// ε (DQN) or 0.
    pub epsilon: f64,
}

const CURVE_HEADER: &str = "episode,flow,heavy_share,reward_sum,reward_mean,decisions,epsilon";

/// A training seed: top bit clear (evaluation seeds have it set).
pub fn train_seed(seed: u64, tag: u64, k: u64) -> u64 {
    let mix = crate::eval::mix;
    mix(seed ^ mix(tag ^ mix(k))) & !crate::eval::EVAL_SEED_BIT
}

/// The demand of a block of episodes.
pub fn block_demand(cfg: &TrainConfig, block: usize) -> DemandConfig {
    let mut rng = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 1, block as u64));
    let duration = cfg.env.horizon_s;
    match cfg.demand {
        DemandSchedule::Paper => DemandConfig::sample_training(&mut rng, duration),
        DemandSchedule::Fixed { flow } => DemandConfig {
            flow_veh_h: flow,
            duration_s: duration,
            heavy_share: rng.random_range(0.0..0.2),
            ..Default::default()
        },
        DemandSchedule::Stochastic => {
            let first = block * cfg.regenerate_every < 30;
            let k = if first {
                rng.random_range(3..=5)
            } else {
                rng.random_range(2..=7)
            };
            DemandConfig {
                flow_veh_h: 400.0 * k as f64,
                duration_s: duration,
                heavy_share: rng.random_range(0.0..0.2),
                ..Default::default()
            }
        }
    }
}

/// Wall-time breakdown of a run (s).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Stepping the simulators.
    pub simulation_s: f64,
    /// Network inference for actions.
    pub inference_s: f64,
    /// Gradient steps.
    pub learning_s: f64,
    /// Everything.
    pub total_s: f64,
    /// Decisions made.
    pub decisions: u64,
    /// Minibatch gradient steps.
    pub gradient_steps: u64,
    /// Episodes run in this process.
    pub episodes: u64,
}

impl Timing {
    /// The sum of two timings (e.g. the runs before a resume and this one).
    pub fn plus(&self, o: &Timing) -> Timing {
        Timing {
            simulation_s: self.simulation_s + o.simulation_s,
            inference_s: self.inference_s + o.inference_s,
            learning_s: self.learning_s + o.learning_s,
            total_s: self.total_s + o.total_s,
            decisions: self.decisions + o.decisions,
            gradient_steps: self.gradient_steps + o.gradient_steps,
            episodes: self.episodes + o.episodes,
        }
    }
}

/// Whether `out` holds a checkpoint (or the `.old` twin of an interrupted save).
pub fn has_checkpoint(out: &Path) -> bool {
    out.join("checkpoint").join("checkpoint.json").is_file()
        || out.join("checkpoint.old").join("checkpoint.json").is_file()
}

/// Refuses a non-finite loss: training stops there, and the last checkpoint (written
/// before this update) stays the last good model.
pub fn check_loss(loss: f64, episode: usize, out: &Path, last_saved: Option<usize>) -> Result<()> {
    if loss.is_finite() {
        return Ok(());
    }
    let kept = match last_saved {
        Some(e) => format!(
            "the last good checkpoint (after episode {e}) is kept in {}",
            out.join("checkpoint").display()
        ),
        None => "no checkpoint had been written yet".to_string(),
    };
    anyhow::bail!(
        "training diverged: non-finite loss ({loss}) in the update after episode {episode}; \
         stopped, {kept}; lower the learning rate or check the reward and loss settings"
    )
}

/// A backend factory for the environments.
pub type MakeBackend<'a, B> = dyn Fn(usize) -> Result<B> + 'a;

/// Trains (or resumes) into `out`. Returns the learning curve.
pub fn train<B: Backend + Send>(
    cfg: &TrainConfig,
    out: &Path,
    resume: bool,
    make: &MakeBackend<'_, B>,
    quiet: bool,
) -> Result<Vec<CurveRow>> {
    cfg.validate()?;
    crate::warn_pedestrian(cfg.env.green_s);
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let ck_dir = out.join("checkpoint");
    let lanes = vclight_core::junction::N_CONTROLLED_LANES;
    let cells = cfg.env.partition.n_cells();
    let resume = if resume && !has_checkpoint(out) {
        eprintln!(
            "{}: the run never reached a checkpoint; starting it from the beginning",
            out.display()
        );
        false
    } else {
        resume
    };
    let mut earlier = Timing::default();
    let (mut agent, mut norm, mut rng, mut curve, start) = if resume {
        let (agent, meta) = checkpoint::load(&ck_dir)
            .with_context(|| format!("resuming from {}", ck_dir.display()))?;
        anyhow::ensure!(
            meta.algo == cfg.algo,
            "checkpoint is {} but the configuration says {}",
            meta.algo,
            cfg.algo
        );
        let rng = meta
            .rngs
            .first()
            .ok_or_else(|| anyhow::anyhow!("checkpoint has no RNG state"))?
            .restore()
            .map_err(anyhow::Error::msg)?;
        let curve = read_curve(&out.join("learning_curve.csv"))?
            .into_iter()
            .take(meta.episode)
            .collect();
        // Older checkpoints hold only the timing of their own process.
        earlier = ["timing_total", "timing"]
            .iter()
            .find_map(|k| serde_json::from_value(meta.summary.get(*k)?.clone()).ok())
            .unwrap_or_default();
        (agent, meta.normaliser, rng, curve, meta.episode)
    } else {
        let init = train_seed(cfg.seed, 2, 0);
        let agent = match cfg.algo {
            Algo::Ppo => Agent::Ppo(PpoAgent::new(cfg.ppo, lanes, cells, init)?),
            Algo::Dqn => Agent::Dqn(DqnAgent::new(cfg.dqn, lanes, cells, init)?),
        };
        (
            agent,
            Normaliser::default(),
            ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 3, 0)),
            Vec::new(),
            0,
        )
    };
    crate::eval::write_atomic(
        &out.join("config.toml"),
        toml::to_string_pretty(cfg)?.as_bytes(),
    )?;
    let tb = Arc::new(Testbed::paper());
    let mut envs: Vec<Env<B>> = (0..cfg.envs)
        .map(|k| Env::new(make(k)?, cfg.env).map_err(anyhow::Error::from))
        .collect::<Result<_>>()?;
    let bar = if quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(cfg.episodes as u64)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] ep {pos}/{len} {msg}",
        )
        .expect("template")
        .progress_chars("=> "),
    );
    bar.set_position(start as u64);
    let mut timing = Timing::default();
    let t_start = Instant::now();
    let mut last_save = Instant::now();
    let mut last_saved: Option<usize> = resume.then_some(start);
    let mut trips_cache: Option<(usize, Arc<Vec<Trip>>, DemandConfig)> = None;
    let mut e0 = start;
    while e0 < cfg.episodes {
        let n = cfg.envs.min(cfg.episodes - e0);
        let mut flows = Vec::with_capacity(n);
        let mut states: Vec<StateTensor> = Vec::with_capacity(n);
        for (k, env) in envs.iter_mut().enumerate().take(n) {
            let e = e0 + k;
            let block = e / cfg.regenerate_every;
            if trips_cache.as_ref().is_none_or(|c| c.0 != block) {
                let dc = block_demand(cfg, block);
                let d = generate(&tb, &dc, train_seed(cfg.seed, 4, block as u64))?;
                trips_cache = Some((block, Arc::new(d.trips), dc));
            }
            let (_, trips, dc) = trips_cache.as_ref().expect("demand");
            flows.push(*dc);
            let sc = Scenario {
                testbed: tb.clone(),
                trips: trips.clone(),
                seed: train_seed(cfg.seed, 5, e as u64),
            };
            states.push(env.reset(&sc)?);
        }
        let per = 3 * lanes * cells;
        let mut done = vec![false; n];
        let mut reward_sum = vec![0.0f64; n];
        let mut decisions = vec![0usize; n];
        let mut traj: Vec<Vec<Step>> = vec![Vec::new(); n];
        let eps: Vec<f64> = (0..n)
            .map(|k| {
                cfg.dqn
                    .epsilon_at(e0 + k, cfg.episodes, cfg.regenerate_every)
            })
            .collect();
        // Weights change only between rollouts: infer from frozen copies (plain-slice
        // forward passes, several times faster than candle's at these batch sizes).
        enum Net {
            Ppo(vclight_rl::infer::ActorCritic),
            Dqn(vclight_rl::infer::Frozen),
        }
        let net = match &agent {
            Agent::Ppo(a) => Net::Ppo(a.freeze()?),
            Agent::Dqn(a) => Net::Dqn(a.freeze()?),
        };
        while done.iter().any(|d| !d) {
            let active: Vec<usize> = (0..n).filter(|&k| !done[k]).collect();
            let ti = Instant::now();
            let mut batch = vec![0.0f32; active.len() * per];
            for (j, &k) in active.iter().enumerate() {
                norm.observe(&states[k]);
                norm.normalise_slice(&states[k].data, &mut batch[j * per..(j + 1) * per]);
            }
            let mut actions = Vec::with_capacity(active.len());
            let mut extra: Vec<(f32, f32)> = Vec::with_capacity(active.len());
            match &net {
                Net::Ppo(a) => {
                    let (probs, values) = a.policy(&batch)?;
                    for (j, p) in probs.iter().enumerate() {
                        let (act, lp) = PpoAgent::sample(p, &mut rng);
                        actions.push(act);
                        extra.push((lp, values[j]));
                    }
                }
                Net::Dqn(a) => {
                    let q = vclight_rl::infer::rows(a, &batch)?;
                    for (j, qk) in q.iter().enumerate() {
                        actions.push(DqnAgent::act(qk, eps[active[j]], &mut rng));
                        extra.push((0.0, 0.0));
                    }
                }
            }
            timing.inference_s += ti.elapsed().as_secs_f64();
            let ts = Instant::now();
            let mut stepped: Vec<(usize, &mut Env<B>)> = envs
                .iter_mut()
                .enumerate()
                .filter(|(k, _)| active.contains(k))
                .collect();
            let results: Vec<(
                usize,
                Result<vclight_core::env::Transition, vclight_core::Error>,
            )> = stepped
                .par_iter_mut()
                .map(|(k, env)| {
                    let j = active.iter().position(|a| a == k).expect("active");
                    (
                        *k,
                        env.step(Phase::new(actions[j] as usize).expect("action < 8")),
                    )
                })
                .collect();
            timing.simulation_s += ts.elapsed().as_secs_f64();
            timing.decisions += active.len() as u64;
            for (k, res) in results {
                let t = res?;
                let j = active.iter().position(|a| *a == k).expect("active");
                reward_sum[k] += t.reward;
                decisions[k] += 1;
                match &mut agent {
                    Agent::Ppo(_) => traj[k].push(Step {
                        state: batch[j * per..(j + 1) * per].to_vec(),
                        action: actions[j],
                        log_prob: extra[j].0,
                        value: extra[j].1,
                        reward: t.reward as f32,
                        done: false,
                    }),
                    // The horizon truncates the episode, it does not end it: the
                    // transition is not terminal, so the target bootstraps from s'.
                    Agent::Dqn(a) => a.replay.push(
                        &states[k].data,
                        actions[j],
                        t.reward as f32,
                        &t.state.data,
                        false,
                    ),
                }
                states[k] = t.state;
                if t.done {
                    done[k] = true;
                }
            }
        }
        let tl = Instant::now();
        match &mut agent {
            Agent::Ppo(a) => {
                // The horizon cuts episodes: bootstrap each with the value of its last state.
                let mut last = Vec::with_capacity(n);
                for s in states.iter().take(n) {
                    norm.observe(s);
                    let mut x = vec![0.0f32; per];
                    norm.normalise_slice(&s.data, &mut x);
                    let Net::Ppo(frozen) = &net else {
                        unreachable!("a PPO agent has a PPO net")
                    };
                    last.push(frozen.policy(&x)?.1[0]);
                }
                let st = a.update(&traj, &last, &mut rng)?;
                check_loss(st.loss, e0 + n, out, last_saved)?;
                timing.gradient_steps += st.steps as u64;
            }
            Agent::Dqn(a) => {
                for _ in 0..n {
                    for _ in 0..a.cfg.train_steps_per_episode {
                        if let Some(loss) = a.train_step(&norm, &mut rng)? {
                            check_loss(loss as f64, e0 + n, out, last_saved)?;
                            timing.gradient_steps += 1;
                        }
                    }
                    a.sync_target()?;
                }
            }
        }
        timing.learning_s += tl.elapsed().as_secs_f64();
        for k in 0..n {
            curve.push(CurveRow {
                episode: e0 + k,
                flow: flows[k].flow_veh_h,
                heavy_share: flows[k].heavy_share,
                reward_sum: reward_sum[k],
                reward_mean: reward_sum[k] / decisions[k].max(1) as f64,
                decisions: decisions[k],
                epsilon: if cfg.algo == Algo::Dqn { eps[k] } else { 0.0 },
            });
        }
        timing.episodes += n as u64;
        e0 += n;
        let recent = &curve[curve.len().saturating_sub(25)..];
        let mean = recent.iter().map(|r| r.reward_mean).sum::<f64>() / recent.len().max(1) as f64;
        let rate = timing.episodes as f64 / t_start.elapsed().as_secs_f64().max(1e-9);
        bar.set_position(e0 as u64);
        bar.set_message(format!("mean reward (25 ep) {mean:.3}  {rate:.2} ep/s"));
        let due = (e0 / cfg.checkpoint_every) != ((e0 - n) / cfg.checkpoint_every)
            || e0 == cfg.episodes
            || last_save.elapsed().as_secs_f64() >= cfg.checkpoint_every_s;
        if due {
            timing.total_s = t_start.elapsed().as_secs_f64();
            save_all(out, cfg, &agent, &norm, &rng, e0, &curve, &timing, &earlier)?;
            last_save = Instant::now();
            last_saved = Some(e0);
        }
    }
    bar.finish_and_clear();
    Ok(curve)
}

#[allow(clippy::too_many_arguments)]
fn save_all(
    out: &Path,
    cfg: &TrainConfig,
    agent: &Agent,
    norm: &Normaliser,
    rng: &ChaCha8Rng,
    episode: usize,
    curve: &[CurveRow],
    timing: &Timing,
    earlier: &Timing,
) -> Result<()> {
    let mut csv = String::from(CURVE_HEADER);
    csv.push('\n');
    for r in curve {
        csv.push_str(&format!(
            "{},{},{},{},{},{},{}\n",
            r.episode, r.flow, r.heavy_share, r.reward_sum, r.reward_mean, r.decisions, r.epsilon
        ));
    }
    crate::eval::write_atomic(&out.join("learning_curve.csv"), csv.as_bytes())?;
    let pts: Vec<(f64, f64, f64)> = curve
        .iter()
        .map(|r| (r.episode as f64, r.reward_mean, 0.0))
        .collect();
    let w = 25usize;
    let ma: Vec<(f64, f64, f64)> = (0..curve.len())
        .map(|i| {
            let lo = i.saturating_sub(w - 1);
            let s = &curve[lo..=i];
            (
                i as f64,
                s.iter().map(|r| r.reward_mean).sum::<f64>() / s.len() as f64,
                0.0,
            )
        })
        .collect();
    plot::lines(
        &out.join("learning_curve.png"),
        &format!("{} learning curve", cfg.algo),
        "episode",
        "mean reward per decision",
        &[
            ("per episode".to_string(), pts),
            (format!("moving average ({w})"), ma),
        ],
        false,
    )?;
    let (lanes, cells) = agent.shape();
    // `timing` is this process's; `timing_earlier` the processes before a resume;
    // `timing_total` their sum, the whole run.
    let summary = serde_json::json!({
        "timing": timing,
        "timing_earlier": earlier,
        "timing_total": earlier.plus(timing),
        "episodes_done": episode,
    });
    let meta = Meta {
        format: checkpoint::FORMAT,
        algo: agent.algo(),
        partition: cfg.env.partition,
        range_m: cfg.env.range_m,
        green_s: cfg.env.green_s,
        lanes,
        cells,
        normaliser: norm.clone(),
        episode,
        rngs: vec![RngState::of(rng)],
        optimizer_steps: match agent {
            Agent::Ppo(a) => a.opt.t,
            Agent::Dqn(a) => a.opt.t,
        },
        ppo: (cfg.algo == Algo::Ppo).then_some(cfg.ppo),
        dqn: (cfg.algo == Algo::Dqn).then_some(cfg.dqn),
        replay: match agent {
            Agent::Dqn(a) => Some((a.replay.len, a.replay.pos)),
            _ => None,
        },
        config: serde_json::to_value(cfg)?,
        summary: summary.clone(),
    };
    checkpoint::save(&out.join("checkpoint"), agent, &meta)?;
    crate::eval::write_atomic(
        &out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    Ok(())
}

/// Reads `learning_curve.csv`.
pub fn read_curve(path: &Path) -> Result<Vec<CurveRow>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        anyhow::ensure!(
            f.len() == 7,
            "{}:{}: expected 7 columns",
            path.display(),
            i + 1
        );
        let num = |k: usize| {
            f[k].parse::<f64>()
                .with_context(|| format!("{}:{} column {}", path.display(), i + 1, k + 1))
        };
        rows.push(CurveRow {
            episode: num(0)? as usize,
            flow: num(1)?,
            heavy_share: num(2)?,
            reward_sum: num(3)?,
            reward_mean: num(4)?,
            decisions: num(5)? as usize,
            epsilon: num(6)?,
        });
    }
    Ok(rows)
}

/// The checkpoint folder of a model path (a training output folder or the checkpoint
/// folder itself).
pub fn checkpoint_dir(model: &Path) -> PathBuf {
    if model.join("checkpoint").join("checkpoint.json").is_file()
        || model.join("checkpoint.old").is_dir()
    {
        model.join("checkpoint")
    } else {
        model.to_path_buf()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny(algo: Algo) -> TrainConfig {
        let mut c = TrainConfig {
            algo,
            episodes: 2,
            envs: 1,
            checkpoint_every: 1,
            ..Default::default()
        };
        c.env.horizon_s = 120.0;
        c.dqn.batch = 4;
        c.dqn.replay = 64;
        c.dqn.train_steps_per_episode = 2;
        c
    }

    fn native(_: usize) -> Result<vclight_sim::NativeBackend> {
        Ok(vclight_sim::NativeBackend::default())
    }

    /// The horizon truncates an episode: the DQN's last transition of each episode is
    /// stored as non-terminal, so its target bootstraps from the next state (it was
    /// stored as terminal, teaching the network that the world ends at the horizon).
    #[test]
    fn dqn_stores_truncated_episodes_as_non_terminal() {
        let tmp = tempfile::tempdir().unwrap();
        let cfg = tiny(Algo::Dqn);
        train(&cfg, tmp.path(), false, &native, true).unwrap();
        let (agent, _) = checkpoint::load(&tmp.path().join("checkpoint")).unwrap();
        let Agent::Dqn(a) = agent else {
            panic!("a DQN")
        };
        assert!(a.replay.len >= 2 * 8, "{} transitions", a.replay.len);
        assert!(a.replay.dones[..a.replay.len].iter().all(|&d| d == 0.0));
    }

    /// A non-finite loss stops the run with an error naming it, and the checkpoint
    /// on disk stays the last good one (it used to train on and save a NaN model).
    #[test]
    fn a_non_finite_loss_stops_training_and_keeps_the_last_good_checkpoint() {
        let tmp = tempfile::tempdir().unwrap();
        let good = tiny(Algo::Ppo);
        train(&good, tmp.path(), false, &native, true).unwrap();
        let before = std::fs::read(tmp.path().join("checkpoint/weights.safetensors")).unwrap();
        // Rewards of 1e30 per decision: the critic's squared error overflows f32, so
        // the next update's loss is not finite.
        let mut bad = good.clone();
        bad.episodes = 4;
        bad.env.reward.speed_weight = 1e30;
        let e = train(&bad, tmp.path(), true, &native, true).unwrap_err();
        let msg = format!("{e:#}");
        assert!(msg.contains("non-finite loss"), "{msg}");
        assert!(msg.contains("after episode 2"), "{msg}");
        let after = std::fs::read(tmp.path().join("checkpoint/weights.safetensors")).unwrap();
        assert_eq!(before, after);
        let (_, meta) = checkpoint::load(&tmp.path().join("checkpoint")).unwrap();
        assert_eq!(meta.episode, 2);
    }

    #[test]
    fn check_loss_passes_finite_and_names_the_kept_checkpoint() {
        let d = Path::new("runs/x");
        assert!(check_loss(0.5, 3, d, None).is_ok());
        let e = check_loss(f64::NAN, 3, d, Some(2)).unwrap_err().to_string();
        assert!(e.contains("episode 2") && e.contains("runs/x"), "{e}");
    }
}
