//! The paper's experiments as configurations: `compare` (and `sumo-check`, the same
//! evaluation on SUMO) — learned methods against the classical controllers — and
//! `transfer` — models trained at several detection ranges, run at the last one.
//! The command line runs them and writes their reports.

use serde::{Deserialize, Serialize};
use vclight_core::partition::{PartitionSpec, Scheme};
use vclight_rl::checkpoint::Algo;
use vclight_train::TrainConfig;

/// One learned method of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Method {
    /// Label in tables and plots.
    pub name: String,
    /// Algorithm.
    pub algo: Algo,
    /// State partition.
    pub partition: PartitionSpec,
    /// Training episodes of this method, when not `train.episodes` (e.g. a smaller
    /// budget for the DQN, whose 100 minibatches per episode make it the slowest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub episodes: Option<usize>,
}

impl Method {
    /// The training configuration of this method.
    pub fn train_config(&self, shared: &TrainConfig) -> TrainConfig {
        let mut tc = shared.clone();
        tc.algo = self.algo;
        tc.env.partition = self.partition;
        if let Some(e) = self.episodes {
            tc.episodes = e;
        }
        tc
    }
}

/// The experiment (saved as `experiment.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompareConfig {
    /// Learned methods.
    pub methods: Vec<Method>,
    /// Classical controllers.
    pub classical: Vec<String>,
    /// Training settings shared by the methods (algorithm and partition per method).
    pub train: TrainConfig,
    /// Evaluation grid.
    pub flows: Vec<f64>,
    /// Runs per flow.
    pub runs: usize,
    /// Simulated seconds per evaluation run.
    pub duration_s: f64,
    /// Warm-up (s).
    pub warmup_s: f64,
    /// Evaluation base seed.
    pub seed: u64,
    /// Backend of the evaluation.
    pub backend: String,
}

impl CompareConfig {
    /// The paper's protocol (3000 training episodes; 6 flows × 10 runs × 2 h).
    pub fn paper() -> Self {
        let vcl = PartitionSpec::default();
        Self {
            methods: vec![
                Method {
                    name: "VCL-PPO".into(),
                    algo: Algo::Ppo,
                    partition: vcl,
                    episodes: None,
                },
                Method {
                    name: "VCL-DQN".into(),
                    algo: Algo::Dqn,
                    partition: vcl,
                    episodes: None,
                },
                Method {
                    name: "FCL-PPO".into(),
                    algo: Algo::Ppo,
                    partition: PartitionSpec {
                        scheme: Scheme::Fcl,
                        ..vcl
                    },
                    episodes: None,
                },
                Method {
                    name: "PPO (no cells)".into(),
                    algo: Algo::Ppo,
                    partition: PartitionSpec {
                        scheme: Scheme::Lane,
                        ..vcl
                    },
                    episodes: None,
                },
            ],
            classical: vec![
                "fixed".into(),
                "webster".into(),
                "actuated".into(),
                "max-pressure".into(),
            ],
            train: TrainConfig::default(),
            flows: vec![500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0],
            runs: 10,
            duration_s: 7200.0,
            warmup_s: 1800.0,
            seed: 0,
            backend: "native".into(),
        }
    }

    /// A few minutes' budget: VCL-PPO only, 150 one-hour episodes, 2 flows × 2 runs of
    /// one hour.
    pub fn quick() -> Self {
        let mut c = Self::paper();
        c.methods.truncate(1);
        c.train.episodes = 150;
        c.train.checkpoint_every = 25;
        c.flows = vec![1000.0, 2000.0];
        c.runs = 2;
        c.duration_s = 3600.0;
        c.warmup_s = 900.0;
        c
    }
}

/// The folder name of a method (`VCL-PPO` → `vcl-ppo`).
pub fn slug(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect()
}

/// The transfer experiment (saved as `transfer.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransferConfig {
    /// Training settings (range and demand set per model).
    pub train: TrainConfig,
    /// Training flow of the two range models (veh/h).
    pub flow: f64,
    /// The ranges trained at (m); the last is also the deployment range.
    pub ranges: Vec<f64>,
    /// Also train the stochastic-demand model.
    pub stochastic: bool,
    /// Evaluation runs.
    pub runs: usize,
    /// Evaluation length (s).
    pub duration_s: f64,
    /// Evaluation base seed.
    pub seed: u64,
}

impl TransferConfig {
    /// The paper's settings.
    pub fn paper() -> Self {
        Self {
            train: TrainConfig::default(),
            flow: 1600.0,
            ranges: vec![300.0, 500.0],
            stochastic: true,
            runs: 10,
            duration_s: 1800.0,
            seed: 0,
        }
    }

    /// A few minutes' budget.
    pub fn quick() -> Self {
        let mut c = Self::paper();
        c.train.episodes = 100;
        c.train.checkpoint_every = 25;
        c.runs = 3;
        c
    }
}

/// The label of the model trained at `range` m (`PPO-300m`).
pub fn model_name(range: f64) -> String {
    format!("PPO-{range:.0}m")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The configurations of the README's full runs stay readable and stay the paper's
    /// protocol apart from the lines they are documented to change.
    #[test]
    fn shipped_configs_are_the_papers_but_for_their_budgets() {
        let c: CompareConfig =
            toml::from_str(include_str!("../../../configs/compare-full.toml")).unwrap();
        let mut want = CompareConfig::paper();
        want.methods[1].episodes = Some(1000);
        want.train.checkpoint_every = 100;
        assert_eq!(c, want);
        let s: CompareConfig =
            toml::from_str(include_str!("../../../configs/sumo-check.toml")).unwrap();
        assert_eq!(s, CompareConfig { runs: 2, ..want });
        let t: TransferConfig =
            toml::from_str(include_str!("../../../configs/transfer-full.toml")).unwrap();
        let mut want = TransferConfig::paper();
        want.train.episodes = 1000;
        want.train.checkpoint_every = 100;
        assert_eq!(t, want);
    }
}
