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
    /// Output folder (tune_<controller>.csv and .json)
    #[arg(long, default_value = "runs/tune")]
    pub out: std::path::PathBuf,
}

/// Runs the search and prints the best rows.
pub fn run(a: Args) -> anyhow::Result<()> {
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
    let table = tune(&cfg, jobs)?;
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
