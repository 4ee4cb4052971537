//! `vclight serve` and `vclight decide`: a trained model on raw sensor detections.

use crate::InputError;
use std::io::BufRead;
use std::path::PathBuf;
use vclight_deploy::{Decider, DeployConfig, Frame};

/// Arguments of `vclight serve`.
#[derive(clap::Args, Debug)]
pub struct ServeArgs {
    /// Model folder (from `vclight train`).
    #[arg(long)]
    model: PathBuf,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1:8080")]
    addr: std::net::SocketAddr,
    /// Seconds without frames after which an intersection falls back to fixed time.
    #[arg(long, default_value_t = 30.0)]
    watchdog: f64,
    /// Maximum green (s).
    #[arg(long, default_value_t = 120.0)]
    max_green: f64,
}

/// Arguments of `vclight decide`.
#[derive(clap::Args, Debug)]
pub struct DecideArgs {
    /// Model folder.
    #[arg(long)]
    model: PathBuf,
    /// A JSON frame file, or `-` for JSON lines on stdin (one answer per line).
    #[arg(long)]
    frame: String,
}

fn decider(model: &std::path::Path, watchdog: f64, max_green: f64) -> anyhow::Result<Decider> {
    let mut cfg = DeployConfig {
        watchdog_s: watchdog,
        ..DeployConfig::default()
    };
    cfg.guard.max_green_s = Some(max_green);
    Decider::load(model, cfg).map_err(|e| InputError(format!("{}: {e}", model.display())).into())
}

/// Runs `vclight serve`.
pub fn serve(a: ServeArgs) -> anyhow::Result<()> {
    let d = decider(&a.model, a.watchdog, a.max_green)?;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    rt.block_on(vclight_deploy::service::serve(d, a.addr))?;
    Ok(())
}

/// Runs `vclight decide`.
pub fn decide(a: DecideArgs) -> anyhow::Result<()> {
    let mut d = decider(&a.model, 30.0, 120.0)?;
    let answer = |d: &mut Decider, text: &str| -> anyhow::Result<String> {
        let f: Frame = serde_json::from_str(text).map_err(|e| InputError(format!("frame: {e}")))?;
        let out = d.decide(&f).map_err(|e| InputError(e.to_string()))?;
        Ok(serde_json::to_string(&out)?)
    };
    if a.frame == "-" {
        // One answer (or one error object) per line; a bad line never stops the stream.
        for line in std::io::stdin().lock().lines() {
            let line = line?;
            if line.trim().is_empty() {
                continue;
            }
            match answer(&mut d, &line) {
                Ok(s) => println!("{s}"),
                Err(e) => println!("{}", serde_json::json!({ "error": e.to_string() })),
            }
        }
        return Ok(());
    }
    let text =
        std::fs::read_to_string(&a.frame).map_err(|e| InputError(format!("{}: {e}", a.frame)))?;
    println!("{}", answer(&mut d, &text)?);
    Ok(())
}

/// Arguments of `vclight control`.
#[derive(clap::Args, Debug)]
pub struct ControlArgs {
    /// Model folder.
    #[arg(long)]
    model: PathBuf,
    /// Simulation backend: sumo (the default: a live SUMO) or native.
    #[arg(long, default_value = "sumo")]
    backend: String,
    /// Show the run in sumo-gui.
    #[arg(long)]
    gui: bool,
    /// With --gui: milliseconds per simulated second, so the run can be watched.
    #[arg(long, default_value_t = 100)]
    delay_ms: u32,
    /// Demand (veh/h).
    #[arg(long, default_value_t = 1600.0)]
    flow: f64,
    /// Simulated seconds.
    #[arg(long, default_value_t = 1800.0)]
    duration: f64,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The sensor's detection range (m).
    #[arg(long, default_value_t = 500.0)]
    range: f64,
}

/// Drives node 9 with the model through the same frame → decision path as the service.
fn control_loop<B: vclight_core::backend::Backend>(
    b: &mut B,
    a: &ControlArgs,
) -> anyhow::Result<()> {
    use vclight_core::control::steps_of;
    use vclight_core::junction::lane_signals;
    let mut d = decider(&a.model, 30.0, 120.0)?;
    let sc = crate::cmd::simulate::scenario(a.flow, a.duration, a.seed, 0.1)?;
    b.load(&sc)?;
    let mut acc = vclight_core::metrics::MetricsAccumulator::new(0.0);
    let mut decisions = 0usize;
    let mut modes = std::collections::BTreeMap::new();
    while b.time_s() < a.duration {
        let frame = Frame::from_observation(b.observation(), "n9", b.time_s(), a.range);
        let out = d
            .decide(&frame)
            .map_err(|e| anyhow::anyhow!("decision at {} s: {e}", b.time_s()))?;
        *modes.entry(out.mode.clone()).or_insert(0usize) += 1;
        decisions += 1;
        let plan = d.last_plan().cloned().expect("a decision has a plan");
        for iv in &plan.intervals {
            b.set_signals(&lane_signals(&iv.signals))?;
            for _ in 0..steps_of(iv.duration_s) {
                if b.time_s() >= a.duration {
                    break;
                }
                let o = b.step()?;
                acc.observe(o);
            }
        }
    }
    let m = acc.metrics();
    println!(
        "{} s on {}: {decisions} decisions {modes:?}; node 9 throughput {}, cumulative queue {:.0} veh·s, mean waiting {:.1} s, teleports {}",
        a.duration,
        b.name(),
        m.throughput,
        m.cumulative_queue_veh_s,
        m.mean_waiting_per_vehicle_s,
        acc.teleports
    );
    Ok(())
}

/// Runs `vclight control`.
pub fn control(a: ControlArgs) -> anyhow::Result<()> {
    match a.backend.as_str() {
        "sumo" => {
            let dir = std::env::temp_dir().join(format!("vclight-control-{}", std::process::id()));
            let mut b = vclight_sumo::SumoBackend::new(vclight_sumo::SumoConfig {
                work_dir: Some(dir),
                gui: a.gui,
                gui_delay_ms: a.delay_ms,
                ..Default::default()
            })?;
            control_loop(&mut b, &a)
        }
        "native" => control_loop(&mut vclight_sim::NativeBackend::default(), &a),
        other => Err(InputError(format!("unknown backend {other:?} (sumo or native)")).into()),
    }
}
