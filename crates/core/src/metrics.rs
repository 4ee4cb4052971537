//! Node-9 performance metrics over a measurement window (SPEC §8), accumulated from
//! backend observations, with the field names users script against.

use crate::backend::Observation;
use serde::{Deserialize, Serialize};

/// The metrics of one run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Σ over steps of halting vehicles on the 16 incoming lanes (veh·s).
    pub cumulative_queue_veh_s: f64,
    /// Σ over steps of the waiting times of the vehicles on the incoming lanes (s).
    pub cumulative_waiting_s: f64,
    /// Mean waiting time on the approach of the vehicles that crossed the stop line (s).
    pub mean_waiting_per_vehicle_s: f64,
    /// Mean travel time of the trips completed in the window (s).
    pub mean_travel_time_s: f64,
    /// Vehicles that crossed node 9's stop line.
    pub throughput: f64,
    /// Fuel burnt on the incoming lanes (L).
    pub fuel_l: f64,
}

impl Metrics {
    /// The metric names, in CSV column order.
    pub const NAMES: [&'static str; 6] = [
        "cumulative_queue_veh_s",
        "cumulative_waiting_s",
        "mean_waiting_per_vehicle_s",
        "mean_travel_time_s",
        "throughput",
        "fuel_l",
    ];

    /// The values in [`Metrics::NAMES`] order.
    pub fn values(&self) -> [f64; 6] {
        [
            self.cumulative_queue_veh_s,
            self.cumulative_waiting_s,
            self.mean_waiting_per_vehicle_s,
            self.mean_travel_time_s,
            self.throughput,
            self.fuel_l,
        ]
    }
}

/// Accumulates [`Metrics`] over observations whose time lies after `from_s`.
#[derive(Debug, Clone, Default)]
pub struct MetricsAccumulator {
    from_s: f64,
    queue: f64,
    waiting: f64,
    crossed: u64,
    crossed_wait: f64,
    trips: u64,
    travel: f64,
    fuel_ml: f64,
    /// Trips completed anywhere, window or not (for summaries).
    pub all_arrived: u64,
    /// Σ travel time of all completed trips (s).
    pub all_travel_s: f64,
    /// Halting vehicles at node 9 in the last observation.
    pub last_queue: u32,
    /// Jam teleports anywhere, window or not.
    pub teleports: u64,
}

impl MetricsAccumulator {
    /// Measures from `from_s` on (the end of the warm-up).
    pub fn new(from_s: f64) -> Self {
        Self {
            from_s,
            ..Self::default()
        }
    }

    /// Adds one step's observation.
    pub fn observe(&mut self, o: &Observation) {
        for a in &o.arrived {
            self.all_arrived += 1;
            self.all_travel_s += a.arrived_s - a.inserted_s;
        }
        self.teleports += o.teleports as u64;
        let q: u32 = o.incoming_halting.iter().sum();
        self.last_queue = q;
        if o.time_s <= self.from_s {
            return;
        }
        self.queue += q as f64;
        for lane in &o.incoming {
            for v in lane {
                self.waiting += v.waiting_s;
                self.fuel_ml += v.fuel_ml;
            }
        }
        for c in &o.crossings {
            self.crossed += 1;
            self.crossed_wait += c.waiting_s;
        }
        for a in &o.arrived {
            self.trips += 1;
            self.travel += a.arrived_s - a.inserted_s;
        }
    }

    /// The metrics so far.
    pub fn metrics(&self) -> Metrics {
        Metrics {
            cumulative_queue_veh_s: self.queue,
            cumulative_waiting_s: self.waiting,
            mean_waiting_per_vehicle_s: if self.crossed > 0 {
                self.crossed_wait / self.crossed as f64
            } else {
                0.0
            },
            mean_travel_time_s: if self.trips > 0 {
                self.travel / self.trips as f64
            } else {
                0.0
            },
            throughput: self.crossed as f64,
            fuel_l: self.fuel_ml / 1000.0,
        }
    }
}
