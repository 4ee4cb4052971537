//! Deployment at a junction of any SUMO network (NETWORKS.md §8): a site file fixes
//! the junction's layout, frames name lanes by SUMO lane id, answers carry the light's
//! state strings.
//!
//! - **Site files** (`vclight scenario site PATH --tls ID`): JSON of
//!   [`vclight_core::netinfo::Site`], read and checked by [`SiteSpec::load`] (a bad
//!   file is an error naming it and what is wrong); `vclight serve --site
//!   [INTERSECTION=]FILE` serves the frames of that intersection id (by default the
//!   traffic light's id) with it.
//! - **Frames**: the same [`Frame`] JSON, each lane entry with `"lane": "<SUMO lane
//!   id>"` instead of approach / movement / index, its vehicles' `distance_m` measured
//!   to that lane's downstream end. Every lane must be one of the site's detection
//!   lanes. Every row's own lane is **required**, as the testbed's 12 lanes are (a
//!   row's lane missing is far likelier a sensor fault than an empty lane; give it
//!   with no vehicles when it has none); an upstream lane a row's sensor also covers
//!   may be left out (no vehicles there). The range is the frame's `detection_range_m`
//!   or, left out, the site's; it may not exceed the site's (its coverage ends there);
//!   a lane cannot override it.
//! - **State**: per row, the vehicles on its detection lanes, each at the lane's
//!   `offset_m` plus its distance along the lane, kept within the lane's covered
//!   stretch and the range, nearest first — what the simulation backends hand the
//!   environment — encoded by the environment's own encoder
//!   ([`vclight_core::netenv::LayoutEncoder`]) and fed to the model's frozen policy
//!   ([`vclight_rl::policy::ModelPolicy::act_state`]), with the phase features from
//!   the guard's link tracking ([`vclight_core::phase_obs::link_phase_features`]) when
//!   the model takes them.
//! - **Decision**: the greedy action through
//!   [`PhaseGuard::plan_links`](vclight_core::guard::PhaseGuard::plan_links) (minimum
//!   green, yellow and all-red on the links losing green, maximum green, and the
//!   maximum red per link from the greens of the plans answered, as the environment
//!   tracks it), answered as intervals with their state strings.
//! - **Fallback** (after a restart, or when the model fails): the site's next action
//!   after the running one (the first at start-up) for the model's green, through the
//!   guard. A site file records the actions, not the program's timings, so this is a
//!   fixed-time cycle over the actions (the program's stages unless a phase set
//!   replaced them), one step per fallback decision.

use crate::decider::{bad, vehicles, Decider, DeployError};
use crate::frame::{cut, kind_name, DecisionOut, Frame, IntervalOut, Naming};
use crate::track::Track;
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::Arc;
use vclight_core::guard::{ActionSet, LinkInterval, LinkPlan, LinkRunning};
use vclight_core::netenv::LayoutEncoder;
use vclight_core::netinfo::Site;
use vclight_core::partition::Partition;
use vclight_core::state::{Detection, StateTensor};
use vclight_rl::checkpoint::Meta;

/// A site file that cannot be served.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("site file {file}: {message}")]
pub struct SiteError {
    /// The file.
    pub file: String,
    /// What is wrong.
    pub message: String,
}

/// One detection lane of a site: the rows whose sensors cover it.
#[derive(Debug, Clone, PartialEq)]
struct Covered {
    /// Per row covering it: the row, the lane's offset from that row's stop line and
    /// how much of it is covered (m).
    rows: Vec<(usize, f64, f64)>,
}

/// A site the decider serves: an intersection id, the site read from a file, checked,
/// and indexed by lane id.
#[derive(Debug, Clone, PartialEq)]
pub struct SiteSpec {
    intersection: String,
    file: String,
    site: Site,
    actions: ActionSet,
    /// Detection lane id → its index in `lanes`.
    index: HashMap<String, usize>,
    lanes: Vec<Covered>,
    /// Per row, the index of its own lane in `lanes`.
    row_lane: Vec<usize>,
    /// Per model action slot, the site's action serving the same movements (set when
    /// a model is checked against the site; identity until then).
    map: Vec<usize>,
    /// A phase-scoring model's phase–row incidence at the site (set with `map`; empty
    /// for the CNN).
    incidence: Vec<f32>,
}

impl SiteSpec {
    /// Reads the site file `path` for `intersection` (`None`: the site's traffic-light
    /// id).
    pub fn load(path: &Path, intersection: Option<&str>) -> Result<Self, SiteError> {
        let file = path.display().to_string();
        let err = |message: String| SiteError {
            file: file.clone(),
            message,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
        let site: Site = serde_json::from_str(&text).map_err(|e| {
            err(format!(
                "not a site file (vclight scenario site PATH --tls ID writes one): {e}"
            ))
        })?;
        Self::new(site, intersection, &file)
    }

    /// A `--site` argument: `INTERSECTION=FILE`, or `FILE` (the intersection is the
    /// site's traffic-light id). An argument naming an existing file is a file even if
    /// it holds a `=`.
    pub fn from_arg(arg: &str) -> Result<Self, SiteError> {
        match arg.split_once('=') {
            Some((id, file)) if !Path::new(arg).exists() => {
                if id.is_empty() {
                    return Err(SiteError {
                        file: file.to_string(),
                        message: format!("{arg:?}: the intersection id before '=' is empty"),
                    });
                }
                Self::load(Path::new(file), Some(id))
            }
            _ => Self::load(Path::new(arg), None),
        }
    }

    /// Checks `site` (read from `file`) and indexes its detection lanes; served for
    /// `intersection` (`None`: its traffic-light id).
    pub fn new(mut site: Site, intersection: Option<&str>, file: &str) -> Result<Self, SiteError> {
        // The site's range is its layout's (files written before layouts recorded
        // their range have only the site's).
        site.layout.range_m = site.range_m;
        let err = |message: String| SiteError {
            file: file.to_string(),
            message,
        };
        let l = &site.layout;
        let intersection = intersection.unwrap_or(&l.id).to_string();
        if intersection.is_empty() || intersection.len() > 128 {
            return Err(err(format!(
                "intersection id {intersection:?} must be 1 to 128 characters"
            )));
        }
        if !l.controllable {
            return Err(err(format!(
                "traffic light {:?} is not controllable (fewer than two stages): it replays \
                 its program and no model decides there",
                l.id
            )));
        }
        if l.rows.is_empty() || l.detection.len() != l.rows.len() {
            return Err(err(format!(
                "{} rows and {} detection lists: needs one list per row, at least one row",
                l.rows.len(),
                l.detection.len()
            )));
        }
        if !(site.range_m.is_finite() && site.range_m > 0.0) {
            return Err(err(format!(
                "range_m must be positive and finite, got {}",
                site.range_m
            )));
        }
        let actions = ActionSet::new(&l.actions).map_err(|e| err(format!("actions: {e}")))?;
        if actions.links() != l.links || actions.len() > usize::from(u8::MAX) + 1 {
            return Err(err(format!(
                "{} actions of {} links; the light has {} links (and at most 256 actions)",
                actions.len(),
                actions.links(),
                l.links
            )));
        }
        let mut index: HashMap<String, usize> = HashMap::new();
        let mut lanes: Vec<Covered> = Vec::new();
        for (r, dets) in l.detection.iter().enumerate() {
            for d in dets {
                let ok = |x: f64| x.is_finite() && x >= 0.0;
                if d.lane.is_empty() || !ok(d.offset_m) || !ok(d.covered_m) {
                    return Err(err(format!(
                        "row {r}: detection lane {:?} needs an id and finite non-negative \
                         offset_m and covered_m (got {} and {})",
                        d.lane, d.offset_m, d.covered_m
                    )));
                }
                let k = *index.entry(d.lane.clone()).or_insert_with(|| {
                    lanes.push(Covered { rows: Vec::new() });
                    lanes.len() - 1
                });
                if lanes[k].rows.iter().any(|c| c.0 == r) {
                    return Err(err(format!("row {r}: detection lane {:?} twice", d.lane)));
                }
                lanes[k].rows.push((r, d.offset_m, d.covered_m));
            }
        }
        let mut row_lane = Vec::with_capacity(l.rows.len());
        for (r, row) in l.rows.iter().enumerate() {
            match index.get(&row.lane) {
                Some(&k) if lanes[k].rows.iter().any(|c| c.0 == r) => row_lane.push(k),
                _ => {
                    return Err(err(format!(
                        "row {r}: its lane {:?} is not among its detection lanes",
                        row.lane
                    )))
                }
            }
        }
        let actions_len = actions.len();
        Ok(Self {
            intersection,
            file: file.to_string(),
            site,
            actions,
            index,
            lanes,
            row_lane,
            map: (0..actions_len).collect(),
            incidence: Vec::new(),
        })
    }

    /// The intersection id whose frames it reads.
    pub fn intersection(&self) -> &str {
        &self.intersection
    }

    /// The file it was read from.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The site.
    pub fn site(&self) -> &Site {
        &self.site
    }

    fn refuse(&self, message: String) -> DeployError {
        DeployError::Site {
            intersection: self.intersection.clone(),
            file: self.file.clone(),
            message,
        }
    }

    /// The range a frame is read at: its `detection_range_m`, or the site's.
    pub fn range(&self, f: &Frame) -> Result<f64, DeployError> {
        let range = f.detection_range_m.unwrap_or(self.site.range_m);
        if !(range.is_finite() && range > 0.0) {
            return Err(bad(
                "detection_range_m",
                format!("must be positive and finite, got {range}"),
            ));
        }
        if range > self.site.range_m * (1.0 + 1e-12) {
            return Err(bad(
                "detection_range_m",
                format!(
                    "{range} m is beyond the {} m the site {} was derived for: its sensors \
                     cover no road past it (derive the site for the longer range: vclight \
                     scenario site --range)",
                    self.site.range_m, self.file
                ),
            ));
        }
        Ok(range)
    }

    /// Per row, the detections of a lane-id frame (see the module doc), nearest first.
    pub fn rows(&self, f: &Frame, range: f64) -> Result<Vec<Vec<Detection>>, DeployError> {
        let layout = &self.site.layout;
        if f.lanes.len() > self.lanes.len() {
            return Err(bad(
                "lanes",
                format!(
                    "{} entries, but the site {} has {} detection lanes",
                    f.lanes.len(),
                    self.file,
                    self.lanes.len()
                ),
            ));
        }
        let mut rows: Vec<Vec<Detection>> = vec![Vec::new(); layout.rows.len()];
        let mut seen = vec![false; self.lanes.len()];
        for (i, l) in f.lanes.iter().enumerate() {
            let at = |k: &str| format!("lanes[{i}].{k}");
            let id = match l.naming() {
                Ok(Naming::Lane(id)) => id,
                Ok(Naming::Testbed { .. }) => {
                    return Err(bad(
                        at("approach"),
                        format!(
                            "intersection {:?} is served with the site {} (traffic light \
                             {:?}): name its lanes by SUMO lane id (\"lane\")",
                            self.intersection, self.file, layout.id
                        ),
                    ))
                }
                Err((field, message)) => return Err(bad(at(field), message)),
            };
            let Some(&k) = self.index.get(id) else {
                let known: Vec<&str> = layout.rows.iter().map(|r| r.lane.as_str()).collect();
                return Err(bad(
                    at("lane"),
                    format!(
                        "lane {id:?} is not a detection lane of the site {} (traffic light \
                         {:?}; its rows' lanes: {})",
                        self.file,
                        layout.id,
                        known.join(", ")
                    ),
                ));
            };
            if std::mem::replace(&mut seen[k], true) {
                return Err(bad(at("lane"), format!("lane {id:?} given twice")));
            }
            if l.detection_range_m.is_some() {
                return Err(bad(
                    at("detection_range_m"),
                    "at a site the range is the frame's detection_range_m (or the site's); \
                     a lane cannot override it",
                ));
            }
            let given = vehicles(i, i, &l.vehicles)?;
            for &(row, offset, covered) in &self.lanes[k].rows {
                rows[row].extend(
                    given
                        .iter()
                        .filter(|v| v.distance_m <= covered && offset + v.distance_m < range)
                        .map(|v| Detection {
                            distance_m: offset + v.distance_m,
                            ..*v
                        }),
                );
            }
        }
        let missing: Vec<&str> = (0..layout.rows.len())
            .filter(|&r| !seen[self.row_lane[r]])
            .map(|r| layout.rows[r].lane.as_str())
            .collect();
        if !missing.is_empty() {
            return Err(bad(
                "lanes",
                format!(
                    "no entry for the lane of row(s) {} of the site {}: every row's lane is \
                     required (with no vehicles when it has none); upstream lanes may be \
                     left out",
                    missing.join(", "),
                    self.file
                ),
            ));
        }
        for r in &mut rows {
            r.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
        }
        Ok(rows)
    }

    /// How the site's input fits `meta`'s model (padded when the model is shared over
    /// larger layouts); a site larger than the model is refused.
    pub(crate) fn padding(&self, meta: &Meta) -> Result<vclight_core::padding::Padding, String> {
        vclight_core::padding::Padding::new(
            (self.site.layout.rows.len(), self.actions.len()),
            (meta.lanes, meta.actions()),
        )
    }

    /// The raw state `[3, rows, cells]` of a lane-id frame under `partition` (its
    /// range the frame's, [`SiteSpec::range`]): the environment's encoder on
    /// [`SiteSpec::rows`].
    pub fn encode(&self, f: &Frame, partition: Partition) -> Result<StateTensor, DeployError> {
        let rows = self.rows(f, partition.range_m())?;
        Ok(LayoutEncoder::new(&self.site.layout, partition).encode(&rows))
    }
}

/// Checks the sites given to a model at start-up: each must have a layout the model's
/// maps onto ([`Meta::actions_at`]: the same rows, or the same approaches from another
/// starting one, actions mapped by the movements they serve, or any layout within a
/// phase-scoring model's size; a testbed model
/// takes none), its range must fit the model's partition,
/// and no intersection may have two. Indexed by intersection id.
pub(crate) fn check_sites(
    meta: &Meta,
    sites: Vec<SiteSpec>,
) -> Result<BTreeMap<String, Arc<SiteSpec>>, DeployError> {
    if let (Some(sig), true) = (
        meta.layout.as_ref().or(meta.layouts.first()),
        sites.is_empty(),
    ) {
        return Err(DeployError::Model(format!(
            "the model was trained at traffic light {:?} of a scenario ({} rows, {} actions): \
             serve it with that junction's site file (vclight scenario site PATH --tls ID; \
             vclight serve --site FILE)",
            sig.tls,
            sig.rows.len(),
            sig.actions.len()
        )));
    }
    if meta.exit_obs {
        return Err(DeployError::Model(
            "the model reads the exit features (trained with --exit-obs: how full the lanes \
             each action sends vehicles into are), which a deployment frame does not carry \
             (its detections are of the roads into the junction); serve a model trained \
             without --exit-obs"
                .into(),
        ));
    }
    if let Some(sig) = &meta.layout {
        if meta.lanes != sig.rows.len() {
            return Err(DeployError::Model(format!(
                "the model has {} lane rows but its layout {}",
                meta.lanes,
                sig.rows.len()
            )));
        }
    }
    let mut out = BTreeMap::new();
    for mut s in sites {
        let mapped = meta
            .actions_at(&s.site.layout.signature())
            .map_err(|m| s.refuse(m))?;
        if !mapped.rows_in_order() {
            // The model reads the site's rows in its own order (the same approaches
            // from another starting one): the site as the model sees it, its frames
            // still naming lanes by id.
            let mut site = s.site.clone();
            site.layout = site.layout.reordered(&mapped.rows);
            s = SiteSpec::new(site, Some(&s.intersection), &s.file)
                .map_err(|e| s.refuse(e.message))?;
        }
        s.map = mapped.actions;
        let pad = s.padding(meta).map_err(|m| s.refuse(m))?;
        if meta.phase_scoring() {
            s.incidence = pad.incidence(&s.site.layout.phase_rows(), &s.map);
        }
        if let Err(e) = meta.partition.build(s.site.range_m) {
            return Err(s.refuse(format!(
                "the model's partition cannot be built for the site's range {} m: {e}",
                s.site.range_m
            )));
        }
        if let Some(other) = out.get(&s.intersection) {
            let other: &Arc<SiteSpec> = other;
            return Err(s.refuse(format!(
                "the intersection already has the site {}",
                other.file
            )));
        }
        out.insert(s.intersection.clone(), Arc::new(s));
    }
    Ok(out)
}

/// What a site's intersection keeps of its signals.
#[derive(Debug, Clone)]
pub(crate) struct SiteSignals {
    site: Arc<SiteSpec>,
    /// The running sequence (last answered with mode `model` or `fallback`).
    plan: LinkPlan,
    /// The sequence of the last answer, from its frame's time.
    answer: LinkPlan,
    /// Per link, when its green last ended (sensor time; planned greens included):
    /// the guard's maximum red and the phase features, as the environment tracks them.
    link_green_end_s: Vec<f64>,
}

impl SiteSignals {
    /// A site's intersection first seen at `t` (start-up: every link red).
    pub fn new(site: &Arc<SiteSpec>, t: f64) -> Self {
        let none = LinkPlan {
            action: 0,
            intervals: Vec::new(),
            switched: false,
            forced: None,
        };
        Self {
            site: site.clone(),
            plan: none.clone(),
            answer: none,
            link_green_end_s: vec![t; site.actions.links()],
        }
    }

    /// The last answer's sequence.
    pub fn answer(&self) -> &LinkPlan {
        &self.answer
    }

    fn out(&self, id: &str, signal: &LinkPlan, probabilities: Vec<f32>, mode: &str) -> DecisionOut {
        let a = self.plan.action;
        DecisionOut {
            intersection: id.to_string(),
            phase: u8::try_from(a).unwrap_or(u8::MAX),
            phase_name: self.site.site.layout.actions[a].clone(),
            signal: render_links(signal),
            probabilities,
            mode: mode.into(),
            remaining_s: None,
        }
    }

    /// The answer while the running sequence has not ended: what is left of it.
    pub fn hold(&mut self, id: &str, skip_s: f64, remaining_s: f64) -> DecisionOut {
        self.answer = remainder_links(&self.plan, skip_s);
        DecisionOut {
            remaining_s: Some(remaining_s),
            ..self.out(id, &self.answer, Vec::new(), "hold")
        }
    }

    /// What the guard knows of the running action at `t`, green for `elapsed` s.
    fn running(&self, elapsed: Option<f64>, t: f64) -> Option<LinkRunning> {
        elapsed.map(|green_elapsed_s| LinkRunning {
            action: self.plan.action,
            green_elapsed_s,
            red_s: self
                .link_green_end_s
                .iter()
                .map(|&e| (t - e).max(0.0))
                .collect(),
        })
    }

    /// Records the greens of `plan`, started at `t`.
    fn record_greens(&mut self, plan: &LinkPlan, t: f64) {
        let mut end = t;
        for iv in &plan.intervals {
            end += iv.duration_s;
            for (e, c) in self.link_green_end_s.iter_mut().zip(iv.state.chars()) {
                if matches!(c, 'G' | 'g') {
                    *e = end;
                }
            }
        }
    }
}

impl Decider {
    /// A new decision at a site (see [`Decider`]'s `next`): the model's greedy action
    /// on the encoded state, or the fallback's, through the link guard.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn next_site(
        &mut self,
        id: &str,
        track: &mut Track,
        st: &mut SiteSignals,
        elapsed: Option<f64>,
        t: f64,
        site: &SiteSpec,
        state: &StateTensor,
    ) -> Result<DecisionOut, DeployError> {
        let running = st.running(elapsed, t);
        let n = site.actions.len();
        let model = if track.restart_pending {
            None
        } else {
            let mut phase = Vec::new();
            if self.model.meta().phase_obs {
                let mut own = Vec::new();
                vclight_core::phase_obs::link_phase_features(
                    &site.actions,
                    running.as_ref(),
                    &mut own,
                );
                phase = vclight_rl::link_policy::model_order(&own, &site.map);
            }
            let act = site
                .padding(self.model.meta())
                .and_then(|pad| {
                    self.model
                        .act_padded(
                            state.clone(),
                            (phase, &site.incidence),
                            &pad,
                            &mut Vec::new(),
                        )
                        .map_err(|e| e.to_string())
                })
                .and_then(|(a, scores)| {
                    if a as usize >= n || scores.iter().any(|s| !s.is_finite()) {
                        Err(format!(
                            "non-finite scores or action {a} out of range: {scores:?}"
                        ))
                    } else {
                        // The model's slots in the site's action order.
                        let mut own = vec![0.0; scores.len()];
                        for (j, s) in scores.iter().enumerate() {
                            own[site.map.get(j).copied().unwrap_or(j)] = *s;
                        }
                        Ok((site.map[a as usize], own))
                    }
                });
            match act {
                Ok(a) => Some(a),
                Err(e) => {
                    tracing::error!(
                        "intersection {id}: decision at {t} s: model: {e}; fallback instead"
                    );
                    self.model_errors += 1;
                    None
                }
            }
        };
        let green = self.model.meta().green_s;
        let (action, probs, mode) = match model {
            Some((a, scores)) => (a, scores, "model"),
            None => {
                let next = running.as_ref().map_or(0, |r| (r.action + 1) % n);
                (next, Vec::new(), "fallback")
            }
        };
        let plan = self
            .guard
            .plan_links(&site.actions, running.as_ref(), action, green)
            .map_err(|e| DeployError::Model(e.to_string()))?;
        let new_green = plan.switched || running.is_none();
        track.commit(
            t,
            plan.duration_s(),
            plan.green_s(),
            new_green,
            mode == "fallback",
        );
        st.record_greens(&plan, t);
        st.plan = plan.clone();
        st.answer = plan;
        Ok(st.out(id, &st.plan, probs, mode))
    }
}

/// What is left of a link plan after its first `skip_s` seconds (as
/// [`crate::frame::remainder`] for node 9's plans).
pub fn remainder_links(plan: &LinkPlan, skip_s: f64) -> LinkPlan {
    let intervals = cut(
        &plan.intervals,
        skip_s,
        |iv| iv.duration_s,
        |iv, d| LinkInterval {
            duration_s: d,
            ..iv.clone()
        },
    );
    let switched = intervals
        .iter()
        .any(|i| i.kind == vclight_core::guard::IntervalKind::Yellow);
    LinkPlan {
        action: plan.action,
        intervals,
        switched,
        forced: plan.forced.filter(|_| switched),
    }
}

/// A link plan as the answer's intervals, each with its state string.
pub fn render_links(plan: &LinkPlan) -> Vec<IntervalOut> {
    plan.intervals
        .iter()
        .map(|iv| IntervalOut {
            duration_s: iv.duration_s,
            kind: kind_name(iv.kind),
            movements: BTreeMap::new(),
            state: Some(iv.state.clone()),
        })
        .collect()
}

#[cfg(test)]
mod tests;
