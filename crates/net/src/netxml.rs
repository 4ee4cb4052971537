//! The `.net.xml` parser.
//!
//! Reads edges and lanes, junctions with their `<request>` rows, connections and
//! `tlLogic` programs; references (junctions of edges, lanes of connections, traffic
//! lights of connections) are resolved after the whole file is read, so element order
//! does not matter. Refused (NETWORKS.md §2): pedestrian crossings and walking areas,
//! bidirectional (`bidi`) edges, rail-only lanes. Every error names file and line.

use crate::model::*;
use crate::xml::{self, Element};
use crate::NetError;
use std::collections::HashMap;
use std::path::Path;

const RAIL: [&str; 6] = [
    "rail",
    "rail_urban",
    "rail_electric",
    "rail_fast",
    "tram",
    "subway",
];

struct RawEdge {
    from: Option<String>,
    to: Option<String>,
    line: usize,
}

struct RawJunction {
    inc: Vec<String>,
    int: Vec<String>,
    line: usize,
}

struct RawConn {
    from: String,
    to: String,
    from_lane: usize,
    to_lane: usize,
    via: Option<String>,
    tl: Option<String>,
    link_index: Option<usize>,
    dir: String,
    state: String,
    line: usize,
}

fn unsupported(e: &Element<'_>, message: impl Into<String>) -> NetError {
    NetError::Unsupported {
        file: e.file.display().to_string(),
        line: e.line,
        message: format!("<{}>: {}", e.name, message.into()),
    }
}

fn bits(e: &Element<'_>, key: &str) -> Result<Vec<bool>, NetError> {
    let s = e.req(key)?;
    // SUMO writes link 0's bit last.
    s.chars()
        .rev()
        .map(|c| match c {
            '0' => Ok(false),
            '1' => Ok(true),
            _ => Err(e.err(format!("{key}={s:?} is not a string of 0 and 1"))),
        })
        .collect()
}

fn index_attr(e: &Element<'_>, key: &str) -> Result<Option<usize>, NetError> {
    e.get(key)
        .map(|v| {
            v.trim()
                .parse::<usize>()
                .map_err(|_| e.err(format!("{key}={v:?} is not a non-negative integer")))
        })
        .transpose()
}

/// Parses a `tlLogic` element's own attributes (its phases come as children).
pub(crate) fn tl_logic(e: &Element<'_>) -> Result<TlLogic, NetError> {
    Ok(TlLogic {
        id: e.req("id")?.to_string(),
        kind: e.get("type").unwrap_or("static").to_string(),
        program_id: e.get("programID").unwrap_or("0").to_string(),
        offset: e.opt_num("offset")?.unwrap_or(0.0),
        phases: Vec::new(),
        source: format!("{}:{}", e.file.display(), e.line),
    })
}

/// Parses a `phase` of a `tlLogic`.
pub(crate) fn tl_phase(e: &Element<'_>) -> Result<TlPhase, NetError> {
    let state = e.req("state")?.to_string();
    if let Some(c) = state.chars().find(|c| !"GgyursoO".contains(*c)) {
        return Err(e.err(format!(
            "state {state:?} has {c:?}; expected one of G g y u r s o O per link"
        )));
    }
    let duration = e.num("duration")?;
    if duration <= 0.0 {
        return Err(e.err(format!("duration {duration} must be positive")));
    }
    Ok(TlPhase {
        duration,
        state,
        min_dur: e.opt_num("minDur")?,
        max_dur: e.opt_num("maxDur")?,
    })
}

/// Reads a `.net.xml`.
pub fn read(path: &Path) -> Result<Network, NetError> {
    let text = xml::read(path)?;
    parse(path, &text)
}

/// Parses the text of a `.net.xml` (`path` names it in errors).
pub fn parse(path: &Path, text: &str) -> Result<Network, NetError> {
    let mut net = Network::default();
    let mut raw_edges: Vec<RawEdge> = Vec::new();
    let mut raw_junctions: Vec<RawJunction> = Vec::new();
    let mut conns: Vec<RawConn> = Vec::new();
    let mut tls: Vec<TlLogic> = Vec::new();
    let mut saw_net = false;
    xml::walk(path, text, |e| {
        match (e.name, e.parent()) {
            ("net", _) => saw_net = true,
            ("edge", Some("net")) => {
                let id = e.req("id")?.to_string();
                let function = match e.get("function").unwrap_or("normal") {
                    "normal" => EdgeFunction::Normal,
                    "internal" => EdgeFunction::Internal,
                    "connector" => EdgeFunction::Connector,
                    "crossing" | "walkingarea" => {
                        return Err(unsupported(
                            e,
                            format!("edge {id}: pedestrian crossings and walking areas are not supported (build the net without --crossings.guess / --walkingareas)"),
                        ))
                    }
                    other => return Err(e.err(format!("edge {id}: unknown function {other:?}"))),
                };
                if e.get("bidi").is_some() {
                    return Err(unsupported(e, format!("edge {id}: bidirectional edges")));
                }
                let priority = match e.get("priority") {
                    Some(p) => p
                        .trim()
                        .parse::<i32>()
                        .map_err(|_| e.err(format!("priority={p:?} is not an integer")))?,
                    None => -1,
                };
                net.add_edge(Edge {
                    id,
                    from: None,
                    to: None,
                    priority,
                    function,
                    lanes: Vec::new(),
                });
                raw_edges.push(RawEdge {
                    from: e.get("from").map(str::to_string),
                    to: e.get("to").map(str::to_string),
                    line: e.line,
                });
            }
            ("lane", Some("edge")) => {
                let edge = EdgeIdx(net.edges.len() as u32 - 1);
                let id = e.req("id")?.to_string();
                let list = |k: &str| -> Vec<String> {
                    e.get(k)
                        .map(|v| v.split_whitespace().map(str::to_string).collect())
                        .unwrap_or_default()
                };
                let allow = list("allow");
                if !allow.is_empty() && allow.iter().all(|c| RAIL.contains(&c.as_str())) {
                    return Err(unsupported(e, format!("lane {id}: rail lanes")));
                }
                let shape = parse_shape(e, e.req("shape")?)?;
                let length = e.num("length")?;
                let speed = e.num("speed")?;
                if length < 0.0 || speed <= 0.0 {
                    return Err(e.err(format!(
                        "lane {id}: length {length} and speed {speed} must be non-negative and positive"
                    )));
                }
                let index =
                    index_attr(e, "index")?.ok_or_else(|| e.err("missing attribute \"index\""))?;
                let l = net.add_lane(Lane {
                    id,
                    edge,
                    index,
                    length,
                    speed,
                    shape,
                    allow,
                    disallow: list("disallow"),
                });
                net.edges[edge.ix()].lanes.push(l);
            }
            ("junction", Some("net")) => {
                let id = e.req("id")?.to_string();
                let list = |k: &str| -> Vec<String> {
                    e.get(k)
                        .map(|v| v.split_whitespace().map(str::to_string).collect())
                        .unwrap_or_default()
                };
                net.add_junction(Junction {
                    id,
                    kind: JunctionKind::parse(e.get("type").unwrap_or("unknown")),
                    x: e.opt_num("x")?.unwrap_or(0.0),
                    y: e.opt_num("y")?.unwrap_or(0.0),
                    inc_lanes: Vec::new(),
                    int_lanes: Vec::new(),
                    requests: Vec::new(),
                });
                raw_junctions.push(RawJunction {
                    inc: list("incLanes"),
                    int: list("intLanes"),
                    line: e.line,
                });
            }
            ("request", Some("junction")) => {
                let j = net.junctions.last_mut().expect("inside a junction");
                let index =
                    index_attr(e, "index")?.ok_or_else(|| e.err("missing attribute \"index\""))?;
                let cont = e.get("cont").unwrap_or("0") == "1";
                j.requests.push(Request {
                    index,
                    response: bits(e, "response")?,
                    foes: bits(e, "foes")?,
                    cont,
                });
            }
            ("connection", Some("net")) => {
                let num = |k: &str| -> Result<usize, NetError> {
                    index_attr(e, k)?.ok_or_else(|| e.err(format!("missing attribute {k:?}")))
                };
                conns.push(RawConn {
                    from: e.req("from")?.to_string(),
                    to: e.req("to")?.to_string(),
                    from_lane: num("fromLane")?,
                    to_lane: num("toLane")?,
                    via: e.get("via").map(str::to_string),
                    tl: e.get("tl").filter(|s| !s.is_empty()).map(str::to_string),
                    link_index: index_attr(e, "linkIndex")?,
                    dir: e.get("dir").unwrap_or("s").to_string(),
                    state: e.get("state").unwrap_or("M").to_string(),
                    line: e.line,
                });
            }
            ("tlLogic", Some("net")) => tls.push(tl_logic(e)?),
            ("phase", Some("tlLogic")) => {
                let p = tl_phase(e)?;
                tls.last_mut().expect("inside a tlLogic").phases.push(p);
            }
            _ => {}
        }
        Ok(())
    })?;
    let at = |line: usize, message: String| NetError::Parse {
        file: path.display().to_string(),
        line,
        message,
    };
    if !saw_net {
        return Err(at(1, "no <net> element: not a SUMO network file".into()));
    }
    // Resolve references.
    for (i, r) in raw_edges.iter().enumerate() {
        let find = |id: &Option<String>| -> Result<Option<JunctionIdx>, NetError> {
            id.as_ref()
                .map(|j| {
                    net.junction(j).ok_or_else(|| {
                        at(
                            r.line,
                            format!("edge {}: unknown junction {j:?}", net.edges[i].id),
                        )
                    })
                })
                .transpose()
        };
        let (from, to) = (find(&r.from)?, find(&r.to)?);
        net.edges[i].from = from;
        net.edges[i].to = to;
    }
    for (i, r) in raw_junctions.iter().enumerate() {
        let lanes = |ids: &[String]| -> Result<Vec<LaneIdx>, NetError> {
            ids.iter()
                .map(|l| {
                    net.lane(l).ok_or_else(|| {
                        at(
                            r.line,
                            format!("junction {}: unknown lane {l:?}", net.junctions[i].id),
                        )
                    })
                })
                .collect()
        };
        let (inc, int) = (lanes(&r.inc)?, lanes(&r.int)?);
        net.junctions[i].inc_lanes = inc;
        net.junctions[i].int_lanes = int;
    }
    for t in tls {
        if t.phases.is_empty() {
            return Err(t.error("no phases"));
        }
        net.put_tl(t);
    }
    let lane_at = |edge: &str, k: usize, line: usize, net: &Network| -> Result<LaneIdx, NetError> {
        let ei = net
            .edge(edge)
            .ok_or_else(|| at(line, format!("<connection>: unknown edge {edge:?}")))?;
        net.edges[ei.ix()]
            .lanes
            .iter()
            .copied()
            .find(|&l| net.lanes[l.ix()].index == k)
            .ok_or_else(|| at(line, format!("<connection>: edge {edge:?} has no lane {k}")))
    };
    for c in conns {
        let from = lane_at(&c.from, c.from_lane, c.line, &net)?;
        let to = lane_at(&c.to, c.to_lane, c.line, &net)?;
        let via = c
            .via
            .as_ref()
            .map(|v| {
                net.lane(v)
                    .ok_or_else(|| at(c.line, format!("<connection>: unknown via lane {v:?}")))
            })
            .transpose()?;
        let tl = c
            .tl
            .as_ref()
            .map(|t| {
                net.tl(t)
                    .ok_or_else(|| at(c.line, format!("<connection>: unknown traffic light {t:?}")))
            })
            .transpose()?;
        if tl.is_some() && c.link_index.is_none() {
            return Err(at(
                c.line,
                "<connection>: controlled by a traffic light but no linkIndex".into(),
            ));
        }
        net.connections.push(Connection {
            from,
            to,
            via,
            tl,
            link_index: c.link_index,
            dir: c.dir,
            state: c.state,
        });
    }
    check_programs(&net)?;
    Ok(net)
}

/// Every program's states have one character per link of its traffic light.
pub fn check_programs(net: &Network) -> Result<(), NetError> {
    let mut links: HashMap<TlsIdx, usize> = HashMap::new();
    for c in &net.connections {
        if let (Some(t), Some(k)) = (c.tl, c.link_index) {
            let n = links.entry(t).or_insert(0);
            *n = (*n).max(k + 1);
        }
    }
    for (i, t) in net.tls.iter().enumerate() {
        let want = links.get(&TlsIdx(i as u32)).copied().unwrap_or(0);
        for (k, p) in t.phases.iter().enumerate() {
            let n = p.state.chars().count();
            if n != want {
                return Err(t.error(format!(
                    "(program {}): phase {k}'s state {:?} has {n} links, the network's connections give it {want}",
                    t.program_id, p.state
                )));
            }
        }
    }
    Ok(())
}

fn parse_shape(e: &Element<'_>, s: &str) -> Result<Vec<[f64; 2]>, NetError> {
    s.split_whitespace()
        .map(|pt| {
            let mut it = pt.split(',').map(|v| v.parse::<f64>());
            match (it.next(), it.next()) {
                (Some(Ok(x)), Some(Ok(y))) if x.is_finite() && y.is_finite() => Ok([x, y]),
                _ => Err(e.err(format!("shape point {pt:?} is not x,y"))),
            }
        })
        .collect()
}

/// The `.net.xml` text `net` turned by 90° clockwise about the origin: every junction
/// position (`x="…" y="…"`) and shape point (`shape="x,y[,z] …"`) (x, y) becomes
/// (y, −x); lengths, lanes, links, requests and programs are left as written. The
/// same junctions from another side: a simulator runs it exactly as `net`, while the
/// bearings of its approaches turn by 90° — how a model's independence of a
/// junction's orientation is checked (NETWORKS §6's row mapping by approach rank). A
/// coordinate that is not a number is an error naming it.
pub fn turned_quarter(net: &str) -> Result<String, String> {
    let num = |s: &str| {
        s.parse::<f64>()
            .map_err(|e| format!("coordinate {s:?}: {e}"))
    };
    let point = |p: &str| -> Result<String, String> {
        let c = p
            .split(',')
            .map(num)
            .collect::<Result<Vec<f64>, String>>()?;
        if c.len() < 2 {
            return Err(format!("shape point {p:?} has no y"));
        }
        let mut out = vec![format!("{:.2}", c[1]), format!("{:.2}", -c[0])];
        out.extend(c[2..].iter().map(|z| format!("{z:.2}")));
        Ok(out.join(","))
    };
    let unclosed = |what: &str| format!("an unclosed {what} attribute");
    let mut out = String::with_capacity(net.len());
    let mut rest = net;
    loop {
        let (xy, sh) = (rest.find(" x=\""), rest.find(" shape=\""));
        let at = match (xy, sh) {
            (None, None) => break,
            (Some(a), Some(b)) => a.min(b),
            (a, b) => a.or(b).expect("one found"),
        };
        out.push_str(&rest[..at]);
        rest = &rest[at..];
        if Some(at) == sh {
            let body = &rest[" shape=\"".len()..];
            let end = body.find('"').ok_or_else(|| unclosed("shape"))?;
            let pts = body[..end]
                .split_whitespace()
                .map(point)
                .collect::<Result<Vec<String>, String>>()?;
            out.push_str(&format!(" shape=\"{}\"", pts.join(" ")));
            rest = &body[end + 1..];
        } else {
            let body = &rest[" x=\"".len()..];
            let xe = body.find('"').ok_or_else(|| unclosed("x"))?;
            let after = body[xe + 1..]
                .strip_prefix(" y=\"")
                .ok_or_else(|| format!("x=\"{}\" without a y after it", &body[..xe]))?;
            let ye = after.find('"').ok_or_else(|| unclosed("y"))?;
            let (x, y) = (num(&body[..xe])?, num(&after[..ye])?);
            out.push_str(&format!(" x=\"{y:.2}\" y=\"{:.2}\"", -x));
            rest = &after[ye + 1..];
        }
    }
    out.push_str(rest);
    Ok(out)
}
