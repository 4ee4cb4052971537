//! The evaluation grid (controllers × flows × runs) behind `vclight evaluate`: jobs,
//! seeds, shards, parallel runs and crash-safe per-run results.
//!
//! Every run writes its result atomically to `results/<controller>_<flow>_<seed>.json`
//! (and its signal timeline to `timelines/…csv`) as soon as it finishes, so a killed
//! evaluation resumes where it stopped and shards merge by reading those files.
//! `runs.csv`, `summary.csv` and `summary.md` are rebuilt from them (the plots are the
//! caller's, from the returned [`Summary`]).
//!
//! Stale results: a result file is named by controller, flow and seed only, so an
//! output folder holds the results of one configuration. `config.toml` records it,
//! with a fingerprint of every trained model's checkpoint; rerunning into a folder
//! that already holds results refuses when anything that changes a run's result
//! differs (seed, backend, heavy share, any environment setting — range, duration,
//! warm-up, sensor noise, partition, guard, reward — or a model's checkpoint), naming
//! the differing fields. Only the grid may change (more controllers, flows or runs);
//! the summaries then cover exactly the requested grid.

use crate::summary::{read_results, write_outputs, Summary};
use crate::{Context, Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::controllers::{
    by_name_with, movement_flows, run_controller, ClassicalConfig, Controller,
};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::env::{Env, EnvConfig, TimelineEntry};
use vclight_core::fsio::write_atomic;
use vclight_core::guard::GuardConfig;
use vclight_core::metrics::Metrics;
use vclight_core::testbed::Testbed;
use vclight_train::{eval_seed, BoxedBackend};

/// What an evaluation runs (saved as `config.toml` beside its results).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalConfig {
    /// Controller names (or `model:DIR` for trained models).
    pub controllers: Vec<String>,
    /// Demand levels (veh/h).
    pub flows: Vec<f64>,
    /// Runs per flow.
    pub runs: usize,
    /// Base seed.
    pub seed: u64,
    /// Backend name.
    pub backend: String,
    /// Heavy-vehicle share of the demand.
    pub heavy_share: f64,
    /// Environment (horizon = duration, warm-up, range, guard, reward).
    pub env: EnvConfig,
    /// Fingerprints of the trained models' checkpoints, by controller spec (filled in
    /// by [`evaluate`]; a retrained model makes earlier results stale).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub models: BTreeMap<String, String>,
}

impl EvalConfig {
    /// The environment of an evaluation's runs (`vclight evaluate`'s): the default
    /// partition, `guard`, sensors of range `range_m`, runs of `horizon_s` measured
    /// after `warmup_s`, no sensor noise.
    pub fn run_env(guard: GuardConfig, range_m: f64, horizon_s: f64, warmup_s: f64) -> EnvConfig {
        EnvConfig {
            guard,
            range_m,
            horizon_s,
            warmup_s,
            ..EnvConfig::default()
        }
    }

    /// Checks what the grid will run before any run starts: known classical
    /// controllers, flows within the demand's bounds, a heavy share in [0, 1], at least
    /// one run, a valid environment, and every trained model loadable at the range
    /// evaluated (its partition must exist there). Each is an [`Error::Input`] naming
    /// the flag.
    pub fn validate(&self) -> Result<()> {
        let names = vclight_core::controllers::NAMES;
        let bad = |m: String| Err(crate::Error::Input(m));
        if self.controllers.is_empty() {
            return bad("nothing to evaluate".into());
        }
        for c in &self.controllers {
            match c.strip_prefix("model:") {
                Some(m) => {
                    // Loaded once here so a bad model is refused before any run starts.
                    let dir = Path::new(m.split_once('=').map_or(m, |(_, d)| d));
                    crate::ModelController::load(&display_name(c), dir)
                        .and_then(|m| m.check_range(self.env.range_m))
                        .map_err(|e| crate::Error::Input(crate::chain(&e)))?;
                }
                None if !names.contains(&c.as_str()) => {
                    return bad(format!(
                        "unknown controller {c:?} (one of {})",
                        names.join(", ")
                    ))
                }
                None => {}
            }
        }
        let max_flow = vclight_core::demand::MAX_FLOW_VEH_H;
        let flow_ok = |f: &f64| f.is_finite() && (0.0..=max_flow).contains(f);
        if self.flows.is_empty() || !self.flows.iter().all(flow_ok) {
            return bad(format!(
                "--flows must be numbers within [0, {max_flow}] veh/h"
            ));
        }
        if !(0.0..=1.0).contains(&self.heavy_share) {
            let h = vclight_core::Num(self.heavy_share);
            return bad(format!("--heavy-share must be within [0, 1], got {h}"));
        }
        if self.runs == 0 {
            return bad("--runs must be at least 1".into());
        }
        self.env
            .validate()
            .map(drop)
            .map_err(|e| crate::Error::Input(e.to_string()))
    }
}

/// One cell of the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Controller.
    pub controller: String,
    /// Flow (veh/h).
    pub flow: f64,
    /// Run index.
    pub run: usize,
    /// Seed.
    pub seed: u64,
}

/// The result of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Controller.
    pub controller: String,
    /// Flow (veh/h).
    pub flow: f64,
    /// Seed.
    pub seed: u64,
    /// Run index.
    pub run: usize,
    /// The metrics over the measurement window.
    pub metrics: Metrics,
    /// Jam teleports over the whole run.
    pub teleports: u64,
    /// Wall time (s).
    pub wall_s: f64,
}

impl EvalConfig {
    /// The grid in a fixed order: controller, flow, run.
    pub fn jobs(&self) -> Vec<Job> {
        let mut v = Vec::new();
        for c in &self.controllers {
            for &f in &self.flows {
                for r in 0..self.runs {
                    v.push(Job {
                        controller: c.clone(),
                        flow: f,
                        run: r,
                        seed: eval_seed(self.seed, f, r),
                    });
                }
            }
        }
        v
    }
}

/// `i/N`: run only the jobs whose index is `i` modulo `N`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shard {
    /// This shard (0-based).
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let (a, b) = s
            .split_once('/')
            .ok_or_else(|| format!("shard {s:?} is not i/N"))?;
        let index: usize = a
            .trim()
            .parse()
            .map_err(|_| format!("shard index {a:?} is not a number"))?;
        let count: usize = b
            .trim()
            .parse()
            .map_err(|_| format!("shard count {b:?} is not a number"))?;
        if count == 0 || index >= count {
            return Err(format!("shard {s:?}: need 0 <= i < N"));
        }
        Ok(Shard { index, count })
    }
}

/// Builds a controller for a job under the run's guard (the classical controllers take
/// the settings tuned for it). Trained models are plugged in by the caller.
pub type ControllerFactory<'a> =
    dyn Fn(&str, &Scenario, &GuardConfig) -> Result<Box<dyn Controller>> + Sync + 'a;

/// A backend factory for the runs of the grid.
pub type BackendFactory<'a> = dyn Fn(&Job) -> Result<BoxedBackend> + Sync + 'a;

/// What an evaluation reports as it goes (the command line draws a progress bar);
/// every method does nothing by default.
pub trait GridObserver: Sync {
    /// The configuration is checked (trained models load and fit the range); `runs`
    /// is not known yet.
    fn begin(&self, _cfg: &EvalConfig) {}
    /// `runs` runs are about to start (those without a result yet).
    fn start(&self, _runs: usize) {}
    /// A run finished (or failed).
    fn run_done(&self) {}
    /// Every run finished.
    fn finish(&self) {}
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl GridObserver for Quiet {}

/// The classical controllers by name (Webster from the scenario's own demand), with
/// the settings for `guard` ([`ClassicalConfig::for_guard`]: tuned under the comparison
/// guard, SPEC §8's otherwise).
pub fn classical_factory(
    name: &str,
    sc: &Scenario,
    guard: &GuardConfig,
) -> Result<Box<dyn Controller>> {
    classical_with(name, sc, &ClassicalConfig::for_guard(guard))
}

/// The classical controller `name` with the settings `c` (Webster from the scenario's
/// own demand).
pub fn classical_with(
    name: &str,
    sc: &Scenario,
    c: &ClassicalConfig,
) -> Result<Box<dyn Controller>> {
    let horizon = sc.trips.last().map_or(3600.0, |t| t.depart_s).max(1.0);
    let flows = movement_flows(&sc.testbed, &sc.trips, horizon);
    by_name_with(name, Some(&flows), c).map_err(Error::Input)
}

/// The name a controller spec is reported under: `model:LABEL=DIR` → `LABEL`.
pub fn display_name(spec: &str) -> String {
    match spec.strip_prefix("model:").and_then(|m| m.split_once('=')) {
        Some((label, _)) => label.to_string(),
        None => spec.to_string(),
    }
}

pub(crate) fn file_stem(j: &Job) -> String {
    let safe: String = j
        .controller
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{safe}_{}_{:016x}", j.flow as u64, j.seed)
}

/// Runs one job on `backend`.
pub fn run_job<B: Backend>(
    cfg: &EvalConfig,
    job: &Job,
    backend: B,
    factory: &ControllerFactory<'_>,
) -> Result<(RunResult, Vec<TimelineEntry>)> {
    let start = std::time::Instant::now();
    let tb = Arc::new(Testbed::paper());
    let dc = DemandConfig {
        flow_veh_h: job.flow,
        duration_s: cfg.env.horizon_s,
        heavy_share: cfg.heavy_share,
        ..DemandConfig::default()
    };
    let d = generate(&tb, &dc, job.seed)?;
    let sc = Scenario {
        testbed: tb,
        trips: Arc::new(d.trips),
        seed: job.seed,
    };
    let mut controller = factory(&job.controller, &sc, &cfg.env.guard)?;
    let mut env = Env::new(backend, cfg.env)?;
    env.reset(&sc)?;
    run_controller(&mut env, controller.as_mut())?;
    let metrics = env.metrics().metrics();
    let r = RunResult {
        controller: display_name(&job.controller),
        flow: job.flow,
        seed: job.seed,
        run: job.run,
        metrics,
        teleports: env.metrics().teleports,
        wall_s: start.elapsed().as_secs_f64(),
    };
    Ok((r, env.timeline().to_vec()))
}

/// Runs the grid (or a shard of it) with `jobs` workers, skipping runs whose result
/// already exists; then rebuilds the outputs of `out`.
/// Returns the summary of the requested grid.
pub fn evaluate(
    cfg: &EvalConfig,
    out: &Path,
    shard: Option<Shard>,
    workers: usize,
    factory: &ControllerFactory<'_>,
    backend: &BackendFactory<'_>,
    observer: &dyn GridObserver,
) -> Result<Summary> {
    std::fs::create_dir_all(out).ctx(|| format!("creating {}", out.display()))?;
    let mut cfg = cfg.clone();
    for c in &cfg.controllers {
        if let Some(m) = c.strip_prefix("model:") {
            let dir = Path::new(m.split_once('=').map_or(m, |(_, d)| d));
            cfg.models.insert(c.clone(), model_fingerprint(dir)?);
            // A model that cannot run at this range is refused once, before any run.
            crate::ModelController::load(&display_name(c), dir)
                .map_err(|e| Error::Input(crate::chain(&e)))?
                .check_range(cfg.env.range_m)
                .map_err(|e| Error::Input(crate::chain(&e)))?;
        }
    }
    let cfg = &cfg;
    observer.begin(cfg);
    refuse_stale(cfg, out)?;
    write_atomic(
        &out.join("config.toml"),
        toml::to_string_pretty(cfg)?.as_bytes(),
    )?;
    let all = cfg.jobs();
    let mine: Vec<Job> = all
        .into_iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|s| i % s.count == s.index))
        .map(|(_, j)| j)
        .filter(|j| {
            !out.join("results")
                .join(format!("{}.json", file_stem(j)))
                .exists()
        })
        .collect();
    observer.start(mine.len());
    // A backend that cannot start (SUMO not installed) fails here once, not per run.
    if let Some(j) = mine.first() {
        drop(backend(j)?);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(workers.max(1))
        .build()
        .map_err(Error::other)?;
    let errors: Vec<String> = pool.install(|| {
        mine.par_iter()
            .filter_map(|j| {
                let res = backend(j).and_then(|b| run_job(cfg, j, b, factory));
                observer.run_done();
                match res {
                    Ok((r, tl)) => {
                        let stem = file_stem(j);
                        let mut csv = String::from("phase,kind,start_s,end_s\n");
                        for e in &tl {
                            csv.push_str(&format!(
                                "{},{},{},{}\n",
                                e.phase,
                                kind_name(e.kind),
                                e.start_s,
                                e.end_s
                            ));
                        }
                        let w = || -> Result<()> {
                            write_atomic(
                                &out.join("timelines").join(format!("{stem}.csv")),
                                csv.as_bytes(),
                            )?;
                            write_atomic(
                                &out.join("results").join(format!("{stem}.json")),
                                serde_json::to_string_pretty(&r)?.as_bytes(),
                            )?;
                            Ok(())
                        };
                        w().err()
                            .map(|e| format!("{} {} {}: {e}", j.controller, j.flow, j.run))
                    }
                    Err(e) => Some(format!(
                        "{} at {} veh/h run {}: {e}",
                        j.controller, j.flow, j.run
                    )),
                }
            })
            .collect()
    });
    observer.finish();
    if !errors.is_empty() {
        return Err(Error::Other(format!(
            "{} run(s) failed:\n{}",
            errors.len(),
            errors.join("\n")
        )));
    }
    // The summaries cover the requested grid (the folder may hold more of it).
    let grid: std::collections::BTreeSet<(String, u64, u64)> = cfg
        .jobs()
        .iter()
        .map(|j| (display_name(&j.controller), j.flow.to_bits(), j.seed))
        .collect();
    let results: Vec<RunResult> = read_results(&[out.to_path_buf()])?
        .into_iter()
        .filter(|r| grid.contains(&(r.controller.clone(), r.flow.to_bits(), r.seed)))
        .collect();
    let order: Vec<String> = cfg.controllers.iter().map(|c| display_name(c)).collect();
    write_outputs(out, &order, &results)
}

/// A fingerprint of a model's checkpoint (FNV-1a over its files' names and bytes).
pub fn model_fingerprint(dir: &Path) -> Result<String> {
    let ck = vclight_train::checkpoint_dir(dir);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&ck)
        .ctx(|| format!("reading model {}", ck.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x100_0000_01b3);
        }
    };
    for f in &files {
        eat(f.file_name().map_or(&[][..], |n| n.as_encoded_bytes()));
        eat(&std::fs::read(f).ctx(|| format!("reading {}", f.display()))?);
    }
    Ok(format!("{h:016x}"))
}

pub use vclight_train::setup::differing_fields;

/// Refuses to run into `out` when it holds results of a configuration that differs
/// in anything but the grid (see the module docs).
fn refuse_stale(cfg: &EvalConfig, out: &Path) -> Result<()> {
    let has_results = std::fs::read_dir(out.join("results")).is_ok_and(|mut d| {
        d.any(|e| e.is_ok_and(|e| e.path().extension().and_then(|x| x.to_str()) == Some("json")))
    });
    let path = out.join("config.toml");
    if !has_results {
        return Ok(());
    }
    let saved: EvalConfig = std::fs::read_to_string(&path)
        .ok()
        .and_then(|t| toml::from_str(&t).ok())
        .ok_or_else(|| {
            Error::Input(format!(
                "{} holds results but no readable config.toml: use another --out, or delete \
                 its results/ to start over",
                out.display()
            ))
        })?;
    // The grid may change; models only matter where both name the same one.
    let strip = |c: &EvalConfig, other: &EvalConfig| EvalConfig {
        controllers: Vec::new(),
        flows: Vec::new(),
        runs: 0,
        models: c
            .models
            .iter()
            .filter(|(k, _)| other.models.contains_key(*k))
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect(),
        ..c.clone()
    };
    let diff = differing_fields(&strip(&saved, cfg), &strip(cfg, &saved))?;
    if diff.is_empty() {
        return Ok(());
    }
    Err(Error::Input(format!(
        "{} holds results of another configuration ({}); its runs would be mixed into this \
         summary: use another --out, or delete its results/ to start over",
        out.display(),
        diff.join("; ")
    )))
}

fn kind_name(k: vclight_core::guard::IntervalKind) -> &'static str {
    use vclight_core::guard::IntervalKind::*;
    match k {
        Hold => "hold",
        Yellow => "yellow",
        AllRed => "all-red",
        Green => "green",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(runs: usize) -> EvalConfig {
        EvalConfig {
            controllers: vec!["fixed".into()],
            flows: vec![500.0],
            runs,
            seed: 0,
            backend: "native".into(),
            heavy_share: 0.1,
            env: EnvConfig {
                horizon_s: 120.0,
                ..Default::default()
            },
            models: BTreeMap::new(),
        }
    }

    /// A backend that cannot start (SUMO not installed) is reported once, not once
    /// per run of the grid.
    #[test]
    fn a_backend_that_cannot_start_is_reported_once() {
        let tmp = tempfile::tempdir().unwrap();
        let backend = |_: &Job| -> Result<BoxedBackend> {
            Err(Error::Other("SUMO not found: looked everywhere".into()))
        };
        let e = evaluate(
            &cfg(4),
            tmp.path(),
            None,
            2,
            &classical_factory,
            &backend,
            &Quiet,
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e.matches("SUMO not found").count(), 1, "{e}");
    }

    #[test]
    fn differing_fields_names_the_leaves() {
        let a = cfg(1);
        let mut b = cfg(1);
        b.env.range_m = 300.0;
        b.seed = 2;
        let d = differing_fields(&a, &b).unwrap();
        assert_eq!(
            d,
            vec![
                "env.range_m: saved 500.0, now 300.0".to_string(),
                "seed: saved 0, now 2".to_string()
            ]
        );
    }
}
