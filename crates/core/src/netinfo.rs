//! What vclight makes of a scenario (`vclight scenario info`, NETWORKS.md §8): its
//! time span, demand and, per traffic light, the layout an agent sees. The paper's
//! testbed ships as data (its `.net.xml`, netconvert's build of the export, and its
//! 8-phase phase set), embedded here so `testbed` needs no file.

use crate::layout::{read_phase_sets, JunctionLayout, LayoutConfig, LayoutError, PhaseSets};
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;
use vclight_net::{netxml, NetError, Network, Scenario};

/// The testbed's network (`scenarios/testbed/testbed.net.xml`).
pub const TESTBED_NET_XML: &str = include_str!("../../../scenarios/testbed/testbed.net.xml");
/// The testbed's phase set: SPEC §4's 8 phases.
pub const TESTBED_PHASES_JSON: &str =
    include_str!("../../../scenarios/testbed/testbed.phases.json");

/// A scenario that cannot be read.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InfoError {
    /// A network, route or configuration file.
    #[error(transparent)]
    Net(#[from] NetError),
    /// A layout or phase-set file.
    #[error(transparent)]
    Layout(#[from] LayoutError),
}

/// The testbed's network and phase set, from the embedded files.
pub fn testbed() -> (Network, PhaseSets) {
    let net = netxml::parse(Path::new("testbed.net.xml"), TESTBED_NET_XML)
        .expect("the embedded testbed net parses");
    let sets: PhaseSets =
        serde_json::from_str(TESTBED_PHASES_JSON).expect("the embedded phase set parses");
    (net, sets)
}

/// A row as `scenario info` reports it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowInfo {
    /// SUMO lane id.
    pub lane: String,
    /// Bearing of travel at the stop line (degrees).
    pub bearing_deg: f64,
    /// Link directions.
    pub movements: Vec<String>,
    /// Lanes its sensor covers (with `upstream` detection, more than its own).
    pub detection_lanes: usize,
}

/// A traffic light as `scenario info` reports it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrafficLightInfo {
    /// SUMO id.
    pub id: String,
    /// Whether it is an agent.
    pub controllable: bool,
    /// Links of its state strings.
    pub links: usize,
    /// Its rows, in tensor order.
    pub rows: Vec<RowInfo>,
    /// Its program's green phases.
    pub stages: Vec<String>,
    /// The actions (phase set or stages).
    pub phases: Vec<String>,
    /// Its program's type and offset.
    pub program: String,
}

/// `scenario info`'s answer (NETWORKS.md §8's fields, and a few more).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioInfo {
    /// What was loaded.
    pub path: String,
    /// Begin (s).
    pub begin: f64,
    /// End (s), if given.
    pub end: Option<f64>,
    /// Vehicles in the demand (after `begin`), flows expanded.
    pub vehicles: usize,
    /// Of them, trips routed by vclight.
    pub routed_trips: usize,
    /// What was warned about and ignored.
    pub ignored: Vec<String>,
    /// Junctions, edges and lanes of the network (normal ones).
    pub junctions: usize,
    /// Normal edges.
    pub edges: usize,
    /// Lanes of normal edges.
    pub lanes: usize,
    /// Every traffic light.
    pub traffic_lights: Vec<TrafficLightInfo>,
}

/// The info of `path` (`testbed`, a `.sumocfg` or a `.net.xml`), with the phase sets of
/// `phases` (a file) if given.
pub fn info(
    path: &str,
    cfg: &LayoutConfig,
    phases: Option<&Path>,
) -> Result<ScenarioInfo, InfoError> {
    let (net, sets, begin, end, vehicles, routed, ignored) = if path == "testbed" {
        let (net, sets) = testbed();
        // The testbed's demand is generated per run (SPEC §6).
        (net, sets, 0.0, Some(7200.0), 0, 0, Vec::new())
    } else {
        let s = Scenario::load(Path::new(path))?;
        let sets = match phases {
            Some(p) => read_phase_sets(p, &s.net)?,
            None => PhaseSets::new(),
        };
        let n = s.vehicles.len();
        (s.net, sets, s.begin, s.end, n, s.routed_trips, s.ignored)
    };
    let layouts = JunctionLayout::all(&net, cfg, &sets)?;
    let normal: Vec<&vclight_net::Edge> = net
        .edges
        .iter()
        .filter(|e| e.function != vclight_net::EdgeFunction::Internal)
        .collect();
    let traffic_lights = layouts
        .into_iter()
        .map(|l| {
            let prog = &net.tls[l.tls.ix()];
            TrafficLightInfo {
                id: l.id,
                controllable: l.controllable,
                links: l.links,
                rows: l
                    .rows
                    .iter()
                    .zip(&l.detection)
                    .map(|(r, d)| RowInfo {
                        lane: r.lane.clone(),
                        bearing_deg: (r.bearing_deg * 10.0).round() / 10.0,
                        movements: r.movements.clone(),
                        detection_lanes: d.len(),
                    })
                    .collect(),
                stages: l.stages,
                phases: l.actions,
                program: format!(
                    "{} {} (offset {} s)",
                    prog.kind, prog.program_id, prog.offset
                ),
            }
        })
        .collect();
    Ok(ScenarioInfo {
        path: path.to_string(),
        begin,
        end,
        vehicles,
        routed_trips: routed,
        ignored,
        junctions: net
            .junctions
            .iter()
            .filter(|j| j.kind != vclight_net::JunctionKind::Internal)
            .count(),
        edges: normal.len(),
        lanes: normal.iter().map(|e| e.lanes.len()).sum(),
        traffic_lights,
    })
}

/// A site file (NETWORKS §8, `vclight scenario site`): one traffic light's layout fixed
/// for deployment — its rows (lane ids, bearings, movements, links), the lanes each
/// row's sensor covers, its actions and stages — with the range and detection mode it
/// was derived for. Read back by the deployment service (`vclight serve --site`); a
/// layout read from a file has no network, so its network indices are unset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Site {
    /// The scenario it comes from.
    pub scenario: String,
    /// Sensor range (m).
    pub range_m: f64,
    /// Detection mode.
    pub detection: crate::layout::Detection,
    /// The layout.
    pub layout: JunctionLayout,
}

/// The site of traffic light `tls` of `path` (as [`info`] reads it).
pub fn site(
    path: &str,
    tls: &str,
    cfg: &LayoutConfig,
    phases: Option<&Path>,
) -> Result<Site, InfoError> {
    let (net, sets) = if path == "testbed" {
        testbed()
    } else {
        let s = Scenario::load(Path::new(path))?;
        let sets = match phases {
            Some(p) => read_phase_sets(p, &s.net)?,
            None => PhaseSets::new(),
        };
        (s.net, sets)
    };
    let Some(t) = net.tl(tls) else {
        let mut known: Vec<&str> = net.tls.iter().map(|t| t.id.as_str()).take(8).collect();
        if net.tls.len() > 8 {
            known.push("…");
        }
        return Err(LayoutError::NoSuchTls {
            scenario: path.to_string(),
            id: tls.to_string(),
            known: known.join(", "),
        }
        .into());
    };
    let layout = JunctionLayout::derive(&net, t, cfg, sets.get(tls).map(Vec::as_slice))?;
    Ok(Site {
        scenario: path.to_string(),
        range_m: cfg.range_m,
        detection: cfg.detection,
        layout,
    })
}

/// The readable form `vclight scenario info` prints.
impl std::fmt::Display for ScenarioInfo {
    fn fmt(&self, s: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let i = self;
        let end = i.end.map_or("none".to_string(), |e| format!("{e} s"));
        writeln!(
            s,
            "{}: {} junctions, {} edges, {} lanes; begin {} s, end {end}",
            i.path, i.junctions, i.edges, i.lanes, i.begin
        )?;
        if i.path == "testbed" {
            writeln!(s, "demand: generated per run (vclight demand)")?;
        } else {
            writeln!(
                s,
                "demand: {} vehicles, {} of them trips routed by vclight",
                i.vehicles, i.routed_trips
            )
            .unwrap();
        }
        if !i.ignored.is_empty() {
            writeln!(s, "ignored: {}", i.ignored.join("; "))?;
        }
        let agents = i.traffic_lights.iter().filter(|t| t.controllable).count();
        writeln!(
            s,
            "{} traffic lights, {agents} controllable (agents):",
            i.traffic_lights.len()
        )?;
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
                writeln!(s, "    action {k}: {p}")?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded testbed: one traffic light, 12 rows, 8 phases, 4 stages; 13 nodes.
    #[test]
    fn testbed_info() {
        let cfg = LayoutConfig {
            detection: crate::layout::Detection::Lane,
            ..Default::default()
        };
        let i = info("testbed", &cfg, None).unwrap();
        assert_eq!(i.junctions, 13);
        assert_eq!(i.traffic_lights.len(), 1);
        let t = &i.traffic_lights[0];
        assert_eq!((t.rows.len(), t.phases.len(), t.stages.len()), (12, 8, 4));
        assert!(t.controllable);
        assert_eq!(t.rows[0].bearing_deg, 180.0);
    }

    /// The testbed's site: node 9's 12 rows by lane id, its 8 phases; an unknown id is
    /// an error naming the lights there are.
    #[test]
    fn testbed_site() {
        let cfg = LayoutConfig {
            detection: crate::layout::Detection::Lane,
            ..Default::default()
        };
        let s = site("testbed", "9", &cfg, None).unwrap();
        assert_eq!(s.layout.rows.len(), 12);
        assert_eq!(s.layout.rows[0].lane, "6to9_3");
        assert_eq!(s.layout.actions.len(), 8);
        let j = serde_json::to_value(&s).unwrap();
        assert_eq!(j["layout"]["detection"][0][0]["lane"], "6to9_3");
        let e = site("testbed", "7", &cfg, None).unwrap_err().to_string();
        assert!(e.contains("\"7\"") && e.contains("9"), "{e}");
    }
}
