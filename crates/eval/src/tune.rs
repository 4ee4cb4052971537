//! Tuning the classical controllers' settings under one guard (issue 15): a grid of
//! values per setting, every combination run on the native testbed at a set of flows
//! on training seeds, ranked by one score.
//!
//! The score is SPEC §8's `cumulative_waiting_s` at node 9 (after the warm-up; lower is
//! better), relative per flow: a candidate's mean over the seeds at a flow divided by
//! the best candidate's mean at that flow, averaged over the flows (1.0: best at every
//! flow). The metric weighs long reds heavily, which is the point: a controller must
//! not win by starving a movement. Relative, so that every flow counts alike — the
//! plain mean over runs is decided by the highest flow alone, whose values are 10–40×
//! those at 500 veh/h and the noisiest. The plain mean, the mean queue and the per-flow
//! means are reported beside it.
//!
//! Seeds are the demand and simulator seeds of the runs, training seeds (below 1000,
//! the range training and tuning use): evaluation seeds have the top bit set
//! ([`crate::EVAL_SEED_BIT`]), so no tuning run shares a seed with an evaluation.
//! Runs are independent and merged in grid order, so the table does not depend on the
//! number of workers.

use crate::{Error, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;
use vclight_core::backend::Scenario;
use vclight_core::controllers::{run_controller, ClassicalConfig};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::env::{Env, EnvConfig};
use vclight_core::fsio::write_atomic;
use vclight_core::guard::GuardConfig;
use vclight_core::testbed::Testbed;

/// The largest seed tuning accepts: seeds 0–999 are the training and tuning seeds.
pub const MAX_TUNE_SEED: u64 = 999;

/// One setting and the values tried.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// The setting's name as in the controller's configuration (`min_cycle_s`, …).
    pub name: String,
    /// The values tried, in order.
    pub values: Vec<f64>,
}

/// What a search runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TuneConfig {
    /// The controller: webster, actuated, max-pressure or sotl.
    pub controller: String,
    /// Demand levels (veh/h).
    pub flows: Vec<f64>,
    /// Training seeds (≤ [`MAX_TUNE_SEED`]).
    pub seeds: Vec<u64>,
    /// Simulated seconds per run.
    pub duration_s: f64,
    /// Warm-up before measuring (s).
    pub warmup_s: f64,
    /// Heavy-vehicle share of the demand.
    pub heavy_share: f64,
    /// The guard every candidate runs under.
    pub guard: GuardConfig,
    /// The grid: every combination of the axes' values is a candidate.
    pub grid: Vec<Axis>,
}

impl TuneConfig {
    /// The search of issue 15 for `controller`: its [`default_grid`], 1 h runs with a
    /// 15 min warm-up, flows 500–3000 veh/h in steps of 500, training seeds 1–5, the
    /// comparison guard.
    pub fn new(controller: &str) -> Result<Self> {
        Ok(Self {
            controller: controller.to_string(),
            flows: vec![500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0],
            seeds: vec![1, 2, 3, 4, 5],
            duration_s: 3600.0,
            warmup_s: 900.0,
            heavy_share: 0.1,
            guard: GuardConfig::comparison(),
            grid: default_grid(controller)?,
        })
    }

    /// Checks the search before any run.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::Input(m));
        if self.flows.is_empty() || self.seeds.is_empty() || self.grid.is_empty() {
            return bad("tune needs at least one flow, one seed and one setting".into());
        }
        if let Some(s) = self.seeds.iter().find(|&&s| s > MAX_TUNE_SEED) {
            return bad(format!(
                "seed {s} is not a training seed: tuning uses seeds 0–{MAX_TUNE_SEED}"
            ));
        }
        for a in &self.grid {
            if a.values.is_empty() {
                return bad(format!("setting {} has no values", a.name));
            }
            let mut probe = ClassicalConfig::default();
            for &v in &a.values {
                set(&mut probe, &self.controller, &a.name, v)?;
            }
        }
        self.guard
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
        self.env()
            .validate()
            .map_err(|e| Error::Input(e.to_string()))?;
        Ok(())
    }

    fn env(&self) -> EnvConfig {
        EnvConfig {
            horizon_s: self.duration_s,
            warmup_s: self.warmup_s,
            guard: self.guard,
            ..EnvConfig::default()
        }
    }

    /// Every candidate: the settings (one value per axis, in axis order) and the
    /// controller configuration they make, starting from SPEC §8's.
    pub fn candidates(&self) -> Result<Vec<(Vec<f64>, ClassicalConfig)>> {
        candidates(&self.grid, &self.controller, &ClassicalConfig::default())
    }
}

/// Every combination of `grid`'s values (in grid order, the last axis fastest) applied
/// to `controller`'s settings over `base`.
pub fn candidates(
    grid: &[Axis],
    controller: &str,
    base: &ClassicalConfig,
) -> Result<Vec<(Vec<f64>, ClassicalConfig)>> {
    let mut out: Vec<Vec<f64>> = vec![Vec::new()];
    for a in grid {
        out = out
            .into_iter()
            .flat_map(|p| {
                a.values.iter().map(move |&v| {
                    let mut q = p.clone();
                    q.push(v);
                    q
                })
            })
            .collect();
    }
    out.into_iter()
        .map(|values| {
            let mut c = *base;
            for (a, &v) in grid.iter().zip(&values) {
                set(&mut c, controller, &a.name, v)?;
            }
            Ok((values, c))
        })
        .collect()
}

/// The settings issue 15 names for each controller, with the values searched:
/// Webster's minimum and maximum cycle, actuated's bounds and headway, max-pressure's
/// step and minimum green, SOTL's θ, μ and ω.
pub fn default_grid(controller: &str) -> Result<Vec<Axis>> {
    let axis = |name: &str, values: &[f64]| Axis {
        name: name.to_string(),
        values: values.to_vec(),
    };
    Ok(match controller {
        "webster" => vec![
            axis("min_cycle_s", &[20.0, 30.0, 40.0, 60.0]),
            axis("max_cycle_s", &[60.0, 90.0, 120.0, 180.0]),
        ],
        "actuated" => vec![
            axis("min_green_s", &[5.0, 10.0]),
            axis("max_green_s", &[30.0, 45.0, 60.0]),
            axis("headway_s", &[1.0, 1.5, 2.0, 2.5]),
        ],
        "max-pressure" => vec![
            axis("interval_s", &[5.0, 10.0, 15.0]),
            axis("min_green_s", &[5.0, 10.0, 15.0]),
        ],
        "sotl" => vec![
            axis("theta", &[10.0, 25.0, 50.0, 100.0]),
            axis("mu", &[1.0, 3.0, 5.0]),
            axis("omega_m", &[25.0, 50.0]),
        ],
        other => return Err(unknown(other)),
    })
}

fn unknown(c: &str) -> Error {
    Error::Input(format!(
        "cannot tune {c:?}: tunable controllers are webster, actuated, max-pressure, sotl"
    ))
}

/// Sets `controller`'s setting `name` to `v` in `c`; a name that controller does not
/// have, or a value out of its domain, is an error naming it.
pub fn set(c: &mut ClassicalConfig, controller: &str, name: &str, v: f64) -> Result<()> {
    let no = || {
        Error::Input(format!(
            "{controller} has no setting {name:?} (it has: {})",
            default_grid(controller)
                .map(|g| g.iter().map(|a| a.name.clone()).collect::<Vec<_>>())
                .unwrap_or_default()
                .join(", ")
        ))
    };
    if !(v.is_finite() && v >= 0.0) {
        return Err(Error::Input(format!(
            "{controller}.{name} = {v} must be non-negative and finite"
        )));
    }
    let field: &mut f64 = match (controller, name) {
        ("webster", "min_cycle_s") => &mut c.webster.min_cycle_s,
        ("webster", "max_cycle_s") => &mut c.webster.max_cycle_s,
        ("webster", "lost_s_per_stage") => &mut c.webster.lost_s_per_stage,
        ("webster", "saturation_veh_h") => &mut c.webster.saturation_veh_h,
        ("actuated", "startup_s") => &mut c.actuated.startup_s,
        ("actuated", "headway_s") => &mut c.actuated.headway_s,
        ("actuated", "min_green_s") => &mut c.actuated.min_green_s,
        ("actuated", "max_green_s") => &mut c.actuated.max_green_s,
        ("max-pressure", "interval_s") => &mut c.max_pressure.interval_s,
        ("max-pressure", "min_green_s") => &mut c.max_pressure.min_green_s,
        ("sotl", "theta") => &mut c.sotl.theta,
        ("sotl", "omega_m") => &mut c.sotl.omega_m,
        ("sotl", "min_green_s") => &mut c.sotl.min_green_s,
        ("sotl", "mu") => {
            if v.fract() != 0.0 {
                return Err(Error::Input(format!(
                    "sotl.mu = {v} must be a whole number"
                )));
            }
            c.sotl.mu = v as u32;
            return Ok(());
        }
        ("webster" | "actuated" | "max-pressure" | "sotl", _) => return Err(no()),
        (other, _) => return Err(unknown(other)),
    };
    *field = v;
    Ok(())
}

/// Parses `NAME=V1,V2,…` (one axis of `--grid`).
pub fn parse_axis(s: &str) -> Result<Axis> {
    let (name, values) = s
        .split_once('=')
        .ok_or_else(|| Error::Input(format!("grid axis {s:?} is not NAME=V1,V2,…")))?;
    let values = values
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| Error::Input(format!("grid axis {name}: {v:?} is not a number")))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Axis {
        name: name.trim().to_string(),
        values,
    })
}

/// One candidate's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TuneRow {
    /// 1 for the best score.
    pub rank: usize,
    /// Its settings, one per axis, in axis order.
    pub values: Vec<f64>,
    /// The score: its mean cumulative waiting relative to the best candidate's, per
    /// flow, averaged over the flows (1 = best at every flow).
    pub score: f64,
    /// Mean cumulative waiting time over all its runs (s).
    pub cumulative_waiting_s: f64,
    /// Mean cumulative queue over its runs (veh·s).
    pub cumulative_queue_veh_s: f64,
    /// Mean cumulative waiting per flow, in flow order (s).
    pub waiting_by_flow: Vec<f64>,
    /// Jam teleports over all its runs.
    pub teleports: u64,
}

/// The result of a search, best first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TuneTable {
    /// What was run.
    pub config: TuneConfig,
    /// How the candidates are ranked, in words.
    pub score: String,
    /// Every candidate, best first (ties keep grid order).
    pub rows: Vec<TuneRow>,
    /// The winner's configuration.
    pub best: ClassicalConfig,
    /// Wall time of the search (s).
    pub wall_s: f64,
}

/// Each candidate's score from its mean metric per cell (`per_cell[candidate][cell]`,
/// lower is better): its value relative to the best candidate's in each cell, averaged
/// over the cells (1 = best in every cell), so every cell counts alike. Returns the
/// scores and the candidates best first (ties keep grid order).
pub fn rank(per_cell: &[Vec<f64>]) -> (Vec<f64>, Vec<usize>) {
    let cells = per_cell.first().map_or(0, Vec::len);
    let best_at: Vec<f64> = (0..cells)
        .map(|k| per_cell.iter().map(|r| r[k]).fold(f64::INFINITY, f64::min))
        .collect();
    let scores: Vec<f64> = per_cell
        .iter()
        .map(|r| (0..cells).map(|k| r[k] / best_at[k].max(1e-9)).sum::<f64>() / cells.max(1) as f64)
        .collect();
    let mut order: Vec<usize> = (0..scores.len()).collect();
    order.sort_by(|&a, &b| scores[a].total_cmp(&scores[b]).then(a.cmp(&b)));
    (scores, order)
}

/// Tells an observer a run is done when it goes out of scope (finished or failed).
pub(crate) struct Done<'a>(pub(crate) &'a dyn crate::grid::GridObserver);

impl Drop for Done<'_> {
    fn drop(&mut self) {
        self.0.run_done();
    }
}

/// Runs the search with `workers` threads on the native testbed, telling `observer`
/// of each run.
pub fn tune(
    cfg: &TuneConfig,
    workers: usize,
    observer: &dyn crate::grid::GridObserver,
) -> Result<TuneTable> {
    cfg.validate()?;
    let start = std::time::Instant::now();
    let cands = cfg.candidates()?;
    let tb = Arc::new(Testbed::paper());
    let mut scenarios = Vec::new();
    for &flow in &cfg.flows {
        for &seed in &cfg.seeds {
            let dc = DemandConfig {
                flow_veh_h: flow,
                duration_s: cfg.duration_s,
                heavy_share: cfg.heavy_share,
                ..DemandConfig::default()
            };
            let d = generate(&tb, &dc, seed)?;
            scenarios.push(Scenario {
                testbed: tb.clone(),
                trips: Arc::new(d.trips),
                seed,
            });
        }
    }
    let env_cfg = cfg.env();
    let jobs: Vec<(usize, usize)> = (0..cands.len())
        .flat_map(|c| (0..scenarios.len()).map(move |s| (c, s)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(workers.max(1))
        .build()
        .map_err(Error::other)?;
    observer.start(jobs.len());
    let runs: Vec<(f64, f64, u64)> = pool.install(|| {
        jobs.par_iter()
            .map(|&(c, s)| -> Result<(f64, f64, u64)> {
                let _done = Done(observer);
                let sc = &scenarios[s];
                let mut ctl = crate::grid::classical_with(&cfg.controller, sc, &cands[c].1)?;
                let backend = vclight_train::make_backend("native", &Default::default())?;
                let mut env = Env::new(backend, env_cfg)?;
                env.reset(sc)?;
                run_controller(&mut env, ctl.as_mut())?;
                let m = env.metrics().metrics();
                Ok((
                    m.cumulative_waiting_s,
                    m.cumulative_queue_veh_s,
                    env.metrics().teleports,
                ))
            })
            .collect::<Result<Vec<_>>>()
    })?;
    observer.finish();
    let (nf, ns) = (cfg.flows.len(), cfg.seeds.len());
    let per = nf * ns;
    let mut rows: Vec<TuneRow> = cands
        .iter()
        .enumerate()
        .map(|(c, (values, _))| {
            let r = &runs[c * per..(c + 1) * per];
            let mean = |f: &dyn Fn(&(f64, f64, u64)) -> f64, xs: &[(f64, f64, u64)]| {
                xs.iter().map(f).sum::<f64>() / xs.len() as f64
            };
            TuneRow {
                rank: 0,
                values: values.clone(),
                score: 0.0,
                cumulative_waiting_s: mean(&|x| x.0, r),
                cumulative_queue_veh_s: mean(&|x| x.1, r),
                waiting_by_flow: (0..nf)
                    .map(|f| mean(&|x| x.0, &r[f * ns..(f + 1) * ns]))
                    .collect(),
                teleports: r.iter().map(|x| x.2).sum(),
            }
        })
        .collect();
    let per_cell: Vec<Vec<f64>> = rows.iter().map(|r| r.waiting_by_flow.clone()).collect();
    let (scores, order) = rank(&per_cell);
    for (r, s) in rows.iter_mut().zip(scores) {
        r.score = s;
    }
    let best = cands[order[0]].1;
    let mut sorted: Vec<TuneRow> = order.iter().map(|&i| rows[i].clone()).collect();
    for (k, r) in sorted.iter_mut().enumerate() {
        r.rank = k + 1;
    }
    rows = sorted;
    Ok(TuneTable {
        config: cfg.clone(),
        score: "cumulative_waiting_s at node 9, mean over the seeds relative to the best \
                candidate's at each flow, averaged over the flows (1 = best at every flow; \
                lower is better)"
            .into(),
        rows,
        best,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

impl TuneTable {
    /// The table as CSV: `rank`, one column per setting, `score` (relative),
    /// `cumulative_waiting_s` and `cumulative_queue_veh_s` (means over all runs),
    /// `waiting_<flow>` per flow, `teleports`.
    pub fn csv(&self) -> String {
        let mut s = String::from("rank");
        for a in &self.config.grid {
            s.push_str(&format!(",{}", a.name));
        }
        s.push_str(",score,cumulative_waiting_s,cumulative_queue_veh_s");
        for f in &self.config.flows {
            s.push_str(&format!(",waiting_{f}"));
        }
        s.push_str(",teleports\n");
        for r in &self.rows {
            s.push_str(&r.rank.to_string());
            for v in &r.values {
                s.push_str(&format!(",{v}"));
            }
            s.push_str(&format!(
                ",{:.4},{:.1},{:.1}",
                r.score, r.cumulative_waiting_s, r.cumulative_queue_veh_s
            ));
            for w in &r.waiting_by_flow {
                s.push_str(&format!(",{w:.1}"));
            }
            s.push_str(&format!(",{}\n", r.teleports));
        }
        s
    }

    /// Writes `tune_<controller>.csv` and `tune_<controller>.json` into `out`, each
    /// atomically.
    pub fn write(&self, out: &Path) -> Result<()> {
        let stem = format!("tune_{}", self.config.controller);
        write_atomic(&out.join(format!("{stem}.csv")), self.csv().as_bytes())?;
        let json = serde_json::to_string_pretty(self)?;
        write_atomic(&out.join(format!("{stem}.json")), json.as_bytes())?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three candidates over two cells: delays [10, 40], [20, 20], [10, 20]. Best per
    /// cell 10 and 20; scores (1 + 2)/2 = 1.5, (2 + 1)/2 = 1.5, (1 + 1)/2 = 1 → the third
    /// first, then the tie in grid order.
    #[test]
    fn rank_by_hand() {
        let (scores, order) = rank(&[vec![10.0, 40.0], vec![20.0, 20.0], vec![10.0, 20.0]]);
        assert_eq!(scores, vec![1.5, 1.5, 1.0]);
        assert_eq!(order, vec![2, 0, 1]);
    }

    #[test]
    fn candidates_are_the_grid_product_applied_to_the_controller() {
        let mut c = TuneConfig::new("max-pressure").unwrap();
        c.grid = vec![
            parse_axis("interval_s=5,10").unwrap(),
            parse_axis("min_green_s=7,8,9").unwrap(),
        ];
        let cands = c.candidates().unwrap();
        assert_eq!(cands.len(), 6);
        assert_eq!(cands[4].0, vec![10.0, 8.0]);
        assert_eq!(cands[4].1.max_pressure.interval_s, 10.0);
        assert_eq!(cands[4].1.max_pressure.min_green_s, 8.0);
        // Nothing else changed.
        assert_eq!(cands[4].1.webster, ClassicalConfig::default().webster);
    }

    #[test]
    fn bad_searches_are_refused_up_front() {
        let mut c = TuneConfig::new("sotl").unwrap();
        c.seeds = vec![5000];
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .contains("training seed"));
        let mut c = TuneConfig::new("sotl").unwrap();
        c.grid = vec![parse_axis("headway_s=1").unwrap()];
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("headway_s") && e.contains("theta"), "{e}");
        c.grid = vec![parse_axis("mu=2.5").unwrap()];
        assert!(c.validate().is_err());
        assert!(TuneConfig::new("fixed").is_err());
        assert!(parse_axis("theta").is_err() && parse_axis("theta=x").is_err());
    }

    /// A tiny search runs, ranks by the score and writes both files; the winner's
    /// configuration is the top row's settings.
    #[test]
    fn a_small_search_ranks_and_writes() {
        let mut c = TuneConfig::new("actuated").unwrap();
        c.flows = vec![1500.0];
        c.seeds = vec![1];
        c.duration_s = 600.0;
        c.warmup_s = 120.0;
        c.grid = vec![parse_axis("max_green_s=5,40").unwrap()];
        c.grid.insert(0, parse_axis("min_green_s=5").unwrap());
        let t = tune(&c, 2, &crate::grid::Quiet).unwrap();
        assert_eq!(t.rows.len(), 2);
        assert!(t.rows[0].score <= t.rows[1].score);
        assert_eq!(t.rows[0].rank, 1);
        assert_eq!(t.best.actuated.max_green_s, t.rows[0].values[1]);
        // A 5 s maximum green cannot be as good as 40 s at 1500 veh/h.
        assert_ne!(t.rows[0].score, t.rows[1].score);
        let tmp = tempfile::tempdir().unwrap();
        t.write(tmp.path()).unwrap();
        let csv = std::fs::read_to_string(tmp.path().join("tune_actuated.csv")).unwrap();
        assert!(csv.starts_with("rank,min_green_s,max_green_s,score,cumulative_waiting_s"));
        // The best is best at the one flow: score 1.
        assert_eq!(t.rows[0].score, 1.0);
        assert!(t.rows[1].score > 1.0);
        assert_eq!(csv.lines().count(), 3);
        let back: TuneTable = serde_json::from_str(
            &std::fs::read_to_string(tmp.path().join("tune_actuated.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(back.rows.len(), t.rows.len());
        for (b, r) in back.rows.iter().zip(&t.rows) {
            assert_eq!((b.rank, &b.values), (r.rank, &r.values));
            assert!((b.score - r.score).abs() < 1e-12);
        }
    }
}
