//! `--scenario PATH` for `simulate`: any SUMO scenario, every traffic light under one
//! classical controller, through the one guard (NETWORKS.md §8).

use crate::InputError;
use std::fmt::Write as _;
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::layout::{JunctionLayout, LayoutConfig};
use vclight_net::Scenario;

/// The scenario flags shared by the commands that take `--scenario`.
#[derive(clap::Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// `testbed` (the paper's network, the default) or a `.sumocfg`.
    #[arg(long, default_value = "testbed")]
    pub scenario: String,
    /// Traffic lights to control (comma-separated ids; default: every controllable
    /// one). The others replay their programs.
    #[arg(long, value_delimiter = ',')]
    pub tls: Vec<String>,
    /// Begin (s; default: the file's).
    #[arg(long)]
    pub begin: Option<f64>,
    /// End (s; default: the file's).
    #[arg(long)]
    pub end: Option<f64>,
    /// Warm-up before the measurement window (s; default 0 on a scenario).
    #[arg(long, default_value_t = 0.0)]
    pub warmup: f64,
    /// Scale the scenario's demand (as SUMO's `--scale`: 0.5 half, 2 double).
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// SUMO's seed (default: the file's).
    #[arg(long = "sumo-seed")]
    pub sumo_seed: Option<u64>,
}

/// Loads the scenario and the layouts of the lights asked for.
pub fn layouts(a: &ScenarioArgs) -> anyhow::Result<(Scenario, Vec<JunctionLayout>, f64, f64)> {
    let mut s =
        Scenario::load(std::path::Path::new(&a.scenario)).map_err(|e| InputError(e.to_string()))?;
    if let Some(seed) = a.sumo_seed {
        s.seed = seed;
    }
    if a.scale != 1.0 {
        s = s
            .scaled(a.scale, s.seed)
            .map_err(|e| InputError(format!("--scale: {e}")))?;
    }
    let begin = a.begin.unwrap_or(s.begin);
    let end = match a.end.or(s.end) {
        Some(e) => e,
        None => {
            return Err(InputError(format!(
                "{}: no end time in the file; give --end",
                a.scenario
            ))
            .into())
        }
    };
    if !(begin.is_finite() && end.is_finite() && begin >= 0.0 && end > begin) {
        return Err(InputError(format!("--begin {begin} must be before --end {end}")).into());
    }
    if !(a.warmup >= 0.0 && a.warmup < end - begin) {
        return Err(InputError(format!(
            "--warmup {} must be shorter than the run ({} s)",
            a.warmup,
            end - begin
        ))
        .into());
    }
    let mut all = JunctionLayout::all(&s.net, &LayoutConfig::default(), &Default::default())
        .map_err(|e| InputError(e.to_string()))?;
    if !a.tls.is_empty() {
        for id in &a.tls {
            match all.iter().find(|l| &l.id == id) {
                None => {
                    let known: Vec<&str> = all.iter().map(|l| l.id.as_str()).take(8).collect();
                    return Err(InputError(format!(
                        "--tls {id}: no such traffic light (it has {})",
                        known.join(", ")
                    ))
                    .into());
                }
                Some(l) if !l.controllable => {
                    return Err(InputError(format!(
                        "--tls {id}: not controllable (fewer than two green stages)"
                    ))
                    .into())
                }
                _ => {}
            }
        }
        // The others keep their programs.
        for l in &mut all {
            if !a.tls.contains(&l.id) {
                l.controllable = false;
            }
        }
    }
    Ok((s, all, begin, end))
}

/// Runs `simulate --scenario`.
pub fn run(a: &ScenarioArgs, backend: &str, controller: &str, json: bool) -> anyhow::Result<()> {
    if backend == "native" {
        return Err(InputError(format!(
            "--scenario {}: the native backend runs only the testbed so far (until the native simulator imports SUMO networks); use --backend sumo",
            a.scenario
        ))
        .into());
    }
    if backend != "sumo" {
        return Err(InputError(format!("unknown backend {backend:?} (native or sumo)")).into());
    }
    let (s, layouts, begin, end) = layouts(a)?;
    let guard = PhaseGuard::new(GuardConfig::comparison())?;
    let tools = vclight_sumo::locate::SumoTools::find().map_err(|e| InputError(e.to_string()))?;
    let dir = std::env::temp_dir().join(format!("vclight-scenario-{}", std::process::id()));
    let out = vclight_sumo::simulate::simulate_scenario(
        &tools, &s, &layouts, controller, &guard, begin, end, a.warmup, &dir,
    );
    let _ = std::fs::remove_dir_all(&dir);
    let out = out.map_err(|e| InputError(e.to_string()))?;
    if json {
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    let m = &out.network;
    let mut t = String::new();
    writeln!(
        t,
        "{} on sumo, {controller} at every light, [{begin}, {end}) s, warm-up {} s:",
        a.scenario, a.warmup
    )?;
    writeln!(
        t,
        "  {} scheduled, {} arrived, {} never inserted, {} teleports",
        m.scheduled, m.arrived, m.never_inserted, m.teleports
    )?;
    writeln!(t, "  mean delay {:.1} s (arrived only {:.1} s), trip time {:.1} s, waiting {:.1} s, time loss {:.1} s, queue {:.2} veh per light", m.mean_delay_s, m.mean_delay_arrived_s, m.mean_trip_time_s, m.mean_waiting_time_s, m.mean_time_loss_s, out.mean_queue)?;
    let g = &out.guard;
    writeln!(t, "  guard: min green {} s, yellow {} s, all-red {} s, max green {:?} s, max red {:?} s ({} s wall)", g.min_green_s, g.yellow_s, g.all_red_s, g.max_green_s, g.max_red_s, out.wall_s as u64)?;
    for (id, j) in &out.junctions {
        writeln!(
            t,
            "  {id}: throughput {}, cumulative queue {:.0} veh·s, mean waiting {:.1} s",
            j.throughput, j.cumulative_queue_veh_s, j.mean_waiting_per_vehicle_s
        )?;
    }
    print!("{t}");
    Ok(())
}
