//! Demand: the paper's random-walk trajectories (Algorithm 3) and demand sampling
//! (SPEC §6), seeded and deterministic.
//!
//! A trip starts at its source (a boundary node), moves to the only neighbour, then
//! repeatedly to a uniformly drawn neighbour other than the node just left (no U-turns),
//! and ends at the first sink it reaches (sinks are dead ends) once it has visited at
//! least two nodes besides the source. A walk longer than `max_route_nodes` is redrawn.
//! Per source, the trip count is `round(U[0.8, 1.2] · Q/4 · duration/3600)`; departure
//! times are uniform over `[0, duration)` (rounded to 0.01 s so that the SUMO export
//! round-trips exactly); each trip is heavy with probability `heavy_share`.

use crate::testbed::{NodeId, Testbed, BOUNDARY_NODES, CONTROLLED_NODE};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use thiserror::Error;

/// A demand configuration that cannot be generated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DemandError {
    /// A field is out of its domain.
    #[error("demand: {field} must be {expect}, got {}", crate::Num(*.value))]
    BadConfig {
        /// Field.
        field: &'static str,
        /// What it must be.
        expect: &'static str,
        /// What it is.
        value: f64,
    },
    /// No walk within the cap was found after many draws.
    #[error("demand: no route of at most {cap} nodes found from node {from} after {tries} draws")]
    NoRoute {
        /// Source node.
        from: u8,
        /// The cap.
        cap: usize,
        /// Draws made.
        tries: usize,
    },
}

/// The largest total demand accepted (veh/h): the testbed's four entries carry a few
/// thousand vehicles per hour, so this is several times their capacity (the paper's
/// grid stops at 3000) and keeps a generated demand within memory.
pub const MAX_FLOW_VEH_H: f64 = 20_000.0;

/// The longest demand horizon, and simulated time, accepted (s): 7 days.
pub const MAX_DURATION_S: f64 = 7.0 * 24.0 * 3600.0;

/// Vehicle class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VehicleClass {
    /// Passenger car.
    Car,
    /// Bus or truck.
    Heavy,
}

/// Car-following and size parameters of a vehicle type (SUMO's names in comments).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VehicleType {
    /// SUMO type id.
    pub id: &'static str,
    /// `length` (m).
    pub length_m: f64,
    /// `accel` (m/s²).
    pub accel: f64,
    /// `decel` (m/s²).
    pub decel: f64,
    /// `emergencyDecel` (m/s²).
    pub emergency_decel: f64,
    /// `maxSpeed` (m/s).
    pub max_speed: f64,
    /// `sigma`, the Krauss driver imperfection.
    pub sigma: f64,
    /// `tau`, the reaction time (s).
    pub tau: f64,
    /// `minGap` (m).
    pub min_gap: f64,
    /// `speedDev`, standard deviation of the per-vehicle speed factor.
    pub speed_dev: f64,
}

impl VehicleClass {
    /// The type parameters of SPEC §6.
    pub fn params(self) -> VehicleType {
        match self {
            VehicleClass::Car => VehicleType {
                id: "car",
                length_m: 5.0,
                accel: 2.6,
                decel: 4.5,
                emergency_decel: 9.0,
                max_speed: 55.56,
                sigma: 0.5,
                tau: 1.0,
                min_gap: 2.5,
                speed_dev: 0.1,
            },
            VehicleClass::Heavy => VehicleType {
                id: "heavy",
                length_m: 12.0,
                accel: 1.3,
                decel: 4.0,
                emergency_decel: 7.0,
                max_speed: 25.0,
                sigma: 0.5,
                tau: 1.0,
                min_gap: 2.5,
                speed_dev: 0.1,
            },
        }
    }
}

/// One vehicle's trip.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trip {
    /// Index in departure order.
    pub id: u32,
    /// Desired departure time (s).
    pub depart_s: f64,
    /// Vehicle class.
    pub class: VehicleClass,
    /// Nodes visited, source first, sink last.
    pub route: Vec<NodeId>,
}

impl Trip {
    /// Whether the route passes through node 9.
    pub fn crosses_node9(&self) -> bool {
        self.route.contains(&CONTROLLED_NODE)
    }
}

/// How much demand to generate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DemandConfig {
    /// Total flow `Q` over all sources (veh/h).
    pub flow_veh_h: f64,
    /// Horizon the departures span (s).
    pub duration_s: f64,
    /// Probability that a trip is heavy.
    pub heavy_share: f64,
    /// Lower factor of the per-source spread (0.8).
    pub spread_low: f64,
    /// Upper factor of the per-source spread (1.2).
    pub spread_high: f64,
    /// Longest route in nodes; longer walks are redrawn.
    pub max_route_nodes: usize,
}

impl Default for DemandConfig {
    fn default() -> Self {
        Self {
            flow_veh_h: 2000.0,
            duration_s: 3600.0,
            heavy_share: 0.1,
            spread_low: 0.8,
            spread_high: 1.2,
            max_route_nodes: 20,
        }
    }
}

impl DemandConfig {
    /// Checks every field's domain.
    pub fn validate(&self) -> Result<(), DemandError> {
        let bad = |field, expect, value| {
            Err(DemandError::BadConfig {
                field,
                expect,
                value,
            })
        };
        if !(self.flow_veh_h.is_finite() && (0.0..=MAX_FLOW_VEH_H).contains(&self.flow_veh_h)) {
            return bad(
                "flow_veh_h",
                "within [0, 20000] veh/h (several times what the testbed's entries can carry)",
                self.flow_veh_h,
            );
        }
        if !(self.duration_s.is_finite()
            && self.duration_s > 0.0
            && self.duration_s <= MAX_DURATION_S)
        {
            return bad(
                "duration_s",
                "positive and at most 604800 s (7 days)",
                self.duration_s,
            );
        }
        if !(0.0..=1.0).contains(&self.heavy_share) {
            return bad("heavy_share", "within [0, 1]", self.heavy_share);
        }
        if !(self.spread_low.is_finite()
            && self.spread_low >= 0.0
            && self.spread_high >= self.spread_low
            && self.spread_high.is_finite())
        {
            return bad(
                "spread_low/spread_high",
                "finite with 0 <= low <= high",
                self.spread_low,
            );
        }
        if self.max_route_nodes < 4 {
            return bad("max_route_nodes", "at least 4", self.max_route_nodes as f64);
        }
        Ok(())
    }

    /// The paper's training demand: `Q = 400·U{3..6}` veh/h and a heavy share drawn from
    /// `U[0, 0.2]`, over `duration_s`.
    pub fn sample_training(rng: &mut impl Rng, duration_s: f64) -> Self {
        let q = 400.0 * rng.random_range(3..=6) as f64;
        Self {
            flow_veh_h: q,
            duration_s,
            heavy_share: rng.random_range(0.0..0.2),
            ..Self::default()
        }
    }
}

/// Generated demand.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Demand {
    /// What it was generated from.
    pub config: DemandConfig,
    /// The seed.
    pub seed: u64,
    /// Trips sorted by departure time, ids in that order.
    pub trips: Vec<Trip>,
}

impl Demand {
    /// The demand as `vclight demand --json` prints it: its configuration, seed,
    /// summary, and every trip (id, departure, class, route as node numbers).
    pub fn to_json(&self) -> serde_json::Value {
        let trips: Vec<serde_json::Value> = self
            .trips
            .iter()
            .map(|t| {
                serde_json::json!({
                    "id": t.id,
                    "depart_s": t.depart_s,
                    "class": t.class,
                    "route": t.route.iter().map(|n| n.0).collect::<Vec<_>>(),
                })
            })
            .collect();
        serde_json::json!({
            "config": self.config,
            "seed": self.seed,
            "summary": self.summary(),
            "trips": trips,
        })
    }
}

/// Draws one random walk from `source`; `None` when it exceeds the cap.
fn walk(tb: &Testbed, source: NodeId, cap: usize, rng: &mut impl Rng) -> Option<Vec<NodeId>> {
    let mut route = vec![source];
    let mut prev = source;
    let mut cur = *tb
        .neighbours(source)
        .first()
        .expect("source has a neighbour");
    route.push(cur);
    loop {
        if route.len() > cap {
            return None;
        }
        if tb.is_boundary(cur) && route.len() >= 4 {
            // Reached a sink after at least two nodes besides the source.
            return Some(route);
        }
        let options: Vec<NodeId> = tb
            .neighbours(cur)
            .into_iter()
            .filter(|&n| n != prev)
            .collect();
        if options.is_empty() {
            return None; // a dead end too early; cannot happen on the testbed
        }
        let next = options[rng.random_range(0..options.len())];
        prev = cur;
        cur = next;
        route.push(cur);
    }
}

/// Generates demand on `tb` from `cfg` with `seed`.
pub fn generate(tb: &Testbed, cfg: &DemandConfig, seed: u64) -> Result<Demand, DemandError> {
    cfg.validate()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let per_source = cfg.flow_veh_h / BOUNDARY_NODES.len() as f64 * cfg.duration_s / 3600.0;
    let mut trips = Vec::new();
    for &src in &BOUNDARY_NODES {
        let factor = if cfg.spread_high > cfg.spread_low {
            rng.random_range(cfg.spread_low..cfg.spread_high)
        } else {
            cfg.spread_low
        };
        let count = (factor * per_source).round() as usize;
        for _ in 0..count {
            let depart = (rng.random_range(0.0..cfg.duration_s) * 100.0).floor() / 100.0;
            let class = if rng.random_bool(cfg.heavy_share) {
                VehicleClass::Heavy
            } else {
                VehicleClass::Car
            };
            const TRIES: usize = 10_000;
            let route = (0..TRIES)
                .find_map(|_| walk(tb, src, cfg.max_route_nodes, &mut rng))
                .ok_or(DemandError::NoRoute {
                    from: src.0,
                    cap: cfg.max_route_nodes,
                    tries: TRIES,
                })?;
            trips.push(Trip {
                id: 0,
                depart_s: depart,
                class,
                route,
            });
        }
    }
    // Stable: equal departure times keep source order.
    trips.sort_by(|a, b| a.depart_s.total_cmp(&b.depart_s));
    for (i, t) in trips.iter_mut().enumerate() {
        t.id = i as u32;
    }
    Ok(Demand {
        config: *cfg,
        seed,
        trips,
    })
}

/// Counts that describe a demand at a glance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DemandSummary {
    /// Number of trips.
    pub trips: usize,
    /// Trips per source node.
    pub per_source: BTreeMap<u8, usize>,
    /// Trips per sink node.
    pub per_sink: BTreeMap<u8, usize>,
    /// Route length in nodes → trips.
    pub route_nodes_histogram: BTreeMap<usize, usize>,
    /// Share of trips whose route passes node 9.
    pub share_through_node9: f64,
    /// Share of heavy vehicles.
    pub heavy_share: f64,
}

impl Demand {
    /// Summary counts.
    pub fn summary(&self) -> DemandSummary {
        let mut per_source = BTreeMap::new();
        let mut per_sink = BTreeMap::new();
        let mut hist = BTreeMap::new();
        let mut through = 0usize;
        let mut heavy = 0usize;
        for t in &self.trips {
            *per_source.entry(t.route[0].0).or_insert(0) += 1;
            *per_sink
                .entry(t.route.last().expect("non-empty route").0)
                .or_insert(0) += 1;
            *hist.entry(t.route.len()).or_insert(0) += 1;
            through += usize::from(t.crosses_node9());
            heavy += usize::from(t.class == VehicleClass::Heavy);
        }
        let n = self.trips.len().max(1) as f64;
        DemandSummary {
            trips: self.trips.len(),
            per_source,
            per_sink,
            route_nodes_histogram: hist,
            share_through_node9: through as f64 / n,
            heavy_share: heavy as f64 / n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn absurd_flows_and_durations_are_refused_up_front() {
        let tb = Testbed::paper();
        for (flow, duration) in [(1e12, 3600.0), (2000.0, 1e8), (20_001.0, 3600.0)] {
            let cfg = DemandConfig {
                flow_veh_h: flow,
                duration_s: duration,
                ..Default::default()
            };
            let e = generate(&tb, &cfg, 1).unwrap_err().to_string();
            assert!(e.len() < 200 && !e.contains("000000000000"), "{e}");
        }
        let ok = DemandConfig {
            flow_veh_h: MAX_FLOW_VEH_H,
            duration_s: 60.0,
            ..Default::default()
        };
        assert!(ok.validate().is_ok());
    }

    #[test]
    fn routes_are_valid_walks() {
        let tb = Testbed::paper();
        let d = generate(&tb, &DemandConfig::default(), 7).unwrap();
        assert!(!d.trips.is_empty());
        for t in &d.trips {
            let r = &t.route;
            assert!(tb.is_boundary(r[0]) && tb.is_boundary(*r.last().unwrap()));
            // At least two nodes besides the source, within the cap.
            assert!(r.len() >= 4 && r.len() <= 20, "{r:?}");
            // Consecutive nodes adjacent; never straight back.
            assert!(tb.route_edges(r).is_some());
            for w in r.windows(3) {
                assert_ne!(w[0], w[2], "U-turn in {r:?}");
            }
            // Only the ends are boundary nodes: the walk stops at the first sink.
            assert!(r[1..r.len() - 1].iter().all(|&n| !tb.is_boundary(n)));
            assert!(t.depart_s >= 0.0 && t.depart_s < 3600.0);
        }
        assert!(d.trips.windows(2).all(|w| w[0].depart_s <= w[1].depart_s));
    }

    #[test]
    fn per_source_counts_within_spread() {
        let tb = Testbed::paper();
        for seed in 0..20 {
            let cfg = DemandConfig {
                flow_veh_h: 1600.0,
                duration_s: 1800.0,
                ..Default::default()
            };
            let s = generate(&tb, &cfg, seed).unwrap().summary();
            // Q/4 · 0.5 h = 200 per source, spread [160, 240].
            for (&src, &n) in &s.per_source {
                assert!((160..=240).contains(&n), "seed {seed} source {src}: {n}");
            }
            assert_eq!(s.per_source.len(), 4);
        }
    }

    #[test]
    fn same_seed_same_trips_different_seed_differs() {
        let tb = Testbed::paper();
        let cfg = DemandConfig::default();
        let a = generate(&tb, &cfg, 42).unwrap();
        let b = generate(&tb, &cfg, 42).unwrap();
        let c = generate(&tb, &cfg, 43).unwrap();
        assert_eq!(a, b);
        assert_ne!(a.trips, c.trips);
    }

    #[test]
    fn heavy_share_and_bad_config() {
        let tb = Testbed::paper();
        let cfg = DemandConfig {
            heavy_share: 0.0,
            ..Default::default()
        };
        assert!(generate(&tb, &cfg, 1)
            .unwrap()
            .trips
            .iter()
            .all(|t| t.class == VehicleClass::Car));
        let s = generate(
            &tb,
            &DemandConfig {
                heavy_share: 0.5,
                flow_veh_h: 4000.0,
                ..Default::default()
            },
            1,
        )
        .unwrap()
        .summary();
        assert!((s.heavy_share - 0.5).abs() < 0.05, "{}", s.heavy_share);
        assert!(generate(
            &tb,
            &DemandConfig {
                flow_veh_h: -1.0,
                ..Default::default()
            },
            0
        )
        .is_err());
        assert!(generate(
            &tb,
            &DemandConfig {
                duration_s: 0.0,
                ..Default::default()
            },
            0
        )
        .is_err());
        assert!(generate(
            &tb,
            &DemandConfig {
                heavy_share: 1.5,
                ..Default::default()
            },
            0
        )
        .is_err());
    }

    #[test]
    fn training_flows_are_multiples_of_400() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..100 {
            let c = DemandConfig::sample_training(&mut rng, 3600.0);
            assert!([1200.0, 1600.0, 2000.0, 2400.0].contains(&c.flow_veh_h));
            assert!((0.0..0.2).contains(&c.heavy_share));
        }
    }
}
