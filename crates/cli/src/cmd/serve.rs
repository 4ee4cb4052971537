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
