//! The paper's experiments as configurations: `compare` (and `sumo-check`, the same
//! evaluation on SUMO) — learned methods against the classical controllers — and
//! `transfer` — models trained at several detection ranges, run at the last one.
//! The command line runs them and writes their reports.

use crate::EvalConfig;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use vclight_core::env::EnvConfig;
use vclight_core::guard::GuardConfig;
use vclight_core::partition::{PartitionSpec, Scheme};
use vclight_rl::checkpoint::Algo;
use vclight_train::{DemandSchedule, Preset, TrainConfig};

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
    /// A preset this method trains with instead of the shared settings' (which then
    /// give only the run's seed, environments, backend, checkpointing, horizon and
    /// range); its episodes are the preset's unless `episodes` says otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<Preset>,
}

impl Method {
    /// The training configuration of this method.
    pub fn train_config(&self, shared: &TrainConfig) -> TrainConfig {
        let mut tc = match self.preset {
            None => shared.clone(),
            Some(p) => {
                let mut tc = TrainConfig::for_preset(p);
                tc.seed = shared.seed;
                tc.envs = shared.envs;
                tc.backend = shared.backend.clone();
                tc.checkpoint_every = shared.checkpoint_every;
                tc.checkpoint_every_s = shared.checkpoint_every_s;
                tc.env.horizon_s = shared.env.horizon_s;
                tc.env.range_m = shared.env.range_m;
                tc
            }
        };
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
    /// The guard every controller, learned or classical, is evaluated under
    /// (experiment files saved before it existed get the comparison guard).
    #[serde(default = "GuardConfig::comparison")]
    pub guard: GuardConfig,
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
                    preset: None,
                },
                Method {
                    name: "VCL-PPO (vclight)".into(),
                    algo: Algo::Ppo,
                    partition: vcl,
                    episodes: None,
                    preset: Some(Preset::Vclight),
                },
                Method {
                    name: "VCL-DQN".into(),
                    algo: Algo::Dqn,
                    partition: vcl,
                    episodes: None,
                    preset: None,
                },
                Method {
                    name: "FCL-PPO".into(),
                    algo: Algo::Ppo,
                    partition: PartitionSpec {
                        scheme: Scheme::Fcl,
                        ..vcl
                    },
                    episodes: None,
                    preset: None,
                },
                Method {
                    name: "PPO (no cells)".into(),
                    algo: Algo::Ppo,
                    partition: PartitionSpec {
                        scheme: Scheme::Lane,
                        ..vcl
                    },
                    episodes: None,
                    preset: None,
                },
            ],
            classical: vec![
                "fixed".into(),
                "webster".into(),
                "actuated".into(),
                "max-pressure".into(),
            ],
            train: TrainConfig::for_preset(Preset::Paper),
            flows: vec![500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0],
            runs: 10,
            duration_s: 7200.0,
            warmup_s: 1800.0,
            seed: 0,
            backend: "native".into(),
            guard: GuardConfig::comparison(),
        }
    }

    /// A few minutes' budget: VCL-PPO with the paper's preset and with vclight's, 150
    /// one-hour episodes each, 2 flows × 2 runs of one hour.
    pub fn quick() -> Self {
        let mut c = Self::paper();
        c.methods.truncate(2);
        c.methods[1].episodes = Some(150);
        c.train.episodes = 150;
        c.train.checkpoint_every = 25;
        c.flows = vec![1000.0, 2000.0];
        c.runs = 2;
        c.duration_s = 3600.0;
        c.warmup_s = 900.0;
        c
    }
}

impl CompareConfig {
    /// The comparison at a traffic light of a SUMO scenario (`st`): each method's
    /// training run there on `backend` (`sumo` or `native`), with its model folder
    /// under `models_dir`.
    pub fn scenario_models(
        &self,
        st: &vclight_train::scenario::ScenarioTraining,
        models_dir: &Path,
        backend: &str,
    ) -> Vec<(String, TrainConfig, PathBuf)> {
        self.methods
            .iter()
            .map(|m| {
                let mut tc = m.train_config(&self.train);
                tc.scenario = Some(st.clone());
                tc.backend = backend.into();
                (m.name.clone(), tc, models_dir.join(slug(&m.name)))
            })
            .collect()
    }

    /// The evaluation there: the classical controllers and the methods' models at the
    /// scenario's light, at each demand scale, the experiment's runs and seed, on
    /// `backend`.
    pub fn scenario_eval_config(
        &self,
        st: &vclight_train::scenario::ScenarioTraining,
        scales: Vec<f64>,
        warmup_s: f64,
        models_dir: &Path,
        backend: &str,
    ) -> crate::scenario_grid::ScenarioEvalConfig {
        let mut controllers = self.classical.clone();
        for m in &self.methods {
            controllers.push(format!(
                "model:{}={}",
                m.name,
                models_dir.join(slug(&m.name)).display()
            ));
        }
        crate::scenario_grid::ScenarioEvalConfig {
            scenario: st.path.clone(),
            tls: st.tls.clone(),
            begin: st.begin,
            end: st.end,
            warmup_s,
            controllers,
            scales,
            runs: self.runs,
            seed: self.seed,
            range_m: self.train.env.range_m,
            ranges: st.ranges.clone(),
            backend: backend.into(),
            guard: self.guard,
            classical: vclight_core::controllers::ClassicalConfig::for_guard(&self.guard),
            sim: st.sim,
        }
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
    /// The range study ([`crate::range_study`]): a model trained at each of these
    /// ranges, and every model run at each (empty: the paper's study only).
    #[serde(default)]
    pub study_ranges: Vec<f64>,
    /// The study's flows (veh/h). With a study, every model trains on the preset's
    /// demand schedule (the study asks about several flows), not at `flow`.
    #[serde(default)]
    pub study_flows: Vec<f64>,
    /// Also train a range-randomised model over `[min, max]` m for the study.
    #[serde(default)]
    pub randomised: Option<[f64; 2]>,
    /// The study's warm-up (s; the paper's study has none).
    #[serde(default)]
    pub warmup_s: f64,
    /// The study's training seeds: every study model is trained once per seed, and its
    /// figures are the mean over them (a gap of a few per cent is below the spread
    /// between training runs of one seed). Empty: `train.seed` alone. The first seed's
    /// model keeps the bare label (`PPO-250m`), the others gain `-s<seed>`.
    #[serde(default)]
    pub train_seeds: Vec<u64>,
    /// The range-randomised model's episodes (default: `train.episodes`): one model
    /// learning every range may be given what the per-range models get together.
    #[serde(default)]
    pub randomised_episodes: Option<usize>,
}

impl TransferConfig {
    /// The paper's settings.
    pub fn paper() -> Self {
        Self {
            train: TrainConfig::for_preset(Preset::Paper),
            flow: 1600.0,
            ranges: vec![300.0, 500.0],
            stochastic: true,
            runs: 10,
            duration_s: 1800.0,
            seed: 0,
            study_ranges: Vec::new(),
            study_flows: Vec::new(),
            randomised: None,
            warmup_s: 0.0,
            train_seeds: Vec::new(),
            randomised_episodes: None,
        }
    }

    /// The range study (issue 21's protocol) on the vclight preset with the physical
    /// (range-aware) state and no phase features: models at 150, 250, 300, 400, 500 and
    /// 600 m and one randomised over 150–600 m (given 1600 episodes, what the per-range
    /// models at 150, 250, 400 and 600 m get together), each trained with seeds 0 and 1;
    /// each run at 150, 250, 400, 500 and 600 m, at 1000, 1600 and 2500 veh/h, 2 h with
    /// 30 min warm-up, 10 runs, seeds from 10 000 (the evaluation seeds, disjoint from
    /// every training seed).
    pub fn ranges() -> Self {
        let mut train = TrainConfig::for_preset(Preset::Vclight);
        train.env.partition.features = vclight_core::state::Features::Physical;
        // The study isolates the state's features: measured without the phase ones.
        train.phase_obs = false;
        Self {
            train,
            flow: 1600.0,
            ranges: vec![300.0, 500.0],
            stochastic: false,
            runs: 10,
            duration_s: 7200.0,
            seed: 10_000,
            study_ranges: vec![150.0, 250.0, 400.0, 500.0, 600.0],
            study_flows: vec![1000.0, 1600.0, 2500.0],
            randomised: Some([150.0, 600.0]),
            warmup_s: 1800.0,
            train_seeds: vec![0, 1],
            randomised_episodes: Some(1600),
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

/// Where the transfer experiment in `out` keeps the model labelled `name`.
pub fn model_dir(out: &Path, name: &str) -> PathBuf {
    out.join("models").join(name.to_lowercase())
}

/// The label of the model trained at `range` m (`PPO-300m`).
pub fn model_name(range: f64) -> String {
    format!("PPO-{range:.0}m")
}

/// The label of study model `name` trained with its `k`-th training seed `seed`: the
/// first keeps `name`, the others are `name-s<seed>` (`PPO-250m-s1`).
pub fn seed_label(name: &str, k: usize, seed: u64) -> String {
    if k == 0 {
        name.to_string()
    } else {
        format!("{name}-s{seed}")
    }
}

impl TransferConfig {
    /// The study's training seeds (`train_seeds`, or `train.seed` alone).
    pub fn seeds(&self) -> Vec<u64> {
        if self.train_seeds.is_empty() {
            vec![self.train.seed]
        } else {
            self.train_seeds.clone()
        }
    }

    /// The labels of study model `name`, one per training seed (the first is `name`).
    pub fn seed_labels(&self, name: &str) -> Vec<String> {
        let seeds = self.seeds();
        seeds
            .iter()
            .enumerate()
            .map(|(k, &s)| seed_label(name, k, s))
            .collect()
    }

    /// The models to train, by label: one PPO per range at the fixed flow (with a
    /// study: per range and training seed, and the randomised one per seed), and the
    /// stochastic-demand one at the deployment range when asked for.
    pub fn models(&self) -> Vec<(String, TrainConfig)> {
        let cfg = self;
        let deploy = *cfg.ranges.last().expect("a range");
        let mut models: Vec<(String, TrainConfig)> = Vec::new();
        let mut ranges = cfg.ranges.clone();
        ranges.extend(cfg.study_ranges.iter().filter(|r| !cfg.ranges.contains(r)));
        for r in ranges {
            let mut tc = cfg.train.clone();
            tc.algo = vclight_rl::checkpoint::Algo::Ppo;
            tc.env.range_m = r;
            if !cfg.has_study() {
                tc.demand = DemandSchedule::Fixed { flow: cfg.flow };
            }
            models.push((model_name(r), tc));
        }
        if let Some(iv) = cfg.randomised {
            let mut tc = cfg.train.clone();
            tc.algo = vclight_rl::checkpoint::Algo::Ppo;
            tc.env.range_m = deploy;
            tc.range_interval_m = Some(iv);
            if let Some(e) = cfg.randomised_episodes {
                tc.episodes = e;
            }
            models.push((crate::range_study::randomised_name(iv), tc));
        }
        if cfg.has_study() {
            // Every range model and the randomised one, once per training seed.
            let seeds = cfg.seeds();
            models = models
                .into_iter()
                .flat_map(|(name, tc)| {
                    seeds.iter().enumerate().map(move |(k, &seed)| {
                        (
                            seed_label(&name, k, seed),
                            TrainConfig { seed, ..tc.clone() },
                        )
                    })
                })
                .collect();
        }
        if cfg.stochastic {
            let mut tc = cfg.train.clone();
            tc.env.range_m = deploy;
            tc.demand = DemandSchedule::Stochastic;
            models.push(("PPO-stochastic".into(), tc));
        }
        models
    }

    /// The evaluation at the deployment range (the last range): fixed time and every
    /// range model unchanged, with the models under `out/models/`.
    pub fn eval_config(&self, out: &Path) -> EvalConfig {
        let cfg = self;
        let deploy = *cfg.ranges.last().expect("a range");
        // Deployment at the last range: every range model unchanged, and fixed time.
        let mut controllers = vec!["fixed".to_string()];
        for &r in &cfg.ranges {
            let label = if r == deploy {
                model_name(r)
            } else {
                crate::range_study::run_at(&model_name(r), deploy)
            };
            controllers.push(format!(
                "model:{label}={}",
                model_dir(out, &model_name(r)).display()
            ));
        }
        EvalConfig {
            controllers,
            flows: vec![cfg.flow],
            runs: cfg.runs,
            seed: cfg.seed,
            backend: "native".into(),
            heavy_share: 0.1,
            env: EnvConfig {
                range_m: deploy,
                horizon_s: cfg.duration_s,
                warmup_s: cfg.warmup_s,
                ..cfg.train.env
            },
            models: Default::default(),
        }
    }
}

impl TransferConfig {
    /// The paper's transfer table (Fig. 9's data) from the evaluation's summary at the
    /// deployment range; the plot is `plots/fig9_transfer_queue.png`.
    pub fn report_markdown(&self, summary: &crate::Summary) -> String {
        let deploy = *self.ranges.last().expect("a range");
        let mut md = format!(
            "# Transfer across detection ranges\n\nTrained at {:?} m ({} episodes each, {}); all run at {deploy:.0} m, {} veh/h, {} s, {} runs. Mean ± std.\n\n| controller | cumulative queue (veh·s) | cumulative waiting (s) | mean waiting / veh (s) | throughput |\n|---|---|---|---|---|\n",
            self.ranges,
            self.train.episodes,
            if self.has_study() {
                "the preset's demand schedule".to_string()
            } else {
                format!("{} veh/h", self.flow)
            },
            self.flow,
            self.duration_s,
            self.runs
        );
        for (c, _, st) in summary {
            md.push_str(&format!(
                "| {c} | {:.0} ± {:.0} | {:.0} ± {:.0} | {:.1} ± {:.1} | {:.0} ± {:.0} |\n",
                st[0].0, st[0].1, st[1].0, st[1].1, st[2].0, st[2].1, st[4].0, st[4].1
            ));
        }
        md.push_str("\nPlots: `plots/fig7_learning_curve_500m.png`, `plots/fig8_learning_curve_300m.png` (both in `plots/fig7_fig8_learning_curves.png`), `plots/fig9_transfer_queue.png` (x: controller index in the table), `plots/fig10_stochastic_learning_curve.png`.\n");
        md
    }
}

impl CompareConfig {
    /// The controllers of the report, in its order: the classical ones, then the
    /// methods.
    pub fn order(&self) -> Vec<String> {
        let mut order: Vec<String> = self.classical.clone();
        order.extend(self.methods.iter().map(|m| m.name.clone()));
        order
    }

    /// The comparison report (`report.md`) from the evaluation's summary: per flow and
    /// headline metric, every controller, the best, and each method against fixed time
    /// and against the best classical controller.
    pub fn report_markdown(&self, summary: &crate::Summary) -> String {
        let cfg = self;
        let order = cfg.order();
        let mut md = String::from("# Comparison of signal controllers\n\n");
        md.push_str(&format!(
            "Testbed of the paper, {} backend; {} flows × {} runs × {} s ({} s warm-up). Mean ± std over runs. Every controller, learned or classical, under one guard: {}.\n\nTraining budgets (1-hour episodes, native backend): {}.\n\n",
            cfg.backend,
            cfg.flows.len(),
            cfg.runs,
            cfg.duration_s,
            cfg.warmup_s,
            cfg.guard.describe(),
            cfg.methods
                .iter()
                .map(|m| format!("{} {}", m.name, m.train_config(&cfg.train).episodes))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        for (k, title) in [
            (0usize, "Cumulative queue (veh·s)"),
            (1, "Cumulative waiting time (s)"),
        ] {
            md.push_str(&format!("## {title}\n\n| flow | "));
            md.push_str(&order.join(" | "));
            md.push_str(" | best |");
            for m in &cfg.methods {
                md.push_str(&format!(
                    " {} vs fixed | {} vs best classical |",
                    m.name, m.name
                ));
            }
            md.push_str("\n|---|");
            md.push_str(&"---|".repeat(order.len() + 1 + 2 * cfg.methods.len()));
            md.push('\n');
            let methods: Vec<String> = cfg.methods.iter().map(|m| m.name.clone()).collect();
            let pct = |x: Option<f64>| x.map_or("–".to_string(), |p| format!("{p:+.1} %"));
            for row in crate::compare(summary, &order, &cfg.classical, &methods, &cfg.flows, k) {
                md.push_str(&format!("| {} |", row.flow));
                for c in &row.cells {
                    match c {
                        Some((m, s)) => md.push_str(&format!(" {m:.0} ± {s:.0} |")),
                        None => md.push_str(" – |"),
                    }
                }
                md.push_str(&format!(" {} |", row.best.as_deref().unwrap_or("–")));
                for (f, b) in row.vs_fixed.iter().zip(&row.vs_best_classical) {
                    let b = b
                        .as_ref()
                        .map_or("–".into(), |(p, n)| format!("{} ({n})", pct(Some(*p))));
                    md.push_str(&format!(" {} | {b} |", pct(*f)));
                }
                md.push('\n');
            }
            md.push('\n');
        }
        md.push_str("Plots (the paper's figures): `fig4_queue_dqn_vs_classical.png` (VCL-DQN against the classical controllers), `fig5_cumulative_queue.png` and `fig6_cumulative_waiting.png` (every method), in the plots folder beside this report; every metric under the evaluation folder's `plots/`.\n\n");
        md.push_str(&format!(
            "All metrics: `eval/summary.csv`, every run: `eval/runs.csv` (columns {}).\n",
            vclight_core::metrics::Metrics::NAMES.join(", ")
        ));
        md
    }

    /// The evaluation of the classical controllers and the methods' models (under
    /// `models_dir`, one folder per [`slug`]) on the experiment's grid.
    pub fn eval_config(&self, models_dir: &Path) -> EvalConfig {
        let cfg = self;
        let mut controllers = cfg.classical.clone();
        for m in &cfg.methods {
            controllers.push(format!(
                "model:{}={}",
                m.name,
                models_dir.join(slug(&m.name)).display()
            ));
        }
        EvalConfig {
            controllers,
            flows: cfg.flows.clone(),
            runs: cfg.runs,
            seed: cfg.seed,
            backend: cfg.backend.clone(),
            heavy_share: 0.1,
            env: EnvConfig {
                horizon_s: cfg.duration_s,
                warmup_s: cfg.warmup_s,
                guard: cfg.guard,
                ..cfg.train.env
            },
            models: Default::default(),
        }
    }
}

/// Episodes done by the model in `dir` (a training output folder; 0 without a
/// readable checkpoint): a model with all its episodes is not retrained, one with
/// fewer resumes.
pub fn episodes_done(dir: &Path) -> usize {
    vclight_rl::checkpoint::load(&dir.join("checkpoint"))
        .map(|(_, meta)| meta.episode)
        .unwrap_or(0)
}

/// Trains, on the native backend, each model of `models` (name, configuration,
/// output folder) that its folder does not already hold with all its episodes; a
/// half-trained one resumes. `notice` hears what is done, `observer` makes each
/// training run's observer (a progress bar, say).
pub fn train_missing(
    models: &[(String, TrainConfig, PathBuf)],
    notice: &mut dyn FnMut(&str),
    observer: &mut dyn FnMut() -> Box<dyn vclight_train::Observer>,
) -> crate::Result<()> {
    for (name, tc, dir) in models {
        let done = episodes_done(dir);
        if done >= tc.episodes {
            notice(&format!("{name}: already trained ({done} episodes)"));
            continue;
        }
        let resuming = if done > 0 {
            format!(", resuming at {done}")
        } else {
            String::new()
        };
        notice(&format!(
            "training {name} ({} episodes{resuming})",
            tc.episodes
        ));
        let trained = if tc.scenario.is_some() {
            vclight_train::scenario::train_scenario(tc, dir, done > 0, observer().as_mut())
        } else {
            vclight_train::Trainer::new(tc, dir).resume(done > 0).run(
                &|_| Ok(vclight_sim::NativeBackend::default()),
                observer().as_mut(),
            )
        };
        trained.map_err(|e| e.context(format!("training {name}")))?;
    }
    Ok(())
}

/// A TOML configuration file read into `T`; an unreadable or malformed file is an
/// [`crate::Error::Input`] naming it.
pub fn read_toml<T: serde::de::DeserializeOwned>(p: &Path) -> crate::Result<T> {
    let bad = |e: &dyn std::fmt::Display| crate::Error::Input(format!("{}: {e}", p.display()));
    let t = std::fs::read_to_string(p).map_err(|e| bad(&e))?;
    toml::from_str(&t).map_err(|e| bad(&e))
}

/// The evaluation workers: `jobs` when given, else every core.
pub fn workers(jobs: Option<usize>) -> usize {
    jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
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
        want.methods[2].episodes = Some(1000);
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
        let r: TransferConfig =
            toml::from_str(include_str!("../../../configs/transfer-ranges.toml")).unwrap();
        assert_eq!(r, TransferConfig::ranges());
    }

    /// The range study trains a model per range (the paper's and the study's, once
    /// each) on the preset's schedule, and the randomised one over its interval.
    #[test]
    fn the_range_study_trains_one_model_per_range_and_a_randomised_one() {
        let cfg = TransferConfig::ranges();
        let models = cfg.models();
        let names: Vec<&str> = models.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "PPO-300m",
                "PPO-300m-s1",
                "PPO-500m",
                "PPO-500m-s1",
                "PPO-150m",
                "PPO-150m-s1",
                "PPO-250m",
                "PPO-250m-s1",
                "PPO-400m",
                "PPO-400m-s1",
                "PPO-600m",
                "PPO-600m-s1",
                "PPO-150-600m",
                "PPO-150-600m-s1"
            ]
        );
        assert!(models.iter().all(|(_, tc)| tc.demand == cfg.train.demand));
        let seeds: Vec<u64> = models.iter().map(|(_, tc)| tc.seed).collect();
        assert_eq!(seeds, [0, 1].repeat(7));
        assert_eq!(models[12].1.range_interval_m, Some([150.0, 600.0]));
        // The randomised model gets its own budget, the per-range ones the preset's.
        assert_eq!((models[12].1.episodes, models[11].1.episodes), (1600, 400));
        assert!(models.iter().all(|(_, tc)| tc.validate().is_ok()));
        let evals = cfg.study_eval_configs(Path::new("out"));
        assert_eq!(evals.len(), 5);
        let (d, dir, ec) = &evals[0];
        assert_eq!((*d, ec.env.range_m), (150.0, 150.0));
        assert!(dir.ends_with("eval/range-150m"));
        // fixed, the two seeds of the 150 m model and of each of the three visitors.
        assert_eq!(ec.controllers.len(), 9, "{:?}", ec.controllers);
        assert!(ec.controllers[2].starts_with("model:PPO-150m-s1="));
        assert!(ec.controllers[3].starts_with("model:PPO-300m at 150m="));
        assert!(ec.controllers[4].starts_with("model:PPO-300m-s1 at 150m="));
        // At 500 m the paper's 500 m model is the reference, not a visitor.
        assert_eq!(evals[3].2.controllers.len(), 7);
        // The paper's study is unchanged: fixed 1600 veh/h, no randomised model.
        let paper = TransferConfig::paper().models();
        assert!(paper.iter().all(
            |(_, tc)| tc.demand == DemandSchedule::Fixed { flow: 1600.0 }
                || tc.demand == DemandSchedule::Stochastic
        ));
        assert_eq!(paper.len(), 3);
    }
}
