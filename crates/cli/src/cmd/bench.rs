//! `vclight bench`: speed measurements (reported, never asserted in tests).

use crate::cmd::simulate::simulate_native;
use std::time::Instant;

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
    match a.target.as_str() {
        "sim" => {}
        "sumo" => return bench_sumo(&a),
        "rl" => return bench_rl(&a),
        "deploy" => return bench_deploy(&a),
        other => {
            return Err(crate::InputError(format!(
                "unknown bench target {other:?} (sim, sumo, rl or deploy)"
            ))
            .into())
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

fn median_ms(mut f: impl FnMut(), iters: usize) -> f64 {
    for _ in 0..3 {
        f();
    }
    let mut ts: Vec<f64> = (0..iters)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ts.sort_by(f64::total_cmp);
    ts[ts.len() / 2]
}

/// Network speed at the reference script's shapes: single-state inference and one
/// batch-64 training step (forward, backward, Adam) of PPO's actor+critic and the DQN.
fn bench_rl(a: &Args) -> anyhow::Result<()> {
    use candle_core::{Device, Tensor};
    use vclight_rl::dqn::{DqnAgent, DqnConfig};
    use vclight_rl::ppo::{PpoAgent, PpoConfig};
    let iters = a.runs.max(5) * 10;
    let d = Device::Cpu;
    let mut ppo = PpoAgent::new(PpoConfig::default(), 12, 10, 1)?;
    let one: Vec<f32> = (0..360).map(|i| ((i as f32) * 0.3).sin().abs()).collect();
    let infer = median_ms(
        || {
            ppo.policy(&one).expect("policy");
        },
        iters * 10,
    );
    let frozen =
        vclight_rl::checkpoint::Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 1)?)
            .freeze()?;
    let infer_frozen = median_ms(
        || {
            frozen.greedy(&one).expect("policy");
        },
        iters * 10,
    );
    let xs: Vec<f32> = (0..64 * 360)
        .map(|i| ((i as f32) * 0.17).sin().abs())
        .collect();
    let x = Tensor::from_slice(&xs, (64, 3, 12, 10), &d)?;
    let acts = Tensor::from_vec((0..64u32).map(|i| i % 8).collect::<Vec<_>>(), 64, &d)?;
    let olp = Tensor::full(-(8f32.ln()), 64, &d)?;
    let adv = Tensor::from_vec(
        (0..64)
            .map(|i| ((i as f32) * 0.9).sin())
            .collect::<Vec<_>>(),
        64,
        &d,
    )?;
    let ret = Tensor::from_vec(
        (0..64)
            .map(|i| ((i as f32) * 0.5).cos())
            .collect::<Vec<_>>(),
        64,
        &d,
    )?;
    let ppo_step = median_ms(
        || {
            ppo.train_minibatch(&x, &acts, &olp, &adv, &ret)
                .expect("train");
        },
        iters,
    );
    let mut dqn = DqnAgent::new(
        DqnConfig {
            dropout: 0.0,
            ..Default::default()
        },
        12,
        10,
        1,
    )?;
    let r = Tensor::from_vec(
        (0..64)
            .map(|i| ((i as f32) * 0.7).sin())
            .collect::<Vec<_>>(),
        64,
        &d,
    )?;
    let done = Tensor::zeros(64, candle_core::DType::F32, &d)?;
    let dqn_step = median_ms(
        || {
            dqn.train_batch(&x, &acts, &r, &x, &done, None)
                .expect("train");
        },
        iters,
    );
    let threads = std::env::var("RAYON_NUM_THREADS").unwrap_or_else(|_| "default".into());
    println!("candle 0.11 CPU, RAYON_NUM_THREADS={threads}");
    println!("  infer_b1 (actor softmax + critic): {:.3} ms", infer);
    println!(
        "  infer_b1_frozen (actor softmax, vclight_rl::infer, as deployed): {:.3} ms",
        infer_frozen
    );
    println!(
        "  ppo_train_b64 (actor+critic fwd+bwd+Adam): {:.2} ms",
        ppo_step
    );
    println!(
        "  dqn_train_b64 (online fwd+bwd, target fwd, Adam): {:.2} ms",
        dqn_step
    );
    Ok(())
}

/// In-process decision latency: frame JSON parse + validation + state + forward + guard
/// + answer JSON, over frames taken from a native simulation at 2000 veh/h.
fn bench_deploy(a: &Args) -> anyhow::Result<()> {
    use vclight_core::backend::Backend;
    let tmp;
    let dir = match &a.model {
        Some(d) => d.clone(),
        None => {
            tmp = std::env::temp_dir().join(format!("vclight-bench-model-{}", std::process::id()));
            let cfg = vclight_train::TrainConfig {
                episodes: 1,
                envs: 1,
                env: vclight_core::env::EnvConfig {
                    horizon_s: 60.0,
                    ..Default::default()
                },
                ..Default::default()
            };
            vclight_train::Trainer::new(&cfg, &tmp).run(
                &|_| Ok(vclight_sim::NativeBackend::default()),
                &mut crate::cmd::train::Bar::new(true),
            )?;
            tmp.clone()
        }
    };
    let mut d = vclight_deploy::Decider::load(&dir, vclight_deploy::DeployConfig::default())?;
    let sc = crate::cmd::simulate::scenario(2000.0, 1800.0, 3, 0.1)?;
    let mut b = vclight_sim::NativeBackend::default();
    b.load(&sc)?;
    let mut frames = Vec::new();
    for k in 0..1800 {
        let o = b.step()?;
        if k % 3 == 0 && k > 300 {
            // A new intersection id per frame: every frame is a full model decision.
            let f = vclight_deploy::Frame::from_observation(o, &format!("b{k}"), k as f64, 350.0);
            frames.push(serde_json::to_string(&f)?);
        }
    }
    if let Some(path) = &a.frames_out {
        let mut text = String::new();
        for (k, f) in frames.iter().enumerate() {
            let mut frame: vclight_deploy::Frame = serde_json::from_str(f)?;
            frame.intersection = "@ID@".into();
            frame.time_s = 12345.0;
            text.push_str(&serde_json::to_string(&frame)?);
            text.push('\n');
            if k >= 200 {
                break;
            }
        }
        vclight_core::fsio::write_atomic(path, text.as_bytes())?;
    }
    let mut lat = Vec::with_capacity(frames.len() * 4);
    for pass in 0..4 {
        for f in &frames {
            // A fresh intersection each time, so that every answer is a model decision.
            let f = f.replacen(
                "\"intersection\":\"b",
                &format!("\"intersection\":\"p{pass}b"),
                1,
            );
            let t = Instant::now();
            let frame: vclight_deploy::Frame = serde_json::from_str(&f)?;
            let out = d.decide(&frame)?;
            anyhow::ensure!(out.mode == "model", "bench frames must be model decisions");
            let s = serde_json::to_string(&out)?;
            std::hint::black_box(s);
            lat.push(t.elapsed().as_secs_f64() * 1e6);
        }
    }
    lat.sort_by(f64::total_cmp);
    let p = |q: f64| lat[((lat.len() as f64 - 1.0) * q) as usize];
    let vehicles: usize = frames
        .iter()
        .map(|f| f.matches("distance_m").count())
        .sum::<usize>()
        / frames.len();
    println!(
        "decision latency in-process ({} decisions, {vehicles} vehicles per frame on average):",
        lat.len()
    );
    println!(
        "  p50 {:.0} µs  p99 {:.0} µs  max {:.0} µs  ({:.0} decisions/s on one thread)",
        p(0.5),
        p(0.99),
        p(1.0),
        1e6 / (lat.iter().sum::<f64>() / lat.len() as f64)
    );
    Ok(())
}
