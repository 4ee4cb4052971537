//! Summaries of evaluation results: reading the per-run results of one or more output
//! folders, mean and standard deviation per controller and flow, `runs.csv`,
//! `summary.csv` and `summary.md`, and merging shards.

use crate::grid::{display_name, file_stem, EvalConfig, Job, RunResult};
use crate::{Context, Error, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use vclight_core::fsio::write_atomic;
use vclight_core::metrics::Metrics;

/// A named line of `(flow, mean, std)` points.
pub type Series = (String, Vec<(f64, f64, f64)>);

/// Reads every run result under the given output folders (deduplicated by
/// controller, flow and seed).
pub fn read_results(dirs: &[PathBuf]) -> Result<Vec<RunResult>> {
    let mut map: BTreeMap<(String, u64, u64), RunResult> = BTreeMap::new();
    for d in dirs {
        let rd = d.join("results");
        let entries = std::fs::read_dir(&rd).ctx(|| format!("reading {}", rd.display()))?;
        for e in entries {
            let p = e?.path();
            if p.extension().and_then(|x| x.to_str()) != Some("json") {
                continue;
            }
            let text = std::fs::read_to_string(&p).ctx(|| format!("reading {}", p.display()))?;
            let r: RunResult =
                serde_json::from_str(&text).ctx(|| format!("parsing {}", p.display()))?;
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

/// One flow of a comparison on one metric (lower is better).
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonRow {
    /// Flow (veh/h).
    pub flow: f64,
    /// Mean and std of each controller, in the order asked for (`None`: not run).
    pub cells: Vec<Option<(f64, f64)>>,
    /// The controller with the lowest mean.
    pub best: Option<String>,
    /// Per learned method: its change against fixed time (%).
    pub vs_fixed: Vec<Option<f64>>,
    /// Per learned method: its change against the best classical controller (%), and
    /// that controller.
    pub vs_best_classical: Vec<Option<(f64, String)>>,
}

/// Per flow, metric `k` of every controller of `order`, the best one, and each of
/// `methods` against fixed time and against the best of `classical` — the numbers of
/// a comparison report (lower is better: queue, waiting).
pub fn compare(
    summary: &Summary,
    order: &[String],
    classical: &[String],
    methods: &[String],
    flows: &[f64],
    k: usize,
) -> Vec<ComparisonRow> {
    let rel = |v: f64, b: f64| (b > 0.0).then(|| 100.0 * (v - b) / b);
    flows
        .iter()
        .map(|&flow| {
            let cell = |c: &str| {
                summary
                    .iter()
                    .find(|(n, f, _)| n == c && *f == flow)
                    .map(|(_, _, s)| s[k])
            };
            let lowest = |among: &[String]| {
                among
                    .iter()
                    .filter_map(|c| cell(c).map(|v| (c.clone(), v.0)))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
            };
            let fixed = cell("fixed").map(|v| v.0);
            let best_classical = lowest(classical);
            let of = |m: &String| cell(m).map(|x| x.0);
            ComparisonRow {
                flow,
                cells: order.iter().map(|c| cell(c)).collect(),
                best: lowest(order).map(|b| b.0),
                vs_fixed: methods
                    .iter()
                    .map(|m| of(m).zip(fixed).and_then(|(v, b)| rel(v, b)))
                    .collect(),
                vs_best_classical: methods
                    .iter()
                    .map(|m| {
                        let (n, b) = best_classical.clone()?;
                        Some((rel(of(m)?, b)?, n))
                    })
                    .collect(),
            }
        })
        .collect()
}

/// Writes `runs.csv`, `summary.csv` and `summary.md`; returns the summary (for the
/// caller's plots).
pub fn write_outputs(out: &Path, order: &[String], results: &[RunResult]) -> Result<Summary> {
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
    let mut csv = format!(
        "controller,flow,seed,{},teleports\n",
        Metrics::NAMES.join(",")
    );
    for r in &sorted {
        let vals: Vec<String> = r.metrics.values().iter().map(|v| format!("{v}")).collect();
        csv.push_str(&format!(
            "{},{},{},{},{}\n",
            r.controller,
            r.flow,
            r.seed,
            vals.join(","),
            r.teleports
        ));
    }
    write_atomic(&out.join("runs.csv"), csv.as_bytes())?;
    let mut head = vec!["controller".to_string(), "flow".to_string()];
    for n in Metrics::NAMES {
        head.push(format!("{n}_mean"));
        head.push(format!("{n}_std"));
    }
    head.extend(["teleports_mean", "teleports_std", "runs_with_teleports"].map(String::from));
    // Per summary row, its runs' teleports (for summary.csv and summary.md alike).
    let jams: Vec<Jams> = summary
        .iter()
        .map(|(c, f, _)| Jams::of(results, c, *f))
        .collect();
    let mut s = head.join(",") + "\n";
    for ((c, f, st), j) in summary.iter().zip(&jams) {
        let cells: Vec<String> = st
            .iter()
            .flat_map(|(m, d)| [format!("{m}"), format!("{d}")])
            .collect();
        s.push_str(&format!("{c},{f},{},{}\n", cells.join(","), j.csv()));
    }
    write_atomic(&out.join("summary.csv"), s.as_bytes())?;
    write_atomic(
        &out.join("summary.md"),
        summary_markdown(&summary, &jams, results.len()).as_bytes(),
    )?;
    Ok(summary)
}

/// The summary of the evaluation `cfg` wrote into `dir`, its controllers in the
/// configuration's order (by display name).
pub fn summarise_eval(cfg: &crate::EvalConfig, dir: &Path) -> Result<Summary> {
    let order: Vec<String> = cfg
        .controllers
        .iter()
        .map(|c| crate::display_name(c))
        .collect();
    Ok(summarise(&order, &read_results(&[dir.to_path_buf()])?))
}

/// Per controller, the `(flow, mean, std)` points of metric `k`.
pub fn summary_series(summary: &Summary, k: usize) -> Vec<Series> {
    let mut series: Vec<Series> = Vec::new();
    for (c, f, st) in summary {
        match series.iter_mut().find(|(n, _)| n == c) {
            Some((_, pts)) => pts.push((*f, st[k].0, st[k].1)),
            None => series.push((c.clone(), vec![(*f, st[k].0, st[k].1)])),
        }
    }
    series
}

/// Jam teleports of one controller at one flow: a run whose network jammed somewhere
/// (the simulator moved a vehicle stuck for 300 s) shows here even when node 9's own
/// metrics look fine, as happens when the upstream junctions lock up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jams {
    /// Mean teleports per run.
    pub mean: f64,
    /// Their sample standard deviation.
    pub std: f64,
    /// Runs with at least one teleport.
    pub runs_with: usize,
    /// Runs.
    pub runs: usize,
}

impl Jams {
    /// The teleports of `controller`'s runs at `flow`.
    pub fn of(results: &[RunResult], controller: &str, flow: f64) -> Self {
        let t: Vec<u64> = results
            .iter()
            .filter(|r| r.controller == controller && r.flow == flow)
            .map(|r| r.teleports)
            .collect();
        let (mean, std) = mean_std(&t.iter().map(|&x| x as f64).collect::<Vec<_>>());
        Self {
            mean,
            std,
            runs_with: t.iter().filter(|&&x| x > 0).count(),
            runs: t.len(),
        }
    }

    /// `teleports_mean,teleports_std,runs_with_teleports`.
    fn csv(&self) -> String {
        format!("{},{},{}", self.mean, self.std, self.runs_with)
    }

    /// `mean ± std (runs with any/runs)`.
    fn markdown(&self) -> String {
        let Self { mean, std, .. } = self;
        format!("{mean:.1} ± {std:.1} ({}/{})", self.runs_with, self.runs)
    }
}

fn summary_markdown(summary: &Summary, jams: &[Jams], n_runs: usize) -> String {
    let mut md = format!("# Evaluation summary\n\n{n_runs} runs; mean ± standard deviation over the runs of each cell. Teleports count the whole network's jams (a vehicle stuck 300 s), with the runs that had any.\n\n");
    md.push_str("| controller | flow (veh/h) | cumulative queue (veh·s) | cumulative waiting (s) | mean waiting / veh (s) | mean travel time (s) | throughput | fuel (L) | teleports (runs with any) |\n");
    md.push_str("|---|---|---|---|---|---|---|---|---|\n");
    for ((c, f, st), j) in summary.iter().zip(jams) {
        let cells: Vec<String> = st.iter().map(|(m, d)| format!("{m:.1} ± {d:.1}")).collect();
        let j = j.markdown();
        md.push_str(&format!("| {c} | {f} | {} | {j} |\n", cells.join(" | ")));
    }
    md
}

/// `vclight merge`: joins shard folders into `out`; returns the summary.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Summary> {
    let results = read_results(dirs)?;
    if results.is_empty() {
        return Err(Error::Other(format!("no results found under {dirs:?}")));
    }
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

    fn run(controller: &str, flow: f64, seed: u64, teleports: u64) -> RunResult {
        RunResult {
            controller: controller.into(),
            flow,
            seed,
            run: seed as usize,
            metrics: Metrics::default(),
            teleports,
            wall_s: 0.0,
        }
    }

    /// Teleports 0, 3 and 5 (by hand): mean 8/3 = 2.667, sample std
    /// √(((0 − 8/3)² + (3 − 8/3)² + (5 − 8/3)²) / 2) = √(114/18) = 2.517, two runs
    /// with any; the other controller's and the other flow's runs stay out.
    #[test]
    fn teleports_are_summarised_per_controller_and_flow() {
        let rs = vec![
            run("fixed", 3000.0, 0, 0),
            run("fixed", 3000.0, 1, 3),
            run("fixed", 3000.0, 2, 5),
            run("fixed", 2000.0, 0, 40),
            run("actuated", 3000.0, 0, 90),
        ];
        let j = Jams::of(&rs, "fixed", 3000.0);
        assert!((j.mean - 8.0 / 3.0).abs() < 1e-12);
        assert!((j.std - (114.0f64 / 18.0).sqrt()).abs() < 1e-12);
        assert_eq!((j.runs_with, j.runs), (2, 3));
        let dir = tempfile::tempdir().unwrap();
        write_outputs(dir.path(), &["fixed".into()], &rs).unwrap();
        let runs = std::fs::read_to_string(dir.path().join("runs.csv")).unwrap();
        assert!(runs.lines().next().unwrap().ends_with(",teleports"));
        assert!(runs.contains(",fuel") && runs.lines().any(|l| l.ends_with(",90")));
        let md = std::fs::read_to_string(dir.path().join("summary.md")).unwrap();
        assert!(md.contains("| 2.7 ± 2.5 (2/3) |"), "{md}");
        let csv = std::fs::read_to_string(dir.path().join("summary.csv")).unwrap();
        assert!(csv
            .lines()
            .next()
            .unwrap()
            .ends_with(",teleports_mean,teleports_std,runs_with_teleports"));
    }
}
