//! The classical controllers' settings as configuration: actuated control's and SOTL's
//! (Webster's and max-pressure's are [`WebsterConfig`] and [`MaxPressure`]), and all
//! of them together ([`ClassicalConfig`]) with the values tuned under the comparison
//! guard.

use super::{MaxPressure, WebsterConfig};
use serde::{Deserialize, Serialize};

/// Actuated control's settings (SPEC §8's in [`Default`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActuatedConfig {
    /// Start-up lost time (s).
    pub startup_s: f64,
    /// Saturation headway (s per queued vehicle).
    pub headway_s: f64,
    /// Shortest green (s).
    pub min_green_s: f64,
    /// Longest green (s).
    pub max_green_s: f64,
}

impl Default for ActuatedConfig {
    fn default() -> Self {
        Self {
            startup_s: 2.0,
            headway_s: 2.0,
            min_green_s: 10.0,
            max_green_s: 60.0,
        }
    }
}

/// SOTL's settings (SPEC §8's in [`Default`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SotlConfig {
    /// Demand threshold on red, θ (veh·s).
    pub theta: f64,
    /// Platoon size that holds the green, μ.
    pub mu: u32,
    /// Distance within which approaching vehicles count, ω (m).
    pub omega_m: f64,
    /// Minimum green (s).
    pub min_green_s: f64,
}

impl Default for SotlConfig {
    fn default() -> Self {
        Self {
            theta: 50.0,
            mu: 3,
            omega_m: 25.0,
            min_green_s: 10.0,
        }
    }
}

/// The settings of every classical controller with settings, together.
///
/// [`Default`] is SPEC §8's (the paper setup; what the paper's experiments and the
/// default guard use); [`ClassicalConfig::tuned`] is the result of the search under
/// the comparison guard (`docs/classical-tuning.md`), and
/// [`ClassicalConfig::for_guard`] picks it whenever controllers run under that guard,
/// so a learned controller is compared with the best version of each.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClassicalConfig {
    /// Webster's timing.
    pub webster: WebsterConfig,
    /// Actuated control.
    pub actuated: ActuatedConfig,
    /// Max-pressure.
    pub max_pressure: MaxPressure,
    /// SOTL.
    pub sotl: SotlConfig,
}

impl ClassicalConfig {
    /// The values tuned under [`crate::guard::GuardConfig::comparison`] on training
    /// seeds (`vclight tune`, `docs/classical-tuning.md`).
    pub fn tuned() -> Self {
        Self {
            // Webster: the cycle never reached 60 s on the testbed, so the maximum did
            // not matter; 35 s minimum, 5 s lost per stage (docs/classical-tuning.md,
            // re-tuned on the testbed through the import).
            webster: WebsterConfig {
                min_cycle_s: 35.0,
                lost_s_per_stage: 5.0,
                ..WebsterConfig::default()
            },
            // Actuated: greens from the guard's 5 s minimum, 2.5 s per queued vehicle
            // (the maximum, 30–60 s, never bound).
            actuated: ActuatedConfig {
                startup_s: 2.0,
                headway_s: 2.5,
                min_green_s: 5.0,
                max_green_s: 60.0,
            },
            // Max-pressure: decide every 5 s, a new phase green for 5 s.
            max_pressure: MaxPressure {
                interval_s: 5.0,
                min_green_s: 5.0,
            },
            // SOTL: θ = 25 veh·s, no platoon hold (μ = 1: ω then has no effect).
            sotl: SotlConfig {
                theta: 25.0,
                mu: 1,
                omega_m: 25.0,
                min_green_s: 10.0,
            },
        }
    }

    /// The settings for controllers running under `guard`: [`ClassicalConfig::tuned`]
    /// under the comparison guard, SPEC §8's under any other (the paper setup).
    pub fn for_guard(guard: &crate::guard::GuardConfig) -> Self {
        if *guard == crate::guard::GuardConfig::comparison() {
            Self::tuned()
        } else {
            Self::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::view;
    use super::super::*;

    /// Under the comparison guard the controllers take the tuned settings, under any
    /// other SPEC §8's; the settings reach the controllers `by_name_with` builds.
    #[test]
    fn tuned_settings_under_the_comparison_guard_only() {
        use crate::guard::GuardConfig;
        assert_eq!(
            ClassicalConfig::for_guard(&GuardConfig::comparison()),
            ClassicalConfig::tuned()
        );
        assert_eq!(
            ClassicalConfig::for_guard(&GuardConfig::default()),
            ClassicalConfig::default()
        );
        assert_ne!(ClassicalConfig::tuned(), ClassicalConfig::default());
        let c = ClassicalConfig {
            actuated: ActuatedConfig {
                min_green_s: 7.0,
                ..ActuatedConfig::default()
            },
            ..ClassicalConfig::default()
        };
        let mut a = by_name_with("actuated", None, &c).unwrap();
        assert_eq!(a.decide(&view()).green_s, 7.0);
        let f = [100.0; 12];
        let wc = WebsterConfig {
            min_cycle_s: 96.0,
            ..WebsterConfig::default()
        };
        let c = ClassicalConfig {
            webster: wc,
            ..ClassicalConfig::default()
        };
        let mut w = by_name_with("webster", Some(&f), &c).unwrap();
        // Y is small: the cycle is the minimum, 96 s, not the 40 s default's.
        let (cycle, greens) = webster_timing(&f, &wc);
        assert_eq!(cycle, 96.0);
        assert_eq!(w.decide(&view()).green_s, greens[0]);
        assert!(greens[0] > webster_timing(&f, &WebsterConfig::default()).1[0]);
    }
}
