//! The training loop: parallel environments stepped in lock step on worker threads
//! with batched inference, demand regenerated every `regenerate_every` episodes, the
//! state normaliser updated as it goes, learning curves, and atomic checkpoints from
//! which a resumed run continues exactly.
//!
//! Nothing lost: a checkpoint is written every `checkpoint_every` episodes and at
//! least every `checkpoint_every_s` seconds of wall time (default 60), atomically, so
//! a killed run loses at most a minute; resuming a folder whose run never reached
//! a checkpoint starts it from the beginning (and says so). A non-finite loss stops the
//! run with an error before anything else is written, so the last checkpoint is the
//! last good model.
//!
//! Episodes end only at the horizon, which truncates them: PPO bootstraps the cut with
//! the value of the last state, and the DQN stores these transitions as truncated (not
//! terminal) so its target bootstraps from the next state too.
//!
//! Determinism (SPEC §7): the same seed, number of environments and thread count give
//! the same model. Environments are merged in index order, every random draw comes
//! from seeded host RNGs (the agent's RNG for actions, minibatches and dropout; demand
//! and simulator seeds derived from the run seed), and no hash-map order is involved.
//! Training seeds have the top bit clear, evaluation seeds set (see [`crate::seeds`]).
//!
//! The loop draws nothing: it reports to an [`Observer`] (the command line's draws the
//! progress bar and the learning-curve plot).

use crate::config::{block_demand, has_checkpoint, read_curve, CURVE_HEADER};
use crate::{train_seed, Context, CurveRow, Error, Result, Timing, TrainConfig};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::demand::{generate, DemandConfig, Trip};
use vclight_core::env::Env;
use vclight_core::fsio::write_atomic;
use vclight_core::junction::Phase;
use vclight_core::state::{Normaliser, StateTensor};
use vclight_core::testbed::Testbed;
use vclight_rl::checkpoint::{self, Agent, Algo, Meta, RngState};
use vclight_rl::dqn::{DqnAgent, Ending};
use vclight_rl::ppo::{PpoAgent, Step};

/// Where a run stands, after each round of episodes.
#[derive(Debug, Clone, Copy)]
pub struct Progress<'a> {
    /// Episodes done (of the whole run, resumed ones included).
    pub episodes_done: usize,
    /// Episodes of the run.
    pub episodes: usize,
    /// The learning curve so far.
    pub curve: &'a [CurveRow],
    /// Mean reward per decision over the last 25 episodes.
    pub mean_reward_recent: f64,
    /// Episodes per second of this process.
    pub episodes_per_s: f64,
}

/// A checkpoint being written: the learning curve is on disk, the model not yet.
#[derive(Debug, Clone, Copy)]
pub struct Saving<'a> {
    /// The run's output folder.
    pub out: &'a Path,
    /// The run's configuration.
    pub cfg: &'a TrainConfig,
    /// Episodes done.
    pub episode: usize,
    /// The learning curve.
    pub curve: &'a [CurveRow],
}

/// What a training run reports as it goes; every method does nothing by default.
pub trait Observer {
    /// The configuration is valid and the run begins.
    fn begin(&mut self, _cfg: &TrainConfig) {}
    /// Something the user should know (e.g. a resume that starts from the beginning).
    fn notice(&mut self, _message: &str) {}
    /// The environments are ready; the first episode to run is `first`.
    fn start(&mut self, _first: usize) {}
    /// A round of episodes finished.
    fn progress(&mut self, _progress: &Progress<'_>) {}
    /// A checkpoint is being written (e.g. to draw the learning curve beside it); an
    /// error stops the run.
    fn saving(&mut self, _saving: &Saving<'_>) -> Result<()> {
        Ok(())
    }
    /// The run finished.
    fn finish(&mut self) {}
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl Observer for Quiet {}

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
    Err(Error::Diverged(format!(
        "training diverged: non-finite loss ({loss}) in the update after episode {episode}; \
         stopped, {kept}; lower the learning rate or check the reward and loss settings"
    )))
}

/// A backend factory for the environments: environment index → a fresh backend.
pub type MakeBackend<'a, B> = dyn Fn(usize) -> Result<B> + 'a;

/// A training run: a configuration and its output folder, fresh or resumed.
#[derive(Debug, Clone)]
pub struct Trainer {
    cfg: TrainConfig,
    out: PathBuf,
    resume: bool,
}

impl Trainer {
    /// A fresh run of `cfg` into `out`.
    pub fn new(cfg: &TrainConfig, out: &Path) -> Self {
        Self {
            cfg: cfg.clone(),
            out: out.to_path_buf(),
            resume: false,
        }
    }

    /// Continue the run in `out` from its last checkpoint (from the beginning if it
    /// never reached one).
    pub fn resume(mut self, resume: bool) -> Self {
        self.resume = resume;
        self
    }

    /// Trains with the backends `make` builds, reporting to `observer`. Returns the
    /// learning curve.
    pub fn run<B: Backend + Send>(
        &self,
        make: &MakeBackend<'_, B>,
        observer: &mut dyn Observer,
    ) -> Result<Vec<CurveRow>> {
        run(&self.cfg, &self.out, self.resume, make, observer)
    }
}

/// What a resumed run continues from: its checkpoint's agent, normaliser, RNG, the
/// learning curve up to it, and the timing of the processes before.
pub(crate) struct Resumed {
    pub(crate) agent: Agent,
    pub(crate) norm: Normaliser,
    pub(crate) rng: ChaCha8Rng,
    pub(crate) curve: Vec<CurveRow>,
    pub(crate) episode: usize,
    pub(crate) earlier: Timing,
}

/// Loads the checkpoint of the run in `out` to resume it; a checkpoint of another
/// algorithm or state (partition, shape, layout, phase features) than `cfg` and
/// `shape` describe is an error naming the difference.
pub(crate) fn resume_from(cfg: &TrainConfig, out: &Path, shape: &ModelShape) -> Result<Resumed> {
    let ck_dir = out.join("checkpoint");
    let (agent, meta) =
        checkpoint::load(&ck_dir).ctx(|| format!("resuming from {}", ck_dir.display()))?;
    if meta.algo != cfg.algo {
        return Err(Error::Other(format!(
            "checkpoint is {} but the configuration says {}",
            meta.algo, cfg.algo
        )));
    }
    // The state the networks take must be the checkpoint's (a config.toml saved
    // before a setting existed reads it from its preset, which may differ).
    if let Some(d) = state_difference(&meta, cfg, shape) {
        return Err(Error::Input(format!(
            "--resume: {d}; set {} as the checkpoint has it",
            out.join("config.toml").display()
        )));
    }
    let rng = meta
        .rngs
        .first()
        .ok_or_else(|| Error::Other("checkpoint has no RNG state".into()))?
        .restore()
        .map_err(Error::Other)?;
    let curve = read_curve(&out.join("learning_curve.csv"))?
        .into_iter()
        .take(meta.episode)
        .collect();
    // Older checkpoints hold only the timing of their own process.
    let earlier = ["timing_total", "timing"]
        .iter()
        .find_map(|k| serde_json::from_value(meta.summary.get(*k)?.clone()).ok())
        .unwrap_or_default();
    Ok(Resumed {
        agent,
        norm: meta.normaliser,
        rng,
        curve,
        episode: meta.episode,
        earlier,
    })
}

mod start;
pub(crate) use start::state_difference;
pub use start::{initial_agent, initial_agent_for, ModelShape};

fn run<B: Backend + Send>(
    cfg: &TrainConfig,
    out: &Path,
    resume: bool,
    make: &MakeBackend<'_, B>,
    observer: &mut dyn Observer,
) -> Result<Vec<CurveRow>> {
    cfg.validate()?;
    if let Some(s) = &cfg.scenario {
        return Err(Error::Input(format!(
            "the configuration trains at {}: run it with vclight_train::scenario::train_scenario",
            s.path.display()
        )));
    }
    observer.begin(cfg);
    std::fs::create_dir_all(out).ctx(|| format!("creating {}", out.display()))?;
    let lanes = vclight_core::junction::N_CONTROLLED_LANES;
    let cells = cfg.env.partition.n_cells();
    let resume = if resume && !has_checkpoint(out) {
        observer.notice(&format!(
            "{}: the run never reached a checkpoint; starting it from the beginning",
            out.display()
        ));
        false
    } else {
        resume
    };
    let mut earlier = Timing::default();
    let (mut agent, mut norm, mut rng, mut curve, start) = if resume {
        let r = resume_from(cfg, out, &ModelShape::testbed(cfg.phase_obs))?;
        earlier = r.earlier;
        (r.agent, r.norm, r.rng, r.curve, r.episode)
    } else {
        let (agent, norm) = initial_agent(cfg)?;
        (
            agent,
            norm,
            ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 3, 0)),
            Vec::new(),
            0,
        )
    };
    write_atomic(
        &out.join("config.toml"),
        toml::to_string_pretty(cfg)?.as_bytes(),
    )?;
    let tb = Arc::new(Testbed::paper());
    let mut envs: Vec<Env<B>> = (0..cfg.envs)
        .map(|k| Ok(Env::new(make(k)?, cfg.env)?))
        .collect::<Result<_>>()?;
    observer.start(start);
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
        // Each state's phase features (empty without them).
        let mut sides: Vec<Vec<f32>> = Vec::with_capacity(n);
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
            if let Some(r) = episode_range(cfg, e) {
                env.set_range(r)?;
            }
            states.push(env.reset(&sc)?);
            sides.push(side_of(cfg, env));
        }
        let base = 3 * lanes * cells;
        let per = base + vclight_core::phase_obs::side_inputs(cfg.phase_obs);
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
                let row = &mut batch[j * per..(j + 1) * per];
                norm.normalise_parts(&states[k].data, &sides[k], row);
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
                // The phase features of the next state (the one `t.state` encodes).
                let next_side = side_of(cfg, &envs[k]);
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
                        valid: vclight_core::junction::N_PHASES as u32,
                    }),
                    // The horizon truncates the episode, it does not end it: the last
                    // transition is stored as truncated, not terminal, and the target
                    // bootstraps from s' (unless `dqn.truncation` says otherwise).
                    Agent::Dqn(a) => a.replay.push(
                        &[states[k].data.as_slice(), &sides[k]].concat(),
                        actions[j],
                        t.reward as f32,
                        &[t.state.data.as_slice(), &next_side].concat(),
                        if t.done {
                            Ending::Truncated
                        } else {
                            Ending::Continues
                        },
                    ),
                }
                sides[k] = next_side;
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
                for (s, side) in states.iter().zip(&sides).take(n) {
                    norm.observe(s);
                    let mut x = vec![0.0f32; per];
                    norm.normalise_parts(&s.data, side, &mut x);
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
                    dqn_episode(a, &norm, &mut rng, &mut timing, (e0 + n, out, last_saved))?;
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
                layouts: &[],
            };
            save_all(&run, e0, &curve, &timing, &earlier, observer)?;
            last_save = Instant::now();
            last_saved = Some(e0);
        }
    }
    observer.finish();
    Ok(curve)
}

/// One episode's DQN learning: its minibatch steps (a non-finite loss stops the run,
/// [`check_loss`]; `at` = episodes done after the round, the output folder and the
/// last checkpoint), then the end-of-episode update.
pub(crate) fn dqn_episode(
    a: &mut DqnAgent,
    norm: &Normaliser,
    rng: &mut ChaCha8Rng,
    timing: &mut Timing,
    (episodes, out, last_saved): (usize, &Path, Option<usize>),
) -> Result<()> {
    for _ in 0..a.cfg.train_steps_per_episode {
        if let Some(loss) = a.train_step(norm, rng)? {
            check_loss(loss as f64, episodes, out, last_saved)?;
            timing.gradient_steps += 1;
        }
    }
    a.end_of_episode()?;
    Ok(())
}

/// Reports a round of `n` episodes that brought the run to `done` episodes and its
/// learning curve to `curve` to `observer` (the mean reward of the last 25 episodes,
/// the rate since `started`), and says whether a checkpoint is due: every
/// `checkpoint_every` episodes, at the end, and when `checkpoint_every_s` have passed
/// since `last_save`.
pub(crate) fn round_done(
    cfg: &TrainConfig,
    curve: &[CurveRow],
    (done, n): (usize, usize),
    timing: &Timing,
    (started, last_save): (Instant, Instant),
    observer: &mut dyn Observer,
) -> bool {
    let recent = &curve[curve.len().saturating_sub(25)..];
    let mean = recent.iter().map(|r| r.reward_mean).sum::<f64>() / recent.len().max(1) as f64;
    observer.progress(&Progress {
        episodes_done: done,
        episodes: cfg.episodes,
        curve,
        mean_reward_recent: mean,
        episodes_per_s: timing.episodes as f64 / started.elapsed().as_secs_f64().max(1e-9),
    });
    (done / cfg.checkpoint_every) != ((done - n) / cfg.checkpoint_every)
        || done == cfg.episodes
        || last_save.elapsed().as_secs_f64() >= cfg.checkpoint_every_s
}

/// The phase features of `env` now, when the run feeds them (else none).
fn side_of<B: Backend>(cfg: &TrainConfig, env: &Env<B>) -> Vec<f32> {
    if cfg.phase_obs {
        env.phase_features()
    } else {
        Vec::new()
    }
}

/// The detection range of episode `e` under range-randomised training (uniform over
/// `range_interval_m`, from a stream of its own per episode, so a resumed run draws the
/// same); `None` without it.
pub fn episode_range(cfg: &TrainConfig, e: usize) -> Option<f64> {
    use rand::Rng;
    let [lo, hi] = cfg.range_interval_m?;
    let mut r = ChaCha8Rng::seed_from_u64(train_seed(cfg.seed, 6, e as u64));
    Some(lo + (hi - lo) * r.random::<f64>())
}

/// What a checkpoint is made of.
pub(crate) struct Run<'a> {
    pub(crate) out: &'a Path,
    pub(crate) cfg: &'a TrainConfig,
    pub(crate) agent: &'a Agent,
    pub(crate) norm: &'a Normaliser,
    pub(crate) rng: &'a ChaCha8Rng,
    /// The scenario junctions' layouts (one, or several under a padded shared model;
    /// none: the testbed).
    pub(crate) layouts: &'a [vclight_core::layout::LayoutSignature],
}

/// Writes the learning curve, lets the observer draw it, then the checkpoint and
/// `summary.json`, each atomically.
pub(crate) fn save_all(
    run: &Run<'_>,
    episode: usize,
    curve: &[CurveRow],
    timing: &Timing,
    earlier: &Timing,
    observer: &mut dyn Observer,
) -> Result<()> {
    let Run {
        out,
        cfg,
        agent,
        norm,
        rng,
        layouts,
    } = *run;
    let mut csv = String::from(CURVE_HEADER);
    csv.push('\n');
    for r in curve {
        csv.push_str(&format!(
            "{},{},{},{},{},{},{}\n",
            r.episode, r.flow, r.heavy_share, r.reward_sum, r.reward_mean, r.decisions, r.epsilon
        ));
    }
    write_atomic(&out.join("learning_curve.csv"), csv.as_bytes())?;
    observer.saving(&Saving {
        out,
        cfg,
        episode,
        curve,
    })?;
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
        range_interval_m: cfg.range_interval_m,
        phase_obs: cfg.phase_obs,
        exit_obs: cfg.exit_obs,
        layout: (layouts.len() == 1).then(|| layouts[0].clone()),
        layouts: if layouts.len() > 1 {
            layouts.to_vec()
        } else {
            Vec::new()
        },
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
    write_atomic(
        &out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    Ok(())
}

#[cfg(test)]
mod tests;
