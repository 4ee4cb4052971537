//! The evaluation grid (controllers × flows × runs) behind `vclight evaluate` and
//! `vclight merge`: parallel runs, crash-safe per-run results, shards, summaries.
//!
//! Every run writes its result atomically to `results/<controller>_<flow>_<seed>.json`
//! (and its signal timeline to `timelines/…csv`) as soon as it finishes, so a killed
//! evaluation resumes where it stopped and shards merge by reading those files.
//! `runs.csv`, `summary.csv`, `summary.md` and the plots are rebuilt from them.
//!
//! Stale results: a result file is named by controller, flow and seed only, so an
//! output folder holds the results of one configuration. `config.toml` records it,
//! with a fingerprint of every trained model's checkpoint; rerunning into a folder
//! that already holds results refuses when anything that changes a run's result
//! differs (seed, backend, heavy share, any environment setting — range, duration,
//! warm-up, sensor noise, partition, guard, reward — or a model's checkpoint), naming
//! the differing fields. Only the grid may change (more controllers, flows or runs);
//! the summaries then cover exactly the requested grid.

use crate::plot;
use anyhow::{Context, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::controllers::{by_name, movement_flows, run_controller, Controller};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::env::{Env, EnvConfig, TimelineEntry};
use vclight_core::metrics::Metrics;
use vclight_core::testbed::Testbed;

/// Evaluation seeds have the top bit set; training seeds never do, so the two sets are
/// disjoint by construction.
pub const EVAL_SEED_BIT: u64 = 1 << 63;

/// SplitMix64: a well-mixed function of its input (seed derivation).
pub fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of run `run` at `flow` under base seed `base` (same for every controller,
/// so all controllers face the same demand).
pub fn eval_seed(base: u64, flow: f64, run: usize) -> u64 {
    mix(base ^ mix((flow as u64) << 16 ^ run as u64)) | EVAL_SEED_BIT
}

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

/// Builds a controller for a job. Trained models are plugged in by the caller.
pub type ControllerFactory<'a> = dyn Fn(&str, &Scenario) -> Result<Box<dyn Controller>> + Sync + 'a;

/// The classical controllers by name (Webster from the scenario's own demand).
pub fn classical_factory(name: &str, sc: &Scenario) -> Result<Box<dyn Controller>> {
    let horizon = sc.trips.last().map_or(3600.0, |t| t.depart_s).max(1.0);
    let flows = movement_flows(&sc.testbed, &sc.trips, horizon);
    by_name(name, Some(&flows)).map_err(|e| crate::InputError(e).into())
}

/// The name a controller spec is reported under: `model:LABEL=DIR` → `LABEL`.
pub fn display_name(spec: &str) -> String {
    match spec.strip_prefix("model:").and_then(|m| m.split_once('=')) {
        Some((label, _)) => label.to_string(),
        None => spec.to_string(),
    }
}

fn file_stem(j: &Job) -> String {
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

/// Writes `text` to `path` atomically (temporary file, then rename).
pub fn write_atomic(path: &Path, text: &[u8]) -> Result<()> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
    }
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("renaming to {}", path.display()))?;
    Ok(())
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
    let mut controller = factory(&job.controller, &sc)?;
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
pub fn evaluate(
    cfg: &EvalConfig,
    out: &Path,
    shard: Option<Shard>,
    workers: usize,
    factory: &ControllerFactory<'_>,
    backend: &(dyn Fn(&Job) -> Result<Box<dyn BackendBox>> + Sync),
) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut cfg = cfg.clone();
    for c in &cfg.controllers {
        if let Some(m) = c.strip_prefix("model:") {
            let dir = Path::new(m.split_once('=').map_or(m, |(_, d)| d));
            cfg.models.insert(c.clone(), model_fingerprint(dir)?);
            // A model that cannot run at this range is refused once, before any run.
            crate::model::ModelController::load(&display_name(c), dir)
                .map_err(|e| crate::InputError(format!("{e:#}")))?
                .check_range(cfg.env.range_m)?;
        }
    }
    let cfg = &cfg;
    if !cfg.models.is_empty() {
        crate::warn_pedestrian(cfg.env.green_s);
    }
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
    let bar = indicatif::ProgressBar::new(mine.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} runs ({eta} left) {msg}",
        )
        .expect("progress template")
        .progress_chars("=> "),
    );
    // A backend that cannot start (SUMO not installed) fails here once, not per run.
    if let Some(j) = mine.first() {
        drop(backend(j)?);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(workers.max(1))
        .build()?;
    let errors: Vec<String> = pool.install(|| {
        mine.par_iter()
            .filter_map(|j| {
                let res = backend(j).and_then(|b| b.run(cfg, j, factory));
                bar.inc(1);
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
                        let w = write_atomic(
                            &out.join("timelines").join(format!("{stem}.csv")),
                            csv.as_bytes(),
                        )
                        .and_then(|_| {
                            write_atomic(
                                &out.join("results").join(format!("{stem}.json")),
                                serde_json::to_string_pretty(&r)?.as_bytes(),
                            )
                        });
                        w.err()
                            .map(|e| format!("{} {} {}: {e:#}", j.controller, j.flow, j.run))
                    }
                    Err(e) => Some(format!(
                        "{} at {} veh/h run {}: {e:#}",
                        j.controller, j.flow, j.run
                    )),
                }
            })
            .collect()
    });
    bar.finish_and_clear();
    if !errors.is_empty() {
        anyhow::bail!("{} run(s) failed:\n{}", errors.len(), errors.join("\n"));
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
    let ck = crate::train::checkpoint_dir(dir);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&ck)
        .with_context(|| format!("reading model {}", ck.display()))?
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
        eat(&std::fs::read(f).with_context(|| format!("reading {}", f.display()))?);
    }
    Ok(format!("{h:016x}"))
}

/// Every leaf of a JSON value as `(dotted.path, value)`.
fn leaves(prefix: &str, v: &serde_json::Value, out: &mut BTreeMap<String, String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                leaves(&p, x, out);
            }
        }
        other => {
            out.insert(prefix.to_string(), other.to_string());
        }
    }
}

/// The fields that differ between two configurations, as `field: saved X, now Y`.
pub fn differing_fields<T: Serialize>(saved: &T, now: &T) -> Result<Vec<String>> {
    let (mut a, mut b) = (BTreeMap::new(), BTreeMap::new());
    leaves("", &serde_json::to_value(saved)?, &mut a);
    leaves("", &serde_json::to_value(now)?, &mut b);
    let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    Ok(keys
        .into_iter()
        .filter(|k| a.get(*k) != b.get(*k))
        .map(|k| {
            let show = |m: &BTreeMap<String, String>| m.get(k).cloned().unwrap_or("-".into());
            format!("{k}: saved {}, now {}", show(&a), show(&b))
        })
        .collect())
}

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
            crate::InputError(format!(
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
    Err(crate::InputError(format!(
        "{} holds results of another configuration ({}); its runs would be mixed into this \
         summary: use another --out, or delete its results/ to start over",
        out.display(),
        diff.join("; ")
    ))
    .into())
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

/// A backend that can run a job (type-erased so native and SUMO share the grid code).
pub trait BackendBox: Send {
    /// Runs the job.
    fn run(
        self: Box<Self>,
        cfg: &EvalConfig,
        job: &Job,
        factory: &ControllerFactory<'_>,
    ) -> Result<(RunResult, Vec<TimelineEntry>)>;
}

impl<B: Backend + Send + 'static> BackendBox for B {
    fn run(
        self: Box<Self>,
        cfg: &EvalConfig,
        job: &Job,
        factory: &ControllerFactory<'_>,
    ) -> Result<(RunResult, Vec<TimelineEntry>)> {
        run_job(cfg, job, *self, factory)
    }
}

/// Reads every run result under the given output folders (deduplicated by
/// controller, flow and seed).
pub fn read_results(dirs: &[PathBuf]) -> Result<Vec<RunResult>> {
    let mut map: BTreeMap<(String, u64, u64), RunResult> = BTreeMap::new();
    for d in dirs {
        let rd = d.join("results");
        let entries =
            std::fs::read_dir(&rd).with_context(|| format!("reading {}", rd.display()))?;
        for e in entries {
            let p = e?.path();
            if p.extension().and_then(|x| x.to_str()) != Some("json") {
                continue;
            }
            let text =
                std::fs::read_to_string(&p).with_context(|| format!("reading {}", p.display()))?;
            let r: RunResult =
                serde_json::from_str(&text).with_context(|| format!("parsing {}", p.display()))?;
            map.insert((r.controller.clone(), r.flow.to_bits(), r.seed), r);
        }
    }
    Ok(map.into_values().collect())
}

/// Mean and sample standard deviation.
pub fn mean_std(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    if xs.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let m = xs.iter().sum::<f64>() / n;
    let v = if xs.len() > 1 {
        xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    (m, v.sqrt())
}

/// Per controller × flow: mean and std of each metric.
pub type Summary = Vec<(String, f64, [(f64, f64); 6])>;

/// Summarises results, controllers in `order` (others after, by name), flows ascending.
pub fn summarise(order: &[String], results: &[RunResult]) -> Summary {
    let mut names: Vec<String> = order.to_vec();
    for r in results {
        if !names.contains(&r.controller) {
            names.push(r.controller.clone());
        }
    }
    let mut out = Vec::new();
    for c in &names {
        let mut flows: Vec<f64> = results
            .iter()
            .filter(|r| &r.controller == c)
            .map(|r| r.flow)
            .collect();
        flows.sort_by(f64::total_cmp);
        flows.dedup();
        for f in flows {
            let rs: Vec<&RunResult> = results
                .iter()
                .filter(|r| &r.controller == c && r.flow == f)
                .collect();
            let stats = std::array::from_fn(|k| {
                mean_std(&rs.iter().map(|r| r.metrics.values()[k]).collect::<Vec<_>>())
            });
            out.push((c.clone(), f, stats));
        }
    }
    out
}

/// Writes `runs.csv`, `summary.csv`, `summary.md` and the plots.
pub fn write_outputs(out: &Path, order: &[String], results: &[RunResult]) -> Result<()> {
    let summary = summarise(order, results);
    let pos = |c: &str| {
        summary
            .iter()
            .position(|(n, _, _)| n == c)
            .unwrap_or(usize::MAX)
    };
    let mut sorted: Vec<&RunResult> = results.iter().collect();
    sorted.sort_by(|a, b| {
        pos(&a.controller)
            .cmp(&pos(&b.controller))
            .then(a.flow.total_cmp(&b.flow))
            .then(a.run.cmp(&b.run))
            .then(a.seed.cmp(&b.seed))
    });
    let mut csv = format!("controller,flow,seed,{}\n", Metrics::NAMES.join(","));
    for r in &sorted {
        let vals: Vec<String> = r.metrics.values().iter().map(|v| format!("{v}")).collect();
        csv.push_str(&format!(
            "{},{},{},{}\n",
            r.controller,
            r.flow,
            r.seed,
            vals.join(",")
        ));
    }
    write_atomic(&out.join("runs.csv"), csv.as_bytes())?;
    let mut head = vec!["controller".to_string(), "flow".to_string()];
    for n in Metrics::NAMES {
        head.push(format!("{n}_mean"));
        head.push(format!("{n}_std"));
    }
    let mut s = head.join(",") + "\n";
    for (c, f, st) in &summary {
        let cells: Vec<String> = st
            .iter()
            .flat_map(|(m, d)| [format!("{m}"), format!("{d}")])
            .collect();
        s.push_str(&format!("{c},{f},{}\n", cells.join(",")));
    }
    write_atomic(&out.join("summary.csv"), s.as_bytes())?;
    write_atomic(
        &out.join("summary.md"),
        summary_markdown(&summary, results.len()).as_bytes(),
    )?;
    for (k, name) in Metrics::NAMES.iter().enumerate() {
        let series: Vec<plot::Series> = summary_series(&summary, k);
        plot::metric_vs_flow(
            &out.join("plots").join(format!("{name}.png")),
            name,
            &series,
        )?;
    }
    Ok(())
}

/// Per controller, the `(flow, mean, std)` points of metric `k`.
pub fn summary_series(summary: &Summary, k: usize) -> Vec<plot::Series> {
    let mut series: Vec<plot::Series> = Vec::new();
    for (c, f, st) in summary {
        match series.iter_mut().find(|(n, _)| n == c) {
            Some((_, pts)) => pts.push((*f, st[k].0, st[k].1)),
            None => series.push((c.clone(), vec![(*f, st[k].0, st[k].1)])),
        }
    }
    series
}

fn summary_markdown(summary: &Summary, n_runs: usize) -> String {
    let mut md = format!("# Evaluation summary\n\n{n_runs} runs; mean ± standard deviation over the runs of each cell.\n\n");
    md.push_str("| controller | flow (veh/h) | cumulative queue (veh·s) | cumulative waiting (s) | mean waiting / veh (s) | mean travel time (s) | throughput | fuel (L) |\n");
    md.push_str("|---|---|---|---|---|---|---|---|\n");
    for (c, f, st) in summary {
        let cells: Vec<String> = st.iter().map(|(m, d)| format!("{m:.1} ± {d:.1}")).collect();
        md.push_str(&format!("| {c} | {f} | {} |\n", cells.join(" | ")));
    }
    md
}

/// `vclight merge`: joins shard folders into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let results = read_results(dirs)?;
    anyhow::ensure!(!results.is_empty(), "no results found under {dirs:?}");
    let cfg_text = std::fs::read_to_string(dirs[0].join("config.toml")).ok();
    let order: Vec<String> = cfg_text
        .as_deref()
        .and_then(|t| toml::from_str::<EvalConfig>(t).ok())
        .map(|c| c.controllers.iter().map(|x| display_name(x)).collect())
        .unwrap_or_default();
    std::fs::create_dir_all(out.join("results"))?;
    for r in &results {
        let j = Job {
            controller: r.controller.clone(),
            flow: r.flow,
            run: r.run,
            seed: r.seed,
        };
        write_atomic(
            &out.join("results").join(format!("{}.json", file_stem(&j))),
            serde_json::to_string_pretty(r)?.as_bytes(),
        )?;
    }
    if let Some(t) = cfg_text {
        write_atomic(&out.join("config.toml"), t.as_bytes())?;
    }
    write_outputs(out, &order, &results)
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
        let backend = |_: &Job| -> Result<Box<dyn BackendBox>> {
            anyhow::bail!("SUMO not found: looked everywhere")
        };
        let e = evaluate(&cfg(4), tmp.path(), None, 2, &classical_factory, &backend)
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
