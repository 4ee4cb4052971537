//! A traffic light as an agent sees it (NETWORKS.md §3), derived from the network
//! model for any junction.
//!
//! - **Rows** (the state tensor's lanes): every incoming lane with at least one link of
//!   this traffic light whose state is not green in every phase of its program (yellow
//!   and all-red phases included). Approaches (incoming edges) are ordered by the
//!   compass bearing of travel on the lane's last shape segment, starting from the one
//!   nearest 180° (arriving from the north) and going clockwise, ties by edge id;
//!   within an approach from the highest lane index (leftmost) down. On the testbed
//!   this is SPEC §3's order (N, E, S, W; lanes 3, 2, 1).
//! - **Stages**: the program's green phases (a `G` or `g`, no `y`/`u`) in program
//!   order, duplicates dropped; fewer than two make the light not controllable (it
//!   replays its program).
//! - **Actions**: the stages, or the traffic light's entry of a phase-set file.
//! - **Transitions**: [`JunctionLayout::transition`] — a link losing green (`G`/`g` →
//!   `r`/`s`) shows `y` for the yellow, then `r` for the all-red; `G`→`g` is no loss.
//! - **Detection**: per row, the lanes a sensor of range `range_m` covers: the row's own
//!   lane (`lane`), or also, where it is shorter than the range, every lane feeding it,
//!   through the internal lanes of any junction, each reached once at its shortest
//!   distance (`upstream`). An internal lane adds its length to the distance but is not
//!   itself a detection lane (a vehicle crossing a junction is counted again once it is
//!   on the next lane); [`JunctionLayout::coverage`] gives, per cell, the road covered.
//! - **Scoring lanes**: every incoming lane with a link of this traffic light, full
//!   length.

use serde::{Deserialize, Serialize};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BinaryHeap, HashMap};
use std::path::Path;
use thiserror::Error;
use vclight_net::{LaneIdx, Network, TlsIdx};

/// A layout that cannot be derived, or a bad phase-set file.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LayoutError {
    /// A `--tls` id or phase-set entry naming no traffic light.
    #[error("{file}:{line}: traffic light {id:?} is not in the network (it has {known})")]
    UnknownTls {
        /// Where it was named.
        file: String,
        /// 1-based line.
        line: usize,
        /// The id.
        id: String,
        /// Some ids it has.
        known: String,
    },
    /// A traffic light asked for by id (`--tls`) that the scenario does not have.
    #[error("{scenario}: no traffic light {id:?} (it has {known})")]
    NoSuchTls {
        /// The scenario.
        scenario: String,
        /// The id asked for.
        id: String,
        /// Some ids it has.
        known: String,
    },
    /// A state string of the wrong length or with a bad character.
    #[error("{file}:{line}: traffic light {id}: {message}")]
    BadState {
        /// Where.
        file: String,
        /// 1-based line.
        line: usize,
        /// The traffic light.
        id: String,
        /// What is wrong.
        message: String,
    },
    /// The file is not a phase-set file.
    #[error("{file}: {message}")]
    BadFile {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
}

/// How far a row's detection reaches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Detection {
    /// The row's own lane only (the paper preset; SPEC §3 on the testbed).
    Lane,
    /// Onto the lanes feeding a lane shorter than the range.
    Upstream,
}

/// Settings of a layout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LayoutConfig {
    /// Detection mode.
    pub detection: Detection,
    /// Sensor range (m).
    pub range_m: f64,
}

impl LayoutConfig {
    /// The settings of a detection mode by name (`lane` or `upstream`; `None`: `lane`
    /// on the testbed, whose rows are its own lanes, `upstream` elsewhere) and a range
    /// in (0, 10 000] m; a bad name or range is an error saying what is allowed.
    pub fn from_names(
        detection: Option<&str>,
        range_m: f64,
        testbed: bool,
    ) -> Result<Self, String> {
        let detection = match detection {
            None if testbed => Detection::Lane,
            None | Some("upstream") => Detection::Upstream,
            Some("lane") => Detection::Lane,
            Some(o) => return Err(format!("--detection {o:?}: lane or upstream")),
        };
        if !(range_m.is_finite() && range_m > 0.0 && range_m <= 10_000.0) {
            return Err(format!("--range {range_m}: from 0 to 10000 m"));
        }
        Ok(Self { detection, range_m })
    }
}

/// Per-light ranges from `ID=METRES[,ID=METRES…]` (the `--tls-range` flag); a
/// malformed entry or a light named twice is an error naming it.
pub fn parse_ranges(spec: &str) -> Result<BTreeMap<String, f64>, String> {
    let mut out = BTreeMap::new();
    for part in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (id, r) = part
            .rsplit_once('=')
            .ok_or_else(|| format!("--tls-range {part:?}: ID=METRES"))?;
        let r: f64 = r
            .trim()
            .parse()
            .map_err(|_| format!("--tls-range {part:?}: {r:?} is not a distance in metres"))?;
        if out.insert(id.trim().to_string(), r).is_some() {
            return Err(format!(
                "--tls-range: traffic light {:?} named twice",
                id.trim()
            ));
        }
    }
    Ok(out)
}

impl Default for LayoutConfig {
    fn default() -> Self {
        Self {
            detection: Detection::Upstream,
            range_m: 500.0,
        }
    }
}

/// A row: one controlled incoming lane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// SUMO lane id.
    pub lane: String,
    /// Its edge (the approach).
    pub edge: String,
    /// Bearing of travel at the stop line (degrees, 0 = north, clockwise).
    pub bearing_deg: f64,
    /// Directions of its links (`s`, `l`, `r`, `L`, `R`, `t`), sorted, unique.
    pub movements: Vec<String>,
    /// Its link indices in the traffic light's state.
    pub links: Vec<usize>,
    #[serde(skip, default = "unset_lane")]
    /// Its lane in the network.
    pub lane_idx: LaneIdx,
}

/// A lane covered by a row's sensor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DetectionLane {
    /// SUMO lane id.
    pub lane: String,
    /// Distance from the row's stop line to this lane's downstream end (m).
    pub offset_m: f64,
    /// How much of it is covered, from its downstream end (m).
    pub covered_m: f64,
    #[serde(skip, default = "unset_lane")]
    /// Its lane in the network.
    pub lane_idx: LaneIdx,
}

/// A traffic light as an agent sees it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JunctionLayout {
    /// SUMO id.
    pub id: String,
    /// Whether it is an agent (two or more stages).
    pub controllable: bool,
    /// Links in its state strings.
    pub links: usize,
    /// The rows, in tensor order.
    pub rows: Vec<Row>,
    /// Its program's green phases.
    pub stages: Vec<String>,
    /// The phases an agent may choose.
    pub actions: Vec<String>,
    /// Per row, the lanes its sensor covers.
    pub detection: Vec<Vec<DetectionLane>>,
    /// Lanes scored by rewards and junction metrics.
    pub scoring_lanes: Vec<String>,
    /// The range of its sensors (m): what its detection lanes cover, and what its
    /// state's partition is built over (a setting per traffic light, NETWORKS §3).
    #[serde(default = "default_range_m")]
    pub range_m: f64,
    /// Per link, the movements it serves: `(row, direction)` of each of its
    /// connections from a row (what an action's state string makes green, so that a
    /// model's actions map onto another junction's by the movements they serve).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub link_movements: Vec<Vec<(usize, String)>>,
    /// Per link, the length of the lane it enters (m; 0 for a link without one): how
    /// many vehicles the exit holds, what the exit features
    /// ([`crate::phase_obs::exit_features`]) divide by. Empty in a site file, whose
    /// frames carry no exits.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub link_exit_m: Vec<f64>,
    #[serde(skip, default = "unset_tls")]
    /// Its program in the network.
    pub tls: TlsIdx,
}

/// The network index of a lane read from a site file, which has no network: out of
/// every network's range, so a use of it fails loudly instead of naming lane 0.
fn unset_lane() -> LaneIdx {
    LaneIdx(u32::MAX)
}

/// The range of a layout saved before layouts recorded theirs (a site file's own
/// `range_m` replaces it when the site is read).
fn default_range_m() -> f64 {
    LayoutConfig::default().range_m
}

/// The network index of a traffic light read from a site file (see [`unset_lane`]).
fn unset_tls() -> TlsIdx {
    TlsIdx(u32::MAX)
}

/// Checks a state string against a traffic light's link count.
fn check_state(s: &str, links: usize) -> Result<(), String> {
    if let Some(c) = s.chars().find(|c| !"GgyursoO".contains(*c)) {
        return Err(format!("state {s:?} has {c:?}; expected G g y u r s o O"));
    }
    let n = s.chars().count();
    if n != links {
        return Err(format!(
            "state {s:?} has {n} links, the traffic light has {links}"
        ));
    }
    Ok(())
}

/// Per-traffic-light phase sets: id → state strings, as read from a file.
pub type PhaseSets = BTreeMap<String, Vec<String>>;

/// Reads a phase-set file: a JSON object from traffic-light id to its list of phase
/// states, e.g. `{"9": ["grrrgGGr…", …]}` — and checks it against `net`.
pub fn read_phase_sets(path: &Path, net: &Network) -> Result<PhaseSets, LayoutError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| LayoutError::BadFile {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let sets: PhaseSets = serde_json::from_str(&text).map_err(|e| LayoutError::BadFile {
        file: file.clone(),
        message: format!(
            "line {}: expected {{\"tls id\": [\"state\", …]}}: {e}",
            e.line()
        ),
    })?;
    // The line of a key or value, for messages.
    let line_of = |needle: &str| {
        text.lines()
            .position(|l| l.contains(needle))
            .map_or(1, |i| i + 1)
    };
    for (id, states) in &sets {
        let Some(t) = net.tl(id) else {
            let mut known: Vec<&str> = net.tls.iter().map(|t| t.id.as_str()).take(5).collect();
            if net.tls.len() > 5 {
                known.push("…");
            }
            return Err(LayoutError::UnknownTls {
                file,
                line: line_of(&format!("\"{id}\"")),
                id: id.clone(),
                known: known.join(", "),
            });
        };
        let links = net.tls[t.ix()].links();
        for s in states {
            check_state(s, links).map_err(|message| LayoutError::BadState {
                file: file.clone(),
                line: line_of(&format!("\"{s}\"")),
                id: id.clone(),
                message,
            })?;
        }
    }
    Ok(sets)
}

#[derive(PartialEq)]
struct Near(f64, u32);
impl Eq for Near {}
impl PartialOrd for Near {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Near {
    fn cmp(&self, o: &Self) -> Ordering {
        // A min-heap on distance, ties by lane index.
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

impl JunctionLayout {
    /// What a model trained here depends on ([`LayoutSignature`]).
    pub fn signature(&self) -> LayoutSignature {
        let served = if self.link_movements.is_empty() {
            Vec::new()
        } else {
            self.actions
                .iter()
                .map(|s| {
                    let mut m: Vec<String> = s
                        .chars()
                        .zip(&self.link_movements)
                        .filter(|(c, _)| crate::guard::green(*c))
                        .flat_map(|(_, ms)| ms.iter().map(|(r, d)| format!("{r}{d}")))
                        .collect();
                    m.sort();
                    m.dedup();
                    m
                })
                .collect()
        };
        // Rows come grouped by approach (NETWORKS §3): a new edge is the next rank.
        let mut rank = 0;
        let approaches = (0..self.rows.len())
            .map(|i| {
                rank += usize::from(i > 0 && self.rows[i - 1].edge != self.rows[i].edge);
                rank
            })
            .collect();
        LayoutSignature {
            tls: self.id.clone(),
            rows: self.rows.iter().map(|r| r.movements.clone()).collect(),
            actions: self.actions.clone(),
            served,
            approaches,
        }
    }

    /// Per action, the rows it gives a green (any of the row's links green), in row
    /// order: what a phase-scoring model scores each action from
    /// ([`crate::padding::Padding::incidence`]).
    pub fn phase_rows(&self) -> Vec<Vec<usize>> {
        self.actions
            .iter()
            .map(|s| {
                let state: Vec<char> = s.chars().collect();
                (0..self.rows.len())
                    .filter(|&r| {
                        self.rows[r]
                            .links
                            .iter()
                            .any(|&l| state.get(l).is_some_and(|&c| crate::guard::green(c)))
                    })
                    .collect()
            })
            .collect()
    }

    /// The layout of traffic light `tls`; `actions` replaces its stages as the choice
    /// set (a phase-set file's entry).
    pub fn derive(
        net: &Network,
        tls: TlsIdx,
        cfg: &LayoutConfig,
        actions: Option<&[String]>,
    ) -> Result<Self, LayoutError> {
        let feeders = match cfg.detection {
            Detection::Upstream => Feeders::of(net),
            Detection::Lane => Feeders::default(),
        };
        Self::derive_with(net, tls, cfg, actions, &feeders)
    }

    /// [`JunctionLayout::derive`] with the network's [`Feeders`] built once by the caller.
    pub fn derive_with(
        net: &Network,
        tls: TlsIdx,
        cfg: &LayoutConfig,
        actions: Option<&[String]>,
        feeders: &Feeders,
    ) -> Result<Self, LayoutError> {
        let prog = &net.tls[tls.ix()];
        let links = prog.links();
        let by_link = net.tl_links(tls);
        let phases: Vec<Vec<char>> = prog
            .phases
            .iter()
            .map(|p| p.state.chars().collect())
            .collect();
        // Incoming lanes and their links.
        let mut lanes: BTreeMap<LaneIdx, (Vec<usize>, Vec<String>)> = BTreeMap::new();
        for (k, conns) in by_link.iter().enumerate() {
            for c in conns {
                let c = &net.connections[c.ix()];
                let e = lanes.entry(c.from).or_default();
                if !e.0.contains(&k) {
                    e.0.push(k);
                }
                if !e.1.contains(&c.dir) {
                    e.1.push(c.dir.clone());
                }
            }
        }
        let scoring_lanes: Vec<String> =
            lanes.keys().map(|l| net.lanes[l.ix()].id.clone()).collect();
        let always_green = |k: usize| {
            phases
                .iter()
                .all(|p| p.get(k).copied().is_some_and(crate::guard::green))
        };
        let mut rows: Vec<Row> = lanes
            .into_iter()
            .filter(|(_, (ks, _))| ks.iter().any(|&k| !always_green(k)))
            .map(|(l, (mut ks, mut dirs))| {
                ks.sort_unstable();
                dirs.sort();
                let lane = &net.lanes[l.ix()];
                Row {
                    lane: lane.id.clone(),
                    edge: net.edges[lane.edge.ix()].id.clone(),
                    bearing_deg: lane.end_bearing_deg(),
                    movements: dirs,
                    links: ks,
                    lane_idx: l,
                }
            })
            .collect();
        // Approaches: one bearing per edge (its lanes' mean), from the one nearest 180°
        // clockwise, ties by edge id; lanes leftmost first.
        let mut edge_bearing: BTreeMap<String, f64> = BTreeMap::new();
        for r in &rows {
            edge_bearing.entry(r.edge.clone()).or_insert(r.bearing_deg);
        }
        let start = edge_bearing
            .values()
            .copied()
            .min_by(|a, b| {
                let d = |x: f64| {
                    let d = (x - 180.0).abs();
                    d.min(360.0 - d)
                };
                d(*a).total_cmp(&d(*b))
            })
            .unwrap_or(180.0);
        let key = |r: &Row| (edge_bearing[&r.edge] - start + 360.0) % 360.0;
        rows.sort_by(|a, b| {
            key(a)
                .total_cmp(&key(b))
                .then_with(|| a.edge.cmp(&b.edge))
                .then_with(|| {
                    net.lanes[b.lane_idx.ix()]
                        .index
                        .cmp(&net.lanes[a.lane_idx.ix()].index)
                })
        });
        let row_of: HashMap<LaneIdx, usize> = rows
            .iter()
            .enumerate()
            .map(|(i, r)| (r.lane_idx, i))
            .collect();
        let link_movements = by_link
            .iter()
            .map(|conns| {
                let mut m: Vec<(usize, String)> = conns
                    .iter()
                    .filter_map(|c| {
                        let c = &net.connections[c.ix()];
                        row_of.get(&c.from).map(|&r| (r, c.dir.clone()))
                    })
                    .collect();
                m.sort();
                m.dedup();
                m
            })
            .collect();
        let link_exit_m = by_link
            .iter()
            .map(|conns| {
                conns
                    .first()
                    .map_or(0.0, |c| net.lanes[net.connections[c.ix()].to.ix()].length)
            })
            .collect();
        let mut stages: Vec<String> = Vec::new();
        for p in &prog.phases {
            let green = p.state.chars().any(crate::guard::green);
            let transit = p.state.chars().any(|c| matches!(c, 'y' | 'u'));
            if green && !transit && !stages.contains(&p.state) {
                stages.push(p.state.clone());
            }
        }
        let actions = match actions {
            Some(a) => {
                for s in a {
                    check_state(s, links).map_err(|message| LayoutError::BadState {
                        file: prog.source.clone(),
                        line: 0,
                        id: prog.id.clone(),
                        message,
                    })?;
                }
                a.to_vec()
            }
            None => stages.clone(),
        };
        let detection = rows
            .iter()
            .map(|r| detect(net, r.lane_idx, cfg, feeders))
            .collect();
        Ok(Self {
            id: prog.id.clone(),
            controllable: stages.len() >= 2 && actions.len() >= 2,
            links,
            rows,
            stages,
            actions,
            detection,
            scoring_lanes,
            range_m: cfg.range_m,
            link_movements,
            link_exit_m,
            tls,
        })
    }

    /// Per cell of `p`, the metres of road row `row`'s sensor covers: the overlap of
    /// the cell with every detection lane's covered stretch, summed (what occupancy
    /// divides by, [`crate::state::encode_row_covered`]).
    pub fn coverage(&self, row: usize, p: &crate::partition::Partition) -> Vec<f64> {
        (0..p.n_cells())
            .map(|k| {
                let (s, e) = p.cell_bounds(k);
                self.detection[row]
                    .iter()
                    .map(|d| (e.min(d.offset_m + d.covered_m) - s.max(d.offset_m)).max(0.0))
                    .sum()
            })
            .collect()
    }

    /// The layouts of every traffic light of `net`, phase sets applied.
    pub fn all(
        net: &Network,
        cfg: &LayoutConfig,
        phase_sets: &PhaseSets,
    ) -> Result<Vec<Self>, LayoutError> {
        Self::derive_all(net, cfg, phase_sets, |_| None)
    }

    /// The layouts of every traffic light of `net` as [`JunctionLayout::all`], each
    /// light named in `ranges` with sensors of its own range there (the others
    /// `cfg`'s): one model then serves junctions whose sensors differ. A light that is
    /// not in the network or a range outside (0, 10 000] m is an error naming it.
    pub fn all_ranged(
        net: &Network,
        cfg: &LayoutConfig,
        phase_sets: &PhaseSets,
        ranges: &BTreeMap<String, f64>,
    ) -> Result<Vec<Self>, String> {
        for (id, &r) in ranges {
            if net.tls.iter().all(|t| &t.id != id) {
                let known: Vec<&str> = net.tls.iter().map(|t| t.id.as_str()).take(8).collect();
                return Err(format!(
                    "--tls-range {id}={r}: no traffic light {id:?} in the network (it has {}{})",
                    known.join(", "),
                    if net.tls.len() > 8 { ", …" } else { "" }
                ));
            }
            LayoutConfig::from_names(None, r, false)
                .map_err(|e| format!("--tls-range {id}={r}: {e}"))?;
        }
        Self::derive_all(net, cfg, phase_sets, |id| ranges.get(id).copied())
            .map_err(|e| e.to_string())
    }

    /// Every light's layout, light `id`'s sensors of range `range_of(id)` (`None`:
    /// `cfg`'s).
    fn derive_all(
        net: &Network,
        cfg: &LayoutConfig,
        phase_sets: &PhaseSets,
        range_of: impl Fn(&str) -> Option<f64>,
    ) -> Result<Vec<Self>, LayoutError> {
        let feeders = match cfg.detection {
            Detection::Upstream => Feeders::of(net),
            Detection::Lane => Feeders::default(),
        };
        (0..net.tls.len())
            .map(|i| {
                let t = TlsIdx(i as u32);
                let id = &net.tls[i].id;
                let set = phase_sets.get(id).map(Vec::as_slice);
                let own = LayoutConfig {
                    range_m: range_of(id).unwrap_or(cfg.range_m),
                    ..*cfg
                };
                Self::derive_with(net, t, &own, set, &feeders)
            })
            .collect()
    }

    /// Keeps only the lights `ids` controllable (empty: all that are), the others
    /// replaying their programs; an id that does not exist or is not controllable is
    /// an error naming it (the `--tls` flag) and the lights there are.
    pub fn select(layouts: &mut [JunctionLayout], ids: &[String]) -> Result<(), String> {
        for id in ids {
            match layouts.iter().find(|l| &l.id == id) {
                None => {
                    let known: Vec<&str> = layouts.iter().map(|l| l.id.as_str()).take(8).collect();
                    return Err(format!(
                        "--tls {id}: no such traffic light (it has {})",
                        known.join(", ")
                    ));
                }
                Some(l) if !l.controllable => {
                    return Err(format!(
                        "--tls {id}: not controllable (fewer than two green stages)"
                    ))
                }
                _ => {}
            }
        }
        if !ids.is_empty() {
            for l in layouts.iter_mut() {
                l.controllable = ids.contains(&l.id);
            }
        }
        Ok(())
    }

    /// The timed states from phase `from` to phase `to`: yellow for the links losing
    /// green, then all-red (when `all_red_s` > 0); empty when no link loses green.
    pub fn transition(from: &str, to: &str, yellow_s: f64, all_red_s: f64) -> Vec<(f64, String)> {
        let (a, b): (Vec<char>, Vec<char>) = (from.chars().collect(), to.chars().collect());
        crate::guard::clearance(&a, &b, yellow_s, all_red_s)
            .into_iter()
            .map(|iv| (iv.duration_s, iv.state))
            .collect()
    }
}

/// Per lane, the lanes feeding it and the length of the junction crossing between
/// (the via lane and any internal lane it chains into): the graph upstream detection
/// searches, built once per network.
#[derive(Debug, Clone, Default)]
pub struct Feeders(HashMap<LaneIdx, Vec<(LaneIdx, f64)>>);

impl Feeders {
    /// The feeders of every lane of `net`.
    pub fn of(net: &Network) -> Self {
        let mut internal_to: HashMap<LaneIdx, Vec<(LaneIdx, Option<LaneIdx>)>> = HashMap::new();
        for c in &net.connections {
            if c.is_internal(net) {
                internal_to.entry(c.from).or_default().push((c.to, c.via));
            }
        }
        let mut preds: HashMap<LaneIdx, Vec<(LaneIdx, f64)>> = HashMap::new();
        for c in &net.connections {
            if c.is_internal(net) {
                continue;
            }
            let mut cross = 0.0;
            let mut at = c.via;
            let mut hops = 0;
            while let Some(v) = at {
                cross += net.lanes[v.ix()].length;
                at = internal_to
                    .get(&v)
                    .and_then(|outs| outs.iter().find(|(to, _)| *to == c.to))
                    .and_then(|(_, via)| *via);
                hops += 1;
                if hops > 8 {
                    break;
                }
            }
            preds.entry(c.to).or_default().push((c.from, cross));
        }
        Self(preds)
    }
}

/// The lanes row lane `lane`'s sensor covers (see the module doc).
fn detect(
    net: &Network,
    lane: LaneIdx,
    cfg: &LayoutConfig,
    feeders: &Feeders,
) -> Vec<DetectionLane> {
    let range = cfg.range_m;
    let mk = |l: LaneIdx, offset: f64| DetectionLane {
        lane: net.lanes[l.ix()].id.clone(),
        offset_m: offset,
        covered_m: net.lanes[l.ix()].length.min(range - offset),
        lane_idx: l,
    };
    if cfg.detection == Detection::Lane {
        return vec![mk(lane, 0.0)];
    }
    let preds = &feeders.0;
    let mut best: BTreeMap<LaneIdx, f64> = BTreeMap::new();
    let mut heap = BinaryHeap::new();
    heap.push(Near(0.0, lane.0));
    while let Some(Near(d, l)) = heap.pop() {
        let l = LaneIdx(l);
        if best.contains_key(&l) || d >= range {
            continue;
        }
        best.insert(l, d);
        let end = d + net.lanes[l.ix()].length;
        if end >= range {
            continue;
        }
        for &(p, cross) in preds.get(&l).map(Vec::as_slice).unwrap_or(&[]) {
            let dp = end + cross;
            if dp < range && !best.contains_key(&p) {
                heap.push(Near(dp, p.0));
            }
        }
    }
    let mut v: Vec<DetectionLane> = best.into_iter().map(|(l, d)| mk(l, d)).collect();
    v.sort_by(|a, b| a.offset_m.total_cmp(&b.offset_m).then(a.lane.cmp(&b.lane)));
    v
}

mod signature;
pub use signature::{LayoutMap, LayoutSignature};

#[cfg(test)]
mod tests;
