//! The ranges of the learning settings. Every PPO and DQN hyper-parameter has one,
//! checked by [`PpoConfig::validate`] and [`DqnConfig::validate`] before training
//! starts, so a configuration such as `lr = nan`, `gamma = 1.5` or `clip = -1` is
//! refused with the setting's name and range instead of training an all-NaN model.

use crate::dqn::DqnConfig;
use crate::ppo::PpoConfig;

/// A learning setting outside its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{section}.{name} = {value} is out of range: it must be {range}")]
pub struct SettingError {
    /// `ppo` or `dqn`.
    pub section: &'static str,
    /// The setting.
    pub name: &'static str,
    /// Its value as given.
    pub value: String,
    /// Its range, in words.
    pub range: &'static str,
}

/// Half-open and closed intervals of the settings.
#[derive(Clone, Copy)]
enum R {
    /// `0 < x ≤ 1`.
    UnitOpenLow,
    /// `0 ≤ x ≤ 1`.
    Unit,
    /// `0 ≤ x < 1`.
    UnitOpenHigh,
    /// `0 < x < ∞`.
    Positive,
    /// `0 ≤ x < ∞`.
    NonNegative,
}

impl R {
    fn holds(self, x: f64) -> bool {
        x.is_finite()
            && match self {
                R::UnitOpenLow => x > 0.0 && x <= 1.0,
                R::Unit => (0.0..=1.0).contains(&x),
                R::UnitOpenHigh => (0.0..1.0).contains(&x),
                R::Positive => x > 0.0,
                R::NonNegative => x >= 0.0,
            }
    }
    fn words(self) -> &'static str {
        match self {
            R::UnitOpenLow => "in (0, 1]",
            R::Unit => "in [0, 1]",
            R::UnitOpenHigh => "in [0, 1)",
            R::Positive => "positive and finite",
            R::NonNegative => "non-negative and finite",
        }
    }
}

fn real(section: &'static str, name: &'static str, x: f64, r: R) -> Result<(), SettingError> {
    if r.holds(x) {
        Ok(())
    } else {
        Err(SettingError {
            section,
            name,
            value: vclight_core::Num(x).to_string(),
            range: r.words(),
        })
    }
}

fn count(section: &'static str, name: &'static str, n: usize) -> Result<(), SettingError> {
    if n >= 1 {
        Ok(())
    } else {
        Err(SettingError {
            section,
            name,
            value: n.to_string(),
            range: "at least 1",
        })
    }
}

impl PpoConfig {
    /// Checks every setting against its range.
    pub fn validate(&self) -> Result<(), SettingError> {
        let s = "ppo";
        real(s, "lr", self.lr, R::UnitOpenLow)?;
        real(s, "gamma", self.gamma, R::Unit)?;
        real(s, "lambda", self.lambda, R::Unit)?;
        real(s, "clip", self.clip, R::UnitOpenLow)?;
        count(s, "epochs", self.epochs)?;
        count(s, "minibatch", self.minibatch)?;
        real(s, "entropy_coef", self.entropy_coef, R::NonNegative)?;
        real(s, "value_coef", self.value_coef, R::Positive)?;
        real(s, "max_grad_norm", self.max_grad_norm, R::Positive)?;
        count(s, "buffer", self.buffer)
    }
}

impl DqnConfig {
    /// Checks every setting against its range.
    pub fn validate(&self) -> Result<(), SettingError> {
        let s = "dqn";
        real(s, "lr", self.lr, R::UnitOpenLow)?;
        real(s, "gamma", self.gamma, R::Unit)?;
        count(s, "batch", self.batch)?;
        count(s, "replay", self.replay)?;
        if self.replay < self.batch {
            return Err(SettingError {
                section: s,
                name: "replay",
                value: self.replay.to_string(),
                range: "at least the batch size",
            });
        }
        count(s, "train_steps_per_episode", self.train_steps_per_episode)?;
        real(s, "dropout", self.dropout, R::UnitOpenHigh)?;
        real(s, "huber_delta", self.huber_delta, R::Positive)?;
        real(s, "epsilon_min", self.epsilon_min, R::Unit)?;
        // 0 turns clipping off.
        real(s, "max_grad_norm", self.max_grad_norm, R::NonNegative)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_out_of_range_settings_are_named() {
        assert_eq!(PpoConfig::default().validate(), Ok(()));
        assert_eq!(DqnConfig::default().validate(), Ok(()));
        let bad_ppo = [
            PpoConfig {
                lr: f64::NAN,
                ..Default::default()
            },
            PpoConfig {
                lr: -0.001,
                ..Default::default()
            },
            PpoConfig {
                gamma: 1.5,
                ..Default::default()
            },
            PpoConfig {
                clip: -1.0,
                ..Default::default()
            },
            PpoConfig {
                lambda: 2.0,
                ..Default::default()
            },
            PpoConfig {
                max_grad_norm: f64::INFINITY,
                ..Default::default()
            },
            PpoConfig {
                epochs: 0,
                ..Default::default()
            },
        ];
        let names = [
            "lr",
            "lr",
            "gamma",
            "clip",
            "lambda",
            "max_grad_norm",
            "epochs",
        ];
        for (c, n) in bad_ppo.iter().zip(names) {
            let e = c.validate().unwrap_err();
            assert_eq!(e.name, n);
            assert!(e.to_string().starts_with(&format!("ppo.{n} = ")), "{e}");
        }
        let bad_dqn = [
            DqnConfig {
                lr: f64::NAN,
                ..Default::default()
            },
            DqnConfig {
                gamma: 1.5,
                ..Default::default()
            },
            DqnConfig {
                dropout: 1.0,
                ..Default::default()
            },
            DqnConfig {
                replay: 10,
                ..Default::default()
            },
            DqnConfig {
                epsilon_min: 1.5,
                ..Default::default()
            },
            DqnConfig {
                epsilon_min: -0.1,
                ..Default::default()
            },
            DqnConfig {
                max_grad_norm: -1.0,
                ..Default::default()
            },
            DqnConfig {
                max_grad_norm: f64::NAN,
                ..Default::default()
            },
        ];
        let names = [
            "lr",
            "gamma",
            "dropout",
            "replay",
            "epsilon_min",
            "epsilon_min",
            "max_grad_norm",
            "max_grad_norm",
        ];
        for (c, n) in bad_dqn.iter().zip(names) {
            let e = c.validate().unwrap_err();
            assert_eq!(e.name, n);
            assert!(e.to_string().starts_with(&format!("dqn.{n} = ")), "{e}");
        }
        // The paper's settings and clipping off (0) are in range.
        assert_eq!(DqnConfig::paper().validate(), Ok(()));
        assert_eq!(
            DqnConfig {
                max_grad_norm: 0.0,
                target_sync_steps: 0,
                ..Default::default()
            }
            .validate(),
            Ok(())
        );
    }
}
