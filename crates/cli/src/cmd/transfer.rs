//! `vclight experiment transfer`: the paper's cross-range study (§5).
//!
//! Trains VCL-PPO at 300 m and at 500 m (n = 10, fixed 1600 veh/h), runs at 500 m the
//! 300 m-trained model unchanged (the partition is recomputed for 500 m with its n and
//! l1), the 500 m-trained model and fixed-time control, at 1600 veh/h for 1800 s; also
//! trains under the paper's stochastic demand (400·U{3..5} for 30 episodes, then
//! 400·U{2..7}). Outputs: the learning curves (Figs. 7, 8, 10), the comparison table and
//! plot (Fig. 9), `report.md`.

use crate::cmd::train::Bar;
use crate::{plot, InputError};
use anyhow::Result;
use std::path::Path;
use vclight_eval::experiments::{
    model_dir, model_name, read_toml, train_missing, workers, TransferConfig,
};
use vclight_eval::{self as eval, range_study, Shard};
use vclight_train::read_curve;

/// Runs the experiment; `shard` runs only that slice of the evaluation (no report),
/// `jobs` sets the evaluation workers (default: the cores).
pub fn run(
    out: &Path,
    quick: bool,
    config: Option<&Path>,
    stage: &str,
    shard: Option<Shard>,
    jobs: Option<usize>,
) -> Result<()> {
    let cfg = match config {
        Some(p) => read_toml(p)?,
        None if quick => TransferConfig::quick(),
        None => TransferConfig::paper(),
    };
    anyhow::ensure!(
        !cfg.ranges.is_empty(),
        InputError("ranges must not be empty".into())
    );
    std::fs::create_dir_all(out)?;
    vclight_core::fsio::write_atomic(
        &out.join("transfer.toml"),
        toml::to_string_pretty(&cfg)?.as_bytes(),
    )?;
    let models = cfg.models();
    if stage == "train" || stage == "all" {
        let models: Vec<_> = models
            .into_iter()
            .map(|(name, tc)| {
                let dir = model_dir(out, &name);
                (name, tc, dir)
            })
            .collect();
        train_missing(&models, &mut |m| eprintln!("{m}"), &mut || {
            Box::new(Bar::new(false))
        })?;
    }
    if stage == "train" {
        return Ok(());
    }
    // Learning curves: per range (Figs. 7–8) and under stochastic demand (Fig. 10).
    let ma = |name: &str| -> Result<plot::Series> {
        let rows = read_curve(&model_dir(out, name).join("learning_curve.csv"))?;
        let means: Vec<f64> = rows.iter().map(|r| r.reward_mean).collect();
        let pts = vclight_train::moving_average(&means, 25)
            .into_iter()
            .enumerate()
            .map(|(i, m)| (i as f64, m, 0.0))
            .collect();
        Ok((format!("{name} (moving average 25)"), pts))
    };
    let ranges: Vec<plot::Series> = cfg
        .ranges
        .iter()
        .map(|&r| ma(&model_name(r)))
        .collect::<Result<_>>()?;
    plot::lines(
        &out.join("plots/fig7_fig8_learning_curves.png"),
        "learning curves by detection range",
        "episode",
        "mean reward per decision",
        &ranges,
        false,
    )?;
    // One figure per range as the paper has them: Fig. 7 at 500 m, Fig. 8 at 300 m.
    for (&r, series) in cfg.ranges.iter().zip(&ranges) {
        let fig = if r == 500.0 {
            "fig7_"
        } else if r == 300.0 {
            "fig8_"
        } else {
            ""
        };
        plot::lines(
            &out.join(format!("plots/{fig}learning_curve_{r:.0}m.png")),
            &format!("learning curve, detection range {r:.0} m"),
            "episode",
            "mean reward per decision",
            std::slice::from_ref(series),
            false,
        )?;
    }
    if cfg.stochastic {
        plot::lines(
            &out.join("plots/fig10_stochastic_learning_curve.png"),
            "learning curve under stochastic demand",
            "episode",
            "mean reward per decision",
            &[ma("PPO-stochastic")?],
            false,
        )?;
    }
    let ec = cfg.eval_config(out);
    let eval_dir = out.join("eval");
    crate::cmd::evaluate::evaluate(&ec, &eval_dir, shard, workers(jobs))?;
    if shard.is_some() {
        eprintln!("shard done; `vclight merge` the shards' eval folders, then run without --shard for the report");
        return Ok(());
    }
    let summary = eval::summarise_eval(&ec, &eval_dir)?;
    let mut md = cfg.report_markdown(&summary);
    let bars: Vec<plot::Series> = (summary.iter().enumerate())
        .map(|(i, (c, _, st))| (c.clone(), vec![(i as f64, st[0].0, st[0].1)]))
        .collect();
    plot::lines(
        &out.join("plots/fig9_transfer_queue.png"),
        "cumulative queue at the deployment range",
        "controller (table order)",
        "cumulative queue (veh·s)",
        &bars,
        true,
    )?;
    // The range study: every model at every study range, gaps to the per-range model.
    let mut rows = Vec::new();
    for (d, dir, ec) in cfg.study_eval_configs(out) {
        crate::cmd::evaluate::evaluate(&ec, &dir, None, workers(jobs))?;
        rows.extend(cfg.gap_rows(d, &eval::summarise_eval(&ec, &dir)?));
    }
    if cfg.has_study() {
        md.push_str(&range_study::study_markdown(&cfg, &rows));
        let series = range_study::gap_series(&cfg, &rows);
        let title = "gap to the per-range model (cumulative waiting)";
        plot::lines(
            &out.join("plots/range_gap.png"),
            title,
            "detection range (m)",
            "gap (%)",
            &series,
            true,
        )?;
    }
    vclight_core::fsio::write_atomic(&out.join("report.md"), md.as_bytes())?;
    eprintln!("transfer report in {}", out.join("report.md").display());
    Ok(())
}
