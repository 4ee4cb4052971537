//! Route files (`.rou.xml`, and the demand parts of additional files).
//!
//! Supported (NETWORKS.md §2): `vType`, `vTypeDistribution`, `route`,
//! `routeDistribution`, `vehicle`, `trip` (`from`/`to`/`via`), `flow` (`begin`/`end`
//! with `vehsPerHour`, `period`, `period="exp(λ)"`, `probability` or `number`). Flows
//! are expanded here into vehicles `flowId.k` as SUMO names them; the random ones
//! (`probability`, `exp(λ)`) draw from the scenario's seed, so both backends run the
//! same expanded departures (SUMO gets them written out). SUMO's defaults apply where an
//! attribute is absent (`departLane="first"`, `departSpeed="0"`, `departPos="base"`,
//! the `DEFAULT_VEHTYPE`). Persons and containers are warned about and ignored;
//! `<stop>` and `fromTaz`/`fromJunction` trips are refused.

use crate::model::{EdgeIdx, Network};
use crate::routing::Router;
use crate::xml::{self, Element};
use crate::NetError;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// SUMO's default vehicle type id.
pub const DEFAULT_VTYPE: &str = "DEFAULT_VEHTYPE";

/// A vehicle type. Numbers are SUMO's defaults for a passenger car where absent.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VType {
    /// Id.
    pub id: String,
    /// `vClass` (default `passenger`).
    pub vclass: String,
    /// Length (m).
    pub length: f64,
    /// Gap kept to the leader when standing (m).
    pub min_gap: f64,
    /// Acceleration (m/s²).
    pub accel: f64,
    /// Deceleration (m/s²).
    pub decel: f64,
    /// Krauss driver imperfection.
    pub sigma: f64,
    /// Reaction time (s).
    pub tau: f64,
    /// Maximum speed (m/s).
    pub max_speed: f64,
    /// Mean speed factor (a plain number, or the mean of `normc(mean, dev, …)`).
    pub speed_factor: f64,
    /// Speed-factor deviation.
    pub speed_dev: f64,
    /// Every attribute as written (for the SUMO backend's routed file).
    pub attrs: BTreeMap<String, String>,
}

impl VType {
    /// SUMO's `DEFAULT_VEHTYPE`.
    pub fn sumo_default() -> Self {
        Self {
            id: DEFAULT_VTYPE.to_string(),
            vclass: "passenger".into(),
            length: 5.0,
            min_gap: 2.5,
            accel: 2.6,
            decel: 4.5,
            sigma: 0.5,
            tau: 1.0,
            max_speed: 55.55,
            speed_factor: 1.0,
            speed_dev: 0.1,
            attrs: BTreeMap::new(),
        }
    }
}

/// Where a vehicle goes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum RouteRef {
    /// Its own edges.
    Edges(Vec<EdgeIdx>),
    /// A `route` or `routeDistribution` by id.
    Named(String),
    /// A trip, routed by [`crate::routing`].
    Trip {
        /// First edge.
        from: EdgeIdx,
        /// Last edge.
        to: EdgeIdx,
        /// Edges to pass on the way.
        via: Vec<EdgeIdx>,
    },
}

/// One vehicle to insert.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Departure {
    /// Vehicle id.
    pub id: String,
    /// Scheduled departure (s).
    pub depart: f64,
    /// A `vType` or `vTypeDistribution` id.
    pub vtype: String,
    /// Its route.
    pub route: RouteRef,
    /// `departLane` (SUMO's default `first`).
    pub depart_lane: String,
    /// `departSpeed` (default `0`).
    pub depart_speed: String,
    /// `departPos` (default `base`).
    pub depart_pos: String,
    /// Where it was defined (`file:line`).
    pub source: String,
}

/// What route files define.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Demand {
    /// Vehicle types by id.
    pub vtypes: BTreeMap<String, VType>,
    /// Type distributions: id → (type id, probability).
    pub vtype_dists: BTreeMap<String, Vec<(String, f64)>>,
    /// Routes by id.
    pub routes: BTreeMap<String, Vec<EdgeIdx>>,
    /// Route distributions: id → (route id, probability).
    pub route_dists: BTreeMap<String, Vec<(String, f64)>>,
    /// Vehicles, flows expanded, in file order.
    pub departures: Vec<Departure>,
    /// What was ignored, said once per kind.
    pub ignored: Vec<String>,
}

fn unsupported(e: &Element<'_>, message: impl Into<String>) -> NetError {
    NetError::Unsupported {
        file: e.file.display().to_string(),
        line: e.line,
        message: format!("<{}>: {}", e.name, message.into()),
    }
}

fn edges(e: &Element<'_>, net: &Network, key: &str) -> Result<Vec<EdgeIdx>, NetError> {
    e.req(key)?
        .split_whitespace()
        .map(|id| {
            net.edge(id)
                .ok_or_else(|| e.err(format!("{key}: edge {id:?} is not in the network")))
        })
        .collect()
}

fn edge(e: &Element<'_>, net: &Network, key: &str) -> Result<EdgeIdx, NetError> {
    let id = e.req(key)?;
    net.edge(id)
        .ok_or_else(|| e.err(format!("{key}: edge {id:?} is not in the network")))
}

/// A time: seconds, or `h:m:s`.
fn time(e: &Element<'_>, key: &str, v: &str) -> Result<f64, NetError> {
    let parts: Vec<&str> = v.trim().split(':').collect();
    let bad = || e.err(format!("{key}={v:?} is not a time in seconds"));
    let mut t = 0.0;
    for p in &parts {
        let x: f64 = p.parse().map_err(|_| bad())?;
        t = t * 60.0 + x;
    }
    if parts.len() > 3 || !t.is_finite() || t < 0.0 {
        return Err(bad());
    }
    Ok(t)
}

fn vtype(e: &Element<'_>) -> Result<VType, NetError> {
    let mut v = VType::sumo_default();
    v.id = e.req("id")?.to_string();
    v.vclass = e.get("vClass").unwrap_or("passenger").to_string();
    let set = |x: &mut f64, k: &str| -> Result<(), NetError> {
        if let Some(n) = e.opt_num(k)? {
            if n < 0.0 {
                return Err(e.err(format!("{k}={n} must not be negative")));
            }
            *x = n;
        }
        Ok(())
    };
    set(&mut v.length, "length")?;
    set(&mut v.min_gap, "minGap")?;
    set(&mut v.accel, "accel")?;
    set(&mut v.decel, "decel")?;
    set(&mut v.sigma, "sigma")?;
    set(&mut v.tau, "tau")?;
    set(&mut v.max_speed, "maxSpeed")?;
    set(&mut v.speed_dev, "speedDev")?;
    if let Some(sf) = e.get("speedFactor") {
        let s = sf.trim();
        let mean = if let Some(args) = s.strip_prefix("normc(").or(s.strip_prefix("norm(")) {
            let a: Vec<&str> = args.trim_end_matches(')').split(',').collect();
            if let Some(dev) = a.get(1).and_then(|d| d.trim().parse::<f64>().ok()) {
                v.speed_dev = dev;
            }
            a[0].trim().parse::<f64>().ok()
        } else {
            s.parse::<f64>().ok()
        };
        v.speed_factor = mean
            .filter(|m| m.is_finite() && *m > 0.0)
            .ok_or_else(|| e.err(format!("speedFactor={sf:?} is not a number or normc(…)")))?;
    }
    if v.length <= 0.0 || v.accel <= 0.0 || v.decel <= 0.0 || v.max_speed <= 0.0 {
        return Err(e.err("length, accel, decel and maxSpeed must be positive"));
    }
    v.attrs = e.attrs.iter().cloned().collect();
    Ok(v)
}

/// The probabilities of `members` listed in attribute `ids` with `probabilities`.
fn members(e: &Element<'_>, ids: &str) -> Result<Vec<(String, f64)>, NetError> {
    let names: Vec<String> = ids.split_whitespace().map(str::to_string).collect();
    let probs: Vec<f64> = match e.get("probabilities") {
        Some(p) => p
            .split_whitespace()
            .map(|x| {
                x.parse::<f64>()
                    .map_err(|_| e.err(format!("probabilities: {x:?} is not a number")))
            })
            .collect::<Result<_, _>>()?,
        None => vec![1.0; names.len()],
    };
    if probs.len() != names.len() {
        return Err(e.err(format!(
            "{} members but {} probabilities",
            names.len(),
            probs.len()
        )));
    }
    Ok(names.into_iter().zip(probs).collect())
}

/// The vehicle being read (its nested `<route>` may come as a child).
struct Open {
    dep: Departure,
    line: usize,
    flow: Option<Flow>,
}

#[derive(Debug, Clone)]
enum Rate {
    Period(f64),
    Exp(f64),
    Probability(f64),
}

#[derive(Debug, Clone)]
struct Flow {
    begin: f64,
    end: f64,
    rate: Rate,
    number: Option<usize>,
}

/// Reads one route file into `demand`; `rng` draws the random flows.
pub fn read(
    path: &Path,
    net: &Network,
    router: &Router,
    demand: &mut Demand,
    rng: &mut ChaCha8Rng,
) -> Result<(), NetError> {
    let text = xml::read(path)?;
    parse(path, &text, net, router, demand, rng)
}

/// Parses the text of a route file (`path` names it in errors).
pub fn parse(
    path: &Path,
    text: &str,
    net: &Network,
    router: &Router,
    demand: &mut Demand,
    rng: &mut ChaCha8Rng,
) -> Result<(), NetError> {
    let mut open: Option<Open> = None;
    let mut open_dist: Option<(String, bool)> = None; // (id, is vType distribution)
    let mut depth_of_open = 0usize;
    let ignore = |what: &str, d: &mut Demand| {
        let s = format!("{what} (ignored)");
        if !d.ignored.contains(&s) {
            d.ignored.push(s);
        }
    };
    let finish = |o: Open, d: &mut Demand, rng: &mut ChaCha8Rng| -> Result<(), NetError> {
        expand(o, d, rng, path)
    };
    xml::walk(path, text, |e| {
        // An element at or above the open vehicle's depth closes it.
        if let Some(o) = open.take() {
            if e.parents.len() > depth_of_open {
                open = Some(o);
            } else {
                finish(o, demand, rng)?;
            }
        }
        if open_dist.is_some()
            && e.parents.last().map(String::as_str) != Some("vTypeDistribution")
            && e.parents.last().map(String::as_str) != Some("routeDistribution")
        {
            open_dist = None;
        }
        match e.name {
            "vType" => {
                let v = vtype(e)?;
                if let Some((dist, true)) = &open_dist {
                    let p = e.opt_num("probability")?.unwrap_or(1.0);
                    demand
                        .vtype_dists
                        .entry(dist.clone())
                        .or_default()
                        .push((v.id.clone(), p));
                }
                demand.vtypes.insert(v.id.clone(), v);
            }
            "vTypeDistribution" => {
                let id = e.req("id")?.to_string();
                if let Some(ids) = e.get("vTypes") {
                    let m = members(e, ids)?;
                    demand.vtype_dists.insert(id.clone(), m);
                }
                open_dist = Some((id, true));
            }
            "routeDistribution" => {
                let id = e.req("id")?.to_string();
                if let Some(ids) = e.get("routes") {
                    let m = members(e, ids)?;
                    demand.route_dists.insert(id.clone(), m);
                }
                open_dist = Some((id, false));
            }
            "route" => {
                let es = edges(e, net, "edges")?;
                if es.is_empty() {
                    return Err(e.err("a route needs at least one edge"));
                }
                router.connected(&es).map_err(|(a, b)| {
                    e.err(format!(
                        "edges {:?} and {:?} are not connected (no connection from the one to the other)",
                        net.edges[a.ix()].id, net.edges[b.ix()].id
                    ))
                })?;
                match (&mut open, &open_dist) {
                    (Some(o), _) if e.parents.len() > depth_of_open => {
                        o.dep.route = RouteRef::Edges(es);
                    }
                    (_, Some((dist, false))) => {
                        let id = e.get("id").map(str::to_string).unwrap_or_else(|| {
                            format!(
                                "{dist}#{}",
                                demand.route_dists.get(dist).map_or(0, Vec::len)
                            )
                        });
                        let p = e.opt_num("probability")?.unwrap_or(1.0);
                        demand
                            .route_dists
                            .entry(dist.clone())
                            .or_default()
                            .push((id.clone(), p));
                        demand.routes.insert(id, es);
                    }
                    _ => {
                        demand.routes.insert(e.req("id")?.to_string(), es);
                    }
                }
            }
            "vehicle" | "trip" | "flow" => {
                for k in [
                    "fromTaz",
                    "toTaz",
                    "fromJunction",
                    "toJunction",
                    "fromXY",
                    "toXY",
                    "fromLonLat",
                    "toLonLat",
                ] {
                    if e.get(k).is_some() {
                        return Err(unsupported(e, format!("{k}: trips between districts, junctions or coordinates are not supported (give from/to edges)")));
                    }
                }
                let route = if let Some(r) = e.get("route") {
                    RouteRef::Named(r.to_string())
                } else if e.get("from").is_some() {
                    let via = if e.get("via").is_some() {
                        edges(e, net, "via")?
                    } else {
                        Vec::new()
                    };
                    RouteRef::Trip {
                        from: edge(e, net, "from")?,
                        to: if e.get("to").is_some() {
                            edge(e, net, "to")?
                        } else {
                            edge(e, net, "from")?
                        },
                        via,
                    }
                } else {
                    RouteRef::Edges(Vec::new()) // a nested <route> must follow
                };
                let id = e.req("id")?.to_string();
                let (depart, flow) = if e.name == "flow" {
                    let begin = match e.get("begin") {
                        Some(v) => time(e, "begin", v)?,
                        None => 0.0,
                    };
                    let end = match e.get("end") {
                        Some(v) => time(e, "end", v)?,
                        None => begin + 86_400.0,
                    };
                    let number = e
                        .get("number")
                        .map(|n| {
                            n.trim()
                                .parse::<usize>()
                                .map_err(|_| e.err(format!("number={n:?} is not a count")))
                        })
                        .transpose()?;
                    let rate = if let Some(v) = e.opt_num("vehsPerHour")? {
                        if v <= 0.0 {
                            return Err(e.err("vehsPerHour must be positive"));
                        }
                        Rate::Period(3600.0 / v)
                    } else if let Some(p) = e.get("period") {
                        if let Some(l) = p
                            .trim()
                            .strip_prefix("exp(")
                            .and_then(|s| s.strip_suffix(')'))
                        {
                            let l: f64 = l.trim().parse().map_err(|_| {
                                e.err(format!("period={p:?}: exp(λ) needs a number"))
                            })?;
                            if !(l > 0.0 && l.is_finite()) {
                                return Err(e.err("exp(λ) needs λ > 0"));
                            }
                            Rate::Exp(l)
                        } else {
                            let x = time(e, "period", p)?;
                            if x <= 0.0 {
                                return Err(e.err("period must be positive"));
                            }
                            Rate::Period(x)
                        }
                    } else if let Some(p) = e.opt_num("probability")? {
                        if !(0.0..=1.0).contains(&p) {
                            return Err(e.err("probability must be in [0, 1]"));
                        }
                        Rate::Probability(p)
                    } else if let Some(n) = number {
                        Rate::Period(if n == 0 {
                            f64::INFINITY
                        } else {
                            (end - begin) / n as f64
                        })
                    } else {
                        return Err(
                            e.err("a flow needs vehsPerHour, period, probability or number")
                        );
                    };
                    if end < begin {
                        return Err(e.err(format!("end {end} is before begin {begin}")));
                    }
                    (
                        begin,
                        Some(Flow {
                            begin,
                            end,
                            rate,
                            number,
                        }),
                    )
                } else {
                    let d = e.req("depart")?;
                    if d == "triggered" || d == "containerTriggered" {
                        return Err(unsupported(e, "triggered departures"));
                    }
                    (time(e, "depart", d)?, None)
                };
                let dep = Departure {
                    id,
                    depart,
                    vtype: e.get("type").unwrap_or(DEFAULT_VTYPE).to_string(),
                    route,
                    depart_lane: e.get("departLane").unwrap_or("first").to_string(),
                    depart_speed: e.get("departSpeed").unwrap_or("0").to_string(),
                    depart_pos: e.get("departPos").unwrap_or("base").to_string(),
                    source: format!("{}:{}", path.display(), e.line),
                };
                if matches!(e.parent(), Some("routes") | Some("additional") | None) {
                    depth_of_open = e.parents.len();
                    open = Some(Open {
                        dep,
                        line: e.line,
                        flow,
                    });
                } else {
                    return Err(e.err("a vehicle must sit directly in <routes>"));
                }
            }
            "stop" => return Err(unsupported(e, "stops are not supported")),
            "person" | "personFlow" | "container" | "containerFlow" => {
                ignore("persons and containers", demand)
            }
            _ => {}
        }
        Ok(())
    })?;
    if let Some(o) = open.take() {
        finish(o, demand, rng)?;
    }
    Ok(())
}

/// Adds a vehicle, or a flow's vehicles, to the demand.
fn expand(o: Open, d: &mut Demand, rng: &mut ChaCha8Rng, path: &Path) -> Result<(), NetError> {
    if o.dep.route == RouteRef::Edges(Vec::new()) {
        return Err(NetError::Parse {
            file: path.display().to_string(),
            line: o.line,
            message: format!(
                "vehicle {}: no route (give route=, from=/to= or a nested <route>)",
                o.dep.id
            ),
        });
    }
    let Some(f) = o.flow else {
        d.departures.push(o.dep);
        return Ok(());
    };
    let cap = f.number.unwrap_or(usize::MAX);
    let mut k = 0usize;
    let push = |t: f64, k: &mut usize, d: &mut Demand| {
        let mut v = o.dep.clone();
        v.id = format!("{}.{}", o.dep.id, k);
        v.depart = t;
        d.departures.push(v);
        *k += 1;
    };
    const MAX: usize = 10_000_000;
    match f.rate {
        Rate::Period(p) => {
            let mut t = f.begin;
            while t < f.end && k < cap && k < MAX {
                push(t, &mut k, d);
                t = f.begin + k as f64 * p;
            }
        }
        Rate::Exp(l) => {
            let mut t = f.begin - (1.0 - rng.random::<f64>()).ln() / l;
            while t < f.end && k < cap && k < MAX {
                push(t, &mut k, d);
                t -= (1.0 - rng.random::<f64>()).ln() / l;
            }
        }
        Rate::Probability(p) => {
            let mut t = f.begin;
            while t < f.end && k < cap && k < MAX {
                if rng.random::<f64>() < p {
                    push(t, &mut k, d);
                }
                t += 1.0;
            }
        }
    }
    if k >= MAX {
        return Err(NetError::Parse {
            file: path.display().to_string(),
            line: o.line,
            message: format!("flow {} expands to more than {MAX} vehicles", o.dep.id),
        });
    }
    Ok(())
}
