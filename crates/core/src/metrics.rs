//! Node-9 performance metrics over a measurement window (SPEC §8), accumulated from
//! backend observations, with the field names users script against; and the same
//! per-junction metrics for any junction ([`JunctionAccumulator`], NETWORKS §4), which
//! node 9's are computed with.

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

/// SPEC §8's per-junction metrics, for any junction (NETWORKS §4).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct JunctionMetrics {
    /// Vehicles that crossed its stop lines.
    pub throughput: f64,
    /// Σ over steps of halting vehicles on its scoring lanes (veh·s).
    pub cumulative_queue_veh_s: f64,
    /// Σ over steps of the waiting times of the vehicles on its scoring lanes (s).
    pub cumulative_waiting_s: f64,
    /// Mean waiting time on the approach of the vehicles that crossed (s).
    pub mean_waiting_per_vehicle_s: f64,
}

/// Accumulates one junction's [`JunctionMetrics`] over 1-s steps.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct JunctionAccumulator {
    queue: f64,
    waiting: f64,
    crossed: u64,
    crossed_wait: f64,
}

impl JunctionAccumulator {
    /// Adds one step: `halting` vehicles on the scoring lanes, the waiting times of the
    /// vehicles there, and the waiting times (on the approach) of those that crossed a
    /// stop line during the step.
    pub fn observe(
        &mut self,
        halting: u32,
        waiting: impl IntoIterator<Item = f64>,
        crossed_waiting: impl IntoIterator<Item = f64>,
    ) {
        self.queue += halting as f64;
        for w in waiting {
            self.waiting += w;
        }
        for w in crossed_waiting {
            self.crossed += 1;
            self.crossed_wait += w;
        }
    }

    /// The metrics so far.
    pub fn metrics(&self) -> JunctionMetrics {
        JunctionMetrics {
            throughput: self.crossed as f64,
            cumulative_queue_veh_s: self.queue,
            cumulative_waiting_s: self.waiting,
            mean_waiting_per_vehicle_s: if self.crossed > 0 {
                self.crossed_wait / self.crossed as f64
            } else {
                0.0
            },
        }
    }
}

/// Accumulates [`Metrics`] over observations whose time lies after `from_s`.
#[derive(Debug, Clone, Default)]
pub struct MetricsAccumulator {
    from_s: f64,
    node9: JunctionAccumulator,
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
        self.node9.observe(
            q,
            o.incoming.iter().flatten().map(|v| v.waiting_s),
            o.crossings.iter().map(|c| c.waiting_s),
        );
        for v in o.incoming.iter().flatten() {
            self.fuel_ml += v.fuel_ml;
        }
        for a in &o.arrived {
            self.trips += 1;
            self.travel += a.arrived_s - a.inserted_s;
        }
    }

    /// The metrics so far.
    pub fn metrics(&self) -> Metrics {
        let j = self.node9.metrics();
        Metrics {
            cumulative_queue_veh_s: j.cumulative_queue_veh_s,
            cumulative_waiting_s: j.cumulative_waiting_s,
            mean_waiting_per_vehicle_s: j.mean_waiting_per_vehicle_s,
            mean_travel_time_s: if self.trips > 0 {
                self.travel / self.trips as f64
            } else {
                0.0
            },
            throughput: j.throughput,
            fuel_l: self.fuel_ml / 1000.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two steps by hand: 3 then 1 halting; waiting 1+2+3 then 4; one crossing after 5 s
    /// of waiting, then two after 1 and 3 s → queue 4 veh·s, waiting 10 s, throughput 3,
    /// mean waiting per vehicle (5 + 1 + 3) / 3 = 3 s.
    #[test]
    fn junction_metrics_by_hand() {
        let mut a = JunctionAccumulator::default();
        a.observe(3, [1.0, 2.0, 3.0], [5.0]);
        a.observe(1, [4.0], [1.0, 3.0]);
        assert_eq!(
            a.metrics(),
            JunctionMetrics {
                throughput: 3.0,
                cumulative_queue_veh_s: 4.0,
                cumulative_waiting_s: 10.0,
                mean_waiting_per_vehicle_s: 3.0,
            }
        );
        assert_eq!(
            JunctionAccumulator::default()
                .metrics()
                .mean_waiting_per_vehicle_s,
            0.0
        );
    }
}
