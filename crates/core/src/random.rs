//! Random draws shared by the simulator and the environment.

use rand::Rng;

/// A standard normal draw (Box–Muller; one of the pair is used, for a simple stream):
/// two uniform draws from `rng`, `u1` in (0, 1] and `u2` in [0, 1).
pub fn standard_normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}
