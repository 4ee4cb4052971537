//! `vclight train`: train a DQN or PPO signal controller.

use crate::train::{train, DemandSchedule, TrainConfig};
use crate::InputError;
use std::path::PathBuf;
use vclight_core::partition::{PartitionSpec, Scheme};
use vclight_rl::checkpoint::Algo;

/// Arguments of `vclight train`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Algorithm: ppo or dqn.
    #[arg(long, default_value = "ppo", value_parser = parse_algo)]
    algo: Algo,
    /// State partition: vcl, fcl or lane (one cell per lane).
    #[arg(long, default_value = "vcl")]
    state: Scheme,
    /// Detection range (m).
    #[arg(long, default_value_t = 500.0)]
    range: f64,
    /// Cells per lane.
    #[arg(long, default_value_t = 10)]
    cells: usize,
    /// First-cell length (m, VCL).
    #[arg(long, default_value_t = 7.0)]
    first: f64,
    /// Episodes.
    #[arg(long)]
    episodes: Option<usize>,
    /// Seed.
    #[arg(long)]
    seed: Option<u64>,
    /// A fixed demand (veh/h) instead of the paper's 400·U{3..6}.
    #[arg(long)]
    flow: Option<f64>,
    /// Use the paper's stochastic-demand schedule.
    #[arg(long)]
    stochastic: bool,
    /// Parallel environments.
    #[arg(long)]
    envs: Option<usize>,
    /// Episode length (s).
    #[arg(long)]
    horizon: Option<f64>,
    /// Simulation backend: native or sumo.
    #[arg(long)]
    backend: Option<String>,
    /// A TOML configuration (any field of the saved config.toml); flags override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "runs/train")]
    out: PathBuf,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    resume: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

fn parse_algo(s: &str) -> Result<Algo, String> {
    match s {
        "ppo" => Ok(Algo::Ppo),
        "dqn" => Ok(Algo::Dqn),
        o => Err(format!("unknown algorithm {o:?} (ppo or dqn)")),
    }
}

/// Builds the configuration from flags (over `--config`, or over the saved config when
/// resuming).
pub fn config_from(a: &Args) -> anyhow::Result<TrainConfig> {
    let mut cfg = if a.resume {
        let p = a.out.join("config.toml");
        let t = std::fs::read_to_string(&p)
            .map_err(|e| InputError(format!("--resume: {}: {e}", p.display())))?;
        let mut c: TrainConfig =
            toml::from_str(&t).map_err(|e| InputError(format!("{}: {e}", p.display())))?;
        if let Some(e) = a.episodes {
            c.episodes = e;
        }
        return Ok(c);
    } else if let Some(p) = &a.config {
        let t =
            std::fs::read_to_string(p).map_err(|e| InputError(format!("{}: {e}", p.display())))?;
        toml::from_str(&t).map_err(|e| InputError(format!("{}: {e}", p.display())))?
    } else {
        TrainConfig::default()
    };
    cfg.algo = a.algo;
    cfg.env.partition = PartitionSpec {
        scheme: a.state,
        cells: a.cells,
        first_cell_m: a.first,
    };
    cfg.env.range_m = a.range;
    if let Some(e) = a.episodes {
        cfg.episodes = e;
    }
    if let Some(s) = a.seed {
        cfg.seed = s;
    }
    if let Some(f) = a.flow {
        cfg.demand = DemandSchedule::Fixed { flow: f };
    }
    if a.stochastic {
        cfg.demand = DemandSchedule::Stochastic;
    }
    if let Some(n) = a.envs {
        cfg.envs = n;
    }
    if let Some(h) = a.horizon {
        cfg.env.horizon_s = h;
    }
    if let Some(b) = &a.backend {
        cfg.backend = b.clone();
    }
    Ok(cfg)
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let cfg = config_from(&a)?;
    cfg.validate()?;
    let t = std::time::Instant::now();
    let curve = match cfg.backend.as_str() {
        "native" => train(
            &cfg,
            &a.out,
            a.resume,
            &|_| Ok(vclight_sim::NativeBackend::default()),
            a.quiet,
        )?,
        "sumo" => {
            let dir = a.out.join("sumo-runs");
            train(
                &cfg,
                &a.out,
                a.resume,
                &|_| {
                    Ok(vclight_sumo::SumoBackend::new(vclight_sumo::SumoConfig {
                        work_dir: Some(dir.clone()),
                        ..Default::default()
                    })?)
                },
                a.quiet,
            )?
        }
        other => {
            return Err(InputError(format!("unknown backend {other:?} (native or sumo)")).into())
        }
    };
    let last = &curve[curve.len().saturating_sub(25)..];
    let mean = last.iter().map(|r| r.reward_mean).sum::<f64>() / last.len().max(1) as f64;
    eprintln!(
        "trained {} for {} episodes in {:.1} s (mean reward of the last {}: {mean:.3}); outputs in {}",
        cfg.algo,
        curve.len(),
        t.elapsed().as_secs_f64(),
        last.len(),
        a.out.display()
    );
    Ok(())
}
