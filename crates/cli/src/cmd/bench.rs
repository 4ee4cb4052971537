//! `vclight bench`: speed measurements (reported, never asserted in tests).

/// Arguments of `vclight bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// What to measure: `sim` (native simulator, one hour at 2000 veh/h, fixed time),
    /// `sumo` (the SUMO backend reading the full state each step, beside bare `sumo`),
    /// `rl` (a batch-64 training step of PPO and of the DQN) or `deploy` (decisions of
    /// the deployment path on recorded frames).
    target: String,
    /// Repetitions (the median is reported).
    #[arg(long, default_value_t = 7)]
    runs: usize,
    /// Demand (veh/h).
    #[arg(long, default_value_t = 2000.0)]
    flow: f64,
    /// Also run bare `sumo` on the same scenario, when SUMO is installed.
    #[arg(long)]
    sumo: bool,
    /// `bench sim` on SUMO scenarios instead of the testbed (`.sumocfg` files, comma
    /// separated): the file's window with its programs, beside bare `sumo` with `--sumo`.
    #[arg(long, value_delimiter = ',')]
    scenario: Vec<std::path::PathBuf>,
    /// Model folder for `bench deploy` (default: a freshly initialised VCL-PPO).
    #[arg(long)]
    model: Option<std::path::PathBuf>,
    /// `bench deploy`: also write its frames as JSON lines to this file, with the
    /// intersection id `@ID@` and the time `12345.0` as placeholders for a load
    /// generator to fill in (`scripts/loadtest` does).
    #[arg(long)]
    frames_out: Option<std::path::PathBuf>,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    use vclight_eval::bench;
    match a.target.as_str() {
        "sim" if !a.scenario.is_empty() => {
            for p in &a.scenario {
                let b = bench::scenario_sim(p, a.runs, a.sumo, &mut |k, s| {
                    eprintln!("{} run {}: {:.1} ms", p.display(), k + 1, s * 1e3)
                })?;
                println!("{b}");
            }
        }
        "sim" => {
            let w = bench::native_sim(a.flow, a.runs, &mut |k, s| {
                eprintln!("run {}: {:.1} ms", k + 1, s * 1e3)
            })?;
            println!("{w}");
            if a.sumo {
                let (version, sumo) = bench::bare_sumo_testbed(a.flow)?;
                let x = sumo / w.median_s();
                println!("bare sumo ({version}): {sumo:.2} s for the same hour: native is {x:.0}x faster");
            }
        }
        "sumo" => println!(
            "{}",
            bench::sumo_backend(a.flow, a.runs, &mut |k, w, steps| {
                eprintln!("backend run {}: {w:.2} s ({steps} vehicle-steps)", k + 1)
            })?
        ),
        "rl" => println!("{}", bench::rl_steps(a.runs)?),
        "deploy" => println!(
            "{}",
            bench::deploy_latency(a.model.as_deref(), a.frames_out.as_deref())?
        ),
        other => {
            return Err(crate::InputError(format!(
                "unknown bench target {other:?} (sim, sumo, rl or deploy)"
            ))
            .into())
        }
    }
    Ok(())
}
