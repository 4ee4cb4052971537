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
