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

/// One model at one range and flow against the model trained at that range.
#[derive(Debug, Clone, PartialEq)]
pub struct GapRow {
    /// Deployment range (m).
    pub range_m: f64,
    /// Flow (veh/h).
    pub flow: f64,
    /// The model (its training label, e.g. `PPO-300m` or `PPO-150-600m`).
    pub model: String,
    /// Its cumulative waiting (s): mean and std over the runs.
    pub waiting: (f64, f64),
    /// Its cumulative queue (veh·s): mean and std.
    pub queue: (f64, f64),
    /// The per-range model's mean cumulative waiting (s).
    pub reference_waiting: f64,
    /// The per-range model's mean cumulative queue (veh·s).
    pub reference_queue: f64,
}

impl GapRow {
    /// Gap on cumulative waiting (%; negative: better than the per-range model).
    pub fn waiting_gap_pct(&self) -> f64 {
        100.0 * (self.waiting.0 / self.reference_waiting - 1.0)
    }

    /// Gap on cumulative queue (%).
    pub fn queue_gap_pct(&self) -> f64 {
        100.0 * (self.queue.0 / self.reference_queue - 1.0)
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
                let mut controllers = vec![
                    "fixed".to_string(),
                    format!("model:{own}={}", dir(&own).display()),
                ];
                for m in self.study_models() {
                    if m != own {
                        controllers.push(format!("model:{}={}", run_at(&m, d), dir(&m).display()));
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
    /// against the per-range model, per flow (rows whose reference did not run are left
    /// out).
    pub fn gap_rows(&self, range_m: f64, summary: &Summary) -> Vec<GapRow> {
        let find = |name: &str, flow: f64| {
            summary
                .iter()
                .find(|(c, f, _)| c == name && *f == flow)
                .map(|(_, _, st)| *st)
        };
        let own = model_name(range_m);
        let mut rows = Vec::new();
        for &flow in &self.study_flows {
            let Some(reference) = find(&own, flow) else {
                continue;
            };
            for m in self.study_models() {
                if m == own {
                    continue;
                }
                if let Some(st) = find(&run_at(&m, range_m), flow) {
                    rows.push(GapRow {
                        range_m,
                        flow,
                        model: m,
                        waiting: st[1],
                        queue: st[0],
                        reference_waiting: reference[1].0,
                        reference_queue: reference[0].0,
                    });
                }
            }
        }
        rows
    }
}

/// The study's report section: one row per range, flow and model, the per-range
/// model's figures beside it and both gaps.
pub fn study_markdown(cfg: &TransferConfig, rows: &[GapRow]) -> String {
    let mut md = format!(
        "\n## One model for every detection range\n\nA model trained at each of {:?} m (the reference at its range); the models trained at {:?} m{} run unchanged at every range. Flows {:?} veh/h, {} s with {} s warm-up, {} runs, seeds from {}; guard: {}. Gap: the model's mean over the per-range model's, minus 1 (negative: better).\n\n| range (m) | flow (veh/h) | model | cumulative waiting (s) | per-range model | gap | cumulative queue (veh·s) | per-range model | gap |\n|---|---|---|---|---|---|---|---|---|\n",
        cfg.study_ranges,
        cfg.ranges,
        cfg.randomised
            .map(|iv| format!(" and the range-randomised model ({:.0}–{:.0} m)", iv[0], iv[1]))
            .unwrap_or_default(),
        cfg.study_flows,
        cfg.duration_s,
        cfg.warmup_s,
        cfg.runs,
        cfg.seed,
        cfg.train.env.guard.describe()
    );
    for r in rows {
        md.push_str(&format!(
            "| {:.0} | {:.0} | {} | {:.0} ± {:.0} | {:.0} | {:+.1} % | {:.0} ± {:.0} | {:.0} | {:+.1} % |\n",
            r.range_m,
            r.flow,
            r.model,
            r.waiting.0,
            r.waiting.1,
            r.reference_waiting,
            r.waiting_gap_pct(),
            r.queue.0,
            r.queue.1,
            r.reference_queue,
            r.queue_gap_pct()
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
                "| 250 | 1600 | PPO-300m | 230 ± 2 | 200 | +15.0 % | 45 ± 1 | 50 | -10.0 % |"
            ),
            "{md}"
        );
        // The plot: one point per model at 250 m (one flow, so no spread).
        let series = gap_series(&cfg, &rows);
        assert_eq!(series.len(), 3 - 1, "PPO-500m did not run: {series:?}");
        let (x, y, err) = series[0].1[0];
        assert_eq!((series[0].1.len(), x, err), (1, 250.0, 0.0));
        assert!((y - 15.0).abs() < 1e-9);
    }
}
