//! `vclight tune --scenario`: a classical controller's settings searched on a SUMO
//! scenario (issue 19's "the classical controllers tuned"), so a learned controller
//! there is compared with the best version of each, not with the testbed's.
//!
//! Every candidate of the grid ([`crate::tune::candidates`], over the evaluation's
//! base settings) runs at each demand scale on each seed through the scenario
//! evaluation's own run ([`crate::scenario_grid::run_job`]: same guard, same lights,
//! same window). Seeds are SUMO seeds 0–999, training seeds: an evaluation's start at
//! 10 000. The score is the mean delay (NETWORKS §4) relative to the best candidate's
//! at each scale, averaged over the scales ([`crate::tune::rank`]). The winner's
//! settings are written as a configuration `evaluate --scenario --classical FILE`
//! takes.

use crate::scenario_grid::{run_job, ScenarioEvalConfig, ScenarioJob};
use crate::tune::{candidates, rank, Axis, MAX_TUNE_SEED};
use crate::{Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;
use vclight_core::controllers::ClassicalConfig;
use vclight_core::fsio::write_atomic;

/// What a search on a scenario runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioTuneConfig {
    /// The scenario, lights, window, scales, guard and base settings (its
    /// `controllers`, `runs` and `seed` are not used).
    pub base: ScenarioEvalConfig,
    /// actuated, max-pressure or sotl.
    pub controller: String,
    /// SUMO seeds (≤ [`MAX_TUNE_SEED`]).
    pub seeds: Vec<u64>,
    /// The grid.
    pub grid: Vec<Axis>,
}

/// One candidate's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioTuneRow {
    /// 1 for the best.
    pub rank: usize,
    /// Its settings, one per axis.
    pub values: Vec<f64>,
    /// Mean delay relative to the best at each scale, averaged (1 = best everywhere).
    pub score: f64,
    /// Mean delay per scale (s), over the seeds.
    pub delay_by_scale: Vec<f64>,
    /// Teleports over all its runs.
    pub teleports: f64,
}

/// The ranked search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioTuneTable {
    /// What was run.
    pub config: ScenarioTuneConfig,
    /// Every candidate, best first.
    pub rows: Vec<ScenarioTuneRow>,
    /// The winner's settings (the base with its values).
    pub best: ClassicalConfig,
    /// Wall time (s).
    pub wall_s: f64,
}

impl ScenarioTuneConfig {
    /// Checks the search before any run.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::Input(m));
        if self.controller == "webster" {
            return bad("webster on a scenario keeps NETWORKS §5's settings (lost time = yellow + all-red per stage); tune actuated, max-pressure or sotl".into());
        }
        if self.seeds.is_empty() || self.grid.is_empty() {
            return bad("tune needs at least one seed and one setting".into());
        }
        if let Some(s) = self.seeds.iter().find(|&&s| s > MAX_TUNE_SEED) {
            return bad(format!(
                "seed {s} is not a training seed: tuning uses seeds 0–{MAX_TUNE_SEED}"
            ));
        }
        let mut base = self.base.clone();
        base.controllers = vec![self.controller.clone()];
        base.validate()?;
        candidates(&self.grid, &self.controller, &self.base.classical).map(|_| ())
    }
}

/// Runs the search with `workers` SUMO processes, telling `observer` of each run.
pub fn tune_scenario(
    cfg: &ScenarioTuneConfig,
    workers: usize,
    observer: &dyn crate::grid::GridObserver,
) -> Result<ScenarioTuneTable> {
    cfg.validate()?;
    let start = std::time::Instant::now();
    let cands = candidates(&cfg.grid, &cfg.controller, &cfg.base.classical)?;
    let scales = &cfg.base.scales;
    let (nk, ns) = (scales.len(), cfg.seeds.len());
    let jobs: Vec<(usize, usize, usize)> = (0..cands.len())
        .flat_map(|c| (0..nk).flat_map(move |k| (0..ns).map(move |s| (c, k, s))))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(workers.max(1))
        .build()
        .map_err(Error::other)?;
    observer.start(jobs.len());
    let runs: Vec<(f64, f64)> = pool.install(|| {
        jobs.par_iter()
            .map(|&(c, k, s)| -> Result<(f64, f64)> {
                let mut ec = cfg.base.clone();
                ec.classical = cands[c].1;
                let job = ScenarioJob {
                    controller: cfg.controller.clone(),
                    scale: scales[k],
                    run: s,
                    sumo_seed: cfg.seeds[s],
                };
                let _done = crate::tune::Done(observer);
                let r = run_job(&ec, &job)?;
                Ok((r.network.mean_delay_s, r.network.teleports))
            })
            .collect::<Result<Vec<_>>>()
    })?;
    observer.finish();
    let per = nk * ns;
    let delay: Vec<Vec<f64>> = (0..cands.len())
        .map(|c| {
            (0..nk)
                .map(|k| {
                    let r = &runs[c * per + k * ns..c * per + (k + 1) * ns];
                    r.iter().map(|x| x.0).sum::<f64>() / ns as f64
                })
                .collect()
        })
        .collect();
    let (scores, order) = rank(&delay);
    let rows = order
        .iter()
        .enumerate()
        .map(|(i, &c)| ScenarioTuneRow {
            rank: i + 1,
            values: cands[c].0.clone(),
            score: scores[c],
            delay_by_scale: delay[c].clone(),
            teleports: runs[c * per..(c + 1) * per].iter().map(|x| x.1).sum(),
        })
        .collect();
    Ok(ScenarioTuneTable {
        config: cfg.clone(),
        rows,
        best: cands[order[0]].1,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

impl ScenarioTuneTable {
    /// The table as CSV: `rank`, a column per setting, `score`, `delay_<scale>`,
    /// `teleports`.
    pub fn csv(&self) -> String {
        let mut s = String::from("rank");
        for a in &self.config.grid {
            write!(s, ",{}", a.name).expect("a String takes writes");
        }
        s.push_str(",score");
        for k in &self.config.base.scales {
            write!(s, ",delay_x{k}").expect("a String takes writes");
        }
        s.push_str(",teleports\n");
        for r in &self.rows {
            s.push_str(&r.rank.to_string());
            for v in &r.values {
                write!(s, ",{v}").expect("a String takes writes");
            }
            write!(s, ",{:.4}", r.score).expect("a String takes writes");
            for d in &r.delay_by_scale {
                write!(s, ",{d:.2}").expect("a String takes writes");
            }
            writeln!(s, ",{}", r.teleports).expect("a String takes writes");
        }
        s
    }

    /// Writes `tune_<controller>.csv`, `tune_<controller>.json` and the winner's
    /// settings `classical_<controller>.toml` (for `evaluate --classical`, or as the
    /// next search's base) into `out`, each atomically.
    pub fn write(&self, out: &Path) -> Result<()> {
        let stem = format!("tune_{}", self.config.controller);
        write_atomic(&out.join(format!("{stem}.csv")), self.csv().as_bytes())?;
        let json = serde_json::to_string_pretty(self)?;
        write_atomic(&out.join(format!("{stem}.json")), json.as_bytes())?;
        write_atomic(
            &out.join(format!("classical_{}.toml", self.config.controller)),
            toml::to_string_pretty(&self.best)?.as_bytes(),
        )?;
        Ok(())
    }
}
