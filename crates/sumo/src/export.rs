//! The testbed and its demand as SUMO files.
//!
//! Plain XML: nodes, edges with an explicit `length` so both backends share lane
//! lengths, explicit connections at every junction, and the fixed-time plan as a static
//! `tlLogic`. Node 9's link indices and state strings are the testbed layout's
//! ([`vclight_core::testbed_layout`], derived from the checked-in
//! `scenarios/testbed/testbed.net.xml`: link `approach·4 + lane`), so netconvert's build
//! of this export is that file again — a SUMO-present test checks it. Built with
//! `netconvert --no-turnarounds`; routes with the vehicle types of SPEC §6
//! (`emissionClass="HBEFA3/PC_G_EU4"`, Krauss, no speed-gain or keep-right lane changes)
//! and SPEC §9's depart rules (`departLane="best"`, `departSpeed="max"`);
//! and a `.sumocfg` with the step length, teleport time and seed.

use crate::locate::SumoTools;
use crate::SumoError;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use vclight_core::controllers::FixedTime;
use vclight_core::demand::{Trip, VehicleClass};
use vclight_core::guard::{GuardConfig, PhaseGuard};
use vclight_core::junction::{lane_signals, link_state, IncomingLane, MovementSignals};
use vclight_core::testbed::{NodeKind, Testbed, CONTROLLED_NODE};
use vclight_core::testbed_layout::testbed_layout;

/// The traffic-light id of node 9 in the SUMO network.
pub const TLS_ID: &str = "9";

/// SUMO's `--seed` is a 32-bit signed integer: vclight's 64-bit seeds are folded into
/// `[0, 2³¹)` (deterministically, both halves mixed in).
pub fn sumo_seed(seed: u64) -> u32 {
    ((seed ^ (seed >> 32)) as u32) & 0x7fff_ffff
}

/// Paths of an exported scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// Folder holding everything.
    pub dir: PathBuf,
    /// `net.net.xml`.
    pub net: PathBuf,
    /// `routes.rou.xml`.
    pub routes: PathBuf,
    /// `run.sumocfg`.
    pub config: PathBuf,
}

fn write(path: &Path, text: &str) -> Result<(), SumoError> {
    // Atomic: a half-written file is never left under the final name.
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| SumoError::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| SumoError::io(path, e))
}

fn state_string(m: &MovementSignals) -> String {
    link_state(&lane_signals(m))
}

/// The fixed-time cycle as SUMO phases `(duration, state)`: each stage's green followed
/// by the yellow into the next stage, produced by the same phase guard the native
/// backend runs.
pub fn fixed_time_phases() -> Vec<(f64, String)> {
    let guard = PhaseGuard::new(GuardConfig::default()).expect("default guard");
    let mut ctl = FixedTime::paper(guard);
    let n = ctl.stages().len();
    let plans: Vec<_> = (0..=n)
        .map(|_| ctl.next_plan().expect("fixed plan"))
        .collect();
    let mut phases = Vec::new();
    for k in 0..n {
        let green = plans[k].intervals.last().expect("green");
        phases.push((green.duration_s, state_string(&green.signals)));
        for iv in &plans[k + 1].intervals[..plans[k + 1].intervals.len() - 1] {
            phases.push((iv.duration_s, state_string(&iv.signals)));
        }
    }
    phases
}

/// Writes the plain-XML network files into `dir` and returns their paths
/// `(nodes, edges, connections, tllogic)`.
pub fn write_plain(tb: &Testbed, dir: &Path) -> Result<[PathBuf; 4], SumoError> {
    std::fs::create_dir_all(dir).map_err(|e| SumoError::io(dir, e))?;
    let mut nod = String::from("<nodes>\n");
    for n in &tb.nodes {
        let kind = match n.kind {
            NodeKind::Boundary => "dead_end".to_string(),
            NodeKind::Priority => "priority".to_string(),
            NodeKind::TrafficLight => format!("traffic_light\" tl=\"{TLS_ID}"),
        };
        writeln!(
            nod,
            "    <node id=\"{}\" x=\"{:.2}\" y=\"{:.2}\" type=\"{kind}\"/>",
            n.id.0, n.x, n.y
        )
        .unwrap();
    }
    nod.push_str("</nodes>\n");
    let mut edg = String::from("<edges>\n");
    for e in &tb.edges {
        writeln!(
            edg,
            "    <edge id=\"{}\" from=\"{}\" to=\"{}\" numLanes=\"{}\" speed=\"{:.2}\" priority=\"{}\" length=\"{:.2}\" width=\"{:.2}\"/>",
            e.name, e.from.0, e.to.0, e.lanes.len(), e.speed_mps, e.priority, e.length_m, tb.config.lane_width_m
        )
        .unwrap();
    }
    edg.push_str("</edges>\n");
    let mut con = String::from("<connections>\n");
    for c in &tb.connections {
        let from = tb.edge(c.from_edge);
        let to = tb.edge(c.to_edge);
        let tl = match tb.approach_of(from.id) {
            Some(a) if from.to == CONTROLLED_NODE => {
                let idx = testbed_layout().link(IncomingLane {
                    approach: a,
                    sumo_index: c.from_lane,
                });
                format!(" tl=\"{TLS_ID}\" linkIndex=\"{idx}\"")
            }
            _ => String::new(),
        };
        writeln!(
            con,
            "    <connection from=\"{}\" to=\"{}\" fromLane=\"{}\" toLane=\"{}\"{tl}/>",
            from.name, to.name, c.from_lane, c.to_lane
        )
        .unwrap();
    }
    con.push_str("</connections>\n");
    let mut tll = format!(
        "<tlLogics>\n    <tlLogic id=\"{TLS_ID}\" type=\"static\" programID=\"0\" offset=\"0\">\n"
    );
    for (d, s) in fixed_time_phases() {
        writeln!(tll, "        <phase duration=\"{d:.0}\" state=\"{s}\"/>").unwrap();
    }
    tll.push_str("    </tlLogic>\n</tlLogics>\n");
    let paths = [
        dir.join("nodes.nod.xml"),
        dir.join("edges.edg.xml"),
        dir.join("connections.con.xml"),
        dir.join("tls.tll.xml"),
    ];
    for (p, text) in paths.iter().zip([nod, edg, con, tll]) {
        write(p, &text)?;
    }
    Ok(paths)
}

/// Runs netconvert on the plain files; returns the `.net.xml` path.
pub fn build_net(
    tools: &SumoTools,
    plain: &[PathBuf; 4],
    out: &Path,
) -> Result<PathBuf, SumoError> {
    let nc = tools.tool("netconvert");
    let res = Command::new(&nc)
        .arg("--node-files")
        .arg(&plain[0])
        .arg("--edge-files")
        .arg(&plain[1])
        .arg("--connection-files")
        .arg(&plain[2])
        .arg("--tllogic-files")
        .arg(&plain[3])
        .args([
            "--no-turnarounds",
            "true",
            "--default.lanewidth",
            "3.5",
            "--no-warnings",
            "true",
            "-o",
        ])
        .arg(out)
        .output()
        .map_err(|e| SumoError::io(&nc, e))?;
    if !res.status.success() {
        return Err(SumoError::Tool {
            tool: "netconvert".into(),
            status: res.status.to_string(),
            stderr: tail(&String::from_utf8_lossy(&res.stderr)),
        });
    }
    Ok(out.to_path_buf())
}

/// A SUMO tool's output without its leading `<!-- generated on … -->` comment (it
/// carries the date and the paths), so two builds of the same input compare equal.
pub fn strip_generated_comment(text: &str) -> String {
    match (text.find("<!-- generated on"), text.find("-->")) {
        (Some(a), Some(b)) if b > a => {
            let rest = text[b + 3..].trim_start_matches('\n');
            format!("{}{}", &text[..a], rest)
        }
        _ => text.to_string(),
    }
}

/// The testbed's `.net.xml` as netconvert builds it from the export (built in `dir`),
/// without the generator's comment: the file `scenarios/testbed/testbed.net.xml` holds.
pub fn testbed_net(tools: &SumoTools, dir: &Path) -> Result<String, SumoError> {
    let plain = write_plain(&Testbed::paper(), dir)?;
    let net = build_net(tools, &plain, &dir.join("testbed.net.xml"))?;
    let text = std::fs::read_to_string(&net).map_err(|e| SumoError::io(&net, e))?;
    Ok(strip_generated_comment(&text))
}

pub(crate) fn tail(s: &str) -> String {
    let lines: Vec<&str> = s.lines().collect();
    lines[lines.len().saturating_sub(10)..].join("\n")
}

/// The routes file: vehicle types and one vehicle per trip, in departure order.
pub fn routes_xml(tb: &Testbed, trips: &[Trip]) -> String {
    let mut s = String::from("<routes>\n");
    for class in [VehicleClass::Car, VehicleClass::Heavy] {
        let t = class.params();
        writeln!(
            s,
            "    <vType id=\"{}\" length=\"{}\" accel=\"{}\" decel=\"{}\" emergencyDecel=\"{}\" maxSpeed=\"{}\" sigma=\"{}\" tau=\"{}\" minGap=\"{}\" speedDev=\"{}\" carFollowModel=\"Krauss\" lcSpeedGain=\"0\" lcKeepRight=\"0\" emissionClass=\"HBEFA3/PC_G_EU4\"/>",
            t.id, t.length_m, t.accel, t.decel, t.emergency_decel, t.max_speed, t.sigma, t.tau, t.min_gap, t.speed_dev
        )
        .unwrap();
    }
    for t in trips {
        let edges: Vec<&str> = tb
            .route_edges(&t.route)
            .expect("valid route")
            .into_iter()
            .map(|e| tb.edge(e).name.as_str())
            .collect();
        writeln!(
            s,
            "    <vehicle id=\"{}\" type=\"{}\" depart=\"{:.2}\" departLane=\"best\" departSpeed=\"max\"><route edges=\"{}\"/></vehicle>",
            t.id,
            t.class.params().id,
            t.depart_s,
            edges.join(" ")
        )
        .unwrap();
    }
    s.push_str("</routes>\n");
    s
}

/// Options of the `.sumocfg`.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// End time (s).
    pub end_s: f64,
    /// SUMO's `--seed`.
    pub seed: u64,
    /// Write `tripinfo.xml`.
    pub tripinfo: bool,
    /// Write `edgedata.xml` and `lanedata.xml` (per-edge and per-lane totals over the
    /// run).
    pub edgedata: bool,
}

/// Exports a whole scenario into `dir`: network (built with netconvert), routes,
/// additional outputs and `run.sumocfg`.
pub fn export_scenario(
    tools: &SumoTools,
    tb: &Testbed,
    trips: &[Trip],
    opts: &RunOptions,
    dir: &Path,
) -> Result<Exported, SumoError> {
    let plain = write_plain(tb, dir)?;
    let net = build_net(tools, &plain, &dir.join("net.net.xml"))?;
    let routes = dir.join("routes.rou.xml");
    write(&routes, &routes_xml(tb, trips))?;
    let mut additional = String::new();
    if opts.edgedata {
        let add = dir.join("edgedata.add.xml");
        write(
            &add,
            &format!(
                "<additional>\n    <edgeData id=\"all\" file=\"edgedata.xml\" begin=\"0\" end=\"{0:.0}\" excludeEmpty=\"true\"/>\n    <laneData id=\"lanes\" file=\"lanedata.xml\" begin=\"0\" end=\"{0:.0}\" excludeEmpty=\"true\"/>\n</additional>\n",
                opts.end_s
            ),
        )?;
        additional = "        <additional-files value=\"edgedata.add.xml\"/>\n".into();
    }
    let tripinfo = if opts.tripinfo {
        "        <tripinfo-output value=\"tripinfo.xml\"/>\n"
    } else {
        ""
    };
    let cfg = format!(
        "<configuration>\n    <input>\n        <net-file value=\"net.net.xml\"/>\n        <route-files value=\"routes.rou.xml\"/>\n{additional}    </input>\n    <time>\n        <begin value=\"0\"/>\n        <end value=\"{:.0}\"/>\n        <step-length value=\"1\"/>\n    </time>\n    <processing>\n        <time-to-teleport value=\"300\"/>\n    </processing>\n    <random_number>\n        <seed value=\"{}\"/>\n    </random_number>\n    <output>\n{tripinfo}    </output>\n    <report>\n        <no-step-log value=\"true\"/>\n        <no-warnings value=\"true\"/>\n    </report>\n</configuration>\n",
        opts.end_s, sumo_seed(opts.seed)
    );
    let config = dir.join("run.sumocfg");
    write(&config, &cfg)?;
    Ok(Exported {
        dir: dir.to_path_buf(),
        net,
        routes,
        config,
    })
}

/// Runs bare `sumo` on an exported configuration to its end.
pub fn run_sumo(tools: &SumoTools, exported: &Exported) -> Result<(), SumoError> {
    let sumo = tools.tool("sumo");
    let res = Command::new(&sumo)
        .arg("-c")
        .arg(&exported.config)
        .current_dir(&exported.dir)
        .output()
        .map_err(|e| SumoError::io(&sumo, e))?;
    if !res.status.success() {
        return Err(SumoError::Tool {
            tool: "sumo".into(),
            status: res.status.to_string(),
            stderr: tail(&String::from_utf8_lossy(&res.stderr)),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_plan_cycle_is_92_s_and_safe() {
        let p = fixed_time_phases();
        assert_eq!(p.len(), 8);
        let total: f64 = p.iter().map(|x| x.0).sum();
        assert_eq!(total, 25.0 + 15.0 + 25.0 + 15.0 + 4.0 * 3.0);
        // First phase: E–W through green (E and W lanes 1–2 'G'), rights 'g'.
        assert_eq!(p[0].1, "grrrgGGrgrrrgGGr");
        assert!(p[1].1.contains('y') && !p[1].1.contains('G'));
        assert!(p.iter().all(|(_, s)| s.len() == 16));
    }

    #[test]
    fn routes_have_types_and_depart_rules() {
        let tb = Testbed::paper();
        let d = vclight_core::demand::generate(&tb, &Default::default(), 3).unwrap();
        let x = routes_xml(&tb, &d.trips[..3]);
        assert!(x.contains("emissionClass=\"HBEFA3/PC_G_EU4\""));
        assert!(x.contains("departLane=\"best\" departSpeed=\"max\""));
        assert_eq!(x.matches("<vehicle ").count(), 3);
    }
}
