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
}

/// Arguments of `vclight scenario info`.
#[derive(clap::Args, Debug)]
struct InfoArgs {
    /// A `.sumocfg`, a `.net.xml`, or `testbed`.
    path: String,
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
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

/// Runs `vclight scenario`.
pub fn run(a: Args) -> anyhow::Result<()> {
    let Sub::Info(a) = a.command;
    let detection = match a.detection.as_deref() {
        None if a.path == "testbed" => Detection::Lane,
        None | Some("upstream") => Detection::Upstream,
        Some("lane") => Detection::Lane,
        Some(o) => return Err(InputError(format!("--detection {o:?}: lane or upstream")).into()),
    };
    if !(a.range.is_finite() && a.range > 0.0 && a.range <= 10_000.0) {
        return Err(InputError(format!("--range {}: from 0 to 10000 m", a.range)).into());
    }
    let cfg = LayoutConfig {
        detection,
        range_m: a.range,
    };
    let info =
        netinfo::info(&a.path, &cfg, a.phases.as_deref()).map_err(|e| InputError(e.to_string()))?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{}", text(&info));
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
