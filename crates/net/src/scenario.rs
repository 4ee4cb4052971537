//! A whole scenario: a network, its programs and its demand, routed.
//!
//! [`Scenario::load`] reads a `.sumocfg` (or a bare `.net.xml`, with no demand): the
//! net, every additional file (its `tlLogic` programs replace the net's of the same id,
//! as in SUMO; its demand elements are read like route files; detectors, stops of
//! public transport, rerouters and the like are named in a warning and ignored), every
//! route file. Then each vehicle gets one concrete route and type — a trip routed by
//! [`crate::routing`], a `routeDistribution` or `vTypeDistribution` drawn from the
//! scenario's seed — so that both backends run exactly the same vehicles. Vehicles
//! scheduled before `begin` are dropped, as SUMO does.

use crate::model::{EdgeIdx, Network};
use crate::routes::{self, Demand, RouteRef, VType};
use crate::routing::Router;
use crate::sumocfg::{self, SumoConfig};
use crate::{netxml, xml, NetError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One vehicle as both backends run it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Vehicle {
    /// Id.
    pub id: String,
    /// Scheduled departure (s).
    pub depart: f64,
    /// Its type (a distribution already drawn).
    pub vtype: String,
    /// Its edges.
    pub route: Vec<EdgeIdx>,
    /// `departLane`.
    pub depart_lane: String,
    /// `departSpeed`.
    pub depart_speed: String,
    /// `departPos`.
    pub depart_pos: String,
}

/// A loaded scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file it was loaded from.
    pub path: PathBuf,
    /// The configuration, if a `.sumocfg`.
    pub config: Option<SumoConfig>,
    /// The network, additional programs applied.
    pub net: Network,
    /// Vehicle types (SUMO's default included).
    pub vtypes: BTreeMap<String, VType>,
    /// The vehicles, by scheduled departure (ties in file order).
    pub vehicles: Vec<Vehicle>,
    /// How many were trips routed by vclight.
    pub routed_trips: usize,
    /// Simulation begin (s).
    pub begin: f64,
    /// Simulation end (s), if the configuration gives one.
    pub end: Option<f64>,
    /// `time-to-teleport` (s; negative: never).
    pub time_to_teleport: f64,
    /// Seed (the configuration's, or 0).
    pub seed: u64,
    /// What was ignored, each kind once.
    pub ignored: Vec<String>,
}

const IGNORED_ADDITIONAL: [(&str, &str); 16] = [
    ("inductionLoop", "detectors"),
    ("e1Detector", "detectors"),
    ("laneAreaDetector", "detectors"),
    ("e2Detector", "detectors"),
    ("e3Detector", "detectors"),
    ("entryExitDetector", "detectors"),
    ("instantInductionLoop", "detectors"),
    ("edgeData", "output definitions"),
    ("laneData", "output definitions"),
    ("busStop", "bus stops"),
    ("trainStop", "bus stops"),
    ("chargingStation", "charging stations"),
    ("parkingArea", "parking areas"),
    ("rerouter", "rerouting devices"),
    ("vaporizer", "vaporizers"),
    ("calibrator", "calibrators"),
];

fn once(list: &mut Vec<String>, s: String) {
    if !list.contains(&s) {
        list.push(s);
    }
}

impl Scenario {
    /// The run window `[begin, end)` (s): each bound as given, else the file's; an
    /// error (the `--begin`/`--end` flags named) when the file has no end and none is
    /// given, or when the window is empty or negative.
    pub fn window(&self, begin: Option<f64>, end: Option<f64>) -> Result<(f64, f64), String> {
        let begin = begin.unwrap_or(self.begin);
        let Some(end) = end.or(self.end) else {
            return Err(format!(
                "{}: no end time in the file; give --end",
                self.path.display()
            ));
        };
        if !(begin.is_finite() && end.is_finite() && begin >= 0.0 && end > begin) {
            return Err(format!("--begin {begin} must be before --end {end}"));
        }
        Ok((begin, end))
    }

    /// Loads a `.sumocfg`, or a `.net.xml` alone.
    pub fn load(path: &Path) -> Result<Self, NetError> {
        let name = path.to_string_lossy();
        let config = if name.ends_with(".net.xml") || name.ends_with(".net.xml.gz") {
            None
        } else {
            Some(sumocfg::read(path)?)
        };
        let unsupported = |message: String| NetError::Unsupported {
            file: path.display().to_string(),
            line: 1,
            message,
        };
        let (net_path, routes, additional) = match &config {
            Some(c) => {
                if c.lateral_resolution.is_some_and(|r| r > 0.0) {
                    return Err(unsupported("lateral-resolution: the sublane model".into()));
                }
                let net = c.net.clone().ok_or_else(|| NetError::Parse {
                    file: path.display().to_string(),
                    line: 1,
                    message: "no <net-file> in the configuration".into(),
                })?;
                (net, c.routes.clone(), c.additional.clone())
            }
            None => (path.to_path_buf(), Vec::new(), Vec::new()),
        };
        let mut net = netxml::read(&net_path)?;
        let mut ignored: Vec<String> = config
            .as_ref()
            .map(|c| c.ignored.iter().map(|o| format!("option {o}")).collect())
            .unwrap_or_default();
        // Programs of the additional files replace the net's.
        for a in &additional {
            let text = xml::read(a)?;
            let mut tls = Vec::new();
            xml::walk(a, &text, |e| {
                match e.name {
                    "tlLogic" => tls.push(netxml::tl_logic(e)?),
                    "phase" if e.parent() == Some("tlLogic") => {
                        let p = netxml::tl_phase(e)?;
                        tls.last_mut().expect("inside a tlLogic").phases.push(p);
                    }
                    n => {
                        if let Some((_, what)) = IGNORED_ADDITIONAL.iter().find(|(k, _)| *k == n) {
                            once(&mut ignored, format!("{what} ({n} in {})", a.display()));
                        }
                    }
                }
                Ok(())
            })?;
            for t in tls {
                if net.tl(&t.id).is_none() {
                    return Err(t.error("no such traffic light in the network"));
                }
                net.put_tl(t);
            }
        }
        netxml::check_programs(&net)?;
        let seed = config.as_ref().and_then(|c| c.seed).unwrap_or(0);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let router = Router::new(&net, None);
        let mut demand = Demand::default();
        demand
            .vtypes
            .insert(routes::DEFAULT_VTYPE.into(), VType::sumo_default());
        for f in additional.iter().chain(&routes) {
            routes::read(f, &net, &router, &mut demand, &mut rng)?;
        }
        for i in demand.ignored.drain(..) {
            once(&mut ignored, i);
        }
        let begin = config.as_ref().and_then(|c| c.begin).unwrap_or(0.0);
        let end = config.as_ref().and_then(|c| c.end);
        if let Some(e) = end {
            if e <= begin {
                return Err(NetError::Parse {
                    file: path.display().to_string(),
                    line: 1,
                    message: format!("end {e} is not after begin {begin}"),
                });
            }
        }
        let mut routers: BTreeMap<String, Router> = BTreeMap::new();
        let mut vehicles = Vec::with_capacity(demand.departures.len());
        let mut routed_trips = 0;
        let draw = |members: &[(String, f64)], rng: &mut ChaCha8Rng| -> Option<String> {
            let total: f64 = members.iter().map(|m| m.1).sum();
            if total.is_nan() || total <= 0.0 {
                return None;
            }
            let mut x = rng.random::<f64>() * total;
            for (id, p) in members {
                if x < *p {
                    return Some(id.clone());
                }
                x -= p;
            }
            members.last().map(|m| m.0.clone())
        };
        let route_err = |src: &str, message: String| NetError::Route {
            file: src.to_string(),
            message,
        };
        for d in demand.departures {
            if d.depart < begin {
                continue;
            }
            let vtype = if demand.vtypes.contains_key(&d.vtype) {
                d.vtype.clone()
            } else if let Some(m) = demand.vtype_dists.get(&d.vtype) {
                draw(m, &mut rng).ok_or_else(|| {
                    route_err(
                        &d.source,
                        format!(
                            "vehicle {}: vTypeDistribution {:?} has no positive probability",
                            d.id, d.vtype
                        ),
                    )
                })?
            } else {
                return Err(route_err(
                    &d.source,
                    format!("vehicle {}: unknown vType {:?}", d.id, d.vtype),
                ));
            };
            let vt = demand.vtypes.get(&vtype).ok_or_else(|| {
                route_err(
                    &d.source,
                    format!("vehicle {}: unknown vType {vtype:?}", d.id),
                )
            })?;
            let route = match &d.route {
                RouteRef::Edges(e) => e.clone(),
                RouteRef::Named(r) => {
                    let id = if let Some(m) = demand.route_dists.get(r) {
                        draw(m, &mut rng).ok_or_else(|| route_err(&d.source, format!("vehicle {}: routeDistribution {r:?} has no positive probability", d.id)))?
                    } else {
                        r.clone()
                    };
                    demand.routes.get(&id).cloned().ok_or_else(|| {
                        route_err(&d.source, format!("vehicle {}: unknown route {id:?}", d.id))
                    })?
                }
                RouteRef::Trip { from, to, via } => {
                    let r = routers
                        .entry(vt.vclass.clone())
                        .or_insert_with(|| Router::new(&net, Some(&vt.vclass)));
                    routed_trips += 1;
                    r.route(*from, via, *to).ok_or_else(|| {
                        route_err(
                            &d.source,
                            format!(
                                "trip {}: no path from edge {:?} to {:?} for vClass {}",
                                d.id,
                                net.edges[from.ix()].id,
                                net.edges[to.ix()].id,
                                vt.vclass
                            ),
                        )
                    })?
                }
            };
            vehicles.push(Vehicle {
                id: d.id,
                depart: d.depart,
                vtype,
                route,
                depart_lane: d.depart_lane,
                depart_speed: d.depart_speed,
                depart_pos: d.depart_pos,
            });
        }
        vehicles.sort_by(|a, b| a.depart.total_cmp(&b.depart));
        Ok(Self {
            path: path.to_path_buf(),
            time_to_teleport: config
                .as_ref()
                .and_then(|c| c.time_to_teleport)
                .unwrap_or(300.0),
            config,
            net,
            vtypes: demand.vtypes,
            vehicles,
            routed_trips,
            begin,
            end,
            seed,
            ignored,
        })
    }

    /// Refuses what the native backend cannot run (NETWORKS.md §2): a step length
    /// other than 1 s, vehicle classes other than passenger, truck, bus, delivery.
    pub fn check_native(&self) -> Result<(), NetError> {
        let file = self.path.display().to_string();
        if let Some(s) = self.config.as_ref().and_then(|c| c.step_length) {
            if (s - 1.0).abs() > 1e-9 {
                return Err(NetError::Unsupported {
                    file,
                    line: 1,
                    message: format!("step-length {s}: the native backend steps 1 s"),
                });
            }
        }
        for v in self.vtypes.values() {
            if !["passenger", "truck", "bus", "delivery"].contains(&v.vclass.as_str()) {
                return Err(NetError::Unsupported {
                    file: file.clone(),
                    line: 1,
                    message: format!("vType {}: vClass {} on the native backend (passenger, truck, bus, delivery)", v.id, v.vclass),
                });
            }
        }
        Ok(())
    }

    /// The demand scaled by `factor` (as SUMO's `--scale`): each vehicle is kept
    /// `floor(factor)` times plus once more with probability `factor − floor(factor)`,
    /// drawn from `seed`; copies after the first get ids `id.1`, `id.2`, … Both backends
    /// then run the same scaled demand.
    pub fn scaled(&self, factor: f64, seed: u64) -> Result<Self, NetError> {
        if !(factor.is_finite() && factor > 0.0 && factor <= 20.0) {
            return Err(NetError::Parse {
                file: self.path.display().to_string(),
                line: 0,
                message: format!("demand scale {factor}: from 0 (exclusive) to 20"),
            });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5ca1e);
        let whole = factor.floor() as usize;
        let frac = factor - whole as f64;
        let mut vehicles = Vec::with_capacity((self.vehicles.len() as f64 * factor) as usize + 1);
        for v in &self.vehicles {
            let n = whole + usize::from(rng.random::<f64>() < frac);
            for c in 0..n {
                let mut v = v.clone();
                if c > 0 {
                    v.id = format!("{}.{c}", v.id);
                }
                vehicles.push(v);
            }
        }
        Ok(Self {
            vehicles,
            ..self.clone()
        })
    }
}
