//! DQN (paper §3.1, Table 4): ε-greedy over 8 phases, a preallocated replay ring of raw
//! transitions (normalised when sampled), Huber regression of Q(s, a) on
//! `r + γ·max_a' Q_target(s', a')` (the network form of the paper's tabular update), a
//! target network synced after each episode, and dropout before the last layer with
//! masks drawn from the agent's seeded host RNG.

use crate::nets::{init_rng, DqnNet, Params, Result};
use crate::optim::{Adam, AdamConfig};
use candle_core::{backprop::GradStore, Device, Module, Tensor};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use vclight_core::state::Normaliser;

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

/// DQN's hyper-parameters.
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
    /// Smallest ε.
    pub epsilon_min: f64,
}

impl Default for DqnConfig {
    fn default() -> Self {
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
        }
    }
}

impl DqnConfig {
    /// ε for episode `e` (0-based) of `total`, demand blocks of `block` episodes.
    pub fn epsilon_at(&self, e: usize, total: usize, block: usize) -> f64 {
        let eps = match self.epsilon {
            EpsilonSchedule::Linear => 1.0 - e as f64 / total.max(1) as f64,
            EpsilonSchedule::PerBlock => 1.0 - (e % block.max(1)) as f64 / block.max(1) as f64,
        };
        eps.max(self.epsilon_min)
    }
}

/// A preallocated ring of transitions with raw state features.
#[derive(Debug, Clone, PartialEq)]
pub struct Replay {
    /// Values per state.
    pub per: usize,
    /// Capacity.
    pub cap: usize,
    /// Stored transitions.
    pub len: usize,
    /// Next slot.
    pub pos: usize,
    /// `cap · per` raw states.
    pub states: Vec<f32>,
    /// `cap · per` raw next states.
    pub next: Vec<f32>,
    /// Actions.
    pub actions: Vec<u32>,
    /// Rewards.
    pub rewards: Vec<f32>,
    /// 1 when the transition is terminal (no bootstrap from its next state). An
    /// episode cut by the horizon is not terminal: training stores those as 0.
    pub dones: Vec<f32>,
}

impl Replay {
    /// An empty ring of `cap` transitions of `per` values.
    pub fn new(cap: usize, per: usize) -> Self {
        Self {
            per,
            cap,
            len: 0,
            pos: 0,
            states: vec![0.0; cap * per],
            next: vec![0.0; cap * per],
            actions: vec![0; cap],
            rewards: vec![0.0; cap],
            dones: vec![0.0; cap],
        }
    }

    /// Adds a transition, overwriting the oldest when full.
    pub fn push(&mut self, s: &[f32], a: u32, r: f32, s2: &[f32], done: bool) {
        let (p, per) = (self.pos, self.per);
        self.states[p * per..(p + 1) * per].copy_from_slice(s);
        self.next[p * per..(p + 1) * per].copy_from_slice(s2);
        self.actions[p] = a;
        self.rewards[p] = r;
        self.dones[p] = if done { 1.0 } else { 0.0 };
        self.pos = (p + 1) % self.cap;
        self.len = (self.len + 1).min(self.cap);
    }
}

/// The DQN agent.
#[derive(Debug, Clone)]
pub struct DqnAgent {
    /// Online network parameters (`c1.weight`, … as PyTorch's `DqnNet`).
    pub params: Params,
    online: DqnNet,
    /// Target network parameters (`target.c1.weight`, …).
    pub target_params: Params,
    target: DqnNet,
    /// The target network's weights frozen for its forward pass in the loss (no
    /// gradient flows there); refreshed by [`DqnAgent::refresh_target`].
    target_frozen: crate::infer::Frozen,
    /// Optimiser of the online network.
    pub opt: Adam,
    /// Replay ring.
    pub replay: Replay,
    /// Settings.
    pub cfg: DqnConfig,
    /// Input rows.
    pub lanes: usize,
    /// Input cells.
    pub cells: usize,
    dev: Device,
}

impl DqnAgent {
    /// A fresh agent, weights from `seed`; the target starts equal to the online net.
    pub fn new(cfg: DqnConfig, lanes: usize, cells: usize, seed: u64) -> Result<Self> {
        let dev = Device::Cpu;
        let mut rng = init_rng(seed);
        let mut params = Params::default();
        let online = DqnNet::new(&mut params, "", lanes, cells, cfg.dropout, &mut rng, &dev)?;
        // Rename "" prefixed ".c1.weight" to PyTorch's "c1.weight".
        for (n, _) in &mut params.vars {
            *n = n.trim_start_matches('.').to_string();
        }
        let mut target_params = Params::default();
        let target = DqnNet::new(
            &mut target_params,
            "target",
            lanes,
            cells,
            0.0,
            &mut rng,
            &dev,
        )?;
        let opt = Adam::new(&params, AdamConfig::with_lr(cfg.lr))?;
        let per = 3 * lanes * cells;
        let target_frozen = target.freeze(lanes, cells)?;
        let mut a = Self {
            params,
            online,
            target_params,
            target,
            target_frozen,
            opt,
            replay: Replay::new(cfg.replay, per),
            cfg,
            lanes,
            cells,
            dev,
        };
        a.sync_target()?;
        Ok(a)
    }

    fn input(&self, states: &[f32]) -> Result<Tensor> {
        crate::nets::states_tensor(states, self.lanes, self.cells, &self.dev)
    }

    /// Q-values of a batch of normalised states.
    pub fn q_values(&self, states: &[f32]) -> Result<Vec<Vec<f32>>> {
        self.online.forward(&self.input(states)?)?.to_vec2::<f32>()
    }

    /// A frozen copy of the online network for fast inference.
    pub fn freeze(&self) -> Result<crate::infer::Frozen> {
        self.online.freeze(self.lanes, self.cells)
    }

    /// ε-greedy action from Q-values.
    pub fn act(q: &[f32], epsilon: f64, rng: &mut ChaCha8Rng) -> u32 {
        if rng.random::<f64>() < epsilon {
            return rng.random_range(0..q.len() as u32);
        }
        crate::nets::argmax(q)
    }

    /// Copies the online weights into the target network.
    pub fn sync_target(&mut self) -> Result<()> {
        for ((_, t), (_, o)) in self.target_params.vars.iter().zip(&self.params.vars) {
            t.set(o.as_tensor())?;
        }
        self.refresh_target()
    }

    /// Re-freezes the target network after its weights changed (a sync, or a
    /// checkpoint restoring `target_params`).
    pub fn refresh_target(&mut self) -> Result<()> {
        self.target_frozen = self.target.freeze(self.lanes, self.cells)?;
        Ok(())
    }

    /// The Huber TD loss of a normalised minibatch (dropout `mask` optional).
    pub fn loss(
        &self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: &Tensor,
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<Tensor> {
        // max_a' Q_target(s', a') on the frozen copy: no graph, no candle op per layer.
        let q2 = self
            .target_frozen
            .forward(&s2.flatten_all()?.to_vec1::<f32>()?)?;
        let q_next: Vec<f32> = q2
            .chunks(self.target_frozen.outputs())
            .map(|row| row.iter().copied().fold(f32::NEG_INFINITY, f32::max))
            .collect();
        let q_next = Tensor::from_vec(q_next, s2.dim(0)?, &self.dev)?;
        let not_done = (1.0 - done)?;
        let y = (r + (q_next * not_done)? * self.cfg.gamma)?;
        let q = self
            .online
            .forward_masked(s, mask)?
            .gather(&a.unsqueeze(1)?, 1)?
            .squeeze(1)?;
        let diff = (q - y)?;
        let ad = diff.abs()?;
        let d = self.cfg.huber_delta;
        // Huber: ½x² where |x| ≤ δ, δ(|x| − ½δ) elsewhere.
        let quad = ad.minimum(d)?;
        let lin = (&ad - &quad)?;
        ((quad.sqr()? * 0.5)? + (lin * d)?)?.mean_all()
    }

    /// One minibatch step from the replay (normalised with `norm`); `None` until the
    /// replay holds a batch.
    pub fn train_step(&mut self, norm: &Normaliser, rng: &mut ChaCha8Rng) -> Result<Option<f32>> {
        let b = self.cfg.batch;
        if self.replay.len < b {
            return Ok(None);
        }
        let per = self.replay.per;
        let mut s = vec![0.0f32; b * per];
        let mut s2 = vec![0.0f32; b * per];
        let (mut a, mut r, mut d) = (
            Vec::with_capacity(b),
            Vec::with_capacity(b),
            Vec::with_capacity(b),
        );
        for k in 0..b {
            let i = rng.random_range(0..self.replay.len);
            norm.normalise_slice(
                &self.replay.states[i * per..(i + 1) * per],
                &mut s[k * per..(k + 1) * per],
            );
            norm.normalise_slice(
                &self.replay.next[i * per..(i + 1) * per],
                &mut s2[k * per..(k + 1) * per],
            );
            a.push(self.replay.actions[i]);
            r.push(self.replay.rewards[i]);
            d.push(self.replay.dones[i]);
        }
        let keep = 1.0 - self.cfg.dropout;
        let mask = if self.cfg.dropout > 0.0 {
            let m: Vec<f32> = (0..b * 128)
                .map(|_| {
                    if rng.random::<f64>() < keep {
                        (1.0 / keep) as f32
                    } else {
                        0.0
                    }
                })
                .collect();
            Some(Tensor::from_vec(m, (b, 128), &self.dev)?)
        } else {
            None
        };
        let dev = &self.dev;
        let loss = self.train_batch(
            &self.input(&s)?,
            &Tensor::from_vec(a, b, dev)?,
            &Tensor::from_vec(r, b, dev)?,
            &self.input(&s2)?,
            &Tensor::from_vec(d, b, dev)?,
            mask.as_ref(),
        )?;
        Ok(Some(loss))
    }

    /// One gradient step on a normalised minibatch (arguments as [`DqnAgent::loss`]);
    /// returns the loss. The two halves of the batch run forward and backward on one
    /// core each — the mean over the batch is the sum of each half's sum over the batch
    /// size — and their gradients are added in order before one Adam step.
    pub fn train_batch(
        &mut self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: &Tensor,
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<f32> {
        let (loss, stores) = self.split_gradients(s, a, r, s2, done, mask)?;
        let stores: Vec<&GradStore> = stores.iter().collect();
        self.opt.step_sum(&self.params, &stores)?;
        Ok(loss)
    }

    /// The loss and the gradients of [`DqnAgent::train_batch`], one store per half.
    fn split_gradients(
        &self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: &Tensor,
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<(f32, Vec<GradStore>)> {
        let b = a.dim(0)?;
        let part = |lo: usize, n: usize| -> Result<(f32, GradStore)> {
            let pick = |t: &Tensor| t.narrow(0, lo, n);
            let m = mask.map(pick).transpose()?;
            let l = self.loss(
                &pick(s)?,
                &pick(a)?,
                &pick(r)?,
                &pick(s2)?,
                &pick(done)?,
                m.as_ref(),
            )?;
            let l = (l * (n as f64 / b as f64))?;
            Ok((l.to_scalar::<f32>()?, l.backward()?))
        };
        if b < 2 {
            let (l, g) = part(0, b)?;
            return Ok((l, vec![g]));
        }
        let half = b.div_ceil(2);
        let (p0, p1) = rayon::join(|| part(0, half), || part(half, b - half));
        let ((l0, g0), (l1, g1)) = (p0?, p1?);
        Ok((l0 + l1, vec![g0, g1]))
    }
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

    #[test]
    fn replay_ring_overwrites_oldest() {
        let mut r = Replay::new(3, 2);
        for i in 0..5 {
            r.push(&[i as f32, 0.0], i, i as f32, &[0.0, 0.0], false);
        }
        assert_eq!(r.len, 3);
        assert_eq!(r.actions, vec![3, 4, 2]);
    }

    /// A two-action toy problem with a known best action: the state's first cell says
    /// which action pays 1 (the other pays 0), every transition is terminal. DQN must
    /// learn to pick the paying action in both states.
    #[test]
    fn learns_a_toy_problem() {
        let cfg = DqnConfig {
            lr: 1e-3,
            batch: 32,
            replay: 512,
            dropout: 0.0,
            ..Default::default()
        };
        let mut agent = DqnAgent::new(cfg, 2, 2, 7).unwrap();
        let mut rng = init_rng(11);
        let state = |k: usize| {
            let mut s = vec![0.0f32; 12];
            s[0] = k as f32; // channel 0, lane 0, cell 0
            s[4] = 1.0 - k as f32;
            s
        };
        let norm = Normaliser {
            maxima: [1.0; 3],
            frozen: true,
            clip: true,
        };
        for _ in 0..400 {
            let k = rng.random_range(0..2usize);
            let a = rng.random_range(0..2u32) * 3; // actions 0 and 3 only
            let r = if (a == 0) == (k == 0) { 1.0 } else { 0.0 };
            agent.replay.push(&state(k), a, r, &state(k), true);
        }
        for _ in 0..300 {
            agent.train_step(&norm, &mut rng).unwrap();
        }
        for k in 0..2 {
            let q = &agent.q_values(&state(k)).unwrap()[0];
            let (q0, q3) = (q[0], q[3]);
            if k == 0 {
                assert!(q0 > q3 + 0.3, "state 0: {q:?}");
            } else {
                assert!(q3 > q0 + 0.3, "state 1: {q:?}");
            }
        }
    }

    #[test]
    fn batch_halves_make_the_whole_batch_step() {
        // The training path (two halves forward and backward on two threads, masks
        // included) has the whole batch's loss and gradients.
        let cfg = DqnConfig::default();
        let mut whole = DqnAgent::new(cfg, 12, 10, 3).unwrap();
        let d = Device::Cpu;
        let b = 9; // odd: halves of 5 and 4
        let xs: Vec<f32> = (0..b * 360)
            .map(|j| (j as f32 * 0.11).sin().abs())
            .collect();
        let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
        let x2 = (&x * 0.5).unwrap();
        let a = Tensor::from_vec((0..b as u32).map(|i| i % 8).collect::<Vec<_>>(), b, &d).unwrap();
        let r = Tensor::from_vec(
            (0..b).map(|i| i as f32 * 0.07 - 0.2).collect::<Vec<_>>(),
            b,
            &d,
        )
        .unwrap();
        let done = Tensor::from_vec(
            (0..b)
                .map(|i| (i % 3 == 0) as u8 as f32)
                .collect::<Vec<_>>(),
            b,
            &d,
        )
        .unwrap();
        let m: Vec<f32> = (0..b * 128)
            .map(|i| if i % 10 == 0 { 0.0 } else { 1.0 / 0.9 })
            .collect();
        let mask = Tensor::from_vec(m, (b, 128), &d).unwrap();
        let l = whole.loss(&x, &a, &r, &x2, &done, Some(&mask)).unwrap();
        let g = l.backward().unwrap();
        let (l2, parts) = whole
            .split_gradients(&x, &a, &r, &x2, &done, Some(&mask))
            .unwrap();
        assert_eq!(parts.len(), 2);
        assert!((l.to_scalar::<f32>().unwrap() - l2).abs() < 1e-6);
        for (name, v) in &whole.params.vars {
            let flat = |g: &GradStore| {
                g.get(v.as_tensor())
                    .unwrap()
                    .flatten_all()
                    .unwrap()
                    .to_vec1::<f32>()
                    .unwrap()
            };
            let want = flat(&g);
            let (h0, h1) = (flat(&parts[0]), flat(&parts[1]));
            for k in 0..want.len() {
                let got = h0[k] + h1[k];
                assert!(
                    (got - want[k]).abs() <= 1e-6 + 1e-4 * want[k].abs(),
                    "{name}[{k}]: {got} vs {want:?}",
                    want = want[k]
                );
            }
        }
        // And train_batch steps with them.
        whole
            .train_batch(&x, &a, &r, &x2, &done, Some(&mask))
            .unwrap();
        assert_eq!(whole.opt.t, 1);
    }
}
