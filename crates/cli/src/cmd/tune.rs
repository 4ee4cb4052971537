//! `vclight tune`: search a classical controller's settings on training seeds under the
//! comparison guard ([`vclight_eval::tune`]) and write the ranked table.

use vclight_eval::tune::{parse_axis, tune, TuneConfig};

/// The `tune` flags.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Controller: webster, actuated, max-pressure or sotl
    #[arg(long)]
    pub controller: String,
    /// Demand levels (veh/h), comma-separated [default: 500,1000,1500,2000,2500,3000]
    #[arg(long, value_delimiter = ',')]
    pub flows: Vec<f64>,
    /// Training seeds (0–999), comma-separated [default: 1,2,3,4,5]
    #[arg(long, value_delimiter = ',')]
    pub seeds: Vec<u64>,
    /// A setting and its values, `NAME=V1,V2,…`; repeatable; replaces the default grid
    #[arg(long)]
    pub grid: Vec<String>,
    /// Simulated seconds per run
    #[arg(long, default_value_t = 3600.0)]
    pub duration: f64,
    /// Warm-up (s) before measuring
    #[arg(long, default_value_t = 900.0)]
    pub warmup: f64,
    /// Parallel workers (default: all cores)
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Output folder (tune_<controller>.csv and .json; on a scenario also
    /// classical_<controller>.toml, the winner's settings)
    #[arg(long, default_value = "runs/tune")]
    pub out: std::path::PathBuf,
    /// Search on a SUMO scenario (a `.sumocfg`) instead of the testbed, scored by mean
    /// delay; its SUMO seeds are --seeds
    #[arg(long)]
    pub scenario: Option<String>,
    /// On a scenario: the lights (default: every controllable one)
    #[arg(long, value_delimiter = ',')]
    pub tls: Vec<String>,
    /// On a scenario: begin (s; default: the file's)
    #[arg(long)]
    pub begin: Option<f64>,
    /// On a scenario: end (s; default: the file's)
    #[arg(long)]
    pub end: Option<f64>,
    /// On a scenario: demand scales, comma-separated [default: 1]
    #[arg(long, value_delimiter = ',')]
    pub scale: Vec<f64>,
    /// On a scenario: the settings the search starts from (a classical_*.toml of an
    /// earlier search) [default: the testbed's tuned ones]
    #[arg(long)]
    pub classical: Option<std::path::PathBuf>,
    /// On a scenario: the backend the candidates run on, sumo or native (the seeds then
    /// seed the native engine) [default: sumo]
    #[arg(long)]
    pub backend: Option<String>,
}

/// Runs the search and prints the best rows.
pub fn run(a: Args) -> anyhow::Result<()> {
    if let Some(path) = &a.scenario {
        return scenario(&a, path);
    }
    if a.backend.is_some() {
        return Err(crate::InputError(
            "--backend: on a scenario only (the testbed's search runs natively)".into(),
        )
        .into());
    }
    let mut cfg = TuneConfig::new(&a.controller)?;
    if !a.flows.is_empty() {
        cfg.flows = a.flows;
    }
    if !a.seeds.is_empty() {
        cfg.seeds = a.seeds;
    }
    if !a.grid.is_empty() {
        cfg.grid = a
            .grid
            .iter()
            .map(|s| parse_axis(s))
            .collect::<Result<_, _>>()?;
    }
    cfg.duration_s = a.duration;
    cfg.warmup_s = a.warmup;
    let jobs = a.jobs.unwrap_or_else(rayon::current_num_threads);
    let table = tune(&cfg, jobs, &crate::cmd::evaluate::GridBar::default())?;
    table.write(&a.out)?;
    let names: Vec<&str> = cfg.grid.iter().map(|x| x.name.as_str()).collect();
    println!(
        "{} under the comparison guard, {}",
        cfg.controller, table.score
    );
    for r in table.rows.iter().take(5) {
        let set: Vec<String> = names
            .iter()
            .zip(&r.values)
            .map(|(n, v)| format!("{n}={v}"))
            .collect();
        println!(
            "#{} {}: score {:.3}, mean cumulative waiting {:.0} s",
            r.rank,
            set.join(" "),
            r.score,
            r.cumulative_waiting_s
        );
    }
    println!(
        "{} candidates in {:.1} s; table in {}",
        table.rows.len(),
        table.wall_s,
        a.out.display()
    );
    Ok(())
}

/// `tune --scenario`: the search on a scenario, in SUMO or natively
/// ([`vclight_eval::scenario_tune`]).
fn scenario(a: &Args, path: &str) -> anyhow::Result<()> {
    use vclight_eval::scenario_tune::{tune_scenario, ScenarioTuneConfig};
    if !a.flows.is_empty() {
        return Err(crate::InputError("--flows: not on a scenario (use --scale)".into()).into());
    }
    let guard = vclight_core::guard::GuardConfig::comparison();
    let classical = match &a.classical {
        Some(p) => vclight_eval::experiments::read_toml(p)?,
        None => vclight_core::controllers::ClassicalConfig::for_guard(&guard),
    };
    let base = vclight_eval::scenario_grid::ScenarioEvalConfig {
        scenario: path.into(),
        tls: a.tls.clone(),
        begin: a.begin,
        end: a.end,
        warmup_s: 0.0,
        controllers: vec![a.controller.clone()],
        scales: if a.scale.is_empty() {
            vec![1.0]
        } else {
            a.scale.clone()
        },
        runs: 1,
        seed: 0,
        range_m: 500.0,
        ranges: Default::default(),
        backend: a.backend.clone().unwrap_or_else(|| "sumo".into()),
        guard,
        classical,
        sim: Default::default(),
    };
    base.validate()?;
    let grid = if a.grid.is_empty() {
        vclight_eval::tune::default_grid(&a.controller)?
    } else {
        a.grid
            .iter()
            .map(|s| parse_axis(s))
            .collect::<Result<_, _>>()?
    };
    let cfg = ScenarioTuneConfig {
        base,
        controller: a.controller.clone(),
        seeds: if a.seeds.is_empty() {
            vec![1, 2, 3]
        } else {
            a.seeds.clone()
        },
        grid,
    };
    let jobs = a.jobs.unwrap_or_else(rayon::current_num_threads);
    let table = tune_scenario(&cfg, jobs, &crate::cmd::evaluate::GridBar::default())?;
    table.write(&a.out)?;
    let names: Vec<&str> = cfg.grid.iter().map(|x| x.name.as_str()).collect();
    println!(
        "{} on {path} {} under the comparison guard: mean delay relative to the best candidate per scale, averaged",
        cfg.controller,
        if cfg.base.backend == "native" {
            "natively"
        } else {
            "in SUMO"
        }
    );
    for r in table.rows.iter().take(5) {
        let set: Vec<String> = names
            .iter()
            .zip(&r.values)
            .map(|(n, v)| format!("{n}={v}"))
            .collect();
        let d: Vec<String> = r.delay_by_scale.iter().map(|d| format!("{d:.1}")).collect();
        println!(
            "#{} {}: score {:.3}, mean delay {} s",
            r.rank,
            set.join(" "),
            r.score,
            d.join(" / ")
        );
    }
    println!(
        "{} candidates in {:.1} s; table and classical_{}.toml in {}",
        table.rows.len(),
        table.wall_s,
        cfg.controller,
        a.out.display()
    );
    Ok(())
}
