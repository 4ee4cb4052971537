//! Fuel consumption, HBEFA3 class `PC_G_EU4` as SUMO computes it (SPEC Appendix A):
//! `mg/s = max((c0 + cav1·a·v + cav2·a²·v + c1·v + c2·v² + c3·v³)/3.6, 0)` with
//! `(c0, cav1, cav2, c1, c2, c3) = (3014, 299.3, 0, −149, 9.014, 0)`, and 0 while
//! decelerating (HBEFA3 has no coasting model: any `a < 0` gives 0). Idle: 837.2 mg/s.
//! Petrol: 742 mg per mL.

const C: [f64; 6] = [3014.0, 299.3, 0.0, -149.0, 9.014, 0.0];

/// Density of petrol (mg/mL).
pub const PETROL_MG_PER_ML: f64 = 742.0;

/// Fuel rate (mg/s) at speed `v` (m/s) and acceleration `a` (m/s²).
#[inline]
pub fn fuel_mg_per_s(v: f64, a: f64) -> f64 {
    if a < 0.0 {
        return 0.0;
    }
    (polynomial(v, a) / 3.6).max(0.0)
}

/// HBEFA3's polynomial before the division by 3.6: both rates below evaluate it.
#[inline]
fn polynomial(v: f64, a: f64) -> f64 {
    C[0] + C[1] * a * v + C[2] * a * a * v + C[3] * v + C[4] * v * v + C[5] * v * v * v
}

/// Fuel (mL) used in a 1 s step ending at speed `v` with acceleration `a`: the
/// simulator's per-vehicle, per-step rate, so the two divisions are folded into one
/// multiplication by a constant (the result differs from `fuel_mg_per_s / 742` only in
/// the last bits).
#[inline]
pub fn fuel_ml_per_step(v: f64, a: f64) -> f64 {
    const ML_PER_UNIT: f64 = 1.0 / (3.6 * PETROL_MG_PER_ML);
    let val = polynomial(v, a);
    // 0 while decelerating, as a factor: whether a vehicle brakes is data the branch
    // predictor cannot guess.
    val.max(0.0) * ML_PER_UNIT * f64::from(u8::from(a >= 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_values() {
        // Idle: 3014 / 3.6 = 837.22 mg/s.
        assert!((fuel_mg_per_s(0.0, 0.0) - 837.222).abs() < 1e-3);
        // Cruise 13.89 m/s: (3014 − 149·13.89 + 9.014·13.89²)/3.6
        //   = (3014 − 2069.61 + 1739.10)/3.6 = 745.41 mg/s.
        assert!((fuel_mg_per_s(13.89, 0.0) - 745.41).abs() < 0.01);
        // Accelerating 2.6 at 5.2: (3014 + 299.3·2.6·5.2 − 149·5.2 + 9.014·27.04)/3.6
        //   = (3014 + 4046.54 − 774.8 + 243.74)/3.6 = 1813.74 mg/s.
        assert!((fuel_mg_per_s(5.2, 2.6) - 1813.74).abs() < 0.01);
        assert_eq!(fuel_mg_per_s(10.0, -0.1), 0.0);
        assert!((fuel_ml_per_step(0.0, 0.0) - 837.222 / 742.0).abs() < 1e-6);
    }
}
