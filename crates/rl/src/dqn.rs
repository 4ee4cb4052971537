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
mod tests {
    use super::*;

    /// The agent's targets are [`td_targets`] of its two networks' Q-values: after a
    /// step the online net differs from the target, and Double DQN takes the online
    /// net's argmax.
    #[test]
    fn agent_targets_use_online_argmax_and_target_values() {
        let mut agent = DqnAgent::new(DqnConfig::default(), 12, 10, 5).unwrap();
        let d = Device::Cpu;
        let b = 4;
        let xs: Vec<f32> = (0..b * 360)
            .map(|j| (j as f32 * 0.37).cos().abs())
            .collect();
        let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
        let a = Tensor::from_vec(vec![0u32, 1, 2, 3], b, &d).unwrap();
        let r = Tensor::from_vec(vec![5.0f32, -5.0, 3.0, 1.0], b, &d).unwrap();
        let done = Tensor::from_vec(vec![0f32, 0.0, 1.0, 0.0], b, &d).unwrap();
        for _ in 0..3 {
            agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
        }
        let q_online: Vec<f32> = agent.q_values(&xs).unwrap().concat();
        let q_target = agent.target_frozen.forward(&xs).unwrap();
        assert_ne!(q_online, q_target);
        let y = agent
            .targets(&r, &x, &done)
            .unwrap()
            .to_vec1::<f32>()
            .unwrap();
        let rs = [5.0, -5.0, 3.0, 1.0];
        let want = td_targets(&rs, &[1.0, 1.0, 0.0, 1.0], &q_online, &q_target, 0.99, true);
        for (g, w) in y.iter().zip(&want) {
            assert!((g - w).abs() < 1e-4, "{y:?} vs {want:?}");
        }
        assert_eq!(y[2], 3.0);
    }

    /// Masked targets (a junction with the first `v` of a padded model's 8 actions):
    /// each row's target is [`td_targets`] over its first `v` Q-values only — computed
    /// here from the two networks' rows cut to those — for Double DQN and plain max
    /// alike; with every action valid it is the unmasked target.
    #[test]
    fn masked_targets_take_the_junctions_own_actions() {
        for double in [true, false] {
            let cfg = DqnConfig {
                double,
                ..Default::default()
            };
            let mut agent = DqnAgent::new(cfg, 12, 10, 6).unwrap();
            let d = Device::Cpu;
            let b = 3;
            let xs: Vec<f32> = (0..b * 360)
                .map(|j| (j as f32 * 0.21).sin().abs())
                .collect();
            let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
            let a = Tensor::from_vec(vec![0u32, 1, 0], b, &d).unwrap();
            let r = Tensor::from_vec(vec![1.0f32, 2.0, 3.0], b, &d).unwrap();
            let done = Tensor::zeros(b, candle_core::DType::F32, &d).unwrap();
            for _ in 0..2 {
                agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
            }
            let q_online: Vec<f32> = agent.q_values(&xs).unwrap().concat();
            let q_target = agent.target_frozen.forward(&xs).unwrap();
            let valid = [2u32, 3, 8];
            let y = agent
                .targets_valid(&r, (&x, Some(&valid)), &done)
                .unwrap()
                .to_vec1::<f32>()
                .unwrap();
            for k in 0..b {
                let v = valid[k] as usize;
                let row = |q: &[f32]| q[k * 8..k * 8 + v].to_vec();
                let on = if double { row(&q_online) } else { Vec::new() };
                let rk = [1.0f32, 2.0, 3.0][k];
                let want = td_targets(&[rk], &[1.0], &on, &row(&q_target), 0.99, double);
                assert!(
                    (y[k] - want[0]).abs() < 1e-5,
                    "{double} {k}: {} vs {}",
                    y[k],
                    want[0]
                );
            }
            let all = agent
                .targets_valid(&r, (&x, Some(&[ALL_VALID; 3])), &done)
                .unwrap()
                .to_vec1::<f32>()
                .unwrap();
            let plain = agent
                .targets(&r, &x, &done)
                .unwrap()
                .to_vec1::<f32>()
                .unwrap();
            assert_eq!(all, plain);
        }
    }

    /// A transition the horizon cut bootstraps from s′ (the loss of the sampled batch
    /// is the loss with `done` = 0); under `truncation = "terminal"` it does not
    /// (`done` = 1); a terminal one never does.
    #[test]
    fn truncation_bootstraps_and_terminal_does_not() {
        assert!(DqnConfig::default().bootstraps(false, true));
        assert!(!DqnConfig::default().bootstraps(true, false));
        let old = DqnConfig {
            truncation: Truncation::Terminal,
            ..Default::default()
        };
        assert!(!old.bootstraps(false, true) && old.bootstraps(false, false));
        let norm = Normaliser {
            maxima: [1.0; 3],
            frozen: true,
            clip: true,
        };
        let d = Device::Cpu;
        let s: Vec<f32> = (0..360).map(|j| (j as f32 * 0.21).sin().abs()).collect();
        let s2: Vec<f32> = s.iter().map(|v| 1.0 - v).collect();
        let x = Tensor::from_slice(&s, (1, 3, 12, 10), &d).unwrap();
        let x2 = Tensor::from_slice(&s2, (1, 3, 12, 10), &d).unwrap();
        let act = Tensor::from_vec(vec![2u32], 1, &d).unwrap();
        let rew = Tensor::from_vec(vec![0.5f32], 1, &d).unwrap();
        let flag = |v: f32| Tensor::from_vec(vec![v], 1, &d).unwrap();
        for (truncation, end, done) in [
            (Truncation::Bootstrap, Ending::Truncated, 0.0),
            (Truncation::Terminal, Ending::Truncated, 1.0),
            (Truncation::Bootstrap, Ending::Terminal, 1.0),
        ] {
            let cfg = DqnConfig {
                truncation,
                batch: 1,
                replay: 4,
                dropout: 0.0,
                ..Default::default()
            };
            let mut agent = DqnAgent::new(cfg, 12, 10, 9).unwrap();
            agent.replay.push(&s, 2, 0.5, &s2, end);
            let want = agent
                .loss(&x, &act, &rew, &x2, &flag(done), None)
                .unwrap()
                .to_scalar::<f32>()
                .unwrap();
            let other = agent
                .loss(&x, &act, &rew, &x2, &flag(1.0 - done), None)
                .unwrap()
                .to_scalar::<f32>()
                .unwrap();
            assert!((want - other).abs() > 1e-6, "the two targets must differ");
            let got = agent.train_step(&norm, &mut init_rng(1)).unwrap().unwrap();
            assert!(
                (got - want).abs() < 1e-6,
                "{truncation:?} {end:?}: {got} vs {want}"
            );
        }
    }

    /// Clipping bounds the gradient norm that reaches Adam: after one step Adam's
    /// first moment is (1 − β1)·g, so |m| / 0.1 is the norm of the gradient applied,
    /// at most `max_grad_norm` while the raw norm is far above it; unclipped it is the
    /// raw norm.
    #[test]
    fn clipping_bounds_the_gradient_norm() {
        let d = Device::Cpu;
        let b = 4;
        let xs: Vec<f32> = (0..b * 360)
            .map(|j| (j as f32 * 0.13).sin().abs())
            .collect();
        let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
        let a = Tensor::from_vec(vec![0u32, 1, 2, 3], b, &d).unwrap();
        let r = Tensor::from_vec(vec![100.0f32; 4], b, &d).unwrap();
        let done = Tensor::from_vec(vec![1.0f32; 4], b, &d).unwrap();
        for max in [1e-3, 0.0] {
            let cfg = DqnConfig {
                max_grad_norm: max,
                ..Default::default()
            };
            let mut agent = DqnAgent::new(cfg, 12, 10, 4).unwrap();
            agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
            let m: f64 = agent
                .opt
                .m
                .iter()
                .flatten()
                .map(|&v| (v as f64).powi(2))
                .sum();
            let applied = m.sqrt() / (1.0 - agent.opt.cfg.beta1);
            let raw = agent.last_grad_norm;
            assert!(raw > 0.1, "raw norm {raw}");
            if max > 0.0 {
                assert!(applied <= max * 1.001, "applied {applied} > {max}");
            } else {
                assert!((applied - raw).abs() <= 1e-3 * raw, "{applied} vs {raw}");
            }
        }
    }

    /// The target follows the online net every `target_sync_steps` gradient steps,
    /// not before; with 0 it syncs only at the end of an episode's pass.
    #[test]
    fn target_syncs_every_n_steps() {
        let d = Device::Cpu;
        let b = 2;
        let xs: Vec<f32> = (0..b * 360)
            .map(|j| (j as f32 * 0.29).sin().abs())
            .collect();
        let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
        let a = Tensor::from_vec(vec![0u32, 5], b, &d).unwrap();
        let r = Tensor::from_vec(vec![1.0f32, -1.0], b, &d).unwrap();
        let done = Tensor::from_vec(vec![0.0f32; 2], b, &d).unwrap();
        let synced = |g: &DqnAgent| {
            g.target_frozen.forward(&xs).unwrap() == g.freeze().unwrap().forward(&xs).unwrap()
        };
        for every in [3usize, 0] {
            let cfg = DqnConfig {
                target_sync_steps: every,
                ..Default::default()
            };
            let mut agent = DqnAgent::new(cfg, 12, 10, 2).unwrap();
            assert!(synced(&agent));
            for step in 1..=3 {
                agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
                assert_eq!(
                    synced(&agent),
                    every == 3 && step == 3,
                    "every {every} step {step}"
                );
            }
            agent.end_of_episode().unwrap();
            assert!(synced(&agent));
        }
    }

    #[test]
    fn replay_ring_overwrites_oldest() {
        let mut r = Replay::new(3, 2);
        for i in 0..5 {
            r.push(
                &[i as f32, 0.0],
                i,
                i as f32,
                &[0.0, 0.0],
                Ending::Continues,
            );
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
            agent
                .replay
                .push(&state(k), a, r, &state(k), Ending::Terminal);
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
            .split_gradients(&x, &a, &r, (&x2, None), &done, Some(&mask))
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
