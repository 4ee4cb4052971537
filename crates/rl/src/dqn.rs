//! DQN (paper §3.1, Table 4): ε-greedy over 8 phases, a preallocated replay ring of raw
//! transitions (normalised when sampled), Huber regression of Q(s, a) on a target
//! network's estimate (the network form of the paper's tabular update), and dropout
//! before the last layer with masks drawn from the agent's seeded host RNG.
//!
//! Beyond the paper (each a [`DqnConfig`] setting, the paper's value in
//! [`DqnConfig::paper`]): the Double-DQN target `r + γ·Q_target(s', argmax_a' Q(s', a'))`
//! (the online net chooses, the target net evaluates: the plain max over the target
//! net's own estimates is biased upward and fed the divergence measured with the
//! paper's settings), global gradient-norm clipping, a hard target sync every N
//! gradient steps instead of after each episode's pass, an ε floor, and the horizon
//! as a truncation: a transition the horizon cut stores `truncated`, not `terminal`,
//! and its target bootstraps from s' (the world does not end at the horizon).

use crate::nets::{init_rng, DqnNet, Params, Result};
use crate::optim::{Adam, AdamConfig};
use candle_core::{backprop::GradStore, Device, Module, Tensor};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use vclight_core::state::Normaliser;

mod config;
pub use config::{td_targets, DqnConfig, Ending, EpsilonSchedule, Truncation};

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
    /// 1 when the transition is terminal: no bootstrap from its next state, whatever
    /// the settings (saved as `dones`, its name before truncations were told apart).
    pub terminal: Vec<f32>,
    /// 1 when the horizon cut the episode after this transition: its target
    /// bootstraps unless [`DqnConfig::truncation`] says otherwise.
    pub truncated: Vec<f32>,
    /// The actions valid at the next state — its first ones, a junction under a padded
    /// shared model (NETWORKS.md §6) — whose maximum the target takes; [`ALL_VALID`]:
    /// every action.
    pub next_valid: Vec<u32>,
}

/// [`Replay::next_valid`] of a transition whose next state has every action.
pub const ALL_VALID: u32 = u32::MAX;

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
            terminal: vec![0.0; cap],
            truncated: vec![0.0; cap],
            next_valid: vec![ALL_VALID; cap],
        }
    }

    /// Adds a transition whose next state has every action, overwriting the oldest
    /// when full.
    pub fn push(&mut self, s: &[f32], a: u32, r: f32, s2: &[f32], end: Ending) {
        self.push_valid(s, a, r, s2, end, ALL_VALID);
    }

    /// [`Replay::push`] with the next state's valid actions (its first `next_valid`).
    pub fn push_valid(
        &mut self,
        s: &[f32],
        a: u32,
        r: f32,
        s2: &[f32],
        end: Ending,
        next_valid: u32,
    ) {
        let (p, per) = (self.pos, self.per);
        self.states[p * per..(p + 1) * per].copy_from_slice(s);
        self.next[p * per..(p + 1) * per].copy_from_slice(s2);
        self.actions[p] = a;
        self.rewards[p] = r;
        self.terminal[p] = f32::from(u8::from(end == Ending::Terminal));
        self.truncated[p] = f32::from(u8::from(end == Ending::Truncated));
        self.next_valid[p] = next_valid;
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
    /// Side features per state (the phase features; 0: none).
    pub extra: usize,
    /// The global gradient norm of the last step, before clipping.
    pub last_grad_norm: f64,
    dev: Device,
}

impl DqnAgent {
    /// A fresh agent, weights from `seed`; the target starts equal to the online net.
    pub fn new(cfg: DqnConfig, lanes: usize, cells: usize, seed: u64) -> Result<Self> {
        Self::with_extra(cfg, lanes, cells, 0, seed)
    }

    /// [`DqnAgent::new`] for states with `extra` side features each (the phase
    /// features, after the flatten); the replay stores them with the states.
    pub fn with_extra(
        cfg: DqnConfig,
        lanes: usize,
        cells: usize,
        extra: usize,
        seed: u64,
    ) -> Result<Self> {
        Self::with_actions(cfg, lanes, cells, extra, 8, seed)
    }

    /// [`DqnAgent::with_extra`] with `actions` Q-values (a SUMO scenario's junction; the
    /// testbed has 8). With 8 it is `with_extra` exactly (same draws).
    pub fn with_actions(
        cfg: DqnConfig,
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
        let online = DqnNet::with_actions(
            &mut params,
            "",
            (l, c, e),
            actions,
            cfg.dropout,
            &mut rng,
            &dev,
        )?;
        // Rename "" prefixed ".c1.weight" to PyTorch's "c1.weight".
        for (n, _) in &mut params.vars {
            *n = n.trim_start_matches('.').to_string();
        }
        let mut target_params = Params::default();
        let target = DqnNet::with_actions(
            &mut target_params,
            "target",
            (lanes, cells, extra),
            actions,
            0.0,
            &mut rng,
            &dev,
        )?;
        let adam = AdamConfig {
            max_grad_norm: (cfg.max_grad_norm > 0.0).then_some(cfg.max_grad_norm),
            ..AdamConfig::with_lr(cfg.lr)
        };
        let opt = Adam::new(&params, adam)?;
        let per = 3 * lanes * cells + extra;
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
            extra,
            last_grad_norm: 0.0,
            dev,
        };
        a.sync_target()?;
        Ok(a)
    }

    fn input(&self, states: &[f32]) -> Result<Tensor> {
        crate::nets::inputs_tensor(states, self.lanes, self.cells, self.extra, &self.dev)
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

    /// The TD targets of a normalised minibatch ([`td_targets`]): `done` is 1 where
    /// the target must not bootstrap. Both networks run on frozen copies (no graph,
    /// no gradient), the online one only for Double DQN's argmax.
    pub fn targets(&self, r: &Tensor, s2: &Tensor, done: &Tensor) -> Result<Tensor> {
        self.targets_valid(r, (s2, None), done)
    }

    /// [`DqnAgent::targets`] where next state `k` has only its first `next_valid[k]`
    /// actions: the others' Q-values are −∞ in both networks' rows, so neither the
    /// maximum nor Double DQN's argmax takes a masked action.
    pub fn targets_valid(
        &self,
        r: &Tensor,
        (s2, next_valid): (&Tensor, Option<&[u32]>),
        done: &Tensor,
    ) -> Result<Tensor> {
        let next = s2.flatten_all()?.to_vec1::<f32>()?;
        let mut q_target = self.target_frozen.forward(&next)?;
        let mut q_online = if self.cfg.double {
            self.freeze()?.forward(&next)?
        } else {
            Vec::new()
        };
        if let Some(nv) = next_valid {
            let na = q_target.len() / nv.len().max(1);
            for (k, &v) in nv.iter().enumerate() {
                for j in (v as usize).min(na)..na {
                    q_target[k * na + j] = f32::NEG_INFINITY;
                    if let Some(q) = q_online.get_mut(k * na + j) {
                        *q = f32::NEG_INFINITY;
                    }
                }
            }
        }
        let bootstrap: Vec<f32> = done.to_vec1::<f32>()?.iter().map(|d| 1.0 - d).collect();
        let y = td_targets(
            &r.to_vec1::<f32>()?,
            &bootstrap,
            &q_online,
            &q_target,
            self.cfg.gamma,
            self.cfg.double,
        );
        Tensor::from_vec(y, s2.dim(0)?, &self.dev)
    }

    /// The Huber TD loss of a normalised minibatch (dropout `mask` optional); `done`
    /// is 1 where the target must not bootstrap.
    pub fn loss(
        &self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: &Tensor,
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<Tensor> {
        self.loss_on(s, a, &self.targets(r, s2, done)?, mask)
    }

    /// The Huber loss of Q(s, a) against given targets `y`.
    fn loss_on(&self, s: &Tensor, a: &Tensor, y: &Tensor, mask: Option<&Tensor>) -> Result<Tensor> {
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
        let mut nv = Vec::with_capacity(b);
        for k in 0..b {
            let i = rng.random_range(0..self.replay.len);
            norm.normalise_input(
                &self.replay.states[i * per..(i + 1) * per],
                self.extra,
                &mut s[k * per..(k + 1) * per],
            );
            norm.normalise_input(
                &self.replay.next[i * per..(i + 1) * per],
                self.extra,
                &mut s2[k * per..(k + 1) * per],
            );
            a.push(self.replay.actions[i]);
            r.push(self.replay.rewards[i]);
            nv.push(self.replay.next_valid[i]);
            let boot = self.cfg.bootstraps(
                self.replay.terminal[i] > 0.0,
                self.replay.truncated[i] > 0.0,
            );
            d.push(if boot { 0.0f32 } else { 1.0 });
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
        // Masks only where a next state has fewer actions (a run without padding
        // computes exactly what it did before masks existed).
        let nv = nv.iter().any(|&v| v != ALL_VALID).then_some(nv.as_slice());
        let loss = self.train_batch_valid(
            &self.input(&s)?,
            &Tensor::from_vec(a, b, dev)?,
            &Tensor::from_vec(r, b, dev)?,
            (&self.input(&s2)?, nv),
            &Tensor::from_vec(d, b, dev)?,
            mask.as_ref(),
        )?;
        Ok(Some(loss))
    }

    /// One gradient step on a normalised minibatch (arguments as [`DqnAgent::loss`]);
    /// returns the loss. The two halves of the batch run forward and backward on one
    /// core each — the mean over the batch is the sum of each half's sum over the batch
    /// size — and their gradients are added in order before one Adam step (clipped to
    /// `max_grad_norm`). Every `target_sync_steps` steps the target is synced.
    pub fn train_batch(
        &mut self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: &Tensor,
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<f32> {
        self.train_batch_valid(s, a, r, (s2, None), done, mask)
    }

    /// [`DqnAgent::train_batch`] with the next states' valid actions
    /// ([`DqnAgent::targets_valid`]).
    pub fn train_batch_valid(
        &mut self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: (&Tensor, Option<&[u32]>),
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<f32> {
        let (loss, stores) = self.split_gradients(s, a, r, s2, done, mask)?;
        let stores: Vec<&GradStore> = stores.iter().collect();
        self.last_grad_norm = self.opt.step_sum(&self.params, &stores)?;
        let every = self.cfg.target_sync_steps as u64;
        if every > 0 && self.opt.t.is_multiple_of(every) {
            self.sync_target()?;
        }
        Ok(loss)
    }

    /// After an episode's training pass: syncs the target when it is synced per
    /// episode (`target_sync_steps = 0`, the paper's).
    pub fn end_of_episode(&mut self) -> Result<()> {
        if self.cfg.target_sync_steps == 0 {
            self.sync_target()?;
        }
        Ok(())
    }

    /// The loss and the gradients of [`DqnAgent::train_batch`], one store per half.
    fn split_gradients(
        &self,
        s: &Tensor,
        a: &Tensor,
        r: &Tensor,
        s2: (&Tensor, Option<&[u32]>),
        done: &Tensor,
        mask: Option<&Tensor>,
    ) -> Result<(f32, Vec<GradStore>)> {
        let b = a.dim(0)?;
        let y = self.targets_valid(r, s2, done)?;
        let part = |lo: usize, n: usize| -> Result<(f32, GradStore)> {
            let pick = |t: &Tensor| t.narrow(0, lo, n);
            let m = mask.map(pick).transpose()?;
            let l = self.loss_on(&pick(s)?, &pick(a)?, &pick(&y)?, m.as_ref())?;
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
mod tests;
