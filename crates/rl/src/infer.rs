//! Inference without autograd: a frozen copy of a network's weights and a forward pass
//! on plain slices.
//!
//! Deployment decides one intersection at a time (batch 1), and there candle's
//! per-op overhead — a tensor, a layout and an allocation for each of ~20 ops, the
//! im2col weight rebuilt from PyTorch's layout on every call — costs more than the
//! arithmetic. A [`Frozen`] net lays each weight out once in the order its product
//! wants (im2col rows `(ky·k + kx)·in + c` for convolutions, `[in, out]` for linear
//! layers) and runs the same layers as `nets` — im2col + `gemm`, ReLU, the 2×2
//! floor-mode pool with dimensions below 2 zero-padded, PyTorch's `(c, h, w)` flatten —
//! on channels-last buffers. The tests hold it to the candle networks' outputs.

use crate::matmul::{gemm_into, Operand};
/// The result type of the forward passes (candle's, so that errors travel unchanged).
pub type Result<T> = candle_core::Result<T>;

/// A stride-1 convolution, its weight as the im2col matrix `[k·k·in, out]`.
#[derive(Debug, Clone)]
pub struct FrozenConv {
    w: Vec<f32>,
    b: Vec<f32>,
    cin: usize,
    cout: usize,
    k: usize,
    pad: usize,
}

impl FrozenConv {
    /// From PyTorch's `[out, in, k, k]` weight and `[out]` bias.
    pub fn new(weight: &[f32], bias: &[f32], cin: usize, k: usize, pad: usize) -> Self {
        let cout = bias.len();
        assert_eq!(weight.len(), cout * cin * k * k, "conv weight shape");
        let mut w = vec![0.0; weight.len()];
        for o in 0..cout {
            for c in 0..cin {
                for ky in 0..k {
                    for kx in 0..k {
                        w[((ky * k + kx) * cin + c) * cout + o] =
                            weight[((o * cin + c) * k + ky) * k + kx];
                    }
                }
            }
        }
        Self {
            w,
            b: bias.to_vec(),
            cin,
            cout,
            k,
            pad,
        }
    }

    /// `[b, h, w, in]` → `[b, ho, wo, out]`; returns `(ho, wo)`.
    fn forward(
        &self,
        x: &[f32],
        b: usize,
        h: usize,
        w: usize,
        y: &mut Vec<f32>,
    ) -> Result<(usize, usize)> {
        let (k, p, c) = (self.k, self.pad, self.cin);
        let (ho, wo) = (h + 2 * p + 1 - k, w + 2 * p + 1 - k);
        let cols = k * k * c;
        let rows = b * ho * wo;
        let mut col = vec![0.0f32; rows * cols];
        for n in 0..b {
            for oy in 0..ho {
                for ox in 0..wo {
                    let row = &mut col[((n * ho + oy) * wo + ox) * cols..][..cols];
                    for ky in 0..k {
                        let Some(iy) = (oy + ky).checked_sub(p).filter(|&v| v < h) else {
                            continue;
                        };
                        for kx in 0..k {
                            let Some(ix) = (ox + kx).checked_sub(p).filter(|&v| v < w) else {
                                continue;
                            };
                            let src = ((n * h + iy) * w + ix) * c;
                            row[(ky * k + kx) * c..][..c].copy_from_slice(&x[src..src + c]);
                        }
                    }
                }
            }
        }
        y.clear();
        for _ in 0..rows {
            y.extend_from_slice(&self.b);
        }
        gemm_into(
            y,
            Operand::rows(&col, rows, cols),
            Operand::rows(&self.w, cols, self.cout),
            true,
        )?;
        Ok((ho, wo))
    }
}

/// A fully connected layer, its weight as `[in, out]`.
#[derive(Debug, Clone)]
pub struct FrozenLinear {
    w: Vec<f32>,
    b: Vec<f32>,
    inp: usize,
}

impl FrozenLinear {
    /// From PyTorch's `[out, in]` weight and `[out]` bias.
    pub fn new(weight: &[f32], bias: &[f32]) -> Self {
        let out = bias.len();
        let inp = weight.len() / out.max(1);
        assert_eq!(weight.len(), out * inp, "linear weight shape");
        let mut w = vec![0.0; weight.len()];
        for o in 0..out {
            for i in 0..inp {
                w[i * out + o] = weight[o * inp + i];
            }
        }
        Self {
            w,
            b: bias.to_vec(),
            inp,
        }
    }

    /// `y = x·W + b` for `b` rows of `x`.
    pub(crate) fn forward(&self, x: &[f32], b: usize, y: &mut Vec<f32>) -> Result<()> {
        y.clear();
        for _ in 0..b {
            y.extend_from_slice(&self.b);
        }
        gemm_into(
            y,
            Operand::rows(x, b, self.inp),
            Operand::rows(&self.w, self.inp, self.b.len()),
            true,
        )
    }
}

/// One stage of a frozen network.
#[derive(Debug, Clone)]
pub enum Layer {
    /// Convolution, ReLU, 2×2 pool (channels-last).
    ConvReluPool(FrozenConv),
    /// Channels-last `[b, h, w, c]` to PyTorch's flatten order `[b, c·h·w]`.
    Flatten,
    /// Linear layer, with a ReLU after it or not.
    Linear(FrozenLinear, bool),
}

/// A frozen network for `[3, lanes, cells]` inputs.
#[derive(Debug, Clone)]
pub struct Frozen {
    layers: Vec<Layer>,
    lanes: usize,
    cells: usize,
    out: usize,
    /// Side features per input, joined after the flatten (0: none).
    extra: usize,
    /// The phase-scoring design instead of `layers` ([`crate::scoring`]).
    scoring: Option<Box<crate::scoring::FrozenScoring>>,
}

/// 2×2 floor-mode max pool of `[b, h, w, c]`, dimensions below 2 zero-padded to 2.
fn pool(x: &[f32], b: usize, h: usize, w: usize, c: usize) -> (Vec<f32>, usize, usize) {
    let (ho, wo) = (h.max(2) / 2, w.max(2) / 2);
    let mut y = vec![f32::NEG_INFINITY; b * ho * wo * c];
    for n in 0..b {
        for oy in 0..ho {
            for ox in 0..wo {
                let dst = &mut y[((n * ho + oy) * wo + ox) * c..][..c];
                for (iy, ix) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                    let (iy, ix) = (2 * oy + iy, 2 * ox + ix);
                    if iy < h && ix < w {
                        let src = &x[((n * h + iy) * w + ix) * c..][..c];
                        dst.iter_mut().zip(src).for_each(|(d, &s)| *d = d.max(s));
                    } else {
                        dst.iter_mut().for_each(|d| *d = d.max(0.0));
                    }
                }
            }
        }
    }
    (y, ho, wo)
}

impl Frozen {
    /// A network of `layers` for `[3, lanes, cells]` inputs with `out` outputs.
    pub fn new(layers: Vec<Layer>, lanes: usize, cells: usize, out: usize) -> Self {
        Self {
            layers,
            lanes,
            cells,
            out,
            extra: 0,
            scoring: None,
        }
    }

    /// A frozen phase-scoring network ([`crate::scoring`]).
    pub fn scoring(net: crate::scoring::FrozenScoring) -> Self {
        let s = net.shape();
        Self {
            layers: Vec::new(),
            lanes: s.lanes,
            cells: s.cells,
            out: if s.critic { 1 } else { s.actions },
            extra: s.extra(),
            scoring: Some(Box::new(net)),
        }
    }

    /// The same network taking `extra` side features per input after its state,
    /// joined to the flattened features.
    pub fn with_extra(mut self, extra: usize) -> Self {
        self.extra = extra;
        self
    }

    /// Values per input: the state's `3·lanes·cells` and the side features.
    pub fn input_len(&self) -> usize {
        3 * self.lanes * self.cells + self.extra
    }

    /// Outputs per state.
    pub fn outputs(&self) -> usize {
        self.out
    }

    /// The outputs of a batch of normalised states laid end to end.
    ///
    /// # Shapes
    /// `[b, 3, lanes, cells]` (flat; each state followed by its `extra` side features)
    /// → `[b, out]` (flat).
    pub fn forward(&self, states: &[f32]) -> Result<Vec<f32>> {
        let (h0, w0) = (self.lanes, self.cells);
        let per = self.input_len();
        if states.is_empty() || !states.len().is_multiple_of(per) {
            candle_core::bail!(
                "{} values are not a batch of [3, {h0}, {w0}] states with {} side features",
                states.len(),
                self.extra
            );
        }
        if let Some(net) = &self.scoring {
            return net.forward(states);
        }
        let b = states.len() / per;
        // NCHW → NHWC.
        let mut x = vec![0.0f32; b * 3 * h0 * w0];
        for n in 0..b {
            for c in 0..3 {
                for i in 0..h0 * w0 {
                    x[(n * h0 * w0 + i) * 3 + c] = states[n * per + c * h0 * w0 + i];
                }
            }
        }
        let (mut h, mut w, mut c) = (h0, w0, 3);
        let mut y = Vec::new();
        for layer in &self.layers {
            match layer {
                Layer::ConvReluPool(conv) => {
                    let (ho, wo) = conv.forward(&x, b, h, w, &mut y)?;
                    y.iter_mut().for_each(|v| *v = v.max(0.0));
                    let (p, hp, wp) = pool(&y, b, ho, wo, conv.cout);
                    (x, h, w, c) = (p, hp, wp, conv.cout);
                }
                Layer::Flatten => {
                    let (row, e) = (c * h * w + self.extra, self.extra);
                    let mut f = vec![0.0f32; b * row];
                    for n in 0..b {
                        for i in 0..h * w {
                            for ch in 0..c {
                                f[n * row + ch * h * w + i] = x[(n * h * w + i) * c + ch];
                            }
                        }
                        // The side features after the flattened ones.
                        f[n * row + c * h * w..(n + 1) * row]
                            .copy_from_slice(&states[n * per + per - e..(n + 1) * per]);
                    }
                    x = f;
                }
                Layer::Linear(l, relu) => {
                    l.forward(&x, b, &mut y)?;
                    if *relu {
                        y.iter_mut().for_each(|v| *v = v.max(0.0));
                    }
                    std::mem::swap(&mut x, &mut y);
                }
            }
        }
        Ok(x)
    }
}

/// Softmax of one row of logits.
pub fn softmax_row(logits: &[f32]) -> Vec<f32> {
    let m = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let e: Vec<f32> = logits.iter().map(|&z| (z - m).exp()).collect();
    let s: f32 = e.iter().sum();
    e.into_iter().map(|v| v / s).collect()
}

/// A frozen greedy policy: what evaluation and deployment run.
#[derive(Debug, Clone)]
pub struct Policy {
    net: Frozen,
    /// Whether the outputs are logits (PPO's actor: scores are probabilities) or
    /// Q-values (DQN: scores are the Q-values).
    logits: bool,
}

impl Policy {
    /// The same phase-scoring policy for inputs of `lanes` rows and `actions` actions
    /// ([`crate::scoring`]: the weights fit any shape); `None` for a CNN.
    pub fn at_shape(&self, lanes: usize, actions: usize) -> Option<Self> {
        let net = self.net.scoring.as_ref()?.at_shape(lanes, actions);
        Some(Self {
            net: Frozen::scoring(net),
            logits: self.logits,
        })
    }

    /// Values per input it takes (state and side inputs).
    pub fn input_len(&self) -> usize {
        self.net.input_len()
    }

    /// PPO's actor: scores are the softmax probabilities.
    pub fn from_logits(net: Frozen) -> Self {
        Self { net, logits: true }
    }

    /// A Q-network: scores are the Q-values.
    pub fn from_q(net: Frozen) -> Self {
        Self { net, logits: false }
    }

    /// Greedy actions (the first maximum) and per-action scores for a batch of
    /// normalised states, as `Agent::greedy` gives them.
    pub fn greedy(&self, states: &[f32]) -> Result<Vec<(u32, Vec<f32>)>> {
        let out = self.net.forward(states)?;
        Ok(out
            .chunks(self.net.outputs())
            .map(|row| {
                let scores = if self.logits {
                    softmax_row(row)
                } else {
                    row.to_vec()
                };
                (argmax(&scores), scores)
            })
            .collect())
    }
}

/// PPO's actor and critic, frozen: what a training rollout samples from (weights
/// change only between rollouts).
#[derive(Debug, Clone)]
pub struct ActorCritic {
    /// The actor (8 logits).
    pub actor: Frozen,
    /// The critic (1 value).
    pub critic: Frozen,
}

impl ActorCritic {
    /// Action probabilities and values of a batch of normalised states, as
    /// `PpoAgent::policy` gives them.
    pub fn policy(&self, states: &[f32]) -> Result<(Vec<Vec<f32>>, Vec<f32>)> {
        self.policy_valid(states, &[])
    }

    /// [`ActorCritic::policy`] where state `j` has only its first `valid[j]` actions
    /// (a junction under a padded shared model, NETWORKS.md §6; a state beyond `valid`'s
    /// end has all its actions): its probabilities are
    /// the softmax over those logits alone — `valid[j]` of them, what masking the rest
    /// with −∞ gives — so sampling never picks a masked action.
    pub fn policy_valid(
        &self,
        states: &[f32],
        valid: &[usize],
    ) -> Result<(Vec<Vec<f32>>, Vec<f32>)> {
        let logits = self.actor.forward(states)?;
        let probs = logits
            .chunks(self.actor.outputs())
            .enumerate()
            .map(|(j, row)| {
                softmax_row(&row[..valid.get(j).map_or(row.len(), |&v| v.min(row.len()))])
            })
            .collect();
        Ok((probs, self.critic.forward(states)?))
    }
}

/// Rows of `outputs` values from a frozen net's flat output.
pub fn rows(net: &Frozen, states: &[f32]) -> Result<Vec<Vec<f32>>> {
    Ok(net
        .forward(states)?
        .chunks(net.outputs())
        .map(<[f32]>::to_vec)
        .collect())
}

/// The index of the first maximum: the greedy action of probabilities, logits or
/// Q-values alike (ties go to the lower phase, as PyTorch's `argmax`).
pub fn argmax(xs: &[f32]) -> u32 {
    let mut best = 0;
    for (i, &x) in xs.iter().enumerate() {
        if x > xs[best] {
            best = i;
        }
    }
    best as u32
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checkpoint::Agent;
    use crate::dqn::{DqnAgent, DqnConfig};
    use crate::nets::{init_rng, states_tensor, DqnNet, Params, PpoNet};
    use crate::ppo::{PpoAgent, PpoConfig};
    use candle_core::{Device, Module};

    fn states(b: usize, lanes: usize, cells: usize) -> Vec<f32> {
        (0..b * 3 * lanes * cells)
            .map(|i| ((i as f32) * 0.37).sin().abs())
            .collect()
    }

    fn close(a: &[f32], b: &[f32]) {
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= 1e-5 + 1e-4 * y.abs(), "{x} vs {y}");
        }
    }

    #[test]
    fn frozen_nets_equal_the_candle_nets_for_every_input_shape() {
        let dev = Device::Cpu;
        // 12×10 (VCL/FCL), 12×1 (one cell per lane: pools pad), 12×16 (n = 16).
        for (lanes, cells) in [(12, 10), (12, 1), (12, 16)] {
            let mut rng = init_rng(5);
            let mut p = Params::default();
            let actor = PpoNet::new(&mut p, "a", lanes, cells, 8, &mut rng, &dev).unwrap();
            let critic = PpoNet::new(&mut p, "c", lanes, cells, 1, &mut rng, &dev).unwrap();
            let dqn = DqnNet::new(&mut p, "d", lanes, cells, 0.0, &mut rng, &dev).unwrap();
            let xs = states(3, lanes, cells);
            let x = states_tensor(&xs, lanes, cells, &dev).unwrap();
            let flat = |t: candle_core::Tensor| t.flatten_all().unwrap().to_vec1::<f32>().unwrap();
            close(
                &actor.freeze(lanes, cells).unwrap().forward(&xs).unwrap(),
                &flat(actor.forward(&x).unwrap()),
            );
            close(
                &critic.freeze(lanes, cells).unwrap().forward(&xs).unwrap(),
                &flat(critic.forward(&x).unwrap()),
            );
            close(
                &dqn.freeze(lanes, cells).unwrap().forward(&xs).unwrap(),
                &flat(dqn.forward(&x).unwrap()),
            );
        }
    }

    /// With side features (the phase features, 17 per state) the frozen nets still
    /// equal the candle nets; the first linear layer takes flatten + 17 inputs, and the
    /// side features change the outputs (they are not ignored).
    #[test]
    fn side_features_join_after_the_flatten() {
        let (lanes, cells, extra) = (12, 10, 17);
        let per = 3 * lanes * cells + extra;
        let xs: Vec<f32> = (0..3 * per)
            .map(|i| ((i as f32) * 0.37).sin().abs())
            .collect();
        for agent in [
            Agent::Ppo(PpoAgent::with_extra(PpoConfig::default(), lanes, cells, extra, 9).unwrap()),
            Agent::Dqn(DqnAgent::with_extra(DqnConfig::default(), lanes, cells, extra, 9).unwrap()),
        ] {
            let want = agent.greedy(&xs).unwrap();
            let frozen = agent.freeze().unwrap();
            let got = frozen.greedy(&xs).unwrap();
            for ((a, s), (b, t)) in got.iter().zip(&want) {
                assert_eq!(a, b);
                close(s, t);
            }
            let mut other = xs.clone();
            for v in &mut other[per - extra..per] {
                *v = 1.0 - *v;
            }
            let moved = frozen.greedy(&other).unwrap();
            assert_ne!(moved[0].1, got[0].1, "the side features reach the output");
            assert_eq!(moved[1].1, got[1].1, "and only their own row's");
            assert!(frozen.greedy(&xs[..per - 1]).is_err());
        }
        let a = PpoAgent::with_extra(PpoConfig::default(), lanes, cells, extra, 9).unwrap();
        let l1 = a.params.get("actor.l1.weight").unwrap();
        assert_eq!(l1.dims(), [128, 576 + 17]);
        // Without side features the agent is the one it always was (same draws).
        let plain = PpoAgent::new(PpoConfig::default(), lanes, cells, 9).unwrap();
        let zero = PpoAgent::with_extra(PpoConfig::default(), lanes, cells, 0, 9).unwrap();
        let w = |a: &PpoAgent| {
            a.params
                .get("actor.c1.weight")
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1::<f32>()
                .unwrap()
        };
        assert_eq!(w(&plain), w(&zero));
        assert_eq!(w(&plain), w(&a), "the convolutions draw first, unchanged");
    }

    #[test]
    fn frozen_policy_acts_as_the_agent() {
        let xs = states(4, 12, 10);
        for agent in [
            Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 9).unwrap()),
            Agent::Dqn(DqnAgent::new(DqnConfig::default(), 12, 10, 9).unwrap()),
        ] {
            let want = agent.greedy(&xs).unwrap();
            let got = agent.freeze().unwrap().greedy(&xs).unwrap();
            for ((a, s), (b, t)) in got.iter().zip(&want) {
                assert_eq!(a, b);
                close(s, t);
            }
        }
        let p = Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 9).unwrap())
            .freeze()
            .unwrap();
        assert!(p.greedy(&xs[..100]).is_err(), "a partial state is an error");
        assert!(p.greedy(&[]).is_err());
    }

    #[test]
    fn frozen_actor_critic_equals_the_agents_policy() {
        let a = PpoAgent::new(PpoConfig::default(), 12, 10, 4).unwrap();
        let xs = states(3, 12, 10);
        let (p0, v0) = a.policy(&xs).unwrap();
        let (p1, v1) = a.freeze().unwrap().policy(&xs).unwrap();
        close(&v1, &v0);
        for (x, y) in p1.iter().zip(&p0) {
            close(x, y);
        }
        let d = DqnAgent::new(DqnConfig::default(), 12, 10, 4).unwrap();
        let q0 = d.q_values(&xs).unwrap();
        for (x, y) in rows(&d.freeze().unwrap(), &xs).unwrap().iter().zip(&q0) {
            close(x, y);
        }
    }

    #[test]
    fn pool_pads_and_floors_by_hand() {
        // One channel, 3×1: padded to 3×2, floor → 1×1 = max(1, 0, −2, 0) = 1.
        let (y, h, w) = pool(&[1.0, -2.0, 5.0], 1, 3, 1, 1);
        assert_eq!((y, h, w), (vec![1.0], 1, 1));
        // 2×2 of two channels: per-channel maxima.
        let (y, _, _) = pool(&[1., 8., 4., 2., 3., 6., 0., 7.], 1, 2, 2, 2);
        assert_eq!(y, vec![4., 8.]);
    }
}
