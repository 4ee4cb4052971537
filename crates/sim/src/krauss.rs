//! SUMO's Krauss car-following model (Euler update, 1 s steps), as pure functions.
//!
//! Transcribed from SPEC Appendix A and SUMO's `MSCFModel.cpp` /
//! `MSCFModel_Krauss.cpp` (read through the reference index, not copied):
//! - `brakeGap(v, b, τ)` with `k = floor(v / (b·dt))`: `dt·(k·v − b·dt·k(k+1)/2) + v·τ`;
//! - `maximumSafeStopSpeed(g)` with `g := gap − 0.001`, `B = b·dt`, `s = dt`:
//!   `n = floor(0.5 − (τ − 0.5·sqrt(s² + 4(s(2g/B − τ) + τ²)))/s)`,
//!   `h = 0.5·n(n−1)·B·s + n·B·τ`, `v = n·B + (g − h)/(n·s + τ)`;
//! - follow speed = stop speed for `gap + brakeGap(v_leader, max(b, b_leader), 0)`;
//! - dawdle: `r ~ U[0,1)`, `v' −= σ·v'·r` if `v' < a` else `v' −= σ·a·r`.

/// `floor` for `0 ≤ x < 2⁵²`: the baseline x86-64 target has no SSE4.1 `roundsd`, so
/// `f64::floor` is a library call, and `as i64` adds saturation checks. Adding and
/// subtracting 2⁵² rounds to an integer; one comparison turns that into floor.
#[inline]
fn floor_nonneg(x: f64) -> f64 {
    debug_assert!((0.0..4.0e15).contains(&x), "floor_nonneg({x})");
    const TWO52: f64 = 4_503_599_627_370_496.0;
    let r = (x + TWO52) - TWO52;
    if r > x {
        r - 1.0
    } else {
        r
    }
}

/// `min` and `max` without NaN handling (the models never produce NaN): plain
/// comparisons compile to one instruction where `f64::min` needs a NaN fix-up.
pub trait FastMinMax {
    /// The smaller of the two.
    fn mn(self, other: Self) -> Self;
    /// The larger of the two.
    fn mx(self, other: Self) -> Self;
}

impl FastMinMax for f64 {
    #[inline(always)]
    fn mn(self, other: f64) -> f64 {
        if other < self {
            other
        } else {
            self
        }
    }
    #[inline(always)]
    fn mx(self, other: f64) -> f64 {
        if other > self {
            other
        } else {
            self
        }
    }
}

/// SUMO's NUMERICAL_EPS.
pub const NUMERICAL_EPS: f64 = 0.001;

/// The car-following parameters of one vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Maximum acceleration (m/s²).
    pub accel: f64,
    /// Comfortable deceleration (m/s²).
    pub decel: f64,
    /// Emergency deceleration (m/s²).
    pub emergency_decel: f64,
    /// Reaction time τ (s).
    pub tau: f64,
    /// Driver imperfection σ.
    pub sigma: f64,
    /// Vehicle maximum speed (m/s).
    pub max_speed: f64,
}

/// Braking distance from speed `v` with deceleration `b` and headway `tau` (dt = 1).
#[inline]
pub fn brake_gap(v: f64, b: f64, tau: f64) -> f64 {
    if v <= 0.0 {
        return 0.0;
    }
    let k = floor_nonneg(v / b);
    (k * v - b * k * (k + 1.0) / 2.0) + v * tau
}

/// The highest speed from which a vehicle can still stop within `gap` (dt = 1).
#[inline]
pub fn max_safe_stop_speed(gap: f64, b: f64, tau: f64) -> f64 {
    let g = gap - NUMERICAL_EPS;
    if g < 0.0 {
        return 0.0;
    }
    let s = 1.0;
    let bb = b;
    let n = (0.5 - (tau - 0.5 * (s * s + 4.0 * (s * (2.0 * g / bb - tau) + tau * tau)).sqrt()) / s)
        .mx(0.0);
    let n = floor_nonneg(n);
    let h = 0.5 * n * (n - 1.0) * bb * s + n * bb * tau;
    let v = n * bb + (g - h) / (n * s + tau);
    v.mx(0.0)
}

/// SUMO's secure gap (`getSecureGap`): how far behind a leader at `v_leader` a vehicle
/// at `v` must be to stop behind it braking at `decel` after `tau`, the leader braking
/// at `b_leader`; what a lane change needs to the new leader and follower (each plus
/// the follower's minGap).
#[inline]
pub fn secure_gap(v: f64, decel: f64, tau: f64, v_leader: f64, b_leader: f64) -> f64 {
    (brake_gap(v, decel, tau) - brake_gap(v_leader, b_leader, 0.0)).mx(0.0)
}

/// The highest speed safe behind a leader at `gap` (back of leader minus minGap)
/// driving at `v_leader` with deceleration `b_leader`, with no emergency correction
/// and no cap by the vehicle's own acceleration (SUMO's `maximumSafeFollowSpeed` on
/// insertion): what a vehicle may insert at, and what the lane-change model expects
/// of a lane.
#[inline]
pub fn anticipated_follow_speed(p: &Params, gap: f64, v_leader: f64, b_leader: f64) -> f64 {
    max_safe_stop_speed(
        gap + brake_gap(v_leader, p.decel.mx(b_leader), 0.0),
        p.decel,
        p.tau,
    )
}

/// Speed to keep a safe distance to a leader at `gap` (back of leader minus minGap)
/// driving at `v_leader` with deceleration `b_leader`, capped at the next reachable
/// speed. Includes SUMO's emergency correction for gaps that need more than `decel`.
#[inline]
pub fn follow_speed(p: &Params, v: f64, gap: f64, v_leader: f64, b_leader: f64) -> f64 {
    let x = max_safe_stop_speed(
        gap + brake_gap(v_leader, p.decel.mx(b_leader), 0.0),
        p.decel,
        p.tau,
    );
    let x = if (v - x) > p.decel + NUMERICAL_EPS {
        // Emergency: decelerate just enough (×1.2), at least decel.
        let e = emergency_decel_needed(gap, v, v_leader, b_leader, p.emergency_decel) * 1.2;
        let safe = e.mx(p.decel).mn(v - x);
        (v - safe).mx(0.0)
    } else {
        x
    };
    x.mn(max_next_speed(p, v))
}

fn emergency_decel_needed(gap: f64, v: f64, v_leader: f64, b_leader: f64, emergency: f64) -> f64 {
    let b1 = 0.5 * v * v / (gap + 0.5 * v_leader * v_leader / b_leader).mx(1e-9);
    if b1 <= b_leader {
        return b1;
    }
    if gap <= 0.0 {
        emergency
    } else {
        0.5 * (v * v - v_leader * v_leader) / gap
    }
}

/// Speed to stop within `gap` (Krauss's stopSpeed uses the action step, 1 s, as
/// headway), capped at the next reachable speed.
#[inline]
pub fn stop_speed(p: &Params, v: f64, gap: f64) -> f64 {
    max_safe_stop_speed(gap, p.decel, 1.0).mn(max_next_speed(p, v))
}

/// `min(v + accel, max_speed)`.
#[inline]
pub fn max_next_speed(p: &Params, v: f64) -> f64 {
    (v + p.accel).mn(p.max_speed)
}

/// `max(v − decel, 0)`: the slowest speed reachable with comfortable braking.
#[inline]
pub fn min_next_speed(p: &Params, v: f64) -> f64 {
    (v - p.decel).mx(0.0)
}

/// The speed to have now so as to reach `target` after `dist` metres braking with
/// `decel` (SUMO's `freeSpeed`, Euler): anticipates a lower limit ahead.
#[inline]
pub fn free_speed(decel: f64, dist: f64, target: f64) -> f64 {
    let v = target;
    if dist < v {
        return target;
    }
    let b = decel;
    let y = ((((b + 2.0 * v).powi(2) + 8.0 * b * dist).sqrt() - b) * 0.5 - v) / b;
    let y = y.mx(0.0);
    let yf = floor_nonneg(y);
    let exact = (yf * yf + yf) * 0.5 * b + yf * v + if y > yf { v } else { 0.0 };
    ((dist - exact).mx(0.0) / (yf + 1.0)) + yf * decel + target
}

/// Final speed of a step: clamps the safe speed `v_pos` (already limited by the lane)
/// between what comfortable / emergency braking allow and what acceleration allows,
/// then dawdles with `r ∈ [0,1)`.
#[inline]
pub fn finalize(p: &Params, v: f64, v_pos: f64, r: f64) -> f64 {
    let v_min_emergency = (v - p.emergency_decel).mx(0.0);
    let v_min = min_next_speed(p, v).mn(v_pos.mx(v_min_emergency));
    // SUMO: min(max(laneMax, vPos), maxNext, vPos); v_pos already holds the lane limit.
    let v_max = max_next_speed(p, v).mn(v_pos);
    let v_max = v_max.mx(v_min);
    let d = dawdle(v_max, p.sigma, p.accel, r);
    d.mx(v_min)
}

/// Krauss dawdling: lowers `s` by a random share of `min(s, accel)`·σ.
#[inline]
pub fn dawdle(s: f64, sigma: f64, accel: f64, r: f64) -> f64 {
    let s = if s < accel {
        s - sigma * s * r
    } else {
        s - sigma * accel * r
    };
    s.mx(0.0)
}

/// SUMO's default passenger car without dawdling, for worked examples in tests.
#[cfg(test)]
pub(crate) fn car() -> Params {
    Params {
        accel: 2.6,
        decel: 4.5,
        emergency_decel: 9.0,
        tau: 1.0,
        sigma: 0.0,
        max_speed: 55.56,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitives_match_worked_values() {
        // brakeGap(13.89, 4.5, 0): k = 3, 3·13.89 − 4.5·3·4/2 = 41.67 − 27 = 14.67.
        assert!((brake_gap(13.89, 4.5, 0.0) - 14.67).abs() < 1e-9);
        assert!((brake_gap(13.89, 4.5, 1.0) - 28.56).abs() < 1e-9);
        // maximumSafeStopSpeed(10, 4.5, τ = 1): g = 9.999;
        // sqrt(1 + 4(2·9.999/4.5 − 1 + 1)) = sqrt(18.776) = 4.3332; n = floor(0.5 − (1 − 2.1666)) = 1;
        // h = 4.5; v = 4.5 + (9.999 − 4.5)/2 = 7.2495.
        assert!((max_safe_stop_speed(10.0, 4.5, 1.0) - 7.2495).abs() < 1e-4);
        assert_eq!(max_safe_stop_speed(0.0005, 4.5, 1.0), 0.0);
    }

    /// σ = 0, from rest on a 13.89 m/s lane: v = 2.6, 5.2, 7.8, 10.4, 13.0, 13.89, …
    /// (each step `min(v + 2.6, limit)`, nothing ahead).
    #[test]
    fn free_acceleration_sigma_zero() {
        let p = car();
        let mut v = 0.0;
        let mut seen = vec![];
        for _ in 0..7 {
            let v_pos = max_next_speed(&p, v).min(13.89);
            v = finalize(&p, v, v_pos, 0.7);
            seen.push(v);
        }
        let want = [2.6, 5.2, 7.8, 10.4, 13.0, 13.89, 13.89];
        for (g, w) in seen.iter().zip(want) {
            assert!((g - w).abs() < 1e-9, "{seen:?}");
        }
    }

    #[test]
    fn dawdle_bounds() {
        assert_eq!(dawdle(10.0, 0.5, 2.6, 0.0), 10.0);
        assert!((dawdle(10.0, 0.5, 2.6, 0.999_999) - (10.0 - 1.3)).abs() < 1e-5);
        assert!((dawdle(2.0, 0.5, 2.6, 0.5) - 1.5).abs() < 1e-12);
    }

    #[test]
    fn follower_never_closes_below_zero_gap_behind_stopped_leader() {
        // A car at 20 m/s, 60 m behind a stopped leader (gap after minGap): it must stop
        // with a non-negative gap.
        let p = car();
        let (mut v, mut gap) = (20.0, 60.0);
        for _ in 0..30 {
            let vs = follow_speed(&p, v, gap, 0.0, 4.5);
            v = finalize(&p, v, vs, 0.5);
            gap -= v;
            assert!(gap >= -1e-9, "gap {gap}");
        }
        assert!(v < 1e-9);
    }

    #[test]
    fn free_speed_anticipates_lower_limit() {
        // 50 m before a 6 m/s limit, braking at 4.5: allowed now > 6 but < 30.
        let v = free_speed(4.5, 50.0, 6.0);
        assert!(v > 6.0 && v < 30.0, "{v}");
        assert_eq!(free_speed(4.5, 3.0, 6.0), 6.0);
    }
}
