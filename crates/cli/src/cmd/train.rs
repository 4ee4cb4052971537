//! `vclight train`: train a DQN or PPO signal controller (the loop is
//! `vclight_train`'s); and [`Bar`], the observer that draws a training run's progress
//! bar and learning-curve plot for every command that trains.

use crate::InputError;
use std::path::PathBuf;
use vclight_core::partition::Scheme;
use vclight_rl::checkpoint::Algo;
use vclight_train::setup::{prepare_out, resolve_config};
use vclight_train::{moving_average, Observer, Overrides, Progress, Saving, TrainConfig};

/// Arguments of `vclight train`. Settings left out come from `--config` (or, with
/// `--resume`, from the run's saved config.toml), else from the defaults shown.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Preset the configuration starts from: vclight (a 5 s green step under the
    /// comparison guard, demand over 500–3000 veh/h, 400 episodes) or paper (the
    /// paper's setup exactly: 15 s green, 3000 episodes) [default: vclight, or the
    /// --config file's own]
    #[arg(long)]
    preset: Option<vclight_train::Preset>,
    /// Algorithm: ppo or dqn [default: ppo]
    #[arg(long, value_parser = parse_algo)]
    algo: Option<Algo>,
    /// State partition: vcl, fcl or lane (one cell per lane) [default: vcl]
    #[arg(long)]
    state: Option<Scheme>,
    /// Detection range (m) [default: 500]
    #[arg(long)]
    range: Option<f64>,
    /// Range-randomised training: each episode's range drawn from [A, B] m (with --range-max)
    #[arg(long, value_name = "A")]
    range_min: Option<f64>,
    #[arg(long, value_name = "B", help = "See --range-min")]
    range_max: Option<f64>,
    /// State features: paper (counts, historical maxima) or physical (densities, fixed scale) [default: paper]
    #[arg(long)]
    features: Option<vclight_core::state::Features>,
    /// Reward: paper, diff-waiting, queue, pressure, delay, throughput (vehicles into the junction) or network (minus the vehicles on and waiting to enter the network, the same for every light), or a sum (0.5*queue+paper) [default: paper]
    #[arg(long, value_parser = |s: &str| vclight_core::rewards::RewardSpec::parse(s).map_err(|e| e.to_string()))]
    reward: Option<vclight_core::rewards::RewardSpec>,
    /// Feed the networks the phase one-hot, elapsed green and time since each phase was served
    #[arg(long)]
    phase_obs: bool,
    /// With --design phase-scoring: feed the networks, per action, how full the lanes it
    /// sends vehicles into are (spillback, which the VCL state of the roads in cannot show)
    #[arg(long)]
    exit_obs: bool,
    /// PPO's networks: cnn (the paper's, a shared model padded to the most rows and
    /// actions) or phase-scoring (each action scored from the rows it serves; no
    /// parameter depends on a junction's rows or actions; scenarios only) [default: cnn]
    #[arg(long, value_parser = |s: &str| vclight_rl::ppo::Design::by_name(s).ok_or_else(|| format!("unknown design {s:?} (cnn or phase-scoring)")))]
    design: Option<vclight_rl::ppo::Design>,
    /// Cells per lane, vcl and fcl (lane has one) [default: 10]
    #[arg(long)]
    cells: Option<usize>,
    /// First-cell length (m, VCL) [default: 7]
    #[arg(long)]
    first: Option<f64>,
    /// Episodes, one simulated horizon each [default: the preset's, 400 or 3000]
    #[arg(long)]
    episodes: Option<usize>,
    /// Seed [default: 0]
    #[arg(long)]
    seed: Option<u64>,
    /// A fixed demand (veh/h) instead of the preset's schedule (paper: 400·U{3..6}; vclight: U[500, 3000])
    #[arg(long, conflicts_with = "stochastic")]
    flow: Option<f64>,
    /// Use the paper's stochastic-demand schedule.
    #[arg(long)]
    stochastic: bool,
    /// Parallel environments [default: 2]
    #[arg(long)]
    envs: Option<usize>,
    /// Episode length (s) [default: 3600]
    #[arg(long)]
    horizon: Option<f64>,
    /// Simulation backend: native or sumo [default: native]
    #[arg(long)]
    backend: Option<String>,
    /// Start from this trained model (a `vclight train` folder) instead of fresh
    /// weights: fine-tuning, e.g. `--backend sumo --init MODEL` from a natively trained
    /// one. Same algorithm and state partition required.
    #[arg(long)]
    init: Option<PathBuf>,
    /// A TOML configuration (any field of the saved config.toml); flags override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "runs/train")]
    out: PathBuf,
    /// Continue the run in --out from its last checkpoint (from the beginning if it
    /// never reached one). Flags given with it must agree with the saved run, but
    /// --episodes may extend it.
    #[arg(long)]
    resume: bool,
    /// Train a new model into an --out that already holds one, replacing it.
    #[arg(long, conflicts_with = "resume")]
    force: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Train at the traffic lights of a SUMO scenario (a `.sumocfg`; `testbed`, the
    /// default, is the paper's network): rows and actions from the junctions' layouts,
    /// recorded in the model; either backend (native: the scenario's own files in the
    /// native simulator). Several, comma-separated, train one shared
    /// model on all of them at once (episodes take them in turn).
    #[arg(long, value_delimiter = ',')]
    scenario: Vec<String>,
    /// On a scenario: the traffic lights one shared policy drives, comma-separated
    /// (default: every controllable one); lights of different layouts share one PPO
    /// padded to the most rows and actions.
    #[arg(long, value_delimiter = ',')]
    tls: Vec<String>,
    /// On a scenario: begin (s; default: the file's).
    #[arg(long)]
    begin: Option<f64>,
    /// On a scenario: end (s; default: the file's).
    #[arg(long)]
    end: Option<f64>,
    /// On a scenario: each episode's demand scale, drawn from [A, B] (`A` or `A,B`) [default: 1]
    #[arg(long, value_delimiter = ',')]
    scale: Vec<f64>,
    /// On a scenario: the sensors' range of single lights, `ID=METRES,…` (the others
    /// --range); each light's rows get the partition of its own range.
    #[arg(long, value_parser = vclight_core::layout::parse_ranges)]
    tls_range: Option<std::collections::BTreeMap<String, f64>>,
    #[command(flatten)]
    native: crate::cmd::netsim::SimArgs,
}

fn parse_algo(s: &str) -> Result<Algo, String> {
    match s {
        "ppo" => Ok(Algo::Ppo),
        "dqn" => Ok(Algo::Dqn),
        o => Err(format!("unknown algorithm {o:?} (ppo or dqn)")),
    }
}

impl Args {
    /// The settings these flags give.
    fn overrides(&self) -> Overrides {
        Overrides {
            preset: self.preset,
            algo: self.algo,
            scheme: self.state,
            range_m: self.range,
            cells: self.cells,
            first_cell_m: self.first,
            episodes: self.episodes,
            seed: self.seed,
            flow: self.flow,
            stochastic: self.stochastic,
            envs: self.envs,
            horizon_s: self.horizon,
            backend: self.backend.clone(),
            init: self.init.clone(),
            range_min_m: self.range_min,
            range_max_m: self.range_max,
            features: self.features,
            reward: self.reward,
            phase_obs: self.phase_obs,
            exit_obs: self.exit_obs,
            design: self.design,
            scenario: self.scenario_training(),
        }
    }

    /// Refuses flags that would be ignored: the testbed's demand and horizon on a
    /// scenario, the scenario's lights, window and scale without one.
    fn check_scenario_flags(&self) -> Result<(), InputError> {
        if self.scenario.len() > 1 && self.scenario.iter().any(|p| p == "testbed") {
            return Err(InputError(
                "--scenario: the testbed trains on its own (its environment is the paper's); list only .sumocfg files to train on several at once".into(),
            ));
        }
        let on_scenario = self.scenario.iter().any(|p| p != "testbed");
        let flags: Vec<(bool, &str)> = if on_scenario {
            vec![
                (self.flow.is_some(), "--flow"),
                (self.stochastic, "--stochastic"),
                (self.horizon.is_some(), "--horizon"),
                (self.scale.len() > 2, "--scale (A or A,B)"),
            ]
        } else {
            vec![
                (!self.tls.is_empty(), "--tls"),
                (self.tls_range.is_some(), "--tls-range"),
                (self.native.sim.is_some(), "--sim"),
                (self.begin.is_some(), "--begin"),
                (self.end.is_some(), "--end"),
                (!self.scale.is_empty(), "--scale"),
            ]
        };
        match flags.iter().find(|f| f.0) {
            Some((_, f)) if on_scenario => Err(InputError(format!(
                "{f}: not on a scenario (its demand is its own, scaled by --scale A,B; an episode is its window, --begin to --end)"
            ))),
            Some((_, f)) => Err(InputError(format!(
                "{f}: only with --scenario PATH (a SUMO scenario)"
            ))),
            None => Ok(()),
        }
    }

    /// The scenarios these flags name (`None`: the testbed).
    fn scenario_training(&self) -> Option<vclight_train::scenario::ScenarioTraining> {
        let (path, also) = self.scenario.split_first()?;
        if self.scenario == ["testbed"] {
            return None;
        }
        let scale = match self.scale.as_slice() {
            [] => [1.0, 1.0],
            [a] => [*a, *a],
            [a, b, ..] => [*a, *b],
        };
        Some(vclight_train::scenario::ScenarioTraining {
            path: path.into(),
            tls: self.tls.clone(),
            begin: self.begin,
            end: self.end,
            scale,
            also: also.iter().map(Into::into).collect(),
            ranges: self.tls_range.clone().unwrap_or_default(),
            sim: self.native.sim.unwrap_or_default(),
        })
    }
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    a.check_scenario_flags()?;
    let cfg = resolve_config(&a.out, a.resume, a.config.as_deref(), &a.overrides())?;
    cfg.validate()?;
    // An unknown backend is refused before anything is written.
    if !vclight_train::backend::NAMES.contains(&cfg.backend.as_str()) {
        return Err(InputError(format!(
            "unknown backend {:?} (native or sumo)",
            cfg.backend
        ))
        .into());
    }
    prepare_out(&a.out, a.resume, a.force)?;
    let t = std::time::Instant::now();
    let settings = vclight_train::BackendSettings {
        sumo_work_dir: Some(a.out.join("sumo-runs")),
    };
    let curve = if cfg.scenario.is_some() {
        vclight_train::scenario::train_scenario(&cfg, &a.out, a.resume, &mut Bar::new(a.quiet))?
    } else {
        vclight_train::Trainer::new(&cfg, &a.out)
            .resume(a.resume)
            .run(
                &|_| vclight_train::make_backend(&cfg.backend, &settings),
                &mut Bar::new(a.quiet),
            )?
    };
    eprintln!(
        "preset {}: {} s green step; guard: {}",
        cfg.preset,
        cfg.env.green_s,
        cfg.env.guard.describe()
    );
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

/// The command line's view of a training run: a progress bar (hidden when quiet), the
/// pedestrian warning, notices on stderr, and `learning_curve.png` at each checkpoint.
pub struct Bar {
    bar: indicatif::ProgressBar,
}

impl Bar {
    /// A progress bar, or none when `quiet`.
    pub fn new(quiet: bool) -> Self {
        let bar = if quiet {
            indicatif::ProgressBar::hidden()
        } else {
            indicatif::ProgressBar::new(0)
        };
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:30}] ep {pos}/{len} {msg}",
            )
            .expect("template")
            .progress_chars("=> "),
        );
        Self { bar }
    }
}

impl Observer for Bar {
    fn begin(&mut self, cfg: &TrainConfig) {
        crate::warn_pedestrian(cfg.env.green_s);
        self.bar.set_length(cfg.episodes as u64);
    }
    fn notice(&mut self, message: &str) {
        eprintln!("{message}");
    }
    fn start(&mut self, first: usize) {
        self.bar.set_position(first as u64);
    }
    fn progress(&mut self, p: &Progress<'_>) {
        self.bar.set_position(p.episodes_done as u64);
        self.bar.set_message(format!(
            "mean reward (25 ep) {:.3}  {:.2} ep/s",
            p.mean_reward_recent, p.episodes_per_s
        ));
    }
    fn saving(&mut self, s: &Saving<'_>) -> vclight_train::Result<()> {
        plot_curve(s).map_err(|e| vclight_train::Error::Other(format!("{e:#}")))
    }
    fn finish(&mut self) {
        self.bar.finish_and_clear();
    }
}

/// `learning_curve.png`: the mean reward per decision of each episode and its
/// 25-episode moving average.
fn plot_curve(s: &Saving<'_>) -> anyhow::Result<()> {
    let curve = s.curve;
    let pts: Vec<(f64, f64, f64)> = curve
        .iter()
        .map(|r| (r.episode as f64, r.reward_mean, 0.0))
        .collect();
    let w = 25usize;
    let means: Vec<f64> = curve.iter().map(|r| r.reward_mean).collect();
    let ma = moving_average(&means, w)
        .into_iter()
        .enumerate()
        .map(|(i, m)| (i as f64, m, 0.0))
        .collect();
    crate::plot::lines(
        &s.out.join("learning_curve.png"),
        &format!("{} learning curve", s.cfg.algo),
        "episode",
        "mean reward per decision",
        &[
            ("per episode".to_string(), pts),
            (format!("moving average ({w})"), ma),
        ],
        false,
    )
}
