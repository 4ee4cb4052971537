//! What a training run is: its configuration (saved as `config.toml`), the demand of
//! its episodes, its learning curve (`learning_curve.csv`) and its wall-time breakdown;
//! and where a run keeps its checkpoint.

use crate::{train_seed, Context, Error, Result};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::Path;
use vclight_core::demand::DemandConfig;
use vclight_core::env::EnvConfig;
use vclight_rl::checkpoint::Algo;
use vclight_rl::dqn::DqnConfig;
use vclight_rl::ppo::PpoConfig;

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
    /// A flow drawn uniformly from `[min_flow, max_flow]` veh/h (and a heavy share
    /// from U[0, 0.2]) every `regenerate_every` episodes: the vclight preset's
    /// 500–3000, the whole range the evaluation asks about.
    Range {
        /// Lowest flow (veh/h).
        min_flow: f64,
        /// Highest flow (veh/h).
        max_flow: f64,
    },
}

/// Everything a training run is (saved as `config.toml` beside its results).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// The preset this configuration started from (`paper` or `vclight`; see
    /// [`crate::preset`]).
    pub preset: crate::Preset,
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
    /// A trained model to start from instead of fresh weights (fine-tuning, e.g. in
    /// SUMO from a natively trained model; see [`crate::trainer::initial_agent`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub init: Option<std::path::PathBuf>,
    /// Range-randomised training: each episode's detection range drawn uniformly from
    /// `[min, max]` m (the partition recomputed for it), so one model learns across
    /// sensor ranges; `env.range_m` stays the range the model is deployed at by
    /// default. The checkpoint records the interval, and running the model outside it
    /// warns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_interval_m: Option<[f64; 2]>,
    /// Feed the networks the signal's own state beside the VCL tensor: the phase
    /// one-hot, its elapsed green and the time since each phase was served
    /// (`vclight_core::phase_obs`), joined after the flatten. Recorded in the
    /// checkpoint; evaluation and deployment compute the same features.
    #[serde(default)]
    pub phase_obs: bool,
    /// Feed a phase-scoring network the exit features after the phase features: per
    /// action, how full the lanes it sends vehicles into are
    /// (`vclight_core::phase_obs::exit_features`), so that it can see spillback, which
    /// the VCL state (the roads into the junction) cannot. Recorded in the checkpoint;
    /// evaluation computes the same. Scenarios and the phase-scoring design only.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub exit_obs: bool,
    /// Train at one traffic light of a SUMO scenario instead of the testbed
    /// ([`crate::scenario`]); left out: the testbed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scenario: Option<crate::scenario::ScenarioTraining>,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            preset: crate::Preset::Paper,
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
            dqn: DqnConfig::paper(),
            init: None,
            range_interval_m: None,
            phase_obs: false,
            exit_obs: false,
            scenario: None,
        }
    }
}

impl TrainConfig {
    /// Checks the settings.
    pub fn validate(&self) -> Result<()> {
        self.env
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
        let bad = |m: &str| Err(Error::Input(m.to_string()));
        if self.episodes == 0 {
            return bad("episodes must be at least 1");
        }
        if self.envs == 0 {
            return bad("envs must be at least 1");
        }
        if self.regenerate_every == 0 || self.checkpoint_every == 0 {
            return bad("regenerate_every and checkpoint_every must be at least 1");
        }
        let flow_ok =
            |f: f64| f.is_finite() && f > 0.0 && f <= vclight_core::demand::MAX_FLOW_VEH_H;
        if let DemandSchedule::Fixed { flow } = self.demand {
            if !flow_ok(flow) {
                return bad("demand flow must be positive and at most 20000 veh/h");
            }
        }
        if let DemandSchedule::Range { min_flow, max_flow } = self.demand {
            if !(flow_ok(min_flow) && flow_ok(max_flow) && min_flow <= max_flow) {
                return bad(
                    "demand min_flow and max_flow must be positive, at most 20000 veh/h, min_flow <= max_flow",
                );
            }
        }
        if let Some([lo, hi]) = self.range_interval_m {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(Error::Input(format!(
                    "range_interval_m [{lo}, {hi}]: the lowest range must be below the highest"
                )));
            }
            // Both ends must be ranges the partition can cut.
            for r in [lo, hi] {
                self.env
                    .partition
                    .build(r)
                    .map_err(|e| Error::Input(format!("range_interval_m: at {r} m: {e}")))?;
            }
        }
        if let Some(s) = &self.scenario {
            s.validate()?;
            s.sim.only_native(&self.backend).map_err(Error::Input)?;
            if self.range_interval_m.is_some() {
                return bad(
                    "range-randomised training (--range-min/--range-max) runs on the testbed only",
                );
            }
        }
        if self.ppo.design == vclight_rl::ppo::Design::PhaseScoring {
            if self.algo != Algo::Ppo {
                return bad("the phase-scoring design (--design phase-scoring) is PPO's only");
            }
            if self.scenario.is_none() {
                return bad(
                    "the phase-scoring design (--design phase-scoring) trains on a SUMO scenario (--scenario); the testbed's node 9 keeps the CNN",
                );
            }
        }
        if self.exit_obs && self.ppo.design != vclight_rl::ppo::Design::PhaseScoring {
            return bad(
                "the exit features (--exit-obs) are read by the phase-scoring design only (--design phase-scoring)",
            );
        }
        if !(self.checkpoint_every_s.is_finite() && self.checkpoint_every_s > 0.0) {
            return bad("checkpoint_every_s must be a positive number of seconds");
        }
        self.ppo
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
        self.dqn
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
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

/// The header of `learning_curve.csv`.
pub const CURVE_HEADER: &str = "episode,flow,heavy_share,reward_sum,reward_mean,decisions,epsilon";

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
        DemandSchedule::Range { min_flow, max_flow } => DemandConfig {
            flow_veh_h: rng.random_range(min_flow..=max_flow),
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

/// Reads `learning_curve.csv`.
pub fn read_curve(path: &Path) -> Result<Vec<CurveRow>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = std::fs::read_to_string(path).ctx(|| format!("reading {}", path.display()))?;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 7 {
            return Err(Error::Other(format!(
                "{}:{}: expected 7 columns",
                path.display(),
                i + 1
            )));
        }
        let num = |k: usize| {
            f[k].parse::<f64>().map_err(|e| {
                Error::Other(format!(
                    "{}:{} column {}: {e}",
                    path.display(),
                    i + 1,
                    k + 1
                ))
            })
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
