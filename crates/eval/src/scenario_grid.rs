//! `vclight evaluate --scenario`: controllers × demand scales × seeds on any SUMO
//! scenario (NETWORKS.md §4, §5, §8), every run through the one guard (the comparison
//! guard unless `--guard` says otherwise), the network metrics of §4 with spreads.
//!
//! - **Controllers**: the classical ones by name (`fixed` replays the network's own
//!   programs; `webster` is timed from the run's routed demand) and trained models
//!   (`model:DIR` or `model:LABEL=DIR`) at the traffic lights asked for, each a
//!   [`LinkModelController`] refused before any run if it was trained at another layout.
//! - **Seeds**: run `i` has SUMO seed `10 000 + seed + i` for every controller and scale
//!   (common random numbers; the scale's thinning draws from the same seed). Training
//!   runs draw their SUMO seeds by hashing the run seed (31-bit), so they meet these
//!   only by chance.
//! - **Nothing lost**: each run's result is written atomically to `runs/` as it ends;
//!   a rerun into the same folder skips the runs already there. A run that fails (SUMO
//!   died) records nothing, the others go on, and the evaluation then fails naming it
//!   with SUMO's last words.
//! - **Outputs**: `runs.csv` (a row per run), `summary.csv` (per controller and scale,
//!   `<metric>_mean`, `<metric>_std` for every metric of [`METRICS`]), `summary.md`
//!   and `config.json`.

use crate::simulate::{temp_dir, ScenarioRun};
use crate::summary::mean_std;
use crate::{display_name, Context, Error, GridObserver, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use vclight_core::controllers::ClassicalConfig;
use vclight_core::fsio::write_atomic;
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::netcontrol::{controller_with, Control};
use vclight_rl::link_policy::LinkModelController;
use vclight_rl::policy::ModelPolicy;
use vclight_sumo::simulate::{simulate_controls, ScenarioSummary, Window};

/// The first evaluation seed (SUMO's `--seed`); training runs use seeds below it.
pub const FIRST_EVAL_SEED: u64 = 10_000;

/// The metrics of a scenario run, in column order: NETWORKS §4's network metrics, the
/// mean queue, and SPEC §8's junction metrics averaged over the lights controlled
/// ([`run_job`] keeps only theirs).
pub const METRICS: [&str; 14] = [
    "mean_delay_s",
    "mean_trip_time_s",
    "mean_waiting_time_s",
    "mean_time_loss_s",
    "mean_delay_arrived_s",
    "scheduled",
    "arrived",
    "never_inserted",
    "teleports",
    "mean_queue",
    "throughput",
    "cumulative_queue_veh_s",
    "cumulative_waiting_s",
    "mean_waiting_per_vehicle_s",
];

/// What to evaluate on a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioEvalConfig {
    /// The `.sumocfg`.
    pub scenario: PathBuf,
    /// Traffic lights controlled (empty: every controllable one); the others replay
    /// their programs.
    pub tls: Vec<String>,
    /// Begin (s; `None`: the file's).
    pub begin: Option<f64>,
    /// End (s; `None`: the file's).
    pub end: Option<f64>,
    /// Warm-up before the measurement window (s).
    pub warmup_s: f64,
    /// Controllers: classical names, `model:DIR` or `model:LABEL=DIR`.
    pub controllers: Vec<String>,
    /// Demand scales (SUMO's `--scale`: 1 the file's demand, 2 double).
    pub scales: Vec<f64>,
    /// Runs per controller and scale.
    pub runs: usize,
    /// Base seed (run `i` has SUMO seed `10 000 + seed + i`).
    pub seed: u64,
    /// Sensor range of the trained models (m).
    pub range_m: f64,
    /// Per traffic light, its sensors' own range (m; the others `range_m`).
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub ranges: std::collections::BTreeMap<String, f64>,
    /// `sumo` or `native` (the native simulator on the scenario's own files).
    pub backend: String,
    /// The guard every controller runs under.
    #[serde(default = "GuardConfig::comparison")]
    pub guard: GuardConfig,
    /// The classical controllers' settings (actuated, max-pressure, SOTL; Webster keeps
    /// NETWORKS §5's): [`ClassicalConfig::for_guard`], as on the testbed, unless a
    /// search says otherwise. Recorded, so a folder of runs under other settings is
    /// refused.
    #[serde(default)]
    pub classical: ClassicalConfig,
    /// The native simulator's settings (`--sim`; only with the native backend).
    #[serde(default)]
    pub sim: vclight_sim::SimConfig,
}

impl ScenarioEvalConfig {
    /// Checks the settings; a bad one is an [`Error::Input`] naming it.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::Input(m));
        if !vclight_train::backend::NAMES.contains(&self.backend.as_str()) {
            return bad(format!(
                "unknown backend {:?} (native or sumo)",
                self.backend
            ));
        }
        if self.controllers.is_empty() {
            return bad("no controller to evaluate".into());
        }
        for c in &self.controllers {
            if !c.starts_with("model:")
                && !["fixed", "webster", "actuated", "max-pressure", "sotl"].contains(&c.as_str())
            {
                return bad(format!(
                    "controller {c:?} on a scenario: fixed, webster, actuated, max-pressure, sotl or model:DIR"
                ));
            }
        }
        if self.scales.is_empty() || self.scales.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
            return bad(format!("--scale {:?}: positive factors", self.scales));
        }
        if self.runs == 0 {
            return bad("--runs must be at least 1".into());
        }
        if !(self.range_m.is_finite() && self.range_m > 0.0) {
            return bad(format!("--range {}: a positive distance (m)", self.range_m));
        }
        self.sim.validate().map_err(Error::Input)?;
        self.sim.only_native(&self.backend).map_err(Error::Input)?;
        Ok(())
    }

    /// The runs in a fixed order: controller, scale, run.
    pub fn jobs(&self) -> Vec<ScenarioJob> {
        let mut v = Vec::new();
        for c in &self.controllers {
            for &scale in &self.scales {
                for run in 0..self.runs {
                    v.push(ScenarioJob {
                        controller: c.clone(),
                        scale,
                        run,
                        sumo_seed: FIRST_EVAL_SEED + self.seed + run as u64,
                    });
                }
            }
        }
        v
    }

    /// The run `job` asks for.
    fn run_of(&self, job: &ScenarioJob) -> ScenarioRun {
        ScenarioRun {
            path: self.scenario.clone(),
            tls: self.tls.clone(),
            begin: self.begin,
            end: self.end,
            warmup: self.warmup_s,
            scale: job.scale,
            sumo_seed: Some(job.sumo_seed),
            range_m: self.range_m,
            ranges: self.ranges.clone(),
            sim: self.sim,
        }
    }
}

/// One run of the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioJob {
    /// Controller spec.
    pub controller: String,
    /// Demand scale.
    pub scale: f64,
    /// Run index.
    pub run: usize,
    /// SUMO's seed.
    pub sumo_seed: u64,
}

impl ScenarioJob {
    fn stem(&self) -> String {
        let safe: String = display_name(&self.controller)
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        format!("{safe}-x{}-{}", self.scale, self.run)
    }
}

/// A finished run.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ScenarioResult {
    /// Controller (display name).
    pub controller: String,
    /// Demand scale.
    pub scale: f64,
    /// Run index.
    pub run: usize,
    /// SUMO's seed.
    pub sumo_seed: u64,
    /// The metrics, in [`METRICS`] order.
    pub values: Vec<f64>,
    /// Wall time (s).
    pub wall_s: f64,
}

/// The values of [`METRICS`] of a run's summary.
pub fn metric_values(s: &ScenarioSummary) -> Vec<f64> {
    let m = &s.network;
    let n = s.junctions.len().max(1) as f64;
    let avg = |f: fn(&vclight_core::metrics::JunctionMetrics) -> f64| {
        s.junctions.values().map(f).sum::<f64>() / n
    };
    vec![
        m.mean_delay_s,
        m.mean_trip_time_s,
        m.mean_waiting_time_s,
        m.mean_time_loss_s,
        m.mean_delay_arrived_s,
        m.scheduled,
        m.arrived,
        m.never_inserted,
        m.teleports,
        s.mean_queue,
        avg(|j| j.throughput),
        avg(|j| j.cumulative_queue_veh_s),
        avg(|j| j.cumulative_waiting_s),
        avg(|j| j.mean_waiting_per_vehicle_s),
    ]
}

/// The controls of `spec` for every light of `layouts` (not controllable ones replay
/// their programs).
fn controls(
    spec: &str,
    r: &crate::simulate::ResolvedRun,
    guard: &PhaseGuard,
    classical: &ClassicalConfig,
) -> Result<Vec<Control>> {
    let input = |e: String| Error::Input(e);
    r.layouts
        .iter()
        .map(|l| match spec.strip_prefix("model:") {
            Some(m) if l.controllable => {
                let dir = Path::new(m.split_once('=').map_or(m, |(_, d)| d));
                let model = ModelPolicy::load(dir)
                    .map_err(|e| input(format!("model {}: {}", dir.display(), crate::chain(&e))))?;
                let c = LinkModelController::new(&display_name(spec), model, l)
                    .map_err(|e| input(crate::chain(&e)))?;
                Ok(Control::Guarded(Box::new(c)))
            }
            Some(_) => Ok(Control::Program),
            None => controller_with(spec, &r.scenario, l, guard, (r.begin, r.end), classical)
                .map_err(input),
        })
        .collect()
}

/// Runs one job on the configuration's backend: natively, or in SUMO (its files in a
/// temporary folder of its own, removed afterwards; SUMO is looked for only then).
pub fn run_job(cfg: &ScenarioEvalConfig, job: &ScenarioJob) -> Result<ScenarioSummary> {
    let r = cfg.run_of(job).resolve()?;
    let guard = PhaseGuard::new(cfg.guard)?;
    let ctl = controls(&job.controller, &r, &guard, &cfg.classical)?;
    let window = Window {
        begin: r.begin,
        end: r.end,
        warmup: cfg.warmup_s,
    };
    let label = display_name(&job.controller);
    let mut s = if cfg.backend == "native" {
        crate::simulate::simulate_controls_native(
            &r.scenario,
            &r.layouts,
            &label,
            ctl,
            &guard,
            window,
            cfg.sim,
        )?
    } else {
        let tools =
            vclight_sumo::locate::SumoTools::find().map_err(|e| Error::Input(e.to_string()))?;
        let dir = temp_dir(&format!("vclight-eval-{}", job.stem()));
        let out = simulate_controls(
            &tools,
            &r.scenario,
            &r.layouts,
            &label,
            ctl,
            &guard,
            window,
            &dir,
        );
        let _ = std::fs::remove_dir_all(&dir);
        out.map_err(|e| Error::Other(e.to_string()))?
    };
    // The junction metrics of the lights controlled, not of those replaying programs.
    s.junctions
        .retain(|id, _| r.layouts.iter().any(|l| l.controllable && &l.id == id));
    Ok(s)
}

/// Runs the grid with `workers` parallel SUMO processes into `out`, skipping runs
/// whose result is already there, then writes the outputs; returns every result.
pub fn evaluate_scenario(
    cfg: &ScenarioEvalConfig,
    out: &Path,
    workers: usize,
    observer: &dyn GridObserver,
) -> Result<Vec<ScenarioResult>> {
    cfg.validate()?;
    // Every controller is checked once, before any run: a model at the wrong layout,
    // an unknown light, a bad window.
    // The report states the window run, the file's bounds included.
    let mut shown = cfg.clone();
    if let Some(first) = cfg.jobs().first() {
        let r = cfg.run_of(first).resolve()?;
        let guard = PhaseGuard::new(cfg.guard)?;
        for c in &cfg.controllers {
            controls(c, &r, &guard, &cfg.classical)?;
        }
        (shown.begin, shown.end) = (Some(r.begin), Some(r.end));
    }
    let runs = out.join("runs");
    std::fs::create_dir_all(&runs).ctx(|| format!("creating {}", runs.display()))?;
    refuse_other(cfg, out)?;
    write_atomic(
        &out.join("config.json"),
        serde_json::to_string_pretty(cfg)?.as_bytes(),
    )?;
    let todo: Vec<ScenarioJob> = cfg
        .jobs()
        .into_iter()
        .filter(|j| !runs.join(format!("{}.json", j.stem())).exists())
        .collect();
    observer.start(todo.len());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(workers.max(1))
        .build()
        .map_err(Error::other)?;
    let errors: Vec<String> = pool.install(|| {
        todo.par_iter()
            .filter_map(|j| {
                let res = run_job(cfg, j).and_then(|s| {
                    let r = ScenarioResult {
                        controller: display_name(&j.controller),
                        scale: j.scale,
                        run: j.run,
                        sumo_seed: j.sumo_seed,
                        values: metric_values(&s),
                        wall_s: s.wall_s,
                    };
                    write_atomic(
                        &runs.join(format!("{}.json", j.stem())),
                        serde_json::to_string_pretty(&r)?.as_bytes(),
                    )?;
                    Ok(())
                });
                observer.run_done();
                res.err().map(|e| {
                    format!(
                        "{} at scale {} run {} (seed {}): {}",
                        display_name(&j.controller),
                        j.scale,
                        j.run,
                        j.sumo_seed,
                        crate::chain(&e)
                    )
                })
            })
            .collect()
    });
    observer.finish();
    if !errors.is_empty() {
        return Err(Error::Other(format!(
            "{} run(s) failed (nothing recorded for them; rerun to retry only those):\n{}",
            errors.len(),
            errors.join("\n")
        )));
    }
    let mut results = Vec::new();
    for j in cfg.jobs() {
        let p = runs.join(format!("{}.json", j.stem()));
        let text = std::fs::read_to_string(&p).ctx(|| format!("reading {}", p.display()))?;
        results.push(
            serde_json::from_str::<ScenarioResult>(&text)
                .map_err(|e| Error::Other(format!("{}: {e}", p.display())))?,
        );
    }
    write_outputs(&shown, out, &results)?;
    Ok(results)
}

/// Refuses a folder holding runs of another scenario or window (its results would mix
/// with these under the same names).
fn refuse_other(cfg: &ScenarioEvalConfig, out: &Path) -> Result<()> {
    let p = out.join("config.json");
    let Ok(text) = std::fs::read_to_string(&p) else {
        return Ok(());
    };
    let Ok(old) = serde_json::from_str::<ScenarioEvalConfig>(&text) else {
        return Ok(());
    };
    let key = |c: &ScenarioEvalConfig| {
        (
            c.scenario.clone(),
            c.tls.clone(),
            c.begin.map(f64::to_bits),
            c.end.map(f64::to_bits),
            c.warmup_s.to_bits(),
            c.range_m.to_bits(),
            c.ranges
                .iter()
                .map(|(k, v)| (k.clone(), v.to_bits()))
                .collect::<Vec<_>>(),
            c.seed,
            c.guard.describe(),
            serde_json::to_string(&c.classical).unwrap_or_default(),
        )
    };
    if key(&old) != key(cfg) {
        return Err(Error::Input(format!(
            "{} holds an evaluation of another scenario, lights, window, range, seed, guard or classical settings; use another --out",
            out.display()
        )));
    }
    // A label standing for another model folder, or another controller, than before.
    if let Some(o) = old.controllers.iter().find(|o| {
        cfg.controllers
            .iter()
            .any(|c| display_name(c) == display_name(o) && c != *o)
    }) {
        return Err(Error::Input(format!(
            "{}: its runs of {} were of {o}; use another label or --out",
            out.display(),
            display_name(o)
        )));
    }
    Ok(())
}

/// Per controller and scale, each metric's mean and standard deviation over runs.
pub type ScenarioSummaryTable = Vec<(String, f64, usize, Vec<(f64, f64)>)>;

/// The summary of `results`, in the configuration's controller and scale order.
pub fn summarise(cfg: &ScenarioEvalConfig, results: &[ScenarioResult]) -> ScenarioSummaryTable {
    let mut t = Vec::new();
    for c in &cfg.controllers {
        let name = display_name(c);
        for &scale in &cfg.scales {
            let rs: Vec<&ScenarioResult> = results
                .iter()
                .filter(|r| r.controller == name && r.scale == scale)
                .collect();
            let stats = (0..METRICS.len())
                .map(|k| mean_std(&rs.iter().map(|r| r.values[k]).collect::<Vec<_>>()))
                .collect();
            t.push((name.clone(), scale, rs.len(), stats));
        }
    }
    t
}

/// Writes `runs.csv`, `summary.csv` and `summary.md`.
pub fn write_outputs(
    cfg: &ScenarioEvalConfig,
    out: &Path,
    results: &[ScenarioResult],
) -> Result<()> {
    let mut csv = format!(
        "controller,scale,run,sumo_seed,{},wall_s\n",
        METRICS.join(",")
    );
    for r in results {
        let v: Vec<String> = r.values.iter().map(|x| format!("{x}")).collect();
        writeln!(
            csv,
            "{},{},{},{},{},{}",
            r.controller,
            r.scale,
            r.run,
            r.sumo_seed,
            v.join(","),
            r.wall_s
        )
        .expect("a String takes writes");
    }
    write_atomic(&out.join("runs.csv"), csv.as_bytes())?;
    let table = summarise(cfg, results);
    let mut head = vec!["controller".to_string(), "scale".into(), "runs".into()];
    for m in METRICS {
        head.push(format!("{m}_mean"));
        head.push(format!("{m}_std"));
    }
    let mut s = head.join(",") + "\n";
    for (c, scale, n, stats) in &table {
        let cells: Vec<String> = stats
            .iter()
            .flat_map(|(m, d)| [format!("{m}"), format!("{d}")])
            .collect();
        writeln!(s, "{c},{scale},{n},{}", cells.join(",")).expect("a String takes writes");
    }
    write_atomic(&out.join("summary.csv"), s.as_bytes())?;
    write_atomic(&out.join("summary.md"), markdown(cfg, &table).as_bytes())?;
    Ok(())
}

/// The readable table: per scale, each controller's mean delay, trip time, waiting and
/// queue (mean ± standard deviation over runs), arrivals and teleports.
pub fn markdown(cfg: &ScenarioEvalConfig, table: &ScenarioSummaryTable) -> String {
    let mut s = String::new();
    let guard = cfg.guard;
    let (on, seeds) = match cfg.sim.describe() {
        _ if cfg.backend != "native" => ("SUMO".to_string(), "SUMO"),
        d if d.is_empty() => ("the native simulator".into(), "engine"),
        d => (format!("the native simulator ({d})"), "engine"),
    };
    writeln!(
        s,
        "{} on {on}, [{}, {}) s, warm-up {} s, {} run(s) each ({seeds} seeds {}…), guard: {}; classical settings: {}\n",
        cfg.scenario.display(),
        cfg.begin.map_or("file".into(), |b| b.to_string()),
        cfg.end.map_or("file".into(), |e| e.to_string()),
        cfg.warmup_s,
        cfg.runs,
        FIRST_EVAL_SEED + cfg.seed,
        guard.describe(),
        if cfg.classical == ClassicalConfig::tuned() {
            "tuned on the testbed (docs/classical-tuning.md)"
        } else if cfg.classical == ClassicalConfig::default() {
            "SPEC §8's"
        } else {
            "as in config.json"
        }
    )
    .expect("a String takes writes");
    let col = |name: &str| METRICS.iter().position(|m| *m == name).expect("a metric");
    let shown = [
        ("mean delay (s)", col("mean_delay_s")),
        ("trip time (s)", col("mean_trip_time_s")),
        ("waiting (s)", col("mean_waiting_time_s")),
        ("queue (veh)", col("mean_queue")),
        ("arrived", col("arrived")),
        ("teleports", col("teleports")),
    ];
    for &scale in &cfg.scales {
        writeln!(s, "### demand × {scale}\n").expect("a String takes writes");
        let head: Vec<&str> = shown.iter().map(|x| x.0).collect();
        writeln!(s, "| controller | {} |", head.join(" | ")).expect("a String takes writes");
        writeln!(s, "|---|{}", "---:|".repeat(shown.len())).expect("a String takes writes");
        for (c, sc, _, stats) in table.iter().filter(|r| r.1 == scale) {
            debug_assert_eq!(*sc, scale);
            let cells: Vec<String> = shown
                .iter()
                .map(|&(_, k)| format!("{:.1} ± {:.1}", stats[k].0, stats[k].1))
                .collect();
            writeln!(s, "| {c} | {} |", cells.join(" | ")).expect("a String takes writes");
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> ScenarioEvalConfig {
        ScenarioEvalConfig {
            scenario: "x.sumocfg".into(),
            tls: vec![],
            begin: None,
            end: None,
            warmup_s: 0.0,
            controllers: vec!["fixed".into(), "model:ppo=runs/m".into()],
            scales: vec![1.0, 2.0],
            runs: 3,
            seed: 5,
            range_m: 500.0,
            ranges: Default::default(),
            backend: "sumo".into(),
            guard: GuardConfig::comparison(),
            classical: ClassicalConfig::tuned(),
            sim: Default::default(),
        }
    }

    /// Controller × scale × run, every controller and scale on the same seeds
    /// 10 005, 10 006, 10 007 (common random numbers), the model under its label.
    #[test]
    fn jobs_share_seeds_across_controllers() {
        let jobs = cfg().jobs();
        assert_eq!(jobs.len(), 12);
        let seeds: Vec<u64> = jobs.iter().map(|j| j.sumo_seed).collect();
        assert_eq!(
            &seeds[..6],
            &[10_005, 10_006, 10_007, 10_005, 10_006, 10_007]
        );
        assert_eq!(jobs[6].stem(), "ppo-x1-0");
        assert_eq!(jobs[11].stem(), "ppo-x2-2");
    }

    #[test]
    fn bad_settings_are_named() {
        let mut c = cfg();
        c.backend = "native".into();
        c.validate().unwrap();
        c.backend = "cityflow".into();
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .contains("unknown backend \"cityflow\""));
        let mut c = cfg();
        c.controllers = vec!["greedy".into()];
        assert!(c.validate().unwrap_err().to_string().contains("\"greedy\""));
        let mut c = cfg();
        c.scales = vec![0.0];
        assert!(c.validate().unwrap_err().to_string().contains("--scale"));
        assert!(cfg().validate().is_ok());
    }

    /// Two runs of fixed at scale 1: delay 10 and 20 → mean 15, sample std 7.07.
    #[test]
    fn summary_means_and_spreads_by_hand() {
        let c = cfg();
        let r = |run: usize, d: f64| ScenarioResult {
            controller: "fixed".into(),
            scale: 1.0,
            run,
            sumo_seed: 10_005 + run as u64,
            values: vec![d; METRICS.len()],
            wall_s: 1.0,
        };
        let t = summarise(&c, &[r(0, 10.0), r(1, 20.0)]);
        assert_eq!((t[0].0.as_str(), t[0].1, t[0].2), ("fixed", 1.0, 2));
        assert!((t[0].3[0].0 - 15.0).abs() < 1e-12);
        assert!((t[0].3[0].1 - 50f64.sqrt()).abs() < 1e-12);
        // The model has no runs at scale 1: NaN, not a number made up.
        assert_eq!(t[2].2, 0);
        assert!(t[2].3[0].0.is_nan());
        let md = markdown(&c, &t);
        assert!(md.contains("| fixed | 15.0 ± 7.1 |"), "{md}");
    }
}
