//! Any SUMO scenario run by SUMO itself, with vclight's routed demand (NETWORKS.md §2,
//! §4): the routed vehicle file both backends run, the configuration, and the network
//! metrics read back from tripinfo (`--tripinfo-output.write-unfinished`, so running
//! vehicles count; vehicles never inserted are accounted for from the schedule).
//!
//! [`run_programs`] runs the network's own programs (SUMO's `fixed`, offsets included)
//! with no TraCI: the reference the driven controllers are checked against.

use crate::locate::SumoTools;
use crate::SumoError;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use vclight_core::netmetrics::{NetworkMetrics, TripRecord};
use vclight_net::Scenario;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The routed demand as a SUMO route file: every vehicle type as written, and every
/// vehicle with the route vclight chose for it.
pub fn routes_xml(s: &Scenario) -> String {
    let mut out = String::from("<routes>\n");
    for v in s.vtypes.values() {
        if v.attrs.is_empty() {
            continue; // SUMO's own DEFAULT_VEHTYPE
        }
        let attrs: String = v
            .attrs
            .iter()
            .map(|(k, a)| format!(" {k}=\"{}\"", esc(a)))
            .collect();
        writeln!(out, "    <vType{attrs}/>").unwrap();
    }
    for v in &s.vehicles {
        let edges: Vec<&str> = v
            .route
            .iter()
            .map(|e| s.net.edges[e.ix()].id.as_str())
            .collect();
        writeln!(
            out,
            "    <vehicle id=\"{}\" type=\"{}\" depart=\"{:.2}\" departLane=\"{}\" departSpeed=\"{}\" departPos=\"{}\">\n        <route edges=\"{}\"/>\n    </vehicle>",
            esc(&v.id),
            esc(&v.vtype),
            v.depart,
            esc(&v.depart_lane),
            esc(&v.depart_speed),
            esc(&v.depart_pos),
            esc(&edges.join(" "))
        )
        .unwrap();
    }
    out.push_str("</routes>\n");
    out
}

/// Where a run's files are.
#[derive(Debug, Clone, PartialEq)]
pub struct RunFiles {
    /// The configuration.
    pub config: PathBuf,
    /// The tripinfo output.
    pub tripinfo: PathBuf,
    /// SUMO's log.
    pub log: PathBuf,
}

/// Writes the routed demand, the programs that came from additional files, and a
/// configuration for `[begin, end)` into `dir`.
pub fn write_run(s: &Scenario, dir: &Path, begin: f64, end: f64) -> Result<RunFiles, SumoError> {
    std::fs::create_dir_all(dir).map_err(|e| SumoError::io(dir, e))?;
    let w = |p: &Path, t: &str| std::fs::write(p, t).map_err(|e| SumoError::io(p, e));
    let routes = dir.join("routes.rou.xml");
    w(&routes, &routes_xml(s))?;
    let net_file = match &s.config {
        Some(c) => c.net.clone().unwrap_or_default(),
        None => s.path.clone(),
    };
    let net_file = std::fs::canonicalize(&net_file).map_err(|e| SumoError::io(&net_file, e))?;
    // Programs from additional files (they replaced the net's in vclight's model).
    let net_src = net_file.display().to_string();
    let mut programs = String::from("<additional>\n");
    let mut any = false;
    for t in &s.net.tls {
        let from_net = std::fs::canonicalize(t.source.rsplit_once(':').map_or("", |x| x.0))
            .map(|p| p.display().to_string() == net_src)
            .unwrap_or(false);
        if from_net {
            continue;
        }
        any = true;
        writeln!(
            programs,
            "    <tlLogic id=\"{}\" type=\"{}\" programID=\"{}\" offset=\"{}\">",
            esc(&t.id),
            esc(&t.kind),
            esc(&t.program_id),
            t.offset
        )
        .unwrap();
        for p in &t.phases {
            writeln!(
                programs,
                "        <phase duration=\"{}\" state=\"{}\"/>",
                p.duration, p.state
            )
            .unwrap();
        }
        programs.push_str("    </tlLogic>\n");
    }
    programs.push_str("</additional>\n");
    let additional = if any {
        let p = dir.join("programs.add.xml");
        w(&p, &programs)?;
        "        <additional-files value=\"programs.add.xml\"/>\n"
    } else {
        ""
    };
    let config = dir.join("run.sumocfg");
    let text = format!(
        "<configuration>\n    <input>\n        <net-file value=\"{}\"/>\n        <route-files value=\"routes.rou.xml\"/>\n{additional}    </input>\n    <time>\n        <begin value=\"{begin}\"/>\n        <end value=\"{end}\"/>\n        <step-length value=\"1\"/>\n    </time>\n    <processing>\n        <time-to-teleport value=\"{}\"/>\n    </processing>\n    <random_number>\n        <seed value=\"{}\"/>\n    </random_number>\n    <output>\n        <tripinfo-output value=\"tripinfo.xml\"/>\n        <tripinfo-output.write-unfinished value=\"true\"/>\n    </output>\n    <report>\n        <no-step-log value=\"true\"/>\n    </report>\n</configuration>\n",
        esc(&net_src),
        s.time_to_teleport,
        crate::export::sumo_seed(s.seed)
    );
    w(&config, &text)?;
    Ok(RunFiles {
        config,
        tripinfo: dir.join("tripinfo.xml"),
        log: dir.join("sumo.log"),
    })
}

/// One vehicle of tripinfo (finished or, with write-unfinished, not).
#[derive(Debug, Clone, PartialEq)]
struct Info {
    depart: f64,
    arrival: f64,
    time_loss: f64,
    waiting: f64,
}

/// The records of every scheduled vehicle of `s` from a tripinfo file.
pub fn records(s: &Scenario, tripinfo: &Path) -> Result<(Vec<TripRecord>, u64), SumoError> {
    let text = std::fs::read_to_string(tripinfo).map_err(|e| SumoError::io(tripinfo, e))?;
    let mut by_id: HashMap<String, Info> = HashMap::new();
    let perr = |message: String| SumoError::Parse {
        path: tripinfo.display().to_string(),
        message,
    };
    vclight_net::xml::walk(tripinfo, &text, |e| {
        if e.name == "tripinfo" {
            let n = |k: &str| e.num(k);
            by_id.insert(
                e.req("id")?.to_string(),
                Info {
                    depart: n("depart")?,
                    arrival: n("arrival")?,
                    time_loss: n("timeLoss")?,
                    waiting: n("waitingTime")?,
                },
            );
        }
        Ok(())
    })
    .map_err(|e| perr(e.to_string()))?;
    let recs = s
        .vehicles
        .iter()
        .map(|v| match by_id.get(&v.id) {
            Some(i) if i.depart >= 0.0 => TripRecord {
                id: v.id.clone(),
                scheduled_s: v.depart,
                inserted_s: Some(i.depart),
                arrived_s: (i.arrival >= 0.0).then_some(i.arrival),
                time_loss_s: i.time_loss,
                waiting_s: i.waiting,
            },
            _ => TripRecord {
                id: v.id.clone(),
                scheduled_s: v.depart,
                inserted_s: None,
                arrived_s: None,
                time_loss_s: 0.0,
                waiting_s: 0.0,
            },
        })
        .collect();
    Ok((recs, 0))
}

/// Teleports SUMO reported in its log ("Teleporting vehicle …").
fn teleports(log: &Path) -> u64 {
    std::fs::read_to_string(log)
        .map(|t| t.matches("Teleporting vehicle").count() as u64)
        .unwrap_or(0)
}

/// Runs `s` in SUMO under its own programs over `[begin, end)` in `dir`; the network
/// metrics over `[begin + warmup, end)`.
pub fn run_programs(
    tools: &SumoTools,
    s: &Scenario,
    dir: &Path,
    begin: f64,
    end: f64,
    warmup: f64,
) -> Result<(NetworkMetrics, Vec<TripRecord>), SumoError> {
    let f = write_run(s, dir, begin, end)?;
    let log = std::fs::File::create(&f.log).map_err(|e| SumoError::io(&f.log, e))?;
    let sumo = tools.tool("sumo");
    let st = Command::new(&sumo)
        .arg("-c")
        .arg(&f.config)
        .current_dir(dir)
        .stdout(log.try_clone().map_err(|e| SumoError::io(&f.log, e))?)
        .stderr(log)
        .status()
        .map_err(|e| SumoError::io(&sumo, e))?;
    if !st.success() {
        let text = std::fs::read_to_string(&f.log).unwrap_or_default();
        return Err(SumoError::Tool {
            tool: "sumo".into(),
            status: st.to_string(),
            stderr: crate::export::tail(&text),
        });
    }
    let (recs, _) = records(s, &f.tripinfo)?;
    let m = NetworkMetrics::of(&recs, begin + warmup, end, teleports(&f.log));
    Ok((m, recs))
}
