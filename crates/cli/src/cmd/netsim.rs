//! `--scenario PATH` for `simulate`: any SUMO scenario, every traffic light under one
//! classical controller, through the one guard (NETWORKS.md §8).

use std::fmt::Write as _;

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
    /// The sensors' range of single lights, `ID=METRES,…` (the others 500 m, or
    /// --range where the command has it); each light's rows get the partition of its
    /// own range.
    #[arg(long, value_parser = vclight_core::layout::parse_ranges)]
    pub tls_range: Option<std::collections::BTreeMap<String, f64>>,
    #[command(flatten)]
    pub native: SimArgs,
}

/// `--sim`, the native simulator's settings on a scenario: one flag, one help text, for
/// every command that takes it.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct SimArgs {
    /// On a scenario, natively: the native simulator's settings, `NAME=VALUE,…`
    /// (`SimConfig`'s fields, e.g. `sumo_inside_crossings=true`; docs/native.md says
    /// what each rule changes) [default: `SimConfig::default`]
    #[arg(long, value_parser = vclight_sim::SimConfig::parse)]
    pub sim: Option<vclight_sim::SimConfig>,
}

impl ScenarioArgs {
    /// The run these flags ask for.
    pub fn run(&self) -> vclight_eval::simulate::ScenarioRun {
        vclight_eval::simulate::ScenarioRun {
            path: self.scenario.clone().into(),
            tls: self.tls.clone(),
            begin: self.begin,
            end: self.end,
            warmup: self.warmup,
            scale: self.scale,
            sumo_seed: self.sumo_seed,
            range_m: 500.0,
            ranges: self.tls_range.clone().unwrap_or_default(),
            sim: self.native.sim.unwrap_or_default(),
        }
    }
}

/// Runs `simulate --scenario`.
pub fn run(a: &ScenarioArgs, backend: &str, controller: &str, json: bool) -> anyhow::Result<()> {
    let run = a.run();
    let out = vclight_eval::simulate::simulate_scenario(&run, backend, controller)?;
    let (begin, end) = (out.begin_s, out.end_s);
    if json {
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    let m = &out.network;
    let mut t = String::new();
    let settings = match run.sim.describe() {
        d if d.is_empty() => d,
        d => format!(" ({d})"),
    };
    writeln!(
        t,
        "{} on {}{settings}, {controller} at every light, [{begin}, {end}) s, warm-up {} s:",
        a.scenario, out.backend, a.warmup
    )?;
    writeln!(
        t,
        "  {} scheduled, {} arrived, {} never inserted, {} teleports",
        m.scheduled, m.arrived, m.never_inserted, m.teleports
    )?;
    writeln!(t, "  mean delay {:.1} s (arrived only {:.1} s), trip time {:.1} s, waiting {:.1} s, time loss {:.1} s, queue {:.2} veh per light", m.mean_delay_s, m.mean_delay_arrived_s, m.mean_trip_time_s, m.mean_waiting_time_s, m.mean_time_loss_s, out.mean_queue)?;
    writeln!(
        t,
        "  guard: {} ({} s wall)",
        out.guard.describe(),
        out.wall_s as u64
    )?;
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
