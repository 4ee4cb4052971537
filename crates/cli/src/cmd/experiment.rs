//! `vclight experiment compare`: the paper's comparison in one command — train the
//! learned controllers (VCL-PPO, VCL-DQN, FCL-PPO, PPO without cells), evaluate them
//! with the classical controllers on the paper's protocol, and write a report.
//!
//! Stages (`--stage train|evaluate|all`) are separate and resumable: a model whose
//! checkpoint has all its episodes is not retrained, a half-trained one resumes, and
//! finished evaluation runs are not redone. `--shard i/N` splits the evaluation stage.

use crate::cmd::train::Bar;
use crate::InputError;
use anyhow::Result;
use std::path::{Path, PathBuf};
use vclight_eval::experiments::{read_toml, slug, train_missing, workers, CompareConfig};
use vclight_eval::{self as eval, Shard};
use vclight_rl::checkpoint::Algo;

/// Arguments of `vclight experiment`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Which experiment: compare, transfer or sumo-check.
    name: String,
    /// A reduced budget that finishes in a few minutes.
    #[arg(long)]
    quick: bool,
    /// A TOML experiment configuration (as the saved experiment.toml).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Output folder [default: runs/compare, runs/transfer or runs/sumo-check, after
    /// the experiment]
    #[arg(long)]
    out: Option<PathBuf>,
    /// Use models trained elsewhere: a folder with one subfolder per method name.
    #[arg(long)]
    models: Option<PathBuf>,
    /// train, evaluate or all.
    #[arg(long, default_value = "all")]
    stage: String,
    /// Run only slice i of N of the evaluation stage.
    #[arg(long)]
    shard: Option<Shard>,
    /// Parallel evaluation workers.
    #[arg(long)]
    jobs: Option<usize>,
    /// `compare` at a traffic light of a SUMO scenario: the methods trained there,
    /// then evaluated with the classical controllers at demand × `--scale`.
    #[command(flatten)]
    scenario: crate::cmd::netsim::ScenarioArgs,
    /// `compare --scenario`: the backend the methods train and everything is evaluated
    /// on (sumo or native) [default: sumo].
    #[arg(long)]
    backend: Option<String>,
}

/// Runs the command.
pub fn run(a: Args) -> Result<()> {
    if !["train", "evaluate", "all"].contains(&a.stage.as_str()) {
        return Err(InputError(format!(
            "--stage must be train, evaluate or all, not {:?}",
            a.stage
        ))
        .into());
    }
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("runs/{}", a.name)));
    match a.name.as_str() {
        "compare" if a.scenario.scenario != "testbed" => run_scenario_compare(&a, &out),
        "compare" => run_compare(&a, &out, false),
        "sumo-check" => run_compare(&a, &out, true),
        "transfer" => crate::cmd::transfer::run(
            &out,
            a.quick,
            a.config.as_deref(),
            &a.stage,
            a.shard,
            a.jobs,
        ),
        other => Err(InputError(format!(
            "unknown experiment {other:?} (compare, transfer or sumo-check)"
        ))
        .into()),
    }
}

/// `compare`, or with `sumo` the `sumo-check`: the same evaluation of the same models and
/// controllers on the SUMO backend, into `sumo-eval/` and `report-sumo.md`.
fn run_compare(a: &Args, out: &Path, sumo: bool) -> Result<()> {
    if a.backend.is_some() {
        return Err(InputError(
            "--backend applies to `compare --scenario`; on the testbed the backend is the configuration's `backend` (`sumo-check` runs SUMO)".into(),
        )
        .into());
    }
    let mut cfg: CompareConfig = match &a.config {
        Some(p) => read_toml(p)?,
        None if a.quick => CompareConfig::quick(),
        None => CompareConfig::paper(),
    };
    if sumo {
        cfg.backend = "sumo".into();
    }
    let models_dir = save_experiment(a, out, &cfg)?;
    let t0 = std::time::Instant::now();
    if sumo {
        for m in &cfg.methods {
            let dir = models_dir.join(slug(&m.name));
            vclight_rl::checkpoint::load(&dir.join("checkpoint")).map_err(|e| {
                InputError(format!("sumo-check evaluates trained models; {}: {e} (run `experiment compare --stage train` first)", m.name))
            })?;
        }
    }
    if !sumo && a.models.is_none() && (a.stage == "train" || a.stage == "all") {
        let models: Vec<_> = cfg
            .methods
            .iter()
            .map(|m| {
                (
                    m.name.clone(),
                    m.train_config(&cfg.train),
                    models_dir.join(slug(&m.name)),
                )
            })
            .collect();
        train_missing(&models, &mut |m| eprintln!("{m}"), &mut || {
            Box::new(Bar::new(false))
        })?;
    }
    if a.stage == "train" {
        return Ok(());
    }
    let ec = cfg.eval_config(&models_dir);
    let eval_dir = out.join(if sumo { "sumo-eval" } else { "eval" });
    crate::cmd::evaluate::evaluate(&ec, &eval_dir, a.shard, workers(a.jobs))?;
    if a.shard.is_none() {
        report(
            out,
            &cfg,
            &eval_dir,
            if sumo { "report-sumo.md" } else { "report.md" },
        )?;
    }
    eprintln!(
        "compare finished in {:.1} s; report in {}",
        t0.elapsed().as_secs_f64(),
        out.join("report.md").display()
    );
    Ok(())
}

/// Writes `experiment.toml` into `out`; returns where the models go (`--models`, or
/// `out/models`).
fn save_experiment(a: &Args, out: &Path, cfg: &CompareConfig) -> Result<PathBuf> {
    std::fs::create_dir_all(out)?;
    vclight_core::fsio::write_atomic(
        &out.join("experiment.toml"),
        toml::to_string_pretty(cfg)?.as_bytes(),
    )?;
    Ok(a.models.clone().unwrap_or_else(|| out.join("models")))
}

/// `compare --scenario X`: train each method at the scenario's light (SUMO, or the
/// native simulator with `--backend native`), then
/// evaluate them with the classical controllers there; `report.md` is the table.
fn run_scenario_compare(a: &Args, out: &Path) -> Result<()> {
    let cfg: CompareConfig = match &a.config {
        Some(p) => read_toml(p)?,
        None if a.quick => CompareConfig::quick(),
        None => CompareConfig::paper(),
    };
    let sa = &a.scenario;
    let backend = a.backend.clone().unwrap_or_else(|| "sumo".into());
    if !vclight_train::backend::NAMES.contains(&backend.as_str()) {
        return Err(InputError(format!("unknown backend {backend:?} (native or sumo)")).into());
    }
    let st = vclight_train::scenario::ScenarioTraining {
        path: sa.scenario.clone().into(),
        tls: sa.tls.clone(),
        begin: sa.begin,
        end: sa.end,
        scale: [sa.scale, sa.scale],
        also: Vec::new(),
        ranges: sa.tls_range.clone().unwrap_or_default(),
        sim: sa.native.sim.unwrap_or_default(),
    };
    let models_dir = save_experiment(a, out, &cfg)?;
    let t0 = std::time::Instant::now();
    if a.models.is_none() && (a.stage == "train" || a.stage == "all") {
        let models = cfg.scenario_models(&st, &models_dir, &backend);
        train_missing(&models, &mut |m| eprintln!("{m}"), &mut || {
            Box::new(Bar::new(false))
        })?;
    }
    if a.stage == "train" {
        return Ok(());
    }
    let ec = cfg.scenario_eval_config(&st, vec![sa.scale], sa.warmup, &models_dir, &backend);
    let eval_dir = out.join("eval");
    vclight_eval::scenario_grid::evaluate_scenario(
        &ec,
        &eval_dir,
        workers(a.jobs),
        &crate::cmd::evaluate::GridBar::default(),
    )?;
    std::fs::copy(eval_dir.join("summary.md"), out.join("report.md"))?;
    eprintln!(
        "compare on {} finished in {:.1} s; report in {}",
        sa.scenario,
        t0.elapsed().as_secs_f64(),
        out.join("report.md").display()
    );
    Ok(())
}

/// Writes `report.md` (per flow: the winner of each headline metric and by how much)
/// and copies the headline plots under the paper's figure names.
pub fn report(out: &Path, cfg: &CompareConfig, eval_dir: &Path, file: &str) -> Result<()> {
    let order = cfg.order();
    let summary = eval::summarise(&order, &eval::read_results(&[eval_dir.to_path_buf()])?);
    let md = cfg.report_markdown(&summary);
    vclight_core::fsio::write_atomic(&out.join(file), md.as_bytes())?;
    let plots = out.join(if file == "report.md" {
        "plots".to_string()
    } else {
        format!("plots-{}", cfg.backend)
    });
    let dqn: Vec<String> = cfg
        .methods
        .iter()
        .filter(|m| m.algo == Algo::Dqn)
        .map(|m| m.name.clone())
        .chain(cfg.classical.iter().cloned())
        .collect();
    for (k, file, metric, keep) in [
        (
            0,
            "fig4_queue_dqn_vs_classical",
            "cumulative queue (veh·s)",
            &dqn,
        ),
        (
            0,
            "fig5_cumulative_queue",
            "cumulative queue (veh·s)",
            &order,
        ),
        (
            1,
            "fig6_cumulative_waiting",
            "cumulative waiting time (s)",
            &order,
        ),
    ] {
        let series: Vec<_> = eval::summary_series(&summary, k)
            .into_iter()
            .filter(|(n, _)| keep.contains(n))
            .collect();
        crate::plot::metric_vs_flow(&plots.join(format!("{file}.png")), metric, &series)?;
    }
    Ok(())
}
