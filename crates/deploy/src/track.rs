//! The timing every served intersection keeps, whatever names its signals (the
//! testbed's 12 movements or a site's links): when its running sequence started and
//! ends, when the green at its end started, the last frame's time, and whether a
//! restart is pending — the hold / restart / watchdog rules of [`crate::decider`]'s
//! module doc, written once for both kinds of intersection.

use crate::decider::DeployConfig;
use std::time::Instant;

/// Durations below this are rounding slivers (s).
const SLIVER_S: f64 = 1e-6;

/// One intersection's clock.
#[derive(Debug, Clone)]
pub(crate) struct Track {
    /// When the running sequence (the last plan answered with mode `model` or
    /// `fallback`) started (sensor time).
    pub plan_start_s: f64,
    /// Its length (s).
    pub plan_duration_s: f64,
    /// When the green at its end started (sensor time).
    pub green_start_s: f64,
    /// The last frame's time (sensor time).
    pub last_time_s: f64,
    /// A restart happened: the next decision is the fallback's.
    pub restart_pending: bool,
    /// Whether the last decision was a fallback.
    pub in_fallback: bool,
    /// When the last frame arrived (wall clock).
    pub last_seen: Instant,
}

/// What a frame calls for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Due {
    /// The running sequence has not ended: answer what is left of it, from `skip_s`
    /// into it, `remaining_s` long.
    Hold {
        /// Seconds of the running sequence already shown.
        skip_s: f64,
        /// Seconds left of it.
        remaining_s: f64,
    },
    /// A new decision, the running green having lasted `green_elapsed_s`.
    Decide {
        /// Seconds the green at the sequence's end has been shown.
        green_elapsed_s: f64,
    },
}

impl Track {
    /// The clock of an intersection first seen at `t` (start-up: nothing running).
    pub fn new(t: f64, now: Instant) -> Self {
        Self {
            plan_start_s: t,
            plan_duration_s: 0.0,
            green_start_s: t,
            last_time_s: t,
            restart_pending: false,
            in_fallback: false,
            last_seen: now,
        }
    }

    fn plan_end_s(&self) -> f64 {
        self.plan_start_s + self.plan_duration_s
    }

    /// Reads a frame of intersection `id` at sensor time `time_s`, arrived at `now`:
    /// a clock gone back beyond the tolerance, or a silence beyond the watchdog, is a
    /// restart (logged; the `bool` says so); a clock gone back within the tolerance
    /// reads as the last frame's time. Returns the time the frame counts at and what
    /// it calls for.
    pub fn arrive(
        &mut self,
        id: &str,
        time_s: f64,
        now: Instant,
        cfg: &DeployConfig,
    ) -> (f64, Due, bool) {
        let mut t = time_s;
        let mut restarted = false;
        if t < self.last_time_s - cfg.clock_tolerance_s {
            tracing::warn!(
                "intersection {id}: sensor clock went back ({t} s after {} s): restart, fixed-time fallback through yellow",
                self.last_time_s
            );
            restarted = true;
            // The running sequence is taken as run to its end; the green it ended on
            // counts only the seconds known to have passed (never cut short).
            let known_green = (self.last_time_s - self.green_start_s).max(0.0);
            self.plan_start_s = t - self.plan_duration_s;
            self.green_start_s = t - known_green;
            self.restart_pending = true;
        } else if t < self.last_time_s {
            t = self.last_time_s;
        } else if t - self.last_time_s > cfg.watchdog_s {
            tracing::warn!(
                "intersection {id}: no frame for {:.0} s (watchdog {} s): restart, fixed-time fallback through yellow",
                t - self.last_time_s,
                cfg.watchdog_s
            );
            restarted = true;
            self.restart_pending = true;
        }
        self.last_time_s = t;
        self.last_seen = now;
        let due = if t < self.plan_end_s() - SLIVER_S {
            Due::Hold {
                skip_s: t - self.plan_start_s,
                remaining_s: self.plan_end_s() - t,
            }
        } else {
            Due::Decide {
                green_elapsed_s: (t - self.green_start_s).max(0.0),
            }
        };
        (t, due, restarted)
    }

    /// Records a new sequence planned at `t`, `duration_s` long and ending with a
    /// green of `green_s`; `new_green` says whether that green is a new one (a switch,
    /// or the first plan) rather than an extension of the running one.
    pub fn commit(
        &mut self,
        t: f64,
        duration_s: f64,
        green_s: f64,
        new_green: bool,
        fallback: bool,
    ) {
        if new_green {
            self.green_start_s = t + duration_s - green_s;
        }
        self.restart_pending = false;
        self.in_fallback = fallback;
        self.plan_start_s = t;
        self.plan_duration_s = duration_s;
    }
}
