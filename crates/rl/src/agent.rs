//! The learning algorithms and an agent of either: what training drives and a
//! checkpoint holds.

use crate::dqn::DqnAgent;
use crate::nets::Params;
use crate::ppo::PpoAgent;
use serde::{Deserialize, Serialize};

/// The learning algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algo {
    /// Proximal policy optimisation.
    Ppo,
    /// Deep Q-network.
    Dqn,
}

impl std::fmt::Display for Algo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Algo::Ppo => "ppo",
            Algo::Dqn => "dqn",
        })
    }
}

/// A trained or training agent. (One lives per process, so the size difference of the
/// variants does not matter.)
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum Agent {
    /// PPO.
    Ppo(PpoAgent),
    /// DQN.
    Dqn(DqnAgent),
}

impl Agent {
    /// Its algorithm.
    pub fn algo(&self) -> Algo {
        match self {
            Agent::Ppo(_) => Algo::Ppo,
            Agent::Dqn(_) => Algo::Dqn,
        }
    }

    /// Input `(lanes, cells)`.
    pub fn shape(&self) -> (usize, usize) {
        match self {
            Agent::Ppo(a) => (a.lanes, a.cells),
            Agent::Dqn(a) => (a.lanes, a.cells),
        }
    }

    /// Side features per state (the phase features; 0: none).
    pub fn extra(&self) -> usize {
        match self {
            Agent::Ppo(a) => a.extra,
            Agent::Dqn(a) => a.extra,
        }
    }

    /// Greedy actions and per-action scores (PPO: probabilities; DQN: Q-values) for a
    /// batch of normalised states.
    pub fn greedy(&self, states: &[f32]) -> candle_core::Result<Vec<(u32, Vec<f32>)>> {
        Ok(match self {
            Agent::Ppo(a) => a
                .probs(states)?
                .into_iter()
                .map(|p| (PpoAgent::greedy(&p), p))
                .collect(),
            Agent::Dqn(a) => a
                .q_values(states)?
                .into_iter()
                .map(|q| (DqnAgent::act(&q, 0.0, &mut crate::nets::init_rng(0)), q))
                .collect(),
        })
    }

    /// The frozen greedy policy of the current weights (same actions and scores as
    /// [`Agent::greedy`], several times faster for small batches).
    pub fn freeze(&self) -> candle_core::Result<crate::infer::Policy> {
        Ok(match self {
            Agent::Ppo(a) => crate::infer::Policy::from_logits(a.freeze_actor()?),
            Agent::Dqn(a) => crate::infer::Policy::from_q(a.freeze()?),
        })
    }

    pub(crate) fn params(&self) -> &Params {
        match self {
            Agent::Ppo(a) => &a.params,
            Agent::Dqn(a) => &a.params,
        }
    }
}
