//! Any SUMO scenario on the native simulator (NETWORKS.md §7): [`NativeRun`] imports
//! the scenario's network ([`crate::import`]), runs exactly the vehicles
//! `vclight_net` routed for both backends (their vTypes, their departure times), sets
//! each traffic light's per-link state as the SUMO backend does, and reports per
//! traffic light what its sensors and scoring see ([`TlsView`], the same fields,
//! computed from the same lanes as `vclight_sumo::driven`). At the end the trips
//! give NETWORKS §4's network metrics, as SUMO's tripinfo does.
//!
//! Callers run scenarios with [`SimConfig::default`] (SUMO's junction model where the
//! native one has it). Detection lanes inside junctions (SUMO's internal lanes) are
//! not seen natively: the native model keeps a junction path as one lane of its own.

use crate::engine::{Engine, SimConfig, VehicleSpec};
use crate::import::Imported;
use crate::krauss::Params;
use crate::network::{LaneIdx, Network};
use std::convert::Infallible;
use vclight_core::junction::SignalState;
use vclight_core::layout::JunctionLayout;
use vclight_core::netbackend::{NetStep, NetworkBackend, TlsView};
use vclight_core::netmetrics::{NetworkMetrics, TripRecord};
use vclight_core::rewards::{ScoredVehicle, HALTING_MPS};
use vclight_core::state::Detection;
use vclight_net::Scenario;

/// The lanes one traffic light's view is made of.
#[derive(Debug, Clone, Default)]
struct Sight {
    /// The layout's signal slots start here.
    first_slot: usize,
    /// Per row, its detection lanes and their offsets (m).
    detection: Vec<Vec<(LaneIdx, f64)>>,
    /// Per row, its own lane.
    row_lane: Vec<Option<LaneIdx>>,
    /// Scoring lanes and their limits (m/s).
    scoring: Vec<(LaneIdx, f64)>,
    /// Per link, the lane it leaves and the lane it enters.
    links: Vec<(Option<LaneIdx>, Option<LaneIdx>)>,
    /// Outgoing lanes.
    outgoing: Vec<LaneIdx>,
    /// Vehicles on the scoring lanes last step, by id, with their waiting.
    on_scoring: Vec<(u32, f64)>,
}

/// A native run of a scenario, driven step by step.
#[derive(Debug, Clone)]
pub struct NativeRun {
    engine: Engine,
    ids: Vec<String>,
    sights: Vec<Sight>,
    end: f64,
    warmup_end: f64,
    queue_sum: f64,
    queue_steps: u64,
    last: (u64, u64),
    /// Per light, whether its view is built each step.
    watched: Vec<bool>,
}

/// The native vehicles of a scenario (each vehicle's vType and route).
fn vehicles(s: &Scenario, imp: &Imported) -> Result<Vec<VehicleSpec>, String> {
    s.vehicles
        .iter()
        .map(|v| {
            let t = s
                .vtypes
                .get(&v.vtype)
                .ok_or_else(|| format!("vehicle {}: unknown vType {}", v.vtype, v.id))?;
            let route = v
                .route
                .iter()
                .map(|e| {
                    imp.edge[e.ix()].ok_or_else(|| {
                        format!(
                            "vehicle {}: edge {} is not a road",
                            v.id,
                            s.net.edges[e.ix()].id
                        )
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            let emergency = t
                .attrs
                .get("emergencyDecel")
                .and_then(|x| x.parse::<f64>().ok())
                .unwrap_or(9.0_f64.max(t.decel));
            let lc =
                |k: &str| -> Result<f64, String> {
                    match t.attrs.get(k) {
                        None => Ok(1.0),
                        Some(x) => x.parse::<f64>().ok().filter(|x| *x >= 0.0).ok_or_else(|| {
                            format!("vType {}: {k}=\"{x}\" is not a number ≥ 0", t.id)
                        }),
                    }
                };
            Ok(VehicleSpec {
                depart_s: v.depart,
                route,
                params: Params {
                    accel: t.accel,
                    decel: t.decel,
                    emergency_decel: emergency,
                    tau: t.tau,
                    sigma: t.sigma,
                    max_speed: t.max_speed,
                },
                length_m: t.length,
                min_gap_m: t.min_gap,
                speed_factor: t.speed_factor,
                speed_dev: t.speed_dev,
                lc_speed_gain: lc("lcSpeedGain")?,
                lc_keep_right: lc("lcKeepRight")?,
                class: crate::network::class::of(&t.vclass).ok_or_else(|| {
                    format!("vType {}: vClass {} on the native backend", t.id, t.vclass)
                })?,
            })
        })
        .collect()
}

impl NativeRun {
    /// Starts `scenario` natively over `[begin, end)` for the traffic lights of
    /// `layouts` (every light starts red until a state is set); the queue metric counts
    /// from `begin + warmup`. `seed` seeds the engine (dawdling, speed factors).
    pub fn start(
        scenario: &Scenario,
        layouts: &[JunctionLayout],
        (begin, end, warmup): (f64, f64, f64),
        seed: u64,
        cfg: SimConfig,
    ) -> Result<Self, String> {
        scenario.check_native().map_err(|e| e.to_string())?;
        let net = &scenario.net;
        let (sim_net, imp) = Network::from_net(net)?;
        let lane = |id: &str| net.lane(id).and_then(|l| imp.lane[l.ix()]);
        let mut sights = Vec::with_capacity(layouts.len());
        for l in layouts {
            let mut sight = Sight {
                first_slot: imp.tls[l.tls.ix()].0,
                ..Default::default()
            };
            for (r, row) in l.rows.iter().enumerate() {
                sight.row_lane.push(lane(&row.lane));
                sight.detection.push(
                    l.detection[r]
                        .iter()
                        .filter_map(|d| lane(&d.lane).map(|x| (x, d.offset_m)))
                        .collect(),
                );
            }
            for s in &l.scoring_lanes {
                if let Some(x) = lane(s) {
                    sight.scoring.push((x, sim_net.lanes[x as usize].speed));
                }
            }
            for cs in net.tl_links(l.tls) {
                let pair = cs.first().map_or((None, None), |c| {
                    let c = &net.connections[c.ix()];
                    (imp.lane[c.from.ix()], imp.lane[c.to.ix()])
                });
                sight.links.push(pair);
                for c in &cs {
                    if let Some(x) = imp.lane[net.connections[c.ix()].to.ix()] {
                        sight.outgoing.push(x);
                    }
                }
            }
            sight.outgoing.sort_unstable();
            sight.outgoing.dedup();
            sights.push(sight);
        }
        let specs = vehicles(scenario, &imp)?;
        let n_edges = imp.edge_of.len();
        let mut cfg = cfg;
        if scenario.time_to_teleport > 0.0 {
            cfg.time_to_teleport_s = scenario.time_to_teleport;
        } else if scenario.time_to_teleport < 0.0 {
            cfg.time_to_teleport_s = f64::INFINITY;
        }
        let engine = Engine::with(sim_net, n_edges, &specs, begin, seed, cfg)?;
        Ok(Self {
            engine,
            ids: scenario.vehicles.iter().map(|v| v.id.clone()).collect(),
            sights,
            end,
            warmup_end: begin + warmup,
            queue_sum: 0.0,
            queue_steps: 0,
            last: (0, 0),
            watched: vec![true; layouts.len()],
        })
    }

    /// This run without the traffic lights' views: a step reports no [`TlsView`]s and
    /// the queue metric stays 0 — for measuring the simulator alone (lights replaying
    /// their programs need no view).
    pub fn without_views(mut self) -> Self {
        self.watched.fill(false);
        self
    }

    /// This run with views of the lights marked in `which` (one flag per layout, e.g.
    /// the agents') only: the others' read empty, and the queue metric averages the
    /// marked ones. An environment whose other lights replay their programs needs no
    /// more; building every light's view each second is most of a step's cost.
    pub fn watching(mut self, which: &[bool]) -> Self {
        assert_eq!(which.len(), self.watched.len(), "one flag per layout");
        self.watched = which.to_vec();
        self
    }

    /// The engine.
    pub fn engine(&self) -> &Engine {
        &self.engine
    }

    /// The trips as SUMO's tripinfo would report them now, with their ids.
    pub fn records(&self) -> Vec<TripRecord> {
        self.engine
            .trips()
            .zip(&self.ids)
            .map(|(t, id)| TripRecord {
                id: id.clone(),
                scheduled_s: t.scheduled_s,
                inserted_s: t.inserted_s,
                arrived_s: t.arrived_s,
                time_loss_s: t.time_loss_s,
                waiting_s: t.waiting_s,
            })
            .collect()
    }

    /// Ends the run: the network metrics over `[begin + warmup, end)` and the mean
    /// queue (halting vehicles on the controlled rows per step, averaged over lights).
    pub fn finish(self) -> (NetworkMetrics, f64, Vec<TripRecord>) {
        let recs = self.records();
        let m = NetworkMetrics::of(
            &recs,
            self.warmup_end,
            self.end,
            self.engine.totals().teleports,
        );
        let q = if self.queue_steps > 0 {
            self.queue_sum / self.queue_steps as f64
        } else {
            0.0
        };
        (m, q, recs)
    }

    fn view(&mut self, k: usize) -> TlsView {
        let e = &self.engine;
        let sight = &mut self.sights[k];
        let mut view = TlsView::default();
        for (r, det) in sight.detection.iter().enumerate() {
            let mut dets: Vec<Detection> = Vec::new();
            for &(lane, offset) in det {
                for v in e.lane_vehicles(lane) {
                    dets.push(Detection {
                        distance_m: offset + v.to_end_m,
                        speed_mps: v.speed_mps,
                        length_m: v.length_m,
                    });
                }
            }
            dets.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
            view.rows.push(dets);
            let halting = sight.row_lane[r].map_or(0, |l| {
                e.lane_vehicles(l)
                    .filter(|v| v.speed_mps < HALTING_MPS)
                    .count() as u32
            });
            view.row_halting.push(halting);
        }
        let mut now_on: Vec<(u32, f64)> = Vec::new();
        for &(lane, limit) in &sight.scoring {
            for v in e.lane_vehicles(lane) {
                now_on.push((v.id, v.waiting_s));
                view.scored.push(ScoredVehicle {
                    speed_mps: v.speed_mps,
                    waiting_s: v.waiting_s,
                    fuel_ml: v.fuel_ml,
                    lane_speed_mps: limit,
                });
            }
        }
        for &(from, to) in &sight.links {
            view.link_in_halting.push(from.map_or(0, |l| {
                e.lane_vehicles(l)
                    .filter(|v| v.speed_mps < HALTING_MPS)
                    .count() as u32
            }));
            view.link_out_vehicles
                .push(to.map_or(0, |l| e.lane_vehicles(l).count() as u32));
        }
        now_on.sort_unstable_by_key(|x| x.0);
        // Seen on a scoring lane before and on none now (not teleported): crossed.
        let teleported = e.teleported_now();
        view.crossed_waiting = sight
            .on_scoring
            .iter()
            .filter(|(id, _)| {
                now_on.binary_search_by_key(id, |x| x.0).is_err() && !teleported.contains(id)
            })
            .map(|&(_, w)| w)
            .collect();
        sight.on_scoring = now_on;
        view.outgoing = sight
            .outgoing
            .iter()
            .map(|&l| e.lane_vehicles(l).count())
            .sum();
        view
    }
}

impl NetworkBackend for NativeRun {
    type Error = Infallible;
    fn time_s(&self) -> f64 {
        self.engine.time()
    }
    fn set_state(&mut self, k: usize, state: &str) {
        let first = self.sights[k].first_slot;
        self.engine
            .set_slots(first, state.chars().map(SignalState::from_sumo_char));
    }
    fn step(&mut self) -> Result<NetStep, Infallible> {
        self.engine.step();
        let totals = self.engine.totals();
        let mut out = NetStep {
            time_s: self.engine.time(),
            departed: (totals.departed - self.last.0) as usize,
            arrived: (totals.arrived - self.last.1) as usize,
            teleports: self.engine.teleported_now().len(),
            tls: Vec::with_capacity(self.sights.len()),
        };
        self.last = (totals.departed, totals.arrived);
        let watched = self.watched.iter().filter(|&&w| w).count();
        if watched == 0 {
            return Ok(out);
        }
        let mut halting = 0.0;
        for k in 0..self.sights.len() {
            if !self.watched[k] {
                out.tls.push(TlsView::default());
                continue;
            }
            let v = self.view(k);
            halting += v.row_halting.iter().sum::<u32>() as f64;
            out.tls.push(v);
        }
        if out.time_s > self.warmup_end {
            self.queue_sum += halting / watched as f64;
            self.queue_steps += 1;
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vclight_core::layout::LayoutConfig;
    use vclight_core::program::program_at;

    fn spider() -> (Scenario, Vec<JunctionLayout>) {
        let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/spider/spider.sumocfg");
        let s = Scenario::load(&p).unwrap();
        let cfg = LayoutConfig::from_names(None, 300.0, false).unwrap();
        let l = JunctionLayout::all(&s.net, &cfg, &Default::default()).unwrap();
        (s, l)
    }

    /// Runs the programs for `secs` s and returns the trips and every view.
    fn run(
        s: &Scenario,
        l: &[JunctionLayout],
        seed: u64,
        secs: f64,
    ) -> (Vec<TripRecord>, Vec<NetStep>) {
        let mut r = NativeRun::start(s, l, (0.0, secs, 0.0), seed, SimConfig::default()).unwrap();
        let mut steps = Vec::new();
        while r.time_s() < secs {
            let t = r.time_s();
            for (k, x) in l.iter().enumerate() {
                r.set_state(k, program_at(&s.net.tls[x.tls.ix()], t).state);
            }
            steps.push(r.step().unwrap());
        }
        (r.records(), steps)
    }

    /// The same seed gives the same run bit for bit (trips and every traffic light's
    /// view); another seed another run. Vehicles are conserved: inserted = arrived +
    /// running, and what each step reports adds up to the engine's totals.
    #[test]
    fn same_seed_same_run_and_vehicles_conserved() {
        let (s, l) = spider();
        let (a, sa) = run(&s, &l, 7, 900.0);
        let (b, sb) = run(&s, &l, 7, 900.0);
        assert_eq!(a, b);
        assert_eq!(sa, sb);
        let (c, _) = run(&s, &l, 8, 900.0);
        assert_ne!(a, c);
        let inserted = a.iter().filter(|r| r.inserted_s.is_some()).count();
        let arrived = a.iter().filter(|r| r.arrived_s.is_some()).count();
        assert!(
            arrived > 100 && arrived < inserted,
            "{arrived} of {inserted}"
        );
        let departed: usize = sa.iter().map(|x| x.departed).sum();
        let arr: usize = sa.iter().map(|x| x.arrived).sum();
        assert_eq!((departed, arr), (inserted, arrived));
        // Every light sees its rows; some vehicle crosses each light's stop lines.
        assert!(sa.iter().all(|x| x.tls.len() == l.len()));
        for k in 0..l.len() {
            assert!(
                sa.iter().any(|x| !x.tls[k].crossed_waiting.is_empty()),
                "light {k}"
            );
            assert!(sa
                .iter()
                .any(|x| x.tls[k].rows.iter().any(|r| !r.is_empty())));
        }
    }

    /// A vType's lane-change eagerness must be a number ≥ 0; the error names the vType
    /// and the attribute.
    #[test]
    fn a_bad_lane_change_parameter_is_refused_naming_it() {
        let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/tjunction/tjunction.sumocfg");
        let mut s = Scenario::load(&p).unwrap();
        let cfg = LayoutConfig::from_names(None, 300.0, false).unwrap();
        let l = JunctionLayout::all(&s.net, &cfg, &Default::default()).unwrap();
        let id = s.vehicles[0].vtype.clone();
        let t = s.vtypes.get_mut(&id).unwrap();
        t.attrs.insert("lcSpeedGain".into(), "fast".into());
        let err = NativeRun::start(&s, &l, (0.0, 60.0, 0.0), 1, SimConfig::default())
            .err()
            .unwrap();
        assert!(
            err.contains(&format!("vType {id}")) && err.contains("lcSpeedGain=\"fast\""),
            "{err}"
        );
    }

    /// With internal junctions (`SimConfig::internal_junctions`) the T junction's
    /// permitted left turners enter on green and some stand inside the junction,
    /// before its internal junction, waiting for the opposing stream; without, none
    /// ever stands there (they wait at the stop line).
    #[test]
    fn left_turners_wait_inside_with_internal_junctions() {
        let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/tjunction/tjunction.sumocfg");
        let s = Scenario::load(&p).unwrap();
        let cfg = LayoutConfig::from_names(None, 300.0, false).unwrap();
        let l = JunctionLayout::all(&s.net, &cfg, &Default::default()).unwrap();
        let standing_inside = |inside: bool| {
            let sim_cfg = SimConfig {
                internal_junctions: inside,
                ..Default::default()
            };
            let mut r = NativeRun::start(&s, &l, (0.0, 1800.0, 0.0), 1, sim_cfg).unwrap();
            let net = r.engine().network().clone();
            let (link, at) = net
                .links
                .iter()
                .find_map(|k| k.cont.as_ref().map(|c| (k.via, c.at_m)))
                .unwrap();
            let mut n = 0;
            while r.time_s() < 1800.0 {
                let t = r.time_s();
                r.set_state(0, program_at(&s.net.tls[l[0].tls.ix()], t).state);
                r.step().unwrap();
                n += r
                    .engine()
                    .lane_vehicles(link)
                    .filter(|v| {
                        v.speed_mps < 0.1 && net.lanes[link as usize].length - v.to_end_m < at
                    })
                    .count();
            }
            n
        };
        assert!(standing_inside(true) > 20);
        assert_eq!(standing_inside(false), 0);
    }
}
