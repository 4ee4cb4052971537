//! `vclight scenario info`: what vclight makes of a SUMO scenario.

use crate::InputError;
use std::fmt::Write as _;
use std::path::PathBuf;
use vclight_core::layout::{Detection, LayoutConfig};
use vclight_core::netinfo::{self, ScenarioInfo};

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
    let range = a.range;
    let detection = match a.detection.as_deref() {
        None if path == "testbed" => Detection::Lane,
        None | Some("upstream") => Detection::Upstream,
        Some("lane") => Detection::Lane,
        Some(o) => return Err(InputError(format!("--detection {o:?}: lane or upstream")).into()),
    };
    if !(range.is_finite() && range > 0.0 && range <= 10_000.0) {
        return Err(InputError(format!("--range {range}: from 0 to 10000 m")).into());
    }
    Ok(LayoutConfig {
        detection,
        range_m: range,
    })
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
        print!("{}", text(&info));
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

/// The readable form.
fn text(i: &ScenarioInfo) -> String {
    let mut s = String::new();
    let end = i.end.map_or("none".to_string(), |e| format!("{e} s"));
    writeln!(
        s,
        "{}: {} junctions, {} edges, {} lanes; begin {} s, end {end}",
        i.path, i.junctions, i.edges, i.lanes, i.begin
    )
    .unwrap();
    if i.path == "testbed" {
        writeln!(s, "demand: generated per run (vclight demand)").unwrap();
    } else {
        writeln!(
            s,
            "demand: {} vehicles, {} of them trips routed by vclight",
            i.vehicles, i.routed_trips
        )
        .unwrap();
    }
    if !i.ignored.is_empty() {
        writeln!(s, "ignored: {}", i.ignored.join("; ")).unwrap();
    }
    let agents = i.traffic_lights.iter().filter(|t| t.controllable).count();
    writeln!(
        s,
        "{} traffic lights, {agents} controllable (agents):",
        i.traffic_lights.len()
    )
    .unwrap();
    for t in &i.traffic_lights {
        writeln!(
            s,
            "  {}: {}; {} links, {} rows, {} stages, {} actions; program {}",
            t.id,
            if t.controllable {
                "agent"
            } else {
                "not controllable (replays its program)"
            },
            t.links,
            t.rows.len(),
            t.stages.len(),
            t.phases.len(),
            t.program
        )
        .unwrap();
        for r in &t.rows {
            writeln!(
                s,
                "    row {:<24} {:>5.1}°  {:<6} sensor on {} lane(s)",
                r.lane,
                r.bearing_deg,
                r.movements.join(","),
                r.detection_lanes
            )
            .unwrap();
        }
        for (k, p) in t.phases.iter().enumerate() {
            writeln!(s, "    action {k}: {p}").unwrap();
        }
    }
    s
}
