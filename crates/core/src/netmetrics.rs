//! The network metrics of a run (NETWORKS.md §4), one definition for both backends.
//!
//! Over every vehicle **scheduled** to depart in the measurement window
//! `[from, to)` (begin + warm-up to end):
//! - `mean_delay_s`: an inserted vehicle's time loss plus its departure delay (its time
//!   loss so far if still running at the end of the window); a vehicle never inserted
//!   counts `to − scheduled depart`;
//! - `mean_trip_time_s`, `mean_waiting_time_s` (SUMO's tripinfo `waitingTime`: seconds
//!   at ≤ 0.1 m/s) and `mean_time_loss_s`: over the vehicles that arrived;
//! - `mean_delay_arrived_s`: delay over the arrived ones only (RESCO's tables);
//! - `arrived`, `scheduled`, `never_inserted`, `teleports`.
//!
//! A backend reports one [`TripRecord`] per scheduled vehicle.

use serde::{Deserialize, Serialize};

/// What a backend knows of one scheduled vehicle at the end of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TripRecord {
    /// Vehicle id.
    pub id: String,
    /// Scheduled departure (s).
    pub scheduled_s: f64,
    /// Actual insertion (s), `None` if never inserted.
    pub inserted_s: Option<f64>,
    /// Arrival (s), `None` if still running (or never inserted).
    pub arrived_s: Option<f64>,
    /// Time lost to driving below the ideal speed so far (s; SUMO's `timeLoss`).
    pub time_loss_s: f64,
    /// Seconds at ≤ 0.1 m/s so far (SUMO's `waitingTime`).
    pub waiting_s: f64,
}

/// The network metrics of NETWORKS §4.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct NetworkMetrics {
    /// Mean delay over the vehicles scheduled in the window (s).
    pub mean_delay_s: f64,
    /// Mean trip time of the arrived ones (s).
    pub mean_trip_time_s: f64,
    /// Mean waiting time of the arrived ones (s).
    pub mean_waiting_time_s: f64,
    /// Mean time loss of the arrived ones (s).
    pub mean_time_loss_s: f64,
    /// Mean delay of the arrived ones only (s).
    pub mean_delay_arrived_s: f64,
    /// Vehicles scheduled in the window.
    pub scheduled: f64,
    /// Of them, arrived.
    pub arrived: f64,
    /// Of them, never inserted.
    pub never_inserted: f64,
    /// Jam teleports during the run.
    pub teleports: f64,
}

impl NetworkMetrics {
    /// From the records of a run measured over `[from_s, to_s)`.
    pub fn of(records: &[TripRecord], from_s: f64, to_s: f64, teleports: u64) -> Self {
        let mut m = NetworkMetrics {
            teleports: teleports as f64,
            ..Default::default()
        };
        let (mut delay, mut arr_delay, mut trip, mut wait, mut loss) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for r in records
            .iter()
            .filter(|r| r.scheduled_s >= from_s && r.scheduled_s < to_s)
        {
            m.scheduled += 1.0;
            match r.inserted_s {
                None => {
                    m.never_inserted += 1.0;
                    delay += to_s - r.scheduled_s;
                }
                Some(ins) => {
                    let d = r.time_loss_s + (ins - r.scheduled_s).max(0.0);
                    delay += d;
                    if let Some(a) = r.arrived_s {
                        m.arrived += 1.0;
                        arr_delay += d;
                        trip += a - ins;
                        wait += r.waiting_s;
                        loss += r.time_loss_s;
                    }
                }
            }
        }
        let per = |x: f64, n: f64| if n > 0.0 { x / n } else { 0.0 };
        m.mean_delay_s = per(delay, m.scheduled);
        m.mean_delay_arrived_s = per(arr_delay, m.arrived);
        m.mean_trip_time_s = per(trip, m.arrived);
        m.mean_waiting_time_s = per(wait, m.arrived);
        m.mean_time_loss_s = per(loss, m.arrived);
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(
        id: &str,
        s: f64,
        ins: Option<f64>,
        arr: Option<f64>,
        loss: f64,
        wait: f64,
    ) -> TripRecord {
        TripRecord {
            id: id.into(),
            scheduled_s: s,
            inserted_s: ins,
            arrived_s: arr,
            time_loss_s: loss,
            waiting_s: wait,
        }
    }

    /// Window [100, 1000). By hand: `a` before the window is left out; `b` arrived,
    /// delay 20 + (112 − 110) = 22; `c` still running, delay 50 + 0 = 50; `d` never
    /// inserted, delay 1000 − 900 = 100 → mean delay (22 + 50 + 100) / 3 = 57.33…;
    /// arrived only: b's 22, trip 300 − 112 = 188, waiting 7, time loss 20.
    #[test]
    fn metrics_by_hand() {
        let r = [
            rec("a", 50.0, Some(50.0), Some(200.0), 5.0, 1.0),
            rec("b", 110.0, Some(112.0), Some(300.0), 20.0, 7.0),
            rec("c", 500.0, Some(500.0), None, 50.0, 30.0),
            rec("d", 900.0, None, None, 0.0, 0.0),
            rec("e", 1000.0, None, None, 0.0, 0.0),
        ];
        let m = NetworkMetrics::of(&r, 100.0, 1000.0, 2);
        assert_eq!(
            (m.scheduled, m.arrived, m.never_inserted, m.teleports),
            (3.0, 1.0, 1.0, 2.0)
        );
        assert!((m.mean_delay_s - 172.0 / 3.0).abs() < 1e-12);
        assert_eq!(m.mean_delay_arrived_s, 22.0);
        assert_eq!(m.mean_trip_time_s, 188.0);
        assert_eq!(m.mean_waiting_time_s, 7.0);
        assert_eq!(m.mean_time_loss_s, 20.0);
        assert_eq!(
            NetworkMetrics::of(&[], 0.0, 1.0, 0),
            NetworkMetrics::default()
        );
    }
}
