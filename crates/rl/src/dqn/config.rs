//! DQN's settings ([`DqnConfig`]: the paper's and vclight's), its ε schedules, how a
//! transition ended, and the TD target ([`td_targets`]: plain max or Double DQN).

use serde::{Deserialize, Serialize};

/// How ε decays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EpsilonSchedule {
    /// The paper's text: ε = 1 − e/E over all E episodes.
    Linear,
    /// The paper's Algorithm 1: ε resets to 1 at each demand regeneration and decays
    /// over that block of episodes.
    PerBlock,
}

/// What the target does with a transition the horizon cut.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Truncation {
    /// Bootstrap from s' (correct: the traffic goes on after the horizon). The paper is
    /// silent; this is the default of both presets.
    Bootstrap,
    /// Treat it as terminal (`y = r`): how vclight trained before the horizon was
    /// recognised as a truncation; kept to reproduce those runs.
    Terminal,
}

/// How a stored transition ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// The episode goes on.
    Continues,
    /// The horizon cut the episode here: s' is a real state the world goes on from.
    Truncated,
    /// The task ended here: nothing follows s' (no bootstrap, whatever the settings).
    Terminal,
}

/// The paper's value of a setting that did not exist before: a file written before
/// the setting existed (a saved `config.toml`, a checkpoint) meant that behaviour, so
/// it loads and resumes unchanged.
mod was {
    pub fn double() -> bool {
        false
    }
    pub fn max_grad_norm() -> f64 {
        0.0
    }
    pub fn target_sync_steps() -> usize {
        0
    }
    pub fn truncation() -> super::Truncation {
        super::Truncation::Bootstrap
    }
}

/// DQN's hyper-parameters.
///
/// `Default` is vclight's: the settings measured stable here (`docs/dqn.md`: lr 0.0005,
/// Double DQN, gradient norm clipped at 10, target synced every 1000 gradient steps,
/// ε floor 0.05). [`DqnConfig::paper`] is the paper's (lr 0.002, plain max target, no
/// clipping, target synced after each episode's pass, ε to 0), kept so the paper's
/// runs reproduce exactly. Default is the improved one because the default preset is
/// the best configuration found (issue 15) and a new user should not get the
/// configuration that diverges; the paper's is one call away for the paper preset.
/// A setting missing from a file takes [`DqnConfig::default`]'s value, except the
/// settings added with Double DQN (`double`, `max_grad_norm`, `target_sync_steps`,
/// `truncation`): files written before them meant the paper's behaviour, so they
/// default to it and old configurations and checkpoints load and resume unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DqnConfig {
    /// Adam learning rate (the paper's 0.002).
    pub lr: f64,
    /// Discount γ.
    pub gamma: f64,
    /// Minibatch size.
    pub batch: usize,
    /// Replay capacity.
    pub replay: usize,
    /// Minibatch steps after each episode.
    pub train_steps_per_episode: usize,
    /// Dropout before the last layer.
    pub dropout: f64,
    /// Huber loss threshold.
    pub huber_delta: f64,
    /// ε decay.
    pub epsilon: EpsilonSchedule,
    /// Smallest ε (the floor): exploration never stops entirely, so the replay keeps
    /// seeing the actions the greedy policy has stopped taking.
    pub epsilon_min: f64,
    /// Double DQN: the online net picks the next action, the target net values it
    /// (false: the paper's `max_a' Q_target(s', a')`).
    #[serde(default = "was::double")]
    pub double: bool,
    /// Clip the global gradient norm of each step to this; 0 turns clipping off (the
    /// paper's).
    #[serde(default = "was::max_grad_norm")]
    pub max_grad_norm: f64,
    /// Copy the online weights into the target every this many gradient steps; 0 syncs
    /// after each episode's training pass (the paper's, SPEC §7).
    #[serde(default = "was::target_sync_steps")]
    pub target_sync_steps: usize,
    /// What the target does at a truncation (the horizon).
    #[serde(default = "was::truncation")]
    pub truncation: Truncation,
}

impl Default for DqnConfig {
    fn default() -> Self {
        Self {
            lr: 0.0005,
            double: true,
            max_grad_norm: 10.0,
            target_sync_steps: 1000,
            epsilon_min: 0.05,
            ..Self::paper()
        }
    }
}

impl DqnConfig {
    /// The paper's settings (Table 4, SPEC §7), for the paper preset.
    pub fn paper() -> Self {
        Self {
            lr: 0.002,
            gamma: 0.99,
            batch: 64,
            replay: 10_000,
            train_steps_per_episode: 100,
            dropout: 0.1,
            huber_delta: 1.0,
            epsilon: EpsilonSchedule::Linear,
            epsilon_min: 0.0,
            double: was::double(),
            max_grad_norm: was::max_grad_norm(),
            target_sync_steps: was::target_sync_steps(),
            truncation: was::truncation(),
        }
    }

    /// ε for episode `e` (0-based) of `total`, demand blocks of `block` episodes; never
    /// below `epsilon_min`.
    pub fn epsilon_at(&self, e: usize, total: usize, block: usize) -> f64 {
        let eps = match self.epsilon {
            EpsilonSchedule::Linear => 1.0 - e as f64 / total.max(1) as f64,
            EpsilonSchedule::PerBlock => 1.0 - (e % block.max(1)) as f64 / block.max(1) as f64,
        };
        eps.max(self.epsilon_min)
    }

    /// Whether the target bootstraps from s' after a transition that ended so.
    pub fn bootstraps(&self, terminal: bool, truncated: bool) -> bool {
        !(terminal || (truncated && self.truncation == Truncation::Terminal))
    }
}

/// The TD targets of a minibatch from host values: `y = r + γ·b·Q_target(s', a*)`,
/// with `b` 1 where the transition bootstraps (else 0) and `a*` the online net's argmax
/// at s' (`double`) or the target net's own (the plain max). `q_online` and `q_target`
/// are `[batch, actions]` row-major; `q_online` is read only when `double`.
pub fn td_targets(
    r: &[f32],
    bootstrap: &[f32],
    q_online: &[f32],
    q_target: &[f32],
    gamma: f64,
    double: bool,
) -> Vec<f32> {
    let na = q_target.len() / r.len().max(1);
    (0..r.len())
        .map(|k| {
            let t = &q_target[k * na..(k + 1) * na];
            let next = if double {
                t[crate::nets::argmax(&q_online[k * na..(k + 1) * na]) as usize]
            } else {
                t.iter().copied().fold(f32::NEG_INFINITY, f32::max)
            };
            r[k] + (gamma as f32) * bootstrap[k] * next
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn epsilon_schedules() {
        let c = DqnConfig::default();
        assert_eq!(c.epsilon_at(0, 100, 25), 1.0);
        assert!((c.epsilon_at(50, 100, 25) - 0.5).abs() < 1e-12);
        let b = DqnConfig {
            epsilon: EpsilonSchedule::PerBlock,
            ..c
        };
        assert_eq!(b.epsilon_at(25, 100, 25), 1.0);
        assert!((b.epsilon_at(30, 100, 25) - 0.8).abs() < 1e-12);
    }

    /// The ε floor holds at every episode of both schedules, and the paper's schedule
    /// still reaches 0.
    #[test]
    fn epsilon_never_goes_below_the_floor() {
        let c = DqnConfig::default();
        assert!(c.epsilon_min > 0.0);
        for sched in [EpsilonSchedule::Linear, EpsilonSchedule::PerBlock] {
            let c = DqnConfig {
                epsilon: sched,
                ..c
            };
            for e in 0..=200 {
                assert!(c.epsilon_at(e, 200, 25) >= c.epsilon_min, "{sched:?} {e}");
            }
        }
        assert_eq!(c.epsilon_at(199, 200, 25), c.epsilon_min);
        assert!((DqnConfig::paper().epsilon_at(199, 200, 25) - 0.005).abs() < 1e-12);
    }

    /// Double DQN on a hand-computed example, γ = 0.9, two transitions, three actions:
    ///
    /// | | r | Q_online(s′) | Q_target(s′) | bootstraps |
    /// |---|---|---|---|---|
    /// | 0 | 1 | [1, 3, 2] | [10, 4, 7] | yes |
    /// | 1 | −1 | [0, 0, 5] | [2, 1, −1] | no (terminal) |
    ///
    /// Double: the online net picks a* = 1 in row 0, the target values it at 4, so
    /// y0 = 1 + 0.9·4 = 4.6; the plain max takes the target's 10: y0 = 1 + 0.9·10 = 10.
    /// Row 1 does not bootstrap: y1 = −1 either way.
    #[test]
    fn double_dqn_target_by_hand() {
        let r = [1.0, -1.0];
        let boot = [1.0, 0.0];
        let online = [1.0, 3.0, 2.0, 0.0, 0.0, 5.0];
        let target = [10.0, 4.0, 7.0, 2.0, 1.0, -1.0];
        let y = td_targets(&r, &boot, &online, &target, 0.9, true);
        assert!((y[0] - 4.6).abs() < 1e-6 && y[1] == -1.0, "{y:?}");
        let y = td_targets(&r, &boot, &online, &target, 0.9, false);
        assert!((y[0] - 10.0).abs() < 1e-6 && y[1] == -1.0, "{y:?}");
    }

    /// The paper's settings are what `DqnConfig::default()` was before Double DQN, a
    /// checkpoint's `dqn` of that time loads as them, and the default differs.
    #[test]
    fn paper_settings_and_old_files() {
        let old = r#"{"lr": 0.002, "gamma": 0.99, "batch": 64, "replay": 10000,
            "train_steps_per_episode": 100, "dropout": 0.1, "huber_delta": 1.0,
            "epsilon": "linear", "epsilon_min": 0.0}"#;
        let c: DqnConfig = serde_json::from_str(old).unwrap();
        assert_eq!(c, DqnConfig::paper());
        assert_ne!(DqnConfig::default(), DqnConfig::paper());
        let text = serde_json::to_string(&DqnConfig::default()).unwrap();
        let back: DqnConfig = serde_json::from_str(&text).unwrap();
        assert_eq!(back, DqnConfig::default());
    }
}
