//! PPO (paper §3.2, Table 5): separate actor and critic, clipped surrogate, GAE,
//! several epochs of minibatch updates per rollout, entropy bonus, value loss and
//! gradient-norm clipping. Actions are sampled from the softmax in training (with a
//! seeded host RNG); argmax is available for evaluation.

use crate::nets::{init_rng, Params, PpoNet, Result};
use crate::optim::{Adam, AdamConfig};
use crate::scoring::{ScoringNet, ScoringShape};
use candle_core::{Device, Module, Tensor, D};
use rand::seq::SliceRandom;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// PPO's hyper-parameters (the paper's, and SPEC §7's defaults for what it leaves open).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PpoConfig {
    /// Adam learning rate.
    pub lr: f64,
    /// Discount γ.
    pub gamma: f64,
    /// GAE λ.
    pub lambda: f64,
    /// Clip range ε.
    pub clip: f64,
    /// Passes over each rollout.
    pub epochs: usize,
    /// Minibatch size.
    pub minibatch: usize,
    /// Entropy bonus coefficient.
    pub entropy_coef: f64,
    /// Value loss coefficient.
    pub value_coef: f64,
    /// Global gradient-norm clip.
    pub max_grad_norm: f64,
    /// Most transitions one update uses (the paper's experience pool).
    pub buffer: usize,
    /// Normalise advantages over each rollout.
    pub normalize_advantages: bool,
    /// The actor's and critic's design: the paper's CNN over a state padded to the
    /// model's rows, or the phase-scoring networks ([`crate::scoring`]).
    #[serde(skip_serializing_if = "Design::is_cnn")]
    pub design: Design,
}

/// The networks' design (issue 19).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Design {
    /// The paper's CNN (Table 5) over `[3, rows, cells]`, a shared model's junctions
    /// padded to its rows and actions.
    #[default]
    Cnn,
    /// Each action scored from the rows it serves ([`crate::scoring`]): parameters
    /// independent of rows and actions. Reads the phase–row incidence beside the state.
    PhaseScoring,
}

impl Design {
    /// Whether it is the paper's CNN (the default, left out of saved settings).
    pub fn is_cnn(&self) -> bool {
        *self == Design::Cnn
    }

    /// Its name in configurations and on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            Design::Cnn => "cnn",
            Design::PhaseScoring => "phase-scoring",
        }
    }

    /// The design called `name` (`cnn`, `phase-scoring`).
    pub fn by_name(name: &str) -> Option<Self> {
        [Design::Cnn, Design::PhaseScoring]
            .into_iter()
            .find(|d| d.name() == name)
    }
}

/// The actor or the critic, of either design.
#[derive(Debug, Clone)]
enum Head {
    Cnn(PpoNet),
    Scoring(ScoringNet),
}

impl Head {
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        match self {
            Head::Cnn(n) => n.forward(x),
            Head::Scoring(n) => n.forward(x),
        }
    }

    fn freeze(&self, lanes: usize, cells: usize) -> Result<crate::infer::Frozen> {
        match self {
            Head::Cnn(n) => n.freeze(lanes, cells),
            Head::Scoring(n) => n.freeze(),
        }
    }
}

impl Default for PpoConfig {
    fn default() -> Self {
        Self {
            lr: 3e-4,
            gamma: 0.99,
            lambda: 0.95,
            clip: 0.2,
            epochs: 4,
            minibatch: 64,
            entropy_coef: 0.01,
            value_coef: 0.5,
            max_grad_norm: 0.5,
            buffer: 10_000,
            normalize_advantages: true,
            design: Design::Cnn,
        }
    }
}

/// The loss terms of one minibatch.
#[derive(Debug, Clone)]
pub struct PpoLoss {
    /// `policy + value_coef·value − entropy_coef·entropy`.
    pub total: Tensor,
    /// Clipped surrogate (negated).
    pub policy: Tensor,
    /// Mean squared value error.
    pub value: Tensor,
    /// Mean policy entropy.
    pub entropy: Tensor,
}

/// One transition of a rollout (raw state features are normalised by the caller).
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Normalised state, `3·lanes·cells` values (then its side features, if any).
    pub state: Vec<f32>,
    /// Action taken.
    pub action: u32,
    /// Its log-probability when taken.
    pub log_prob: f32,
    /// The critic's value then.
    pub value: f32,
    /// Reward received.
    pub reward: f32,
    /// Whether the episode ended after it.
    pub done: bool,
    /// The actions valid at this state: slots `0..valid` (a junction with fewer
    /// actions than a padded shared model, NETWORKS.md §6; the others are masked out of
    /// the loss as they were out of the sampling). The agent's action count when
    /// nothing is masked.
    pub valid: u32,
}

/// What a masked action's logit gets added (finite, so the entropy's `p·log p` of a
/// masked action is 0, not NaN; its probability is `exp(−1e9) = 0` in `f32`).
pub const MASKED: f32 = -1e9;

/// Statistics of one update.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct UpdateStats {
    /// Mean total loss over the minibatches.
    pub loss: f64,
    /// Mean policy loss.
    pub policy_loss: f64,
    /// Mean value loss.
    pub value_loss: f64,
    /// Mean entropy.
    pub entropy: f64,
    /// Minibatch steps taken.
    pub steps: usize,
}

/// The PPO agent.
#[derive(Debug, Clone)]
pub struct PpoAgent {
    /// Actor (`actor.*`) and critic (`critic.*`) parameters, PyTorch names.
    pub params: Params,
    actor: Head,
    critic: Head,
    /// The optimiser over all parameters.
    pub opt: Adam,
    /// Settings.
    pub cfg: PpoConfig,
    /// Input rows.
    pub lanes: usize,
    /// Input cells.
    pub cells: usize,
    /// Side features per state (the phase features; 0: none).
    pub extra: usize,
    /// Actions (the actor's outputs).
    pub actions: usize,
    dev: Device,
}

/// Generalised advantage estimation over one trajectory: returns `(advantages,
/// returns)`; `last_value` bootstraps a trajectory cut before its end (0 when done).
pub fn gae(
    rewards: &[f32],
    values: &[f32],
    dones: &[bool],
    last_value: f32,
    gamma: f64,
    lambda: f64,
) -> (Vec<f32>, Vec<f32>) {
    let n = rewards.len();
    let mut adv = vec![0.0f32; n];
    let mut next_value = last_value as f64;
    let mut acc = 0.0f64;
    for t in (0..n).rev() {
        let nonterminal = if dones[t] { 0.0 } else { 1.0 };
        let delta = rewards[t] as f64 + gamma * next_value * nonterminal - values[t] as f64;
        acc = delta + gamma * lambda * nonterminal * acc;
        adv[t] = acc as f32;
        next_value = values[t] as f64;
    }
    let ret = adv.iter().zip(values).map(|(a, v)| a + v).collect();
    (adv, ret)
}

impl PpoAgent {
    /// A fresh agent for `[3, lanes, cells]` states, weights from `seed`.
    pub fn new(cfg: PpoConfig, lanes: usize, cells: usize, seed: u64) -> Result<Self> {
        Self::with_extra(cfg, lanes, cells, 0, seed)
    }

    /// [`PpoAgent::new`] for states with `extra` side features each (the phase
    /// features, after the flatten).
    pub fn with_extra(
        cfg: PpoConfig,
        lanes: usize,
        cells: usize,
        extra: usize,
        seed: u64,
    ) -> Result<Self> {
        Self::with_actions(cfg, lanes, cells, extra, 8, seed)
    }

    /// [`PpoAgent::with_extra`] choosing between `actions` actions (a SUMO scenario's
    /// junction; the testbed has 8). With 8 it is `with_extra` exactly (same draws).
    /// With the phase-scoring design, `extra` counts the phase features (or none) and
    /// the `actions × lanes` incidence after them.
    pub fn with_actions(
        cfg: PpoConfig,
        lanes: usize,
        cells: usize,
        extra: usize,
        actions: usize,
        seed: u64,
    ) -> Result<Self> {
        let dev = Device::Cpu;
        let mut rng = init_rng(seed);
        let mut params = Params::default();
        let (l, c, e) = (lanes, cells, extra);
        let (actor, critic) = match cfg.design {
            Design::Cnn => (
                Head::Cnn(PpoNet::with_extra(
                    &mut params,
                    "actor",
                    l,
                    c,
                    e,
                    actions,
                    &mut rng,
                    &dev,
                )?),
                Head::Cnn(PpoNet::with_extra(
                    &mut params,
                    "critic",
                    l,
                    c,
                    e,
                    1,
                    &mut rng,
                    &dev,
                )?),
            ),
            Design::PhaseScoring => {
                let a = ScoringShape::from_extra(l, c, actions, e, false)?;
                let v = ScoringShape::from_extra(l, c, actions, e, true)?;
                (
                    Head::Scoring(ScoringNet::new(&mut params, "actor", a, &mut rng, &dev)?),
                    Head::Scoring(ScoringNet::new(&mut params, "critic", v, &mut rng, &dev)?),
                )
            }
        };
        let opt = Adam::new(
            &params,
            AdamConfig {
                max_grad_norm: Some(cfg.max_grad_norm),
                ..AdamConfig::with_lr(cfg.lr)
            },
        )?;
        Ok(Self {
            params,
            actor,
            critic,
            opt,
            cfg,
            lanes,
            cells,
            extra,
            actions,
            dev,
        })
    }

    /// The device tensors live on.
    pub fn device(&self) -> &Device {
        &self.dev
    }

    fn input(&self, states: &[f32]) -> Result<Tensor> {
        crate::nets::inputs_tensor(states, self.lanes, self.cells, self.extra, &self.dev)
    }

    /// Action probabilities and values of a batch of normalised states.
    pub fn policy(&self, states: &[f32]) -> Result<(Vec<Vec<f32>>, Vec<f32>)> {
        let x = self.input(states)?;
        let probs =
            candle_nn::ops::softmax(&self.actor.forward(&x)?, D::Minus1)?.to_vec2::<f32>()?;
        let values = self.critic.forward(&x)?.squeeze(1)?.to_vec1::<f32>()?;
        Ok((probs, values))
    }

    /// Action probabilities only (the actor; what acting greedily needs).
    pub fn probs(&self, states: &[f32]) -> Result<Vec<Vec<f32>>> {
        let x = self.input(states)?;
        candle_nn::ops::softmax(&self.actor.forward(&x)?, D::Minus1)?.to_vec2::<f32>()
    }

    /// A frozen copy of the actor for fast inference (greedy evaluation, deployment).
    pub fn freeze_actor(&self) -> Result<crate::infer::Frozen> {
        self.actor.freeze(self.lanes, self.cells)
    }

    /// Frozen copies of the actor and the critic (a training rollout's inference).
    pub fn freeze(&self) -> Result<crate::infer::ActorCritic> {
        Ok(crate::infer::ActorCritic {
            actor: self.actor.freeze(self.lanes, self.cells)?,
            critic: self.critic.freeze(self.lanes, self.cells)?,
        })
    }

    /// Samples an action from `probs` with `rng`; returns it and its log-probability.
    pub fn sample(probs: &[f32], rng: &mut ChaCha8Rng) -> (u32, f32) {
        let u: f32 = rng.random();
        let mut acc = 0.0;
        for (i, &p) in probs.iter().enumerate() {
            acc += p;
            if u < acc {
                return (i as u32, p.max(1e-12).ln());
            }
        }
        let last = probs.len() - 1;
        (last as u32, probs[last].max(1e-12).ln())
    }

    /// The most probable action.
    pub fn greedy(probs: &[f32]) -> u32 {
        crate::nets::argmax(probs)
    }

    /// The PPO loss of a minibatch: `x [b,3,l,c]`, `actions [b] u32`, `old_log_prob`,
    /// `advantages`, `returns` `[b]`.
    pub fn loss(
        &self,
        x: &Tensor,
        actions: &Tensor,
        old_log_prob: &Tensor,
        advantages: &Tensor,
        returns: &Tensor,
    ) -> Result<PpoLoss> {
        let (actor, policy, entropy) =
            self.actor_loss(x, (actions, None), old_log_prob, advantages)?;
        let (critic, value) = self.critic_loss(x, returns)?;
        Ok(PpoLoss {
            total: (actor + critic)?,
            policy,
            value,
            entropy,
        })
    }

    /// The actor's part of the loss, `policy − entropy_coef·entropy`, with both terms.
    /// It depends on the actor's parameters only, so its backward pass can run beside
    /// the critic's. `mask` (`[b, actions]`: 0 for a valid action, [`MASKED`] for a
    /// masked one) is added to the logits, so a masked action has no probability, no
    /// entropy and no gradient.
    fn actor_loss(
        &self,
        x: &Tensor,
        (actions, mask): (&Tensor, Option<&Tensor>),
        old_log_prob: &Tensor,
        advantages: &Tensor,
    ) -> Result<(Tensor, Tensor, Tensor)> {
        let c = &self.cfg;
        let mut logits = self.actor.forward(x)?;
        if let Some(m) = mask {
            logits = (logits + m)?;
        }
        let logp_all = candle_nn::ops::log_softmax(&logits, D::Minus1)?;
        let logp = logp_all.gather(&actions.unsqueeze(1)?, 1)?.squeeze(1)?;
        let ratio = (logp - old_log_prob)?.exp()?;
        let s1 = (&ratio * advantages)?;
        let s2 = (ratio.clamp(1.0 - c.clip, 1.0 + c.clip)? * advantages)?;
        let policy = s1.minimum(&s2)?.mean_all()?.neg()?;
        let entropy = (logp_all.exp()? * &logp_all)?.sum(1)?.mean_all()?.neg()?;
        let total = (&policy - (&entropy * c.entropy_coef)?)?;
        Ok((total, policy, entropy))
    }

    /// The critic's part, `value_coef·value`, with the value loss.
    fn critic_loss(&self, x: &Tensor, returns: &Tensor) -> Result<(Tensor, Tensor)> {
        let v = self.critic.forward(x)?.squeeze(1)?;
        let value = (v - returns)?.sqr()?.mean_all()?;
        Ok(((&value * self.cfg.value_coef)?, value))
    }

    /// One minibatch step: the actor's and the critic's forward and backward passes on
    /// one core each (they share no parameter), then one Adam step over both.
    pub fn train_minibatch(
        &mut self,
        x: &Tensor,
        actions: (&Tensor, Option<&Tensor>),
        old_log_prob: &Tensor,
        advantages: &Tensor,
        returns: &Tensor,
    ) -> Result<PpoLoss> {
        let (actor, critic) = rayon::join(
            || -> Result<_> {
                let (total, policy, entropy) =
                    self.actor_loss(x, actions, old_log_prob, advantages)?;
                let grads = total.backward()?;
                Ok((total, policy, entropy, grads))
            },
            || -> Result<_> {
                let (total, value) = self.critic_loss(x, returns)?;
                let grads = total.backward()?;
                Ok((total, value, grads))
            },
        );
        let (a_total, policy, entropy, a_grads) = actor?;
        let (c_total, value, c_grads) = critic?;
        self.opt.step_sum(&self.params, &[&a_grads, &c_grads])?;
        Ok(PpoLoss {
            total: (a_total + c_total)?,
            policy,
            value,
            entropy,
        })
    }

    /// Several epochs of minibatch updates on `steps` (one or more trajectories in
    /// order; `last_values[k]` bootstraps trajectory `k` when it was cut before its end).
    pub fn update(
        &mut self,
        trajectories: &[Vec<Step>],
        last_values: &[f32],
        rng: &mut ChaCha8Rng,
    ) -> Result<UpdateStats> {
        let mut states = Vec::new();
        let mut actions = Vec::new();
        let mut old = Vec::new();
        let mut adv = Vec::new();
        let mut ret = Vec::new();
        let mut valid = Vec::new();
        for (k, tr) in trajectories.iter().enumerate() {
            let r: Vec<f32> = tr.iter().map(|s| s.reward).collect();
            let v: Vec<f32> = tr.iter().map(|s| s.value).collect();
            let d: Vec<bool> = tr.iter().map(|s| s.done).collect();
            let (a, rt) = gae(
                &r,
                &v,
                &d,
                last_values.get(k).copied().unwrap_or(0.0),
                self.cfg.gamma,
                self.cfg.lambda,
            );
            for (i, s) in tr.iter().enumerate() {
                states.extend_from_slice(&s.state);
                actions.push(s.action);
                old.push(s.log_prob);
                adv.push(a[i]);
                ret.push(rt[i]);
                valid.push(s.valid as usize);
            }
        }
        let n = actions.len();
        if n == 0 {
            return Ok(UpdateStats::default());
        }
        // The most recent `buffer` transitions.
        let skip = n.saturating_sub(self.cfg.buffer);
        if self.cfg.normalize_advantages && n - skip > 1 {
            let m = adv[skip..].iter().map(|&x| x as f64).sum::<f64>() / (n - skip) as f64;
            let var = adv[skip..]
                .iter()
                .map(|&x| (x as f64 - m).powi(2))
                .sum::<f64>()
                / (n - skip - 1) as f64;
            let sd = var.sqrt().max(1e-8);
            for a in &mut adv[skip..] {
                *a = ((*a as f64 - m) / sd) as f32;
            }
        }
        let per = 3 * self.lanes * self.cells + self.extra;
        // Masks only where some action is masked (a run without padding computes
        // exactly what it did before masks existed).
        let masked = valid[skip..].iter().any(|&v| v < self.actions);
        let mut idx: Vec<usize> = (skip..n).collect();
        let mut stats = UpdateStats::default();
        for _ in 0..self.cfg.epochs {
            idx.shuffle(rng);
            for chunk in idx.chunks(self.cfg.minibatch) {
                let mut xs = Vec::with_capacity(chunk.len() * per);
                for &i in chunk {
                    xs.extend_from_slice(&states[i * per..(i + 1) * per]);
                }
                let pick = |v: &[f32]| chunk.iter().map(|&i| v[i]).collect::<Vec<f32>>();
                let x = self.input(&xs)?;
                let a = Tensor::from_vec(
                    chunk.iter().map(|&i| actions[i]).collect::<Vec<u32>>(),
                    chunk.len(),
                    &self.dev,
                )?;
                let o = Tensor::from_vec(pick(&old), chunk.len(), &self.dev)?;
                let ad = Tensor::from_vec(pick(&adv), chunk.len(), &self.dev)?;
                let rt = Tensor::from_vec(pick(&ret), chunk.len(), &self.dev)?;
                let mask = if masked {
                    let m: Vec<f32> = chunk
                        .iter()
                        .flat_map(|&i| {
                            let v = valid[i];
                            (0..self.actions).map(move |j| (j, v))
                        })
                        .map(|(j, v)| if j < v { 0.0 } else { MASKED })
                        .collect();
                    Some(Tensor::from_vec(m, (chunk.len(), self.actions), &self.dev)?)
                } else {
                    None
                };
                let l = self.train_minibatch(&x, (&a, mask.as_ref()), &o, &ad, &rt)?;
                stats.loss += l.total.to_scalar::<f32>()? as f64;
                stats.policy_loss += l.policy.to_scalar::<f32>()? as f64;
                stats.value_loss += l.value.to_scalar::<f32>()? as f64;
                stats.entropy += l.entropy.to_scalar::<f32>()? as f64;
                stats.steps += 1;
            }
        }
        let k = stats.steps.max(1) as f64;
        stats.loss /= k;
        stats.policy_loss /= k;
        stats.value_loss /= k;
        stats.entropy /= k;
        Ok(stats)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gae_by_hand() {
        // γ = 0.5, λ = 1: r = [1, 1], v = [0, 0], episode ends after step 2.
        // δ1 = 1 + 0 − 0 = 1 (terminal); δ0 = 1 + 0.5·0 − 0 = 1; A0 = 1 + 0.5·1 = 1.5.
        let (a, r) = gae(&[1.0, 1.0], &[0.0, 0.0], &[false, true], 9.0, 0.5, 1.0);
        assert_eq!(a, vec![1.5, 1.0]);
        assert_eq!(r, vec![1.5, 1.0]);
        // Cut before the end: the last value bootstraps. δ0 = 1 + 0.5·2 − 1 = 1.
        let (a, _) = gae(&[1.0], &[1.0], &[false], 2.0, 0.5, 1.0);
        assert_eq!(a, vec![1.0]);
    }

    /// The clipped loss on a 2-sample batch, worked out by hand with zero weights, so
    /// that every logit is 0 and the policy uniform (p = 1/8, log p = −ln 8), and the
    /// critic outputs 0:
    /// - sample 1: old log p = −ln 8 + ln 2 (ratio 0.5), A = +1 → min(0.5, clip(0.5)=0.8)
    ///   = 0.5;
    /// - sample 2: old log p = −ln 8 − ln 2 (ratio 2), A = +1 → min(2, 1.2) = 1.2;
    ///
    /// policy = −(0.5 + 1.2)/2 = −0.85; returns [1, 3]: value = (1 + 9)/2 = 5;
    /// entropy = ln 8 = 2.0794; total = −0.85 + 0.5·5 − 0.01·2.0794 = 1.629206.
    #[test]
    fn clipped_loss_by_hand() {
        let agent = PpoAgent::new(PpoConfig::default(), 12, 10, 1).unwrap();
        for (_, v) in &agent.params.vars {
            v.set(&v.zeros_like().unwrap()).unwrap();
        }
        let d = Device::Cpu;
        let x = Tensor::ones((2, 3, 12, 10), candle_core::DType::F32, &d).unwrap();
        let ln8 = 8f32.ln();
        let ln2 = 2f32.ln();
        let a = Tensor::from_vec(vec![3u32, 5], 2, &d).unwrap();
        let o = Tensor::from_vec(vec![-ln8 + ln2, -ln8 - ln2], 2, &d).unwrap();
        let ad = Tensor::from_vec(vec![1.0f32, 1.0], 2, &d).unwrap();
        let rt = Tensor::from_vec(vec![1.0f32, 3.0], 2, &d).unwrap();
        let l = agent.loss(&x, &a, &o, &ad, &rt).unwrap();
        let f = |t: &Tensor| t.to_scalar::<f32>().unwrap();
        assert!((f(&l.policy) - -0.85).abs() < 1e-5, "{}", f(&l.policy));
        assert!((f(&l.value) - 5.0).abs() < 1e-5);
        assert!((f(&l.entropy) - ln8).abs() < 1e-5);
        assert!((f(&l.total) - 1.629206).abs() < 1e-5, "{}", f(&l.total));
    }

    #[test]
    fn a_gradient_step_lowers_the_loss_on_a_fixed_batch() {
        let mut agent = PpoAgent::new(PpoConfig::default(), 12, 10, 2).unwrap();
        let d = Device::Cpu;
        let xs: Vec<f32> = (0..32 * 360)
            .map(|j| (j as f32 * 0.13).sin().abs())
            .collect();
        let x = Tensor::from_slice(&xs, (32, 3, 12, 10), &d).unwrap();
        let a = Tensor::from_vec((0..32u32).map(|i| i % 8).collect::<Vec<_>>(), 32, &d).unwrap();
        let o = Tensor::full(-(8f32.ln()), 32, &d).unwrap();
        let ad = Tensor::from_vec(
            (0..32)
                .map(|i| if i % 8 == 2 { 1.0f32 } else { -0.2 })
                .collect::<Vec<_>>(),
            32,
            &d,
        )
        .unwrap();
        let rt = ad.clone();
        let loss = |ag: &PpoAgent| ag.loss(&x, &a, &o, &ad, &rt).unwrap();
        let before = loss(&agent).total.to_scalar::<f32>().unwrap();
        for _ in 0..3 {
            let g = loss(&agent).total.backward().unwrap();
            let params = agent.params.clone();
            agent.opt.step(&params, &g).unwrap();
        }
        let after = loss(&agent).total.to_scalar::<f32>().unwrap();
        assert!(after < before, "{before} -> {after}");
        // The training path (actor and critic backward apart, on two threads) makes the
        // same steps as the whole loss's backward pass.
        let mut split = PpoAgent::new(PpoConfig::default(), 12, 10, 2).unwrap();
        for _ in 0..3 {
            split.train_minibatch(&x, (&a, None), &o, &ad, &rt).unwrap();
        }
        for ((name, p), (_, q)) in agent.params.vars.iter().zip(&split.params.vars) {
            let diff = (p.as_tensor() - q.as_tensor())
                .unwrap()
                .abs()
                .unwrap()
                .max_all()
                .unwrap()
                .to_scalar::<f32>()
                .unwrap();
            assert!(diff < 1e-6, "{name}: {diff}");
        }
    }

    /// A padded model's junction with 2 of its 4 actions: the masked loss's entropy is
    /// that of the softmax over the first two logits alone (computed here from the
    /// frozen actor's logits), the frozen rollout's probabilities cover the valid
    /// actions only and sum to 1, and an update on such steps stays finite.
    #[test]
    fn masked_actions_have_no_probability_in_the_loss() {
        let agent = PpoAgent::with_actions(PpoConfig::default(), 2, 10, 0, 4, 5).unwrap();
        let b = 6;
        let xs: Vec<f32> = (0..b * 60).map(|i| ((i * 37) % 11) as f32 / 11.0).collect();
        let frozen = agent.freeze().unwrap();
        let logits = frozen.actor.forward(&xs).unwrap();
        let mut h = 0.0f64;
        for row in logits.chunks(4) {
            let p = crate::infer::softmax_row(&row[..2]);
            h -= p.iter().map(|&q| q as f64 * (q as f64).ln()).sum::<f64>();
        }
        h /= b as f64;
        let d = Device::Cpu;
        let x = agent.input(&xs).unwrap();
        let a = Tensor::from_vec(vec![0u32, 1, 0, 1, 1, 0], b, &d).unwrap();
        let m: Vec<f32> = (0..b).flat_map(|_| [0.0, 0.0, MASKED, MASKED]).collect();
        let m = Tensor::from_vec(m, (b, 4), &d).unwrap();
        let o = Tensor::full(-(2f32.ln()), b, &d).unwrap();
        let ad = Tensor::full(1f32, b, &d).unwrap();
        let (_, _, ent) = agent.actor_loss(&x, (&a, Some(&m)), &o, &ad).unwrap();
        let ent = ent.to_scalar::<f32>().unwrap() as f64;
        assert!((ent - h).abs() < 1e-5, "{ent} vs {h}");
        assert!(h < 2f64.ln() + 1e-9, "at most ln 2 over two actions: {h}");
        let (probs, _) = frozen.policy_valid(&xs, &[2; 6]).unwrap();
        for p in &probs {
            assert_eq!(p.len(), 2);
            assert!((p.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        }
        let mut agent = agent;
        let mut rng = init_rng(1);
        let steps: Vec<Step> = (0..b)
            .map(|i| Step {
                state: xs[i * 60..(i + 1) * 60].to_vec(),
                action: (i % 2) as u32,
                log_prob: probs[i][i % 2].ln(),
                value: 0.0,
                reward: 1.0,
                done: i + 1 == b,
                valid: 2,
            })
            .collect();
        let st = agent.update(&[steps], &[0.0], &mut rng).unwrap();
        assert!(
            st.loss.is_finite() && st.entropy < 2f64.ln() + 1e-6,
            "{st:?}"
        );
    }

    #[test]
    fn update_runs_epochs_of_minibatches() {
        let mut agent = PpoAgent::new(
            PpoConfig {
                minibatch: 16,
                epochs: 2,
                ..Default::default()
            },
            12,
            1,
            4,
        )
        .unwrap();
        let mut rng = init_rng(3);
        let steps: Vec<Step> = (0..40)
            .map(|i| Step {
                state: vec![0.1 * (i % 5) as f32; 36],
                action: (i % 8) as u32,
                log_prob: -2.0,
                value: 0.0,
                reward: 0.1,
                done: i == 39,
                valid: 8,
            })
            .collect();
        let st = agent.update(&[steps], &[0.0], &mut rng).unwrap();
        // 40 transitions in minibatches of 16: 3 per epoch, 2 epochs.
        assert_eq!(st.steps, 6);
        assert!(st.loss.is_finite());
    }
}
