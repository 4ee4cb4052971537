//! `vclight evaluate` and `vclight merge`: the paper's evaluation protocol.

use crate::InputError;
use std::path::PathBuf;
use vclight_eval::{EvalConfig, GridObserver, Job, Shard};

/// Arguments of `vclight evaluate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Controllers, comma-separated: fixed, webster, actuated, max-pressure, sotl.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "fixed,webster,actuated,max-pressure"
    )]
    controller: Vec<String>,
    /// A trained model folder (from `vclight train`) to evaluate as well; repeatable.
    /// It is listed as `model:DIR`.
    #[arg(long)]
    model: Vec<PathBuf>,
    /// Evaluate only the models, no classical controller.
    #[arg(long)]
    models_only: bool,
    /// Demand levels (veh/h), comma-separated [default: 500,1000,1500,2000,2500,3000;
    /// the testbed only: a scenario's demand is its own, scaled by --scale]
    #[arg(long, value_delimiter = ',')]
    flows: Vec<f64>,
    /// Runs per flow.
    #[arg(long, default_value_t = 10)]
    runs: usize,
    /// Simulated seconds per run [default: 7200; the testbed only: a scenario runs its
    /// window, --begin to --end]
    #[arg(long)]
    duration: Option<f64>,
    /// Warm-up (s) before measuring, under the same controller [default: 1800 on the
    /// testbed, 0 on a scenario]
    #[arg(long)]
    warmup: Option<f64>,
    /// `testbed` (the paper's network) or a `.sumocfg`: any SUMO scenario, evaluated
    /// in SUMO at every light asked for (`--tls`), demand scaled by `--scale`.
    #[arg(long, default_value = "testbed")]
    scenario: String,
    /// On a scenario: the traffic lights to control (default: every controllable one).
    #[arg(long, value_delimiter = ',')]
    tls: Vec<String>,
    /// On a scenario: the sensors' range of single lights, `ID=METRES,…` (the others
    /// --range).
    #[arg(long, value_parser = vclight_core::layout::parse_ranges)]
    tls_range: Option<std::collections::BTreeMap<String, f64>>,
    #[command(flatten)]
    native: crate::cmd::netsim::SimArgs,
    /// On a scenario: begin (s; default: the file's).
    #[arg(long)]
    begin: Option<f64>,
    /// On a scenario: end (s; default: the file's).
    #[arg(long)]
    end: Option<f64>,
    /// On a scenario: the classical controllers' settings (a classical_*.toml from
    /// `tune --scenario`) [default: the testbed's for the guard]
    #[arg(long)]
    classical: Option<PathBuf>,
    /// On a scenario: demand scales, comma-separated (as SUMO's `--scale`) [default: 1]
    #[arg(long, value_delimiter = ',')]
    scale: Vec<f64>,
    /// Base seed (evaluation seeds are derived from it and disjoint from training seeds).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Detection range (m) of what the controllers see.
    #[arg(long, default_value_t = 500.0)]
    range: f64,
    /// The guard every controller runs under: comparison (minimum green 5 s, yellow
    /// 3 s, no all-red, maximum green 60 s, maximum red 120 s) or paper (minimum green
    /// 5 s, yellow 3 s, no maximum).
    #[arg(long, default_value = "comparison")]
    guard: String,
    /// Simulation backend: native or sumo.
    #[arg(long, default_value = "native")]
    backend: String,
    /// Heavy-vehicle share of the demand [default: 0.1; the testbed only: a scenario's
    /// vTypes are its own]
    #[arg(long)]
    heavy_share: Option<f64>,
    /// Degrade what controllers see like a real sensor: `position=σ,speed=σ,miss=p`
    /// (distance and speed errors in m and m/s, probability of missing a vehicle).
    #[arg(long)]
    sensor_noise: Option<String>,
    /// Output folder.
    #[arg(long, default_value = "runs/evaluate")]
    out: PathBuf,
    /// Run only slice i of N of the grid (0-based), e.g. 0/4; join with `vclight merge`.
    #[arg(long)]
    shard: Option<Shard>,
    /// Parallel workers (default: all cores).
    #[arg(long)]
    jobs: Option<usize>,
}

/// Arguments of `vclight merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// Shard output folders.
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Where to write the merged outputs (default: the first folder).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs `vclight evaluate`.
pub fn run(a: Args) -> anyhow::Result<()> {
    if a.scenario != "testbed" {
        return scenario(a);
    }
    for (given, flag) in [
        (!a.tls.is_empty(), "--tls"),
        (a.tls_range.is_some(), "--tls-range"),
        (a.native.sim.is_some(), "--sim"),
        (a.begin.is_some(), "--begin"),
        (a.end.is_some(), "--end"),
        (!a.scale.is_empty(), "--scale"),
        (a.classical.is_some(), "--classical"),
    ] {
        if given {
            return Err(InputError(format!(
                "{flag}: only with --scenario PATH (the testbed's demand is --flows, its length --duration)"
            ))
            .into());
        }
    }
    let guard = vclight_core::guard::GuardConfig::by_name(&a.guard)
        .ok_or_else(|| InputError(format!("--guard {:?}: comparison or paper", a.guard)))?;
    let mut env = EvalConfig::run_env(
        guard,
        a.range,
        a.duration.unwrap_or(7200.0),
        a.warmup.unwrap_or(1800.0),
    );
    if let Some(n) = &a.sensor_noise {
        env.sensor_noise = vclight_core::env::SensorNoise::parse(n)
            .map_err(|e| InputError(format!("--sensor-noise: {e}")))?;
    }
    let mut controllers = if a.models_only {
        Vec::new()
    } else {
        a.controller.clone()
    };
    controllers.extend(a.model.iter().map(|m| format!("model:{}", m.display())));
    let cfg = EvalConfig {
        controllers,
        flows: if a.flows.is_empty() {
            vec![500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0]
        } else {
            a.flows.clone()
        },
        runs: a.runs,
        seed: a.seed,
        backend: a.backend.clone(),
        heavy_share: a.heavy_share.unwrap_or(0.1),
        env,
        models: Default::default(),
    };
    cfg.validate()?;
    let t = std::time::Instant::now();
    evaluate(
        &cfg,
        &a.out,
        a.shard,
        vclight_eval::experiments::workers(a.jobs),
    )?;
    eprintln!(
        "evaluated {} runs in {:.1} s under the {} guard ({}); outputs in {}",
        cfg.jobs().len(),
        t.elapsed().as_secs_f64(),
        a.guard,
        guard.describe(),
        a.out.display()
    );
    Ok(())
}

/// Runs `vclight evaluate --scenario X`: controllers × scales × runs in SUMO.
fn scenario(a: Args) -> anyhow::Result<()> {
    let mut controllers = if a.models_only {
        Vec::new()
    } else {
        a.controller.clone()
    };
    controllers.extend(a.model.iter().map(|m| format!("model:{}", m.display())));
    // Testbed-only flags are refused rather than silently ignored.
    for (given, flag, why) in [
        (
            a.shard.is_some(),
            "--shard",
            "a rerun skips the runs already done",
        ),
        (
            !a.flows.is_empty(),
            "--flows",
            "the demand is the scenario's, scaled by --scale",
        ),
        (
            a.duration.is_some(),
            "--duration",
            "a scenario runs from --begin to --end",
        ),
        (
            a.heavy_share.is_some(),
            "--heavy-share",
            "the vTypes are the scenario's",
        ),
        (
            a.sensor_noise.is_some(),
            "--sensor-noise",
            "not built for scenarios yet",
        ),
    ] {
        if given {
            return Err(InputError(format!("{flag}: not on a scenario ({why})")).into());
        }
    }
    let guard = vclight_core::guard::GuardConfig::by_name(&a.guard)
        .ok_or_else(|| InputError(format!("--guard {:?}: comparison or paper", a.guard)))?;
    let cfg = vclight_eval::scenario_grid::ScenarioEvalConfig {
        scenario: a.scenario.clone().into(),
        tls: a.tls.clone(),
        begin: a.begin,
        end: a.end,
        warmup_s: a.warmup.unwrap_or(0.0),
        controllers,
        scales: if a.scale.is_empty() {
            vec![1.0]
        } else {
            a.scale.clone()
        },
        runs: a.runs,
        seed: a.seed,
        range_m: a.range,
        ranges: a.tls_range.clone().unwrap_or_default(),
        backend: a.backend.clone(),
        guard,
        classical: match &a.classical {
            Some(p) => vclight_eval::experiments::read_toml(p)?,
            None => vclight_core::controllers::ClassicalConfig::for_guard(&guard),
        },
        sim: a.native.sim.unwrap_or_default(),
    };
    cfg.validate().map_err(|e| InputError(e.to_string()))?;
    let t = std::time::Instant::now();
    let workers = vclight_eval::experiments::workers(a.jobs);
    vclight_eval::scenario_grid::evaluate_scenario(&cfg, &a.out, workers, &GridBar::default())?;
    print!("{}", std::fs::read_to_string(a.out.join("summary.md"))?);
    eprintln!(
        "evaluated {} runs in {:.1} s; outputs in {}",
        cfg.jobs().len(),
        t.elapsed().as_secs_f64(),
        a.out.display()
    );
    Ok(())
}

/// Runs the grid of `cfg` into `out` on its backend (SUMO's files under
/// `out/sumo-runs`), with a progress bar, then draws the evaluation plots.
pub fn evaluate(
    cfg: &EvalConfig,
    out: &std::path::Path,
    shard: Option<Shard>,
    workers: usize,
) -> anyhow::Result<vclight_eval::Summary> {
    let settings = vclight_train::BackendSettings {
        sumo_work_dir: Some(out.join("sumo-runs")),
    };
    let backend = |_: &Job| vclight_train::make_backend(&cfg.backend, &settings);
    let summary = vclight_eval::evaluate(
        cfg,
        out,
        shard,
        workers,
        &vclight_eval::factory,
        &backend,
        &GridBar::default(),
    )?;
    crate::plot::summary_plots(out, &summary)?;
    Ok(summary)
}

/// The progress bar of an evaluation, and the pedestrian warning for its models.
#[derive(Default)]
pub struct GridBar {
    bar: std::sync::OnceLock<indicatif::ProgressBar>,
}

impl GridObserver for GridBar {
    fn begin(&self, cfg: &EvalConfig) {
        // Each model runs its own green step (the one it was trained with).
        for c in &cfg.controllers {
            let Some(m) = c.strip_prefix("model:") else {
                continue;
            };
            let dir = std::path::Path::new(m.split_once('=').map_or(m, |(_, d)| d));
            if let Ok(p) = vclight_rl::policy::ModelPolicy::load(dir) {
                crate::warn_pedestrian(p.meta().green_s);
                if let Some(w) = p.meta().range_warning(cfg.env.range_m) {
                    eprintln!("{w}");
                }
            }
        }
    }
    fn start(&self, runs: usize) {
        let bar = indicatif::ProgressBar::new(runs as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} runs ({eta} left) {msg}",
            )
            .expect("progress template")
            .progress_chars("=> "),
        );
        let _ = self.bar.set(bar);
    }
    fn run_done(&self) {
        if let Some(b) = self.bar.get() {
            b.inc(1);
        }
    }
    fn finish(&self) {
        if let Some(b) = self.bar.get() {
            b.finish_and_clear();
        }
    }
}

/// Runs `vclight merge`.
pub fn merge(a: MergeArgs) -> anyhow::Result<()> {
    let out = a.out.clone().unwrap_or_else(|| a.dirs[0].clone());
    let summary = vclight_eval::merge(&a.dirs, &out)?;
    crate::plot::summary_plots(&out, &summary)?;
    eprintln!("merged {} folders into {}", a.dirs.len(), out.display());
    Ok(())
}
