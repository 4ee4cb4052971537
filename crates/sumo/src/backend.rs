//! SUMO behind the core [`Backend`] trait, driven over TraCI.
//!
//! `load` exports the scenario into a run folder (kept, so a user can open it in
//! `sumo-gui`), starts `sumo` (or `sumo-gui`) on a free loopback port and subscribes
//! once: a context subscription on junction 9 brings every nearby vehicle's lane,
//! position, speed, length and fuel with each step reply, and a simulation
//! subscription the departed, arrived and teleporting ids. Each `step` sends the signal
//! state (when it changed) and `simulationStep` in one message. The observation is
//! built exactly as the native backend builds it: waiting time is vclight's own count
//! from speeds, fuel is converted from mg/s, halting is speed < 0.1 m/s.
//!
//! The SUMO process is killed when the backend is dropped or reloaded; a SUMO that
//! exits or crashes mid-run is a [`BackendError::Failed`] naming the end of its log.

use crate::export::{export_scenario, RunOptions, TLS_ID};
use crate::locate::SumoTools;
use crate::process::Running;
use crate::traci::{cmd, var, Client, SubscriptionResult, Value};
use std::collections::HashMap;
use std::path::PathBuf;
use std::time::Duration;
use vclight_core::backend::{
    Arrival, Backend, BackendError, Crossing, Observation, Scenario, VehicleObs, HALTING_SPEED_MPS,
};
use vclight_core::junction::{IncomingLane, SignalState, Turn, N_INCOMING_LANES};
use vclight_core::testbed::{Testbed, CONTROLLED_NODE};
use vclight_core::testbed_layout::testbed_layout;

const NAME: &str = "sumo";
/// sumo-gui's view for a demonstration: the real-world scheme, node 9 and its full 500 m
/// approaches in view (zoom 300; netconvert moves the nodes' bounding box to the
/// origin, so node 9 sits at its offset from the box's corner), and the delay per step.
fn gui_settings(tb: &vclight_core::testbed::Testbed, delay_ms: u32) -> String {
    let min = |f: fn(&vclight_core::testbed::Node) -> f64| {
        tb.nodes.iter().map(f).fold(f64::INFINITY, f64::min)
    };
    let c = tb.node(vclight_core::testbed::CONTROLLED_NODE);
    let (x, y) = (c.x - min(|n| n.x), c.y - min(|n| n.y));
    format!(
        "<viewsettings>\n    <scheme name=\"real world\"/>\n    <viewport zoom=\"300\" x=\"{x:.1}\" y=\"{y:.1}\"/>\n    <delay value=\"{delay_ms}\"/>\n</viewsettings>\n"
    )
}

/// A run folder no other SUMO run uses: parallel evaluation workers share one work
/// folder and, by design (common random numbers), run different controllers on the
/// same seed; a name from the seed and a per-backend count alone made two workers export
/// into one folder and rewrite each other's files mid-run (seen: a missing routes file).
/// The process id and a process-wide count make it unique across workers and shards.
fn run_dir(base: &std::path::Path, seed: u64) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    base.join(format!("run-{}-{n:05}-seed{seed}", std::process::id()))
}

use crate::PETROL_MG_PER_ML;

/// How SUMO is run.
#[derive(Debug, Clone, PartialEq)]
pub struct SumoConfig {
    /// Folder under which each loaded scenario gets its own run folder; a fresh
    /// temporary folder when `None`.
    pub work_dir: Option<PathBuf>,
    /// Run `sumo-gui` instead of `sumo`.
    pub gui: bool,
    /// With `gui`: sumo-gui's `--delay` in ms per simulated step, so that a person can
    /// follow the run (0: as fast as it goes).
    pub gui_delay_ms: u32,
    /// Timeout of every TraCI read and write.
    pub io_timeout: Duration,
    /// How long to wait for SUMO to accept the connection.
    pub connect_timeout: Duration,
    /// Have SUMO write `tripinfo.xml` in the run folder (costs ≈ 0.4 ms per step when
    /// stepping over TraCI, as SUMO then flushes it every step).
    pub tripinfo: bool,
}

impl Default for SumoConfig {
    fn default() -> Self {
        Self {
            work_dir: None,
            gui: false,
            gui_delay_ms: 0,
            io_timeout: Duration::from_secs(60),
            connect_timeout: Duration::from_secs(30),
            tripinfo: false,
        }
    }
}

/// SUMO as a vclight backend.
pub struct SumoBackend {
    cfg: SumoConfig,
    tools: SumoTools,
    run: Option<Running>,
    temp: Option<PathBuf>,
    lane_index: HashMap<String, LaneRole>,
    pending_signals: Option<String>,
    last_signals: String,
    time: f64,
    depart: Vec<f64>,
    inserted: Vec<f64>,
    departed_total: u64,
    arrived_total: u64,
    next_due: usize,
    veh: HashMap<u32, VehTrack>,
    obs: Observation,
    results: Vec<SubscriptionResult>,
    run_dir: Option<PathBuf>,
    lengths: [f64; N_INCOMING_LANES],
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum LaneRole {
    Incoming(u8),
    Exit(u8),
}

#[derive(Debug, Clone, Default)]
struct VehTrack {
    edge: String,
    waiting: f64,
    /// The node-9 incoming lane it was last seen on, and its waiting time there.
    incoming: Option<(u8, f64)>,
    /// Last step it was seen on an incoming lane.
    incoming_step: u64,
    seen_step: u64,
}

impl std::fmt::Debug for SumoBackend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SumoBackend")
            .field("cfg", &self.cfg)
            .field("time", &self.time)
            .finish()
    }
}

fn failed(message: impl Into<String>) -> BackendError {
    BackendError::Failed {
        backend: NAME,
        message: message.into(),
        source: None,
    }
}

impl SumoBackend {
    /// A backend using the SUMO found by [`SumoTools::find`].
    pub fn new(cfg: SumoConfig) -> Result<Self, crate::SumoError> {
        Ok(Self::with_tools(cfg, SumoTools::find()?))
    }

    /// A backend using the given SUMO installation.
    pub fn with_tools(cfg: SumoConfig, tools: SumoTools) -> Self {
        Self {
            cfg,
            tools,
            run: None,
            temp: None,
            lane_index: HashMap::new(),
            pending_signals: None,
            last_signals: String::new(),
            time: 0.0,
            depart: Vec::new(),
            inserted: Vec::new(),
            departed_total: 0,
            arrived_total: 0,
            next_due: 0,
            veh: HashMap::new(),
            obs: Observation::empty(),
            results: Vec::new(),
            run_dir: None,
            lengths: [0.0; N_INCOMING_LANES],
        }
    }

    /// The process id of the running SUMO, if any.
    pub fn pid(&self) -> Option<u32> {
        self.run.as_ref().map(|r| r.child.id())
    }

    /// The run folder of the loaded scenario (SUMO files, `sumo.log`, `tripinfo.xml`).
    pub fn run_dir(&self) -> Option<&PathBuf> {
        self.run_dir.as_ref()
    }

    /// Node 9's incoming lanes by the testbed layout's SUMO lane ids; its exit lanes
    /// from the testbed's edges.
    fn lane_roles(tb: &Testbed) -> HashMap<String, LaneRole> {
        let mut m = HashMap::new();
        let layout = testbed_layout();
        for k in 0..N_INCOMING_LANES {
            let id = layout.lane_id(IncomingLane::from_index(k));
            m.insert(id.to_string(), LaneRole::Incoming(k as u8));
        }
        for e in &tb.edges {
            for i in 0..e.lanes.len() {
                let id = format!("{}_{}", e.name, i);
                if e.from == CONTROLLED_NODE {
                    let a = tb.side(CONTROLLED_NODE, e.to);
                    m.insert(id, LaneRole::Exit((a.index() * 2 + i) as u8));
                }
            }
        }
        m
    }

    fn log_tail(&self) -> String {
        self.run
            .as_ref()
            .and_then(|r| std::fs::read_to_string(&r.log).ok())
            .map(|s| crate::export::tail(&s))
            .unwrap_or_default()
    }

    fn traci_failed(&mut self, e: crate::traci::TraciError) -> BackendError {
        let status = self
            .run
            .as_mut()
            .and_then(|r| r.child.try_wait().ok().flatten())
            .map(|s| format!("SUMO exited ({s})"))
            .unwrap_or_else(|| "SUMO stopped answering".into());
        let tail = self.log_tail();
        let message = format!(
            "{status}: {e}{}",
            if tail.is_empty() {
                String::new()
            } else {
                format!("; SUMO log: {tail}")
            }
        );
        self.run = None;
        BackendError::Failed {
            backend: NAME,
            message,
            source: Some(Box::new(e)),
        }
    }

    fn start(&mut self, scenario: &Scenario) -> Result<(), BackendError> {
        self.run = None;
        let base = match &self.cfg.work_dir {
            // Absolute: SUMO runs inside the run folder, so a relative path (an
            // `--out` given relative to the caller's folder) would not resolve there.
            Some(d) => std::path::absolute(d)
                .map_err(|e| failed(format!("work folder {}: {e}", d.display())))?,
            None => {
                let d = self
                    .temp
                    .get_or_insert_with(|| {
                        std::env::temp_dir().join(format!("vclight-sumo-{}", std::process::id()))
                    })
                    .clone();
                d
            }
        };
        let dir = run_dir(&base, scenario.seed);
        let end = scenario.trips.last().map_or(3600.0, |t| t.depart_s) + 100_000.0;
        let opts = RunOptions {
            end_s: end,
            seed: scenario.seed,
            tripinfo: self.cfg.tripinfo,
            edgedata: false,
        };
        let ex = export_scenario(&self.tools, &scenario.testbed, &scenario.trips, &opts, &dir)
            .map_err(|e| failed(format!("export: {e}")))?;
        let mut args: Vec<String> = [
            "--seed".to_string(),
            crate::export::sumo_seed(scenario.seed).to_string(),
        ]
        .into_iter()
        .chain(
            [
                "--step-length",
                "1",
                "--time-to-teleport",
                "300",
                "--no-step-log",
                "true",
            ]
            .map(String::from),
        )
        .collect();
        if self.cfg.gui {
            std::fs::create_dir_all(&dir).map_err(|e| failed(format!("{}: {e}", dir.display())))?;
            let settings = dir.join("gui.settings.xml");
            std::fs::write(
                &settings,
                gui_settings(&scenario.testbed, self.cfg.gui_delay_ms),
            )
            .map_err(|e| failed(format!("{}: {e}", settings.display())))?;
            args.extend(
                [
                    "--start",
                    "--quit-on-end",
                    "--window-size",
                    "1280,960",
                    "--gui-settings-file",
                ]
                .map(String::from),
            );
            args.push(settings.display().to_string());
        }
        let running = crate::process::launch(
            &self.tools,
            self.cfg.gui,
            &ex.config,
            &dir,
            &args,
            self.cfg.io_timeout,
            self.cfg.connect_timeout,
        )
        .map_err(failed)?;
        self.run = Some(running);
        self.run_dir = Some(dir);
        Ok(())
    }

    fn client(&mut self) -> Result<&mut Client, BackendError> {
        self.run
            .as_mut()
            .map(|r| &mut r.client)
            .ok_or(BackendError::NotLoaded { backend: NAME })
    }

    fn subscribe(&mut self) -> Result<(), BackendError> {
        // One context subscription per observed lane (node 9's 16 incoming and 8 exit
        // lanes) with a 1 m range: only the vehicles on those lanes (lanes lie 3.5 m
        // apart), each with the variables below, come with every step reply.
        let mut lanes: Vec<&String> = self.lane_index.keys().collect();
        lanes.sort();
        let commands = Client::lane_vehicle_subscriptions(lanes.into_iter().map(String::as_str));
        let r = self.client()?.batch(&commands);
        r.map(|_| ()).map_err(|e| self.traci_failed(e))
    }

    fn process_results(&mut self) -> Result<(), BackendError> {
        let step_no = self.time as u64;
        let results = std::mem::take(&mut self.results);
        self.obs.clear();
        self.obs.time_s = self.time;
        let mut fuel_total = 0.0;
        let mut teleported: Vec<u32> = Vec::new();
        for res in &results {
            match res {
                SubscriptionResult::Variable { values, .. } => {
                    for (v, val) in values {
                        let ids = val.as_str_list().map_err(|e| failed(e.to_string()))?;
                        match *v {
                            var::DEPARTED_IDS => {
                                for id in ids {
                                    let k = parse_id(id)?;
                                    *self
                                        .inserted
                                        .get_mut(k as usize)
                                        .ok_or_else(|| failed(format!("unknown vehicle {k}")))? =
                                        self.time;
                                    self.departed_total += 1;
                                    self.obs.departed.push(k);
                                }
                            }
                            var::ARRIVED_IDS => {
                                for id in ids {
                                    let k = parse_id(id)?;
                                    self.arrived_total += 1;
                                    self.obs.arrived.push(Arrival {
                                        id: k,
                                        depart_s: self.depart[k as usize],
                                        inserted_s: self.inserted[k as usize],
                                        arrived_s: self.time,
                                    });
                                }
                            }
                            var::TELEPORT_STARTING_IDS => {
                                for id in ids {
                                    teleported.push(parse_id(id)?);
                                }
                                self.obs.teleports += ids.len() as u32;
                            }
                            _ => {}
                        }
                    }
                }
                SubscriptionResult::Context {
                    id: context_lane,
                    objects,
                    ..
                } => {
                    let Some(&role) = self.lane_index.get(context_lane) else {
                        continue;
                    };
                    for (oid, values) in objects {
                        let mut lane = "";
                        let (mut pos, mut speed, mut length, mut fuel) = (0.0, 0.0, 0.0, 0.0);
                        for (v, val) in values {
                            match *v {
                                var::LANE_ID => {
                                    lane = val.as_str().map_err(|e| failed(e.to_string()))?
                                }
                                var::LANE_POSITION => pos = num(val)?,
                                var::SPEED => speed = num(val)?,
                                var::LENGTH => length = num(val)?,
                                var::FUEL => fuel = num(val)?,
                                _ => {}
                            }
                        }
                        if lane != context_lane.as_str() {
                            continue; // a neighbour within the range: counted on its own lane
                        }
                        let k = parse_id(oid)?;
                        let fuel_ml = fuel / PETROL_MG_PER_ML;
                        fuel_total += fuel_ml;
                        let edge = lane.rsplit_once('_').map_or(lane, |(e, _)| e);
                        let t = self.veh.entry(k).or_default();
                        if t.edge != edge {
                            t.edge = edge.to_string();
                            t.waiting = 0.0;
                        }
                        if speed < HALTING_SPEED_MPS {
                            t.waiting += 1.0;
                        }
                        t.seen_step = step_no;
                        match role {
                            LaneRole::Incoming(i) => {
                                t.incoming = Some((i, t.waiting));
                                t.incoming_step = step_no;
                                self.obs.incoming[i as usize].push(VehicleObs {
                                    id: k,
                                    distance_m: (self.lengths[i as usize] - pos).max(0.0),
                                    speed_mps: speed,
                                    length_m: length,
                                    waiting_s: t.waiting,
                                    fuel_ml,
                                });
                                if speed < HALTING_SPEED_MPS {
                                    self.obs.incoming_halting[i as usize] += 1;
                                }
                            }
                            LaneRole::Exit(x) => {
                                self.obs.exit_vehicles[x as usize] += 1;
                                if speed < HALTING_SPEED_MPS {
                                    self.obs.exit_halting[x as usize] += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        // A vehicle seen on an incoming lane before and on none now (and not starting a
        // teleport) has crossed the stop line into the junction.
        for (&k, t) in self.veh.iter_mut() {
            if t.incoming_step != step_no {
                if let Some((i, w)) = t.incoming.take() {
                    if !teleported.contains(&k) {
                        self.obs.crossings.push(Crossing {
                            id: k,
                            lane: i,
                            waiting_s: w,
                        });
                    }
                }
            }
        }
        self.obs.crossings.sort_by_key(|c| c.id);
        // Vehicles out of sight are forgotten (their waiting restarts on a new edge anyway).
        self.veh
            .retain(|_, t| t.seen_step == step_no || t.incoming.is_some());
        for l in &mut self.obs.incoming {
            l.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
        }
        self.obs.network_fuel_ml = fuel_total;
        while self.next_due < self.depart.len() && self.depart[self.next_due] <= self.time {
            self.next_due += 1;
        }
        self.obs.running = (self.departed_total - self.arrived_total) as u32;
        self.obs.waiting_to_insert =
            (self.next_due as u64).saturating_sub(self.departed_total) as u32;
        self.results = results;
        Ok(())
    }
}

fn num(v: &Value) -> Result<f64, BackendError> {
    v.as_f64().map_err(|e| failed(e.to_string()))
}

fn parse_id(id: &str) -> Result<u32, BackendError> {
    id.parse::<u32>()
        .map_err(|_| failed(format!("unexpected vehicle id {id:?}")))
}

impl Backend for SumoBackend {
    fn name(&self) -> &'static str {
        NAME
    }

    fn load(&mut self, scenario: &Scenario) -> Result<(), BackendError> {
        for (i, t) in scenario.trips.iter().enumerate() {
            if t.id as usize != i {
                return Err(BackendError::InvalidScenario {
                    backend: NAME,
                    message: format!("trip ids must be 0..n in order; trip {i} has id {}", t.id),
                });
            }
        }
        self.start(scenario)?;
        let (api, version) = {
            let r = self.client()?.version();
            r.map_err(|e| self.traci_failed(e))?
        };
        if api < 20 {
            return Err(failed(format!(
                "TraCI API {api} ({version}) is too old; SUMO 1.15 or newer is needed"
            )));
        }
        tracing::info!("SUMO {version} (TraCI API {api}) in {:?}", self.run_dir);
        self.lane_index = Self::lane_roles(&scenario.testbed);
        let tb = &scenario.testbed;
        self.lengths = std::array::from_fn(|k| {
            tb.edge(tb.approach_edge(IncomingLane::from_index(k).approach))
                .length_m
        });
        self.time = 0.0;
        self.depart = scenario.trips.iter().map(|t| t.depart_s).collect();
        self.inserted = vec![f64::NAN; scenario.trips.len()];
        self.departed_total = 0;
        self.arrived_total = 0;
        self.next_due = 0;
        self.veh.clear();
        self.obs = Observation::empty();
        self.subscribe()?;
        let mut red = [SignalState::Red; N_INCOMING_LANES];
        for (k, s) in red.iter_mut().enumerate() {
            if IncomingLane::from_index(k).turn() == Turn::Right {
                *s = SignalState::GreenYield;
            }
        }
        self.last_signals.clear();
        self.set_signals(&red)?;
        Ok(())
    }

    fn set_signals(
        &mut self,
        signals: &[SignalState; N_INCOMING_LANES],
    ) -> Result<(), BackendError> {
        if self.run.is_none() {
            return Err(BackendError::NotLoaded { backend: NAME });
        }
        let s = testbed_layout().link_state(signals);
        if s != self.last_signals {
            self.pending_signals = Some(s);
        }
        Ok(())
    }

    fn step(&mut self) -> Result<&Observation, BackendError> {
        let extra: Vec<(u8, Vec<u8>)> = match self.pending_signals.take() {
            Some(s) => {
                let p = Client::tl_state_payload(TLS_ID, &s);
                self.last_signals = s;
                vec![(cmd::SET_TL, p)]
            }
            None => Vec::new(),
        };
        let mut results = std::mem::take(&mut self.results);
        let r = self.client()?.step_with(&extra, &mut results);
        self.results = results;
        r.map_err(|e| self.traci_failed(e))?;
        self.time += 1.0;
        self.process_results()?;
        Ok(&self.obs)
    }

    fn observation(&self) -> &Observation {
        &self.obs
    }
}

impl Drop for SumoBackend {
    fn drop(&mut self) {
        if let Some(r) = self.run.as_mut() {
            let _ = r.client.close();
        }
        self.run = None;
    }
}

#[cfg(test)]
mod gui_tests {
    use super::gui_settings;
    use vclight_core::testbed::Testbed;

    #[test]
    fn every_run_gets_its_own_folder() {
        let base = std::path::Path::new("/tmp/x");
        let (a, b) = (super::run_dir(base, 7), super::run_dir(base, 7));
        assert_ne!(a, b, "same seed, two runs");
        assert!(a.starts_with(base) && a.to_string_lossy().ends_with("seed7"));
    }

    #[test]
    fn gui_view_is_centred_on_node_9() {
        // Node 9 is at (500, 500) and the nodes span −500 … 1500 m on both axes
        // (Testbed::build with 500 m spacing), so after netconvert's shift it sits at
        // (1000, 1000).
        let s = gui_settings(&Testbed::paper(), 40);
        assert!(s.contains("x=\"1000.0\" y=\"1000.0\""), "{s}");
        assert!(s.contains("<delay value=\"40\"/>") && s.contains("real world"));
    }
}
