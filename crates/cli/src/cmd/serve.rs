//! `vclight serve` and `vclight decide`: a trained model on raw sensor detections —
//! the testbed's node 9, or with `--site` the junctions whose layouts site files fix
//! (NETWORKS.md §8; frames name their lanes by SUMO lane id).

use crate::InputError;
use std::io::BufRead;
use std::path::PathBuf;
use vclight_deploy::{Decider, DeployConfig, DeployError, Frame, SiteSpec};

/// Arguments of `vclight serve`.
#[derive(clap::Args, Debug)]
pub struct ServeArgs {
    /// Model folder (from `vclight train`).
    #[arg(long)]
    model: PathBuf,
    /// A site file (`vclight scenario site PATH --tls ID`) fixing an intersection's
    /// layout, as `INTERSECTION=FILE` or `FILE` (the intersection id is then the site's
    /// traffic-light id); repeatable. That intersection's frames name lanes by SUMO lane
    /// id. A model trained at a scenario's traffic light needs its site; a testbed
    /// model takes none.
    #[arg(long = "site", value_name = "[INTERSECTION=]FILE")]
    sites: Vec<String>,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1:8080")]
    addr: std::net::SocketAddr,
    /// Seconds (sensor time) without frames after which an intersection restarts on the
    /// fixed-time plan.
    #[arg(long, default_value_t = 30.0)]
    watchdog: f64,
    /// Maximum green (s).
    #[arg(long, default_value_t = 120.0)]
    max_green: f64,
    /// Maximum red per movement (s): a movement red this long is served next [default: none]
    #[arg(long)]
    max_red: Option<f64>,
    /// Most intersections served at once (a new one beyond it gets 429).
    #[arg(long, default_value_t = 1000)]
    max_intersections: usize,
    /// Seconds (wall clock) of silence after which an intersection is forgotten.
    #[arg(long, default_value_t = 3600.0)]
    evict_after: f64,
    /// A sensor clock going back by at most this many seconds is tolerated; further
    /// back restarts the intersection.
    #[arg(long, default_value_t = 1.0)]
    clock_tolerance: f64,
}

/// Arguments of `vclight decide`.
#[derive(clap::Args, Debug)]
pub struct DecideArgs {
    /// Model folder.
    #[arg(long)]
    model: PathBuf,
    /// A site file, as for `vclight serve --site`; repeatable.
    #[arg(long = "site", value_name = "[INTERSECTION=]FILE")]
    sites: Vec<String>,
    /// A JSON frame file, or `-` for JSON lines on stdin (one answer per line).
    #[arg(long)]
    frame: String,
}

/// The decider for `model` with `cfg` serving the `--site` arguments `sites`; a bad
/// setting is named as the flag that set it, a bad site file by its path.
fn decider(
    model: &std::path::Path,
    cfg: DeployConfig,
    sites: &[String],
) -> anyhow::Result<Decider> {
    let sites = sites
        .iter()
        .map(|a| SiteSpec::from_arg(a).map_err(|e| InputError(format!("--site: {e}"))))
        .collect::<Result<Vec<_>, _>>()?;
    Decider::load_sites(model, cfg, sites).map_err(|e| match e {
        DeployError::Config { field, message } => {
            let flag = match field {
                "watchdog_s" => "--watchdog",
                "max_intersections" => "--max-intersections",
                "evict_after_s" => "--evict-after",
                "clock_tolerance_s" => "--clock-tolerance",
                _ => "--max-green or --max-red",
            };
            InputError(format!("{flag}: {message}")).into()
        }
        e => InputError(format!("{}: {e}", model.display())).into(),
    })
}

/// Runs `vclight serve`.
pub fn serve(a: ServeArgs) -> anyhow::Result<()> {
    let mut cfg = DeployConfig {
        watchdog_s: a.watchdog,
        max_intersections: a.max_intersections,
        evict_after_s: a.evict_after,
        clock_tolerance_s: a.clock_tolerance,
        ..DeployConfig::default()
    };
    cfg.guard.max_green_s = Some(a.max_green);
    cfg.guard.max_red_s = a.max_red;
    let d = decider(&a.model, cfg, &a.sites)?;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    rt.block_on(vclight_deploy::service::serve(d, a.addr))
        .map_err(|e| InputError(e.to_string()))?;
    Ok(())
}

/// Runs `vclight decide`.
pub fn decide(a: DecideArgs) -> anyhow::Result<()> {
    let mut d = decider(&a.model, DeployConfig::default(), &a.sites)?;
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
    let mut d = decider(&a.model, DeployConfig::default(), &[])?;
    let demand = vclight_core::demand::DemandConfig {
        flow_veh_h: a.flow,
        duration_s: a.duration,
        ..Default::default()
    };
    let sc = vclight_eval::simulate::testbed_scenario(&demand, a.seed)?;
    let r = vclight_deploy::control::drive(b, &mut d, &sc, a.duration, a.range)?;
    let m = &r.metrics;
    println!(
        "{} s on {}: {} decisions {:?}; node 9 throughput {}, cumulative queue {:.0} veh·s, mean waiting {:.1} s, teleports {}",
        a.duration,
        b.name(),
        r.decisions,
        r.modes,
        m.throughput,
        m.cumulative_queue_veh_s,
        m.mean_waiting_per_vehicle_s,
        r.teleports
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
