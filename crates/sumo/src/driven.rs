//! Any SUMO scenario driven over TraCI, every controllable traffic light set by vclight
//! (NETWORKS.md §4, §7): [`DrivenRun`] starts SUMO on vclight's routed demand
//! ([`crate::scenario::write_run`]), subscribes to every lane the layouts need (rows'
//! detection lanes, scoring lanes, outgoing lanes; a 1 m lane-context subscription
//! each, filtered by lane id), sends each traffic light's state with
//! `setRedYellowGreenState` in the step message, and reports per traffic light the
//! detections of its rows (distance along the road to the stop line), the halting
//! vehicles on its rows, its scored vehicles and the vehicles downstream. Waiting is
//! vclight's own count (seconds below 0.1 m/s since entering the current edge). At the
//! end, tripinfo (unfinished vehicles included) gives the network metrics.

use crate::locate::SumoTools;
use crate::process::{launch, Running};
use crate::traci::{cmd, var, Client, SubscriptionResult};
use crate::SumoError;
use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::time::Duration;
use vclight_core::layout::JunctionLayout;
use vclight_core::netbackend::{NetStep, NetworkBackend, TlsView};
use vclight_core::netmetrics::{NetworkMetrics, TripRecord};
use vclight_core::rewards::{ScoredVehicle, HALTING_MPS};
use vclight_core::state::Detection;
use vclight_net::Scenario;

use crate::PETROL_MG_PER_ML;

/// One vehicle on a subscribed lane.
#[derive(Debug, Clone, PartialEq)]
struct Seen {
    id: String,
    pos: f64,
    speed: f64,
    length: f64,
    fuel_ml: f64,
    waiting: f64,
}

/// A SUMO run of a scenario, driven step by step.
pub struct DrivenRun {
    layouts: Vec<JunctionLayout>,
    run: Option<Running>,
    dir: PathBuf,
    tripinfo: PathBuf,
    time: f64,
    end: f64,
    pending: Vec<(u8, Vec<u8>)>,
    lanes: HashMap<String, (f64, f64)>,
    outgoing: Vec<Vec<String>>,
    /// Per layout, per link: the lane it leaves and the lane it enters.
    links: Vec<Vec<(String, String)>>,
    waiting: HashMap<String, (String, f64)>,
    /// Per layout, the vehicles on its scoring lanes last step and their waiting.
    on_scoring: Vec<HashMap<String, f64>>,
    results: Vec<SubscriptionResult>,
    teleports: u64,
    queue_sum: f64,
    queue_steps: u64,
    warmup_end: f64,
}

fn failed(message: impl Into<String>) -> SumoError {
    SumoError::Tool {
        tool: "sumo".into(),
        status: "failed".into(),
        stderr: message.into(),
    }
}

impl DrivenRun {
    /// Starts SUMO on `scenario` over `[begin, end)` in `dir`, for the traffic lights of
    /// `layouts` (their programs run until a state is set); the queue metric counts from
    /// `begin + warmup`. `dir` may be relative to the caller's folder (SUMO runs inside
    /// it, so it is made absolute first).
    pub fn start(
        tools: &SumoTools,
        scenario: &Scenario,
        layouts: &[JunctionLayout],
        dir: &Path,
        begin: f64,
        end: f64,
        warmup: f64,
    ) -> Result<Self, SumoError> {
        let dir = &std::path::absolute(dir).map_err(|e| SumoError::io(dir, e))?;
        let files = crate::scenario::write_run(scenario, dir, begin, end)?;
        let running = launch(
            tools,
            false,
            &files.config,
            dir,
            &[],
            Duration::from_secs(60),
            Duration::from_secs(30),
        )
        .map_err(failed)?;
        let net = &scenario.net;
        let mut wanted: BTreeSet<String> = BTreeSet::new();
        let mut outgoing = Vec::new();
        let mut links = Vec::new();
        for l in layouts {
            links.push(
                net.tl_links(l.tls)
                    .iter()
                    .map(|cs| {
                        cs.first().map_or((String::new(), String::new()), |c| {
                            let c = &net.connections[c.ix()];
                            (
                                net.lanes[c.from.ix()].id.clone(),
                                net.lanes[c.to.ix()].id.clone(),
                            )
                        })
                    })
                    .collect::<Vec<_>>(),
            );
            for d in l.detection.iter().flatten() {
                wanted.insert(d.lane.clone());
            }
            wanted.extend(l.scoring_lanes.iter().cloned());
            let mut out: Vec<String> = net
                .tl_links(l.tls)
                .iter()
                .flatten()
                .map(|c| net.lanes[net.connections[c.ix()].to.ix()].id.clone())
                .collect();
            out.sort();
            out.dedup();
            wanted.extend(out.iter().cloned());
            outgoing.push(out);
        }
        let lanes = wanted
            .iter()
            .map(|id| {
                let l = &net.lanes[net.lane(id).expect("a lane of the layouts").ix()];
                (id.clone(), (l.length, l.speed))
            })
            .collect();
        let mut me = Self {
            layouts: layouts.to_vec(),
            run: Some(running),
            dir: dir.to_path_buf(),
            tripinfo: files.tripinfo,
            time: begin,
            end,
            pending: Vec::new(),
            lanes,
            outgoing,
            links,
            waiting: HashMap::new(),
            on_scoring: vec![HashMap::new(); layouts.len()],
            results: Vec::new(),
            teleports: 0,
            queue_sum: 0.0,
            queue_steps: 0,
            warmup_end: begin + warmup,
        };
        let commands = Client::lane_vehicle_subscriptions(wanted.iter().map(String::as_str));
        let r = me.client()?.batch(&commands);
        r.map_err(|e| me.traci_failed(e))?;
        Ok(me)
    }

    fn client(&mut self) -> Result<&mut Client, SumoError> {
        self.run
            .as_mut()
            .map(|r| &mut r.client)
            .ok_or_else(|| failed("the run has ended"))
    }

    fn traci_failed(&mut self, e: crate::traci::TraciError) -> SumoError {
        let tail = self
            .run
            .as_ref()
            .and_then(|r| std::fs::read_to_string(&r.log).ok())
            .map(|s| crate::export::tail(&s))
            .unwrap_or_default();
        self.run = None;
        failed(format!("{e}; SUMO log: {tail}"))
    }

    /// Simulation time (s).
    pub fn time_s(&self) -> f64 {
        self.time
    }

    /// The run folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Sets traffic light `k`'s (of the layouts) state from the next step on.
    pub fn set_state(&mut self, k: usize, state: &str) {
        let id = self.layouts[k].id.clone();
        self.pending
            .push((cmd::SET_TL, Client::tl_state_payload(&id, state)));
    }

    /// Advances one second.
    pub fn step(&mut self) -> Result<NetStep, SumoError> {
        if self.time >= self.end {
            return Err(failed(format!("the run ended at {} s", self.end)));
        }
        let extra = std::mem::take(&mut self.pending);
        let mut results = std::mem::take(&mut self.results);
        let r = self.client()?.step_with(&extra, &mut results);
        r.map_err(|e| self.traci_failed(e))?;
        self.time += 1.0;
        let mut out = NetStep {
            time_s: self.time,
            ..Default::default()
        };
        let mut on: HashMap<&str, Vec<Seen>> = HashMap::new();
        let mut seen_now: Vec<String> = Vec::new();
        for res in &results {
            match res {
                SubscriptionResult::Variable { values, .. } => {
                    for (v, val) in values {
                        let n = val.as_str_list().map(|l| l.len()).unwrap_or(0);
                        match *v {
                            var::DEPARTED_IDS => out.departed += n,
                            var::ARRIVED_IDS => out.arrived += n,
                            var::TELEPORT_STARTING_IDS => out.teleports += n,
                            _ => {}
                        }
                    }
                }
                SubscriptionResult::Context {
                    id: lane_id,
                    objects,
                    ..
                } => {
                    let Some((lane_key, _)) = self.lanes.get_key_value(lane_id.as_str()) else {
                        continue;
                    };
                    for (vid, values) in objects {
                        let (mut lane, mut pos, mut speed, mut length, mut fuel) =
                            ("", 0.0, 0.0, 0.0, 0.0);
                        for (v, val) in values {
                            let x = || val.as_f64().unwrap_or(0.0);
                            match *v {
                                var::LANE_ID => lane = val.as_str().unwrap_or(""),
                                var::LANE_POSITION => pos = x(),
                                var::SPEED => speed = x(),
                                var::LENGTH => length = x(),
                                var::FUEL => fuel = x(),
                                _ => {}
                            }
                        }
                        if lane != lane_id.as_str() {
                            continue;
                        }
                        let edge = lane.rsplit_once('_').map_or(lane, |(e, _)| e);
                        let w = self
                            .waiting
                            .entry(vid.clone())
                            .or_insert_with(|| (edge.to_string(), 0.0));
                        if w.0 != edge {
                            *w = (edge.to_string(), 0.0);
                        }
                        if speed < HALTING_MPS {
                            w.1 += 1.0;
                        }
                        seen_now.push(vid.clone());
                        on.entry(lane_key.as_str()).or_default().push(Seen {
                            id: vid.clone(),
                            pos,
                            speed,
                            length,
                            fuel_ml: fuel / PETROL_MG_PER_ML,
                            waiting: w.1,
                        });
                    }
                }
            }
        }
        self.teleports += out.teleports as u64;
        // Forget vehicles out of sight (their count restarts on a new edge anyway).
        let now: BTreeSet<&String> = seen_now.iter().collect();
        self.waiting.retain(|k, _| now.contains(k));
        let empty: Vec<Seen> = Vec::new();
        let mut halting_sum = 0.0;
        let teleported: BTreeSet<String> = results
            .iter()
            .filter_map(|r| match r {
                SubscriptionResult::Variable { values, .. } => Some(values),
                _ => None,
            })
            .flatten()
            .filter(|(v, _)| *v == var::TELEPORT_STARTING_IDS)
            .filter_map(|(_, val)| val.as_str_list().ok())
            .flatten()
            .cloned()
            .collect();
        for (k, l) in self.layouts.iter().enumerate() {
            let mut view = TlsView::default();
            for (r, row) in l.rows.iter().enumerate() {
                let mut dets: Vec<Detection> = Vec::new();
                for d in &l.detection[r] {
                    let (len, _) = self.lanes[&d.lane];
                    for v in on.get(d.lane.as_str()).unwrap_or(&empty) {
                        dets.push(Detection {
                            distance_m: (d.offset_m + len - v.pos).max(0.0),
                            speed_mps: v.speed,
                            length_m: v.length,
                        });
                    }
                }
                dets.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
                let halting = on
                    .get(row.lane.as_str())
                    .unwrap_or(&empty)
                    .iter()
                    .filter(|v| v.speed < HALTING_MPS)
                    .count() as u32;
                view.rows.push(dets);
                view.row_halting.push(halting);
            }
            let mut now_on: HashMap<String, f64> = HashMap::new();
            for s in &l.scoring_lanes {
                let (_, limit) = self.lanes[s];
                for v in on.get(s.as_str()).unwrap_or(&empty) {
                    now_on.insert(v.id.clone(), v.waiting);
                    view.scored.push(ScoredVehicle {
                        speed_mps: v.speed,
                        waiting_s: v.waiting,
                        fuel_ml: v.fuel_ml,
                        lane_speed_mps: limit,
                    });
                }
            }
            for (from, to) in &self.links[k] {
                let lane = |id: &str| on.get(id).unwrap_or(&empty);
                view.link_in_halting
                    .push(lane(from).iter().filter(|v| v.speed < HALTING_MPS).count() as u32);
                view.link_out_vehicles.push(lane(to).len() as u32);
            }
            // Seen on a scoring lane before and on none now (not teleporting): crossed.
            let mut crossed: Vec<(&String, f64)> = self.on_scoring[k]
                .iter()
                .filter(|(id, _)| !now_on.contains_key(*id) && !teleported.contains(*id))
                .map(|(id, w)| (id, *w))
                .collect();
            crossed.sort_by(|a, b| a.0.cmp(b.0));
            view.crossed_waiting = crossed.into_iter().map(|(_, w)| w).collect();
            self.on_scoring[k] = now_on;
            view.outgoing = self.outgoing[k]
                .iter()
                .map(|o| on.get(o.as_str()).map_or(0, Vec::len))
                .sum();
            halting_sum += view.row_halting.iter().sum::<u32>() as f64;
            out.tls.push(view);
        }
        self.results = results;
        if self.time > self.warmup_end && !self.layouts.is_empty() {
            self.queue_sum += halting_sum / self.layouts.len() as f64;
            self.queue_steps += 1;
        }
        Ok(out)
    }

    /// Ends the run: SUMO writes tripinfo (running vehicles included); the network
    /// metrics over `[begin + warmup, end)` and the mean queue (halting vehicles on
    /// the controlled rows per step, averaged over traffic lights). `scenario` is the
    /// one the run was started with (its vehicles name the trips).
    pub fn finish(
        mut self,
        scenario: &Scenario,
    ) -> Result<(NetworkMetrics, f64, Vec<TripRecord>), SumoError> {
        if let Some(mut r) = self.run.take() {
            let _ = r.client.close();
            let _ = r.child.wait();
        }
        let (recs, _) = crate::scenario::records(scenario, &self.tripinfo)?;
        let m = NetworkMetrics::of(&recs, self.warmup_end, self.end, self.teleports);
        let q = if self.queue_steps > 0 {
            self.queue_sum / self.queue_steps as f64
        } else {
            0.0
        };
        Ok((m, q, recs))
    }
}

impl NetworkBackend for DrivenRun {
    type Error = SumoError;
    fn time_s(&self) -> f64 {
        DrivenRun::time_s(self)
    }
    fn set_state(&mut self, k: usize, state: &str) {
        DrivenRun::set_state(self, k, state)
    }
    fn step(&mut self) -> Result<NetStep, SumoError> {
        DrivenRun::step(self)
    }
}
