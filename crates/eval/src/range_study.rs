//! The range study of `experiment transfer` (beyond the paper's 300 → 500 m): a model
//! per detection range, the paper's source models and one range-randomised model, all
//! run at each study range; each model's gap to the model trained at that range, on
//! cumulative waiting and cumulative queue.
//!
//! The question it answers: can one model serve sensors of every range as well as a
//! model trained for each? The per-range model at a range is the reference; a gap of
//! +5 % means 5 % more cumulative waiting (or queue) than it.

use crate::experiments::{model_name, TransferConfig};
use crate::{EvalConfig, Summary};
use std::path::{Path, PathBuf};
use vclight_core::env::EnvConfig;

/// The label of the range-randomised model (`PPO-150-600m`).
pub fn randomised_name([lo, hi]: [f64; 2]) -> String {
    format!("PPO-{lo:.0}-{hi:.0}m")
}

/// The label of `model` run at `range` m when it was not trained there.
pub fn run_at(model: &str, range: f64) -> String {
    format!("{model} at {range:.0}m")
}

/// One model at one range and flow against the model trained at that range, each
/// side once per training seed.
#[derive(Debug, Clone, PartialEq)]
pub struct GapRow {
    /// Deployment range (m).
    pub range_m: f64,
    /// Flow (veh/h).
    pub flow: f64,
    /// The model (its training label, e.g. `PPO-300m` or `PPO-150-600m`).
    pub model: String,
    /// Its cumulative waiting (s) per training seed: mean and std over the runs.
    pub waiting: Vec<(f64, f64)>,
    /// Its cumulative queue (veh·s) per training seed: mean and std.
    pub queue: Vec<(f64, f64)>,
    /// The per-range model's mean cumulative waiting (s), per training seed.
    pub reference_waiting: Vec<f64>,
    /// The per-range model's mean cumulative queue (veh·s), per training seed.
    pub reference_queue: Vec<f64>,
}

/// The mean of `xs`.
fn mean(xs: impl Iterator<Item = f64>) -> f64 {
    crate::mean_std(&xs.collect::<Vec<_>>()).0
}

impl GapRow {
    /// The model's cumulative waiting (s): the mean over its seeds' means.
    pub fn waiting_mean(&self) -> f64 {
        mean(self.waiting.iter().map(|w| w.0))
    }

    /// The model's cumulative queue (veh·s): the mean over its seeds' means.
    pub fn queue_mean(&self) -> f64 {
        mean(self.queue.iter().map(|q| q.0))
    }

    /// The per-range model's cumulative waiting (s), mean over its seeds.
    pub fn reference_waiting_mean(&self) -> f64 {
        mean(self.reference_waiting.iter().copied())
    }

    /// The per-range model's cumulative queue (veh·s), mean over its seeds.
    pub fn reference_queue_mean(&self) -> f64 {
        mean(self.reference_queue.iter().copied())
    }

    /// Gap on cumulative waiting (%; negative: better than the per-range model).
    pub fn waiting_gap_pct(&self) -> f64 {
        100.0 * (self.waiting_mean() / self.reference_waiting_mean() - 1.0)
    }

    /// Gap on cumulative queue (%).
    pub fn queue_gap_pct(&self) -> f64 {
        100.0 * (self.queue_mean() / self.reference_queue_mean() - 1.0)
    }

    /// Each training seed's gap on waiting against the per-range model's seed mean
    /// (%): how far one training run of the model may land from the mean.
    pub fn waiting_gaps_by_seed(&self) -> Vec<f64> {
        let r = self.reference_waiting_mean();
        self.waiting
            .iter()
            .map(|w| 100.0 * (w.0 / r - 1.0))
            .collect()
    }

    /// The per-range model's own spread between training seeds on waiting (%): the
    /// largest seed mean over the smallest, minus 1 (0 with one seed).
    pub fn reference_spread_pct(&self) -> f64 {
        let lo = self
            .reference_waiting
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let hi = self.reference_waiting.iter().copied().fold(0.0, f64::max);
        100.0 * (hi / lo - 1.0)
    }
}

impl TransferConfig {
    /// Whether the configuration asks for the range study (any `study_ranges`).
    pub fn has_study(&self) -> bool {
        !self.study_ranges.is_empty()
    }

    /// The models every study range compares with its per-range model: the paper's
    /// source models (`ranges`) and the range-randomised one.
    pub fn study_models(&self) -> Vec<String> {
        let mut m: Vec<String> = self.ranges.iter().map(|&r| model_name(r)).collect();
        if let Some(iv) = self.randomised {
            m.push(randomised_name(iv));
        }
        m
    }

    /// The evaluation at each study range (its folder under `out`): fixed time, the
    /// model trained there, and every [`TransferConfig::study_models`] model not
    /// trained there, at the study flows.
    pub fn study_eval_configs(&self, out: &Path) -> Vec<(f64, PathBuf, EvalConfig)> {
        let dir = |name: &str| crate::experiments::model_dir(out, name);
        self.study_ranges
            .iter()
            .map(|&d| {
                let own = model_name(d);
                let mut controllers = vec!["fixed".to_string()];
                for label in self.seed_labels(&own) {
                    controllers.push(format!("model:{label}={}", dir(&label).display()));
                }
                for m in self.study_models() {
                    if m != own {
                        for label in self.seed_labels(&m) {
                            controllers.push(format!(
                                "model:{}={}",
                                run_at(&label, d),
                                dir(&label).display()
                            ));
                        }
                    }
                }
                let ec = EvalConfig {
                    controllers,
                    flows: self.study_flows.clone(),
                    runs: self.runs,
                    seed: self.seed,
                    backend: "native".into(),
                    heavy_share: 0.1,
                    env: EnvConfig {
                        range_m: d,
                        horizon_s: self.duration_s,
                        warmup_s: self.warmup_s,
                        ..self.train.env
                    },
                    models: Default::default(),
                };
                (d, out.join("eval").join(format!("range-{d:.0}m")), ec)
            })
            .collect()
    }

    /// The gap rows of one study range from its evaluation summary: each study model
    /// against the per-range model, per flow. With several training seeds both sides
    /// are the mean over their seeds' means (rows where a seed of either did not run are
    /// left out).
    pub fn gap_rows(&self, range_m: f64, summary: &Summary) -> Vec<GapRow> {
        let find = |name: &str, flow: f64| {
            summary
                .iter()
                .find(|(c, f, _)| c == name && *f == flow)
                .map(|(_, _, st)| *st)
        };
        // Every seed's figures of `labels` at `flow`, or None if one is missing.
        let seeds = |labels: Vec<String>, flow: f64| -> Option<Vec<[(f64, f64); 6]>> {
            labels.iter().map(|l| find(l, flow)).collect()
        };
        let own = model_name(range_m);
        let mut rows = Vec::new();
        for &flow in &self.study_flows {
            let Some(reference) = seeds(self.seed_labels(&own), flow) else {
                continue;
            };
            for m in self.study_models() {
                if m == own {
                    continue;
                }
                let labels = self
                    .seed_labels(&m)
                    .iter()
                    .map(|l| run_at(l, range_m))
                    .collect();
                if let Some(st) = seeds(labels, flow) {
                    rows.push(GapRow {
                        range_m,
                        flow,
                        model: m,
                        waiting: st.iter().map(|s| s[1]).collect(),
                        queue: st.iter().map(|s| s[0]).collect(),
                        reference_waiting: reference.iter().map(|s| s[1].0).collect(),
                        reference_queue: reference.iter().map(|s| s[0].0).collect(),
                    });
                }
            }
        }
        rows
    }
}

/// `xs` as `a / b / c` (one seed: just the value): whole numbers, or signed with one
/// decimal (gaps).
fn slashed(xs: impl Iterator<Item = f64>, signed: bool) -> String {
    let v: Vec<String> = xs
        .map(|x| {
            if signed {
                format!("{x:+.1}")
            } else {
                format!("{x:.0}")
            }
        })
        .collect();
    v.join(" / ")
}

/// The study's report section: one row per range, flow and model, the per-range
/// model's figures beside it and both gaps; with several training seeds, each seed's
/// figure and gap too, and how far the per-range models' seeds lie apart. Last, for
/// each study model, in how many cells it is within 5 % of (or better than) the
/// per-range model.
pub fn study_markdown(cfg: &TransferConfig, rows: &[GapRow]) -> String {
    let seeds = cfg.seeds();
    let mut md = format!(
        "\n## One model for every detection range\n\nA model trained at each of {:?} m (the reference at its range); the models trained at {:?} m{} run unchanged at every range. Training seeds {:?}: each figure is the mean over the seeds' means (the seeds' own figures beside it, in seed order). Flows {:?} veh/h, {} s with {} s warm-up, {} runs, seeds from {}; guard: {}. Gap: the model's mean over the per-range model's, minus 1 (negative: better); per seed: that seed's model against the per-range model's seed mean. Seed spread: the per-range model's largest seed mean on waiting over its smallest, minus 1.\n\n| range (m) | flow (veh/h) | model | cumulative waiting (s) | per seed | per-range model | its seed spread | gap | gap per seed | cumulative queue (veh·s) | per-range model | gap |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        cfg.study_ranges,
        cfg.ranges,
        cfg.randomised
            .map(|iv| format!(" and the range-randomised model ({:.0}–{:.0} m)", iv[0], iv[1]))
            .unwrap_or_default(),
        seeds,
        cfg.study_flows,
        cfg.duration_s,
        cfg.warmup_s,
        cfg.runs,
        cfg.seed,
        cfg.train.env.guard.describe()
    );
    for r in rows {
        md.push_str(&format!(
            "| {:.0} | {:.0} | {} | {:.0} | {} | {:.0} | {:.1} % | {:+.1} % | {} % | {:.0} | {:.0} | {:+.1} % |\n",
            r.range_m,
            r.flow,
            r.model,
            r.waiting_mean(),
            slashed(r.waiting.iter().map(|w| w.0), false),
            r.reference_waiting_mean(),
            r.reference_spread_pct(),
            r.waiting_gap_pct(),
            slashed(r.waiting_gaps_by_seed().into_iter(), true),
            r.queue_mean(),
            r.reference_queue_mean(),
            r.queue_gap_pct()
        ));
    }
    md.push_str("\n| model | cells within 5 % on waiting | on queue | worst waiting gap |\n|---|---|---|---|\n");
    for m in cfg.study_models() {
        let mine: Vec<&GapRow> = rows.iter().filter(|r| r.model == m).collect();
        if mine.is_empty() {
            continue;
        }
        // (5 % inclusive, up to rounding.)
        let within = |f: fn(&GapRow) -> f64| mine.iter().filter(|r| f(r) <= 5.0 + 1e-9).count();
        let worst = mine
            .iter()
            .map(|r| r.waiting_gap_pct())
            .fold(f64::MIN, f64::max);
        md.push_str(&format!(
            "| {m} | {} of {} | {} of {} | {worst:+.1} % |\n",
            within(GapRow::waiting_gap_pct),
            mine.len(),
            within(GapRow::queue_gap_pct),
            mine.len()
        ));
    }
    md.push_str("\nPlot: `plots/range_gap.png` (gap on cumulative waiting vs range, mean over the flows, error bars their std).\n");
    md
}

/// The plot's series: per study model, (range, mean gap on waiting over the flows, std).
pub fn gap_series(cfg: &TransferConfig, rows: &[GapRow]) -> Vec<crate::Series> {
    let mut out = Vec::new();
    for m in cfg.study_models() {
        let pts: Vec<(f64, f64, f64)> = cfg
            .study_ranges
            .iter()
            .filter_map(|&d| {
                let gaps: Vec<f64> = rows
                    .iter()
                    .filter(|r| r.model == m && r.range_m == d)
                    .map(GapRow::waiting_gap_pct)
                    .collect();
                (!gaps.is_empty()).then(|| {
                    let (mean, std) = crate::mean_std(&gaps);
                    (d, mean, std)
                })
            })
            .collect();
        if !pts.is_empty() {
            out.push((m, pts));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaps_by_hand() {
        let mut cfg = TransferConfig::ranges();
        cfg.study_flows = vec![1600.0];
        cfg.train_seeds = vec![0];
        let st = |w: f64, q: f64| {
            let mut a = [(0.0, 0.0); 6];
            a[0] = (q, 1.0);
            a[1] = (w, 2.0);
            a
        };
        let summary: Summary = vec![
            ("fixed".into(), 1600.0, st(900.0, 90.0)),
            ("PPO-250m".into(), 1600.0, st(200.0, 50.0)),
            ("PPO-300m at 250m".into(), 1600.0, st(230.0, 45.0)),
            ("PPO-150-600m at 250m".into(), 1600.0, st(210.0, 50.0)),
        ];
        let rows = cfg.gap_rows(250.0, &summary);
        assert_eq!(rows.len(), 2, "{rows:?}");
        // 230 / 200 − 1 = +15 %; 45 / 50 − 1 = −10 %; 210 / 200 − 1 = +5 %.
        assert_eq!(rows[0].model, "PPO-300m");
        assert!((rows[0].waiting_gap_pct() - 15.0).abs() < 1e-9);
        assert!((rows[0].queue_gap_pct() - -10.0).abs() < 1e-9);
        assert_eq!(rows[1].model, "PPO-150-600m");
        assert!((rows[1].waiting_gap_pct() - 5.0).abs() < 1e-9);
        let md = study_markdown(&cfg, &rows);
        assert!(
            md.contains(
                "| 250 | 1600 | PPO-300m | 230 | 230 | 200 | 0.0 % | +15.0 % | +15.0 % | 45 | 50 | -10.0 % |"
            ),
            "{md}"
        );
        // +15 % misses 5 %, +5 % meets it; queue −10 % and 0 % both meet it.
        assert!(
            md.contains("| PPO-300m | 0 of 1 | 1 of 1 | +15.0 % |"),
            "{md}"
        );
        assert!(
            md.contains("| PPO-150-600m | 1 of 1 | 1 of 1 | +5.0 % |"),
            "{md}"
        );
        // The plot: one point per model at 250 m (one flow, so no spread).
        let series = gap_series(&cfg, &rows);
        assert_eq!(series.len(), 3 - 1, "PPO-500m did not run: {series:?}");
        let (x, y, err) = series[0].1[0];
        assert_eq!((series[0].1.len(), x, err), (1, 250.0, 0.0));
        assert!((y - 15.0).abs() < 1e-9);
    }

    /// Two training seeds: each side is the mean of its seeds' means, and a row needs
    /// every seed of both.
    #[test]
    fn gaps_average_over_training_seeds() {
        let mut cfg = TransferConfig::ranges();
        cfg.study_flows = vec![1600.0];
        cfg.train_seeds = vec![0, 7];
        let st = |w: f64| {
            let mut a = [(0.0, 0.0); 6];
            a[0] = (w / 4.0, 1.0);
            a[1] = (w, 2.0);
            a
        };
        let summary: Summary = vec![
            ("PPO-250m".into(), 1600.0, st(200.0)),
            ("PPO-250m-s7".into(), 1600.0, st(300.0)),
            ("PPO-150-600m at 250m".into(), 1600.0, st(240.0)),
            ("PPO-150-600m-s7 at 250m".into(), 1600.0, st(280.0)),
            // PPO-300m's second seed did not run: no row for it.
            ("PPO-300m at 250m".into(), 1600.0, st(100.0)),
        ];
        let rows = cfg.gap_rows(250.0, &summary);
        assert_eq!(rows.len(), 1, "{rows:?}");
        let r = &rows[0];
        assert_eq!(r.model, "PPO-150-600m");
        // Reference (200 + 300) / 2 = 250; model (240 + 280) / 2 = 260: +4 %. Per seed
        // 240 / 250 − 1 = −4 %, 280 / 250 − 1 = +12 %; the reference's seeds 300 / 200
        // − 1 = 50 % apart. Queue is waiting / 4 throughout: +4 % too.
        assert!((r.waiting_gap_pct() - 4.0).abs() < 1e-9);
        assert!((r.queue_gap_pct() - 4.0).abs() < 1e-9);
        let by_seed = r.waiting_gaps_by_seed();
        assert!((by_seed[0] - -4.0).abs() < 1e-9 && (by_seed[1] - 12.0).abs() < 1e-9);
        assert!((r.reference_spread_pct() - 50.0).abs() < 1e-9);
        let md = study_markdown(&cfg, &rows);
        assert!(
            md.contains("| 250 | 1600 | PPO-150-600m | 260 | 240 / 280 | 250 | 50.0 % | +4.0 % | -4.0 / +12.0 % | 65 | 62 | +4.0 % |"),
            "{md}"
        );
    }
}
