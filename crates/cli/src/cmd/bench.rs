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
        "sim" => {
            let w = bench::native_sim(a.flow, a.runs, &mut |k, s| {
                eprintln!("run {}: {:.1} ms", k + 1, s * 1e3)
            })?;
            let med = w.median_s();
            println!(
                "native: one simulated hour at {} veh/h (fixed time, seed 1)",
                a.flow
            );
            println!(
                "  median wall {:.1} ms over {} runs (min {:.1} ms)",
                med * 1e3,
                w.walls_s.len(),
                w.walls_s[0] * 1e3
            );
            println!(
                "  {:.0} simulated s per wall s, {:.2} M vehicle-updates/s ({} vehicle-steps)",
                3600.0 / med,
                w.vehicle_steps as f64 / med / 1e6,
                w.vehicle_steps
            );
            if a.sumo {
                let (version, sumo) = bench::bare_sumo_testbed(a.flow)?;
                println!(
                    "bare sumo ({version}): {sumo:.2} s for the same hour: native is {:.0}x faster",
                    sumo / med
                );
            }
        }
        "sumo" => {
            let s = bench::sumo_backend(a.flow, a.runs, &mut |k, w, steps| {
                eprintln!("backend run {}: {w:.2} s ({steps} vehicle-steps)", k + 1)
            })?;
            let (w, b) = (s.backend.median_s(), s.bare_s[s.bare_s.len() / 2]);
            println!(
                "SUMO backend ({}), one hour at {} veh/h, fixed time, full state each step:",
                s.version, a.flow
            );
            println!(
                "  backend (load + export + run): {w:.2} s = {:.0} steps/s",
                3600.0 / w
            );
            println!(
                "  bare sumo on the same files:   {b:.2} s = {:.0} steps/s",
                3600.0 / b
            );
            println!("  backend / bare time: {:.2}", w / b);
        }
        "rl" => {
            let r = bench::rl_steps(a.runs)?;
            let threads = std::env::var("RAYON_NUM_THREADS").unwrap_or_else(|_| "default".into());
            println!("candle 0.11 CPU, RAYON_NUM_THREADS={threads}");
            println!(
                "  infer_b1 (actor softmax + critic): {:.3} ms",
                r.infer_b1_ms
            );
            println!(
                "  infer_b1_frozen (actor softmax, vclight_rl::infer, as deployed): {:.3} ms",
                r.infer_b1_frozen_ms
            );
            println!(
                "  ppo_train_b64 (actor+critic fwd+bwd+Adam): {:.2} ms",
                r.ppo_train_b64_ms
            );
            println!(
                "  dqn_train_b64 (online fwd+bwd, target fwd, Adam): {:.2} ms",
                r.dqn_train_b64_ms
            );
        }
        "deploy" => {
            let d = bench::deploy_latency(a.model.as_deref(), a.frames_out.as_deref())?;
            let n = d.latencies_us.len();
            println!(
                "decision latency in-process ({n} decisions, {} vehicles per frame on average):",
                d.vehicles_per_frame
            );
            println!(
                "  p50 {:.0} µs  p99 {:.0} µs  max {:.0} µs  ({:.0} decisions/s on one thread)",
                d.quantile_us(0.5),
                d.quantile_us(0.99),
                d.quantile_us(1.0),
                1e6 / (d.latencies_us.iter().sum::<f64>() / n as f64)
            );
        }
        other => {
            return Err(crate::InputError(format!(
                "unknown bench target {other:?} (sim, sumo, rl or deploy)"
            ))
            .into())
        }
    }
    Ok(())
}
