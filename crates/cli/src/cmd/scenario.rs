//! `vclight scenario info`: what vclight makes of a SUMO scenario.

use crate::InputError;
use std::path::PathBuf;
use vclight_core::layout::LayoutConfig;
use vclight_core::netinfo;

/// Arguments of `vclight scenario`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    command: Sub,
}

#[derive(clap::Subcommand, Debug)]
enum Sub {
    /// Traffic lights, rows, stages and actions, demand and what was ignored.
    Info(InfoArgs),
    /// One traffic light's layout fixed as a site file (JSON) for deployment.
    Site(SiteArgs),
}

/// How the layouts are derived: shared by `info` and `site`.
#[derive(clap::Args, Debug)]
struct LayoutArgs {
    /// A phase-set file (JSON: traffic-light id → phase states) replacing the stages
    /// as the actions.
    #[arg(long)]
    phases: Option<PathBuf>,
    /// Detection: `lane` (the row's own lane) or `upstream` (also the lanes feeding a
    /// short lane). Default: `lane` on the testbed, `upstream` elsewhere.
    #[arg(long)]
    detection: Option<String>,
    /// Sensor range (m).
    #[arg(long, default_value_t = 500.0)]
    range: f64,
}

/// Arguments of `vclight scenario site`.
#[derive(clap::Args, Debug)]
struct SiteArgs {
    /// A `.sumocfg`, a `.net.xml`, or `testbed`.
    path: String,
    /// The traffic light.
    #[arg(long)]
    tls: String,
    #[command(flatten)]
    layout: LayoutArgs,
    /// Write the site file here (atomically) instead of standard output.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Arguments of `vclight scenario info`.
#[derive(clap::Args, Debug)]
struct InfoArgs {
    /// A `.sumocfg`, a `.net.xml`, or `testbed`.
    path: String,
    #[command(flatten)]
    layout: LayoutArgs,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

/// The layout settings from `--detection` and `--range`.
fn layout_config(path: &str, a: &LayoutArgs) -> anyhow::Result<LayoutConfig> {
    let c = LayoutConfig::from_names(a.detection.as_deref(), a.range, path == "testbed");
    Ok(c.map_err(InputError)?)
}

/// Runs `vclight scenario`.
pub fn run(a: Args) -> anyhow::Result<()> {
    let a = match a.command {
        Sub::Info(a) => a,
        Sub::Site(s) => return site(s),
    };
    let cfg = layout_config(&a.path, &a.layout)?;
    let info = netinfo::info(&a.path, &cfg, a.layout.phases.as_deref())
        .map_err(|e| InputError(e.to_string()))?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{info}");
    }
    Ok(())
}

/// Runs `vclight scenario site`.
fn site(a: SiteArgs) -> anyhow::Result<()> {
    let cfg = layout_config(&a.path, &a.layout)?;
    let site = netinfo::site(&a.path, &a.tls, &cfg, a.layout.phases.as_deref())
        .map_err(|e| InputError(e.to_string()))?;
    let text = serde_json::to_string_pretty(&site)? + "\n";
    match &a.out {
        Some(p) => vclight_core::fsio::write_atomic(p, text.as_bytes())
            .map_err(|e| InputError(e.to_string()))?,
        None => print!("{text}"),
    }
    Ok(())
}
