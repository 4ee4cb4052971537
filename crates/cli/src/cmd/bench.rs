//! `vclight bench`: speed measurements (reported, never asserted in tests).

use crate::cmd::simulate::simulate_native;
use std::time::Instant;

/// Arguments of `vclight bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// What to measure: `sim` (native simulator, one hour at 2000 veh/h, fixed time)
    /// or `sumo` (the SUMO backend reading the full state each step, beside bare `sumo`).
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
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    match a.target.as_str() {
        "sim" => {}
        "sumo" => return bench_sumo(&a),
        other => {
            return Err(
                crate::InputError(format!("unknown bench target {other:?} (sim or sumo)")).into(),
            )
        }
    }
    let mut walls = Vec::new();
    let mut steps = 0;
    for k in 0..a.runs.max(1) {
        let s = simulate_native(a.flow, 3600.0, 1, 0.1)?;
        walls.push(s.wall_s);
        steps = s.vehicle_steps;
        eprintln!("run {}: {:.1} ms", k + 1, s.wall_s * 1e3);
    }
    walls.sort_by(f64::total_cmp);
    let med = walls[walls.len() / 2];
    println!(
        "native: one simulated hour at {} veh/h (fixed time, seed 1)",
        a.flow
    );
    println!(
        "  median wall {:.1} ms over {} runs (min {:.1} ms)",
        med * 1e3,
        walls.len(),
        walls[0] * 1e3
    );
    println!(
        "  {:.0} simulated s per wall s, {:.2} M vehicle-updates/s ({} vehicle-steps)",
        3600.0 / med,
        steps as f64 / med / 1e6,
        steps
    );
    if a.sumo {
        let tools = vclight_sumo::locate::SumoTools::find()?;
        let dir = std::env::temp_dir().join(format!("vclight-bench-{}", std::process::id()));
        let tb = vclight_core::testbed::Testbed::paper();
        let cfg = vclight_core::demand::DemandConfig {
            flow_veh_h: a.flow,
            ..Default::default()
        };
        let d = vclight_core::demand::generate(&tb, &cfg, 1)?;
        let opts = vclight_sumo::export::RunOptions {
            end_s: 3600.0,
            seed: 1,
            tripinfo: false,
            edgedata: false,
        };
        let ex = vclight_sumo::export::export_scenario(&tools, &tb, &d.trips, &opts, &dir)?;
        let t = Instant::now();
        vclight_sumo::export::run_sumo(&tools, &ex)?;
        let sumo = t.elapsed().as_secs_f64();
        println!(
            "bare sumo ({}): {:.2} s for the same hour: native is {:.0}x faster",
            tools.version()?,
            sumo,
            sumo / med
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
    Ok(())
}

/// The SUMO backend over TraCI (fixed time, full state every step) beside bare `sumo`
/// on the same files.
fn bench_sumo(a: &Args) -> anyhow::Result<()> {
    let sc = crate::cmd::simulate::scenario(a.flow, 3600.0, 1, 0.1)?;
    let tools = vclight_sumo::locate::SumoTools::find()?;
    let mut backend =
        vclight_sumo::SumoBackend::with_tools(vclight_sumo::SumoConfig::default(), tools.clone());
    let mut walls = Vec::new();
    for k in 0..a.runs.clamp(1, 3) {
        let t = Instant::now();
        let s = crate::cmd::simulate::run_fixed(&mut backend, &sc, 3600.0, sc.trips.len())?;
        walls.push(t.elapsed().as_secs_f64());
        eprintln!(
            "backend run {}: {:.2} s ({} vehicle-steps)",
            k + 1,
            walls[k],
            s.vehicle_steps
        );
    }
    let dir = backend.run_dir().cloned().expect("run folder");
    drop(backend);
    let mut bare = Vec::new();
    for _ in 0..walls.len() {
        let t = Instant::now();
        let out = std::process::Command::new(tools.tool("sumo"))
            .args([
                "-c",
                "run.sumocfg",
                "--end",
                "3600",
                "--no-step-log",
                "true",
            ])
            .current_dir(&dir)
            .output()?;
        anyhow::ensure!(
            out.status.success(),
            "bare sumo failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        bare.push(t.elapsed().as_secs_f64());
    }
    walls.sort_by(f64::total_cmp);
    bare.sort_by(f64::total_cmp);
    let (w, b) = (walls[walls.len() / 2], bare[bare.len() / 2]);
    println!(
        "SUMO backend ({}), one hour at {} veh/h, fixed time, full state each step:",
        tools.version()?,
        a.flow
    );
    println!(
        "  backend (load + export + run): {:.2} s = {:.0} steps/s",
        w,
        3600.0 / w
    );
    println!(
        "  bare sumo on the same files:   {:.2} s = {:.0} steps/s",
        b,
        3600.0 / b
    );
    println!("  backend / bare time: {:.2}", w / b);
    Ok(())
}
