//! The paper's weighted reward (§2.4, SPEC §5):
//!
//! `r = −0.7·min(W/200, 1) + 0.2·min(V/20, 1) − 0.1·min(F/100, 1)`
//!
//! over all 16 incoming lanes of the studied junction, full length, at the end of each
//! decision interval: `W` the mean waiting time of the vehicles there (s, vclight's own
//! unbounded count), `V` their mean speed (m/s; the speed term is 1 when no vehicle is
//! present), `F` the mean fuel consumed per vehicle there during the interval (mL).
//! The paper's prose gives other normalisers (15 m/s, 50 mL) than its equation; the
//! equation's are the default, and all six constants are configuration.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A reward configuration that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("reward: {field} must be {expect}, got {value}")]
pub struct RewardConfigError {
    /// Field name.
    pub field: &'static str,
    /// What it must be.
    pub expect: &'static str,
    /// What it is.
    pub value: f64,
}

/// The six constants of the reward.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RewardConfig {
    /// Weight of the waiting penalty (0.7).
    pub waiting_weight: f64,
    /// Normaliser of the mean waiting time (200 s).
    pub waiting_norm_s: f64,
    /// Weight of the speed reward (0.2).
    pub speed_weight: f64,
    /// Normaliser of the mean speed (20 m/s).
    pub speed_norm_mps: f64,
    /// Weight of the fuel penalty (0.1).
    pub fuel_weight: f64,
    /// Normaliser of the mean fuel per vehicle (100 mL).
    pub fuel_norm_ml: f64,
}

impl Default for RewardConfig {
    fn default() -> Self {
        Self {
            waiting_weight: 0.7,
            waiting_norm_s: 200.0,
            speed_weight: 0.2,
            speed_norm_mps: 20.0,
            fuel_weight: 0.1,
            fuel_norm_ml: 100.0,
        }
    }
}

impl RewardConfig {
    /// Weights finite and non-negative, normalisers finite and positive.
    pub fn validate(&self) -> Result<(), RewardConfigError> {
        let weights = [
            ("waiting_weight", self.waiting_weight),
            ("speed_weight", self.speed_weight),
            ("fuel_weight", self.fuel_weight),
        ];
        for (field, value) in weights {
            if !(value.is_finite() && value >= 0.0) {
                return Err(RewardConfigError {
                    field,
                    expect: "finite and non-negative",
                    value,
                });
            }
        }
        let norms = [
            ("waiting_norm_s", self.waiting_norm_s),
            ("speed_norm_mps", self.speed_norm_mps),
            ("fuel_norm_ml", self.fuel_norm_ml),
        ];
        for (field, value) in norms {
            if !(value.is_finite() && value > 0.0) {
                return Err(RewardConfigError {
                    field,
                    expect: "finite and positive",
                    value,
                });
            }
        }
        Ok(())
    }
}

/// The measured aggregates the reward is a function of.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RewardInputs {
    /// Mean waiting time of the vehicles on the incoming lanes (s).
    pub mean_waiting_s: f64,
    /// Their mean speed (m/s); `None` when no vehicle is present.
    pub mean_speed_mps: Option<f64>,
    /// Mean fuel consumed per vehicle during the interval (mL).
    pub mean_fuel_ml: f64,
}

/// The reward for `m` under `cfg`.
pub fn reward(m: &RewardInputs, cfg: &RewardConfig) -> f64 {
    let waiting = (m.mean_waiting_s / cfg.waiting_norm_s).min(1.0);
    let speed = m
        .mean_speed_mps
        .map_or(1.0, |v| (v / cfg.speed_norm_mps).min(1.0));
    let fuel = (m.mean_fuel_ml / cfg.fuel_norm_ml).min(1.0);
    -cfg.waiting_weight * waiting + cfg.speed_weight * speed - cfg.fuel_weight * fuel
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(w: f64, v: Option<f64>, f: f64) -> f64 {
        reward(
            &RewardInputs {
                mean_waiting_s: w,
                mean_speed_mps: v,
                mean_fuel_ml: f,
            },
            &RewardConfig::default(),
        )
    }

    #[test]
    fn corner_values() {
        // Empty network: no waiting, speed term 1, no fuel → +0.2.
        assert!((r(0.0, None, 0.0) - 0.2).abs() < 1e-12);
        // Everything saturated: −0.7 + 0.2·0 − 0.1 = −0.8.
        assert!((r(500.0, Some(0.0), 1000.0) - -0.8).abs() < 1e-12);
        // Exactly at the normalisers: −0.7 + 0.2 − 0.1 = −0.6.
        assert!((r(200.0, Some(20.0), 100.0) - -0.6).abs() < 1e-12);
        // Halfway: −0.35 + 0.1 − 0.05 = −0.3.
        assert!((r(100.0, Some(10.0), 50.0) - -0.3).abs() < 1e-12);
        // Speeds above the normaliser saturate at +0.2.
        assert!((r(0.0, Some(30.0), 0.0) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn config_is_validated() {
        assert!(RewardConfig::default().validate().is_ok());
        let bad = RewardConfig {
            fuel_norm_ml: 0.0,
            ..Default::default()
        };
        assert!(bad
            .validate()
            .unwrap_err()
            .to_string()
            .contains("fuel_norm_ml"));
        let bad = RewardConfig {
            speed_weight: f64::NAN,
            ..Default::default()
        };
        assert!(bad.validate().is_err());
    }
}
