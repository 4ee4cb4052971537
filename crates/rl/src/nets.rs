//! The paper's networks (Tables 4–5) on candle, with layers built from ops whose
//! gradients are right.
//!
//! - Convolutions are im2col: the `k·k` shifted windows of the zero-padded input are
//!   concatenated on the channel axis and multiplied by the weight in one `matmul`
//!   (candle's stock `conv2d` is several times slower on these shapes).
//! - 2×2 max pools are built from `reshape` and `max` (candle's `max_pool2d` backward
//!   divides the gradient by k·k and routes odd sizes wrongly): crop to even sizes
//!   (floor mode), any dimension below 2 zero-padded to 2 first, then
//!   `reshape(b, c, h/2, 2, w/2, 2)` and a max over the two window axes.
//! - Weights use PyTorch's layouts and names (`c1.weight` `[out, in, kh, kw]`,
//!   `l1.weight` `[out, in]`) so its `state_dict`s load as they are; they are
//!   initialised from a seeded host RNG with PyTorch's default
//!   (Kaiming-uniform: U(±1/√fan_in) for weights and biases).
//!
//! Both networks accept any `[3, lanes, cells]` input: the flatten size is derived from
//! the input shape (576 for the PPO nets and 128 for the DQN at 12×10, as in PyTorch).

use candle_core::{DType, Device, Module, Tensor, Var, D};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Result type of this module.
pub type Result<T> = candle_core::Result<T>;

/// Named parameters in a fixed order (so saving, loading and optimising never depend
/// on hash-map order).
#[derive(Debug, Clone, Default)]
pub struct Params {
    /// `(name, variable)` in creation order.
    pub vars: Vec<(String, Var)>,
}

impl Params {
    /// Adds a variable.
    pub fn add(&mut self, name: String, t: Tensor) -> Result<Var> {
        let v = Var::from_tensor(&t)?;
        self.vars.push((name, v.clone()));
        Ok(v)
    }

    /// The variable called `name`.
    pub fn get(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// Number of scalar parameters.
    pub fn count(&self) -> usize {
        self.vars.iter().map(|(_, v)| v.elem_count()).sum()
    }
}

/// Uniform `U(−bound, bound)` values from `rng`.
fn uniform(rng: &mut ChaCha8Rng, n: usize, bound: f64) -> Vec<f32> {
    (0..n)
        .map(|_| (rng.random::<f64>() * 2.0 - 1.0) * bound)
        .map(|x| x as f32)
        .collect()
}

/// A convolution with stride 1, computed by im2col.
#[derive(Debug, Clone)]
pub struct Conv {
    /// `[out, in, k, k]`.
    pub weight: Var,
    /// `[out]`.
    pub bias: Var,
    k: usize,
    pad: usize,
    out: usize,
}

impl Conv {
    /// A `k×k` convolution `inp → out` with zero padding `pad`, named `prefix.weight`
    /// and `prefix.bias`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        p: &mut Params,
        prefix: &str,
        inp: usize,
        out: usize,
        k: usize,
        pad: usize,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        let fan_in = inp * k * k;
        let bound = 1.0 / (fan_in as f64).sqrt();
        let w = Tensor::from_vec(uniform(rng, out * fan_in, bound), (out, inp, k, k), dev)?;
        let b = Tensor::from_vec(uniform(rng, out, bound), out, dev)?;
        Ok(Self {
            weight: p.add(format!("{prefix}.weight"), w)?,
            bias: p.add(format!("{prefix}.bias"), b)?,
            k,
            pad,
            out,
        })
    }

    /// Output spatial size for input `(h, w)`.
    pub fn out_size(&self, h: usize, w: usize) -> (usize, usize) {
        (h + 2 * self.pad + 1 - self.k, w + 2 * self.pad + 1 - self.k)
    }
}

impl Conv {
    /// The im2col weight `[k·k·in + 1, out]`: rows in window-major, channel-minor order
    /// `(ky·k + kx)·in + c` (PyTorch's `[out, in, ky, kx]` permuted), plus the bias as
    /// the last row (the input gets a column of ones), so no broadcast op is needed.
    fn matrix(&self, c: usize) -> Result<Tensor> {
        let wm = self
            .weight
            .as_tensor()
            .permute((0, 2, 3, 1))?
            .reshape((self.out, self.k * self.k * c))?;
        let b = self.bias.as_tensor().reshape((self.out, 1))?;
        Tensor::cat(&[&wm, &b], 1)?.t()
    }

    /// The convolution on channels-last activations.
    ///
    /// # Shapes
    /// `[b, h, w, c]` → `[b, h + 2p − k + 1, w + 2p − k + 1, out]`.
    pub fn forward_nhwc(&self, x: &Tensor) -> Result<Tensor> {
        let (b, h, w, c) = x.dims4()?;
        let (ho, wo) = self.out_size(h, w);
        let col = crate::ops::im2col(x, self.k, self.pad)?;
        crate::matmul::matmul(&col, &self.matrix(c)?)?.reshape((b, ho, wo, self.out))
    }

    /// [`Conv::forward_nhwc`] from candle's own ops (shifted `narrow`s concatenated):
    /// the reference the hand-written kernel is tested against.
    pub fn forward_nhwc_composite(&self, x: &Tensor) -> Result<Tensor> {
        let (b, h, w, c) = x.dims4()?;
        let x = x
            .pad_with_zeros(1, self.pad, self.pad)?
            .pad_with_zeros(2, self.pad, self.pad)?;
        let (ho, wo) = self.out_size(h, w);
        let mut cols = Vec::with_capacity(self.k * self.k + 1);
        for ky in 0..self.k {
            for kx in 0..self.k {
                cols.push(x.narrow(1, ky, ho)?.narrow(2, kx, wo)?);
            }
        }
        cols.push(Tensor::ones((b, ho, wo, 1), x.dtype(), x.device())?);
        let col = Tensor::cat(&cols, 3)?.reshape((b * ho * wo, self.k * self.k * c + 1))?;
        col.matmul(&self.matrix(c)?)?.reshape((b, ho, wo, self.out))
    }
}

impl Module for Conv {
    /// # Shapes
    /// `[b, c, h, w]` → `[b, out, h + 2p − k + 1, w + 2p − k + 1]`.
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        self.forward_nhwc(&x.permute((0, 2, 3, 1))?.contiguous()?)?
            .permute((0, 3, 1, 2))?
            .contiguous()
    }
}

/// A fully connected layer in PyTorch's layout.
#[derive(Debug, Clone)]
pub struct Linear {
    /// `[out, in]`.
    pub weight: Var,
    /// `[out]`.
    pub bias: Var,
}

impl Linear {
    /// `inp → out`, named `prefix.weight` / `prefix.bias`.
    pub fn new(
        p: &mut Params,
        prefix: &str,
        inp: usize,
        out: usize,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        let bound = 1.0 / (inp as f64).sqrt();
        let w = Tensor::from_vec(uniform(rng, out * inp, bound), (out, inp), dev)?;
        let b = Tensor::from_vec(uniform(rng, out, bound), out, dev)?;
        Ok(Self {
            weight: p.add(format!("{prefix}.weight"), w)?,
            bias: p.add(format!("{prefix}.bias"), b)?,
        })
    }
}

impl Module for Linear {
    /// # Shapes
    /// `[b, in]` → `[b, out]`.
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        crate::matmul::matmul(x, &self.weight.as_tensor().t()?)?
            .broadcast_add(self.bias.as_tensor())
    }
}

fn host(v: &Var) -> Result<Vec<f32>> {
    v.as_tensor().flatten_all()?.to_vec1::<f32>()
}

impl Conv {
    /// The frozen copy of this convolution for [`crate::infer`].
    fn freeze(&self) -> Result<crate::infer::FrozenConv> {
        let cin = self.weight.dims()[1];
        Ok(crate::infer::FrozenConv::new(
            &host(&self.weight)?,
            &host(&self.bias)?,
            cin,
            self.k,
            self.pad,
        ))
    }
}

impl Linear {
    /// The frozen copy of this layer for [`crate::infer`].
    pub(crate) fn freeze(&self) -> Result<crate::infer::FrozenLinear> {
        Ok(crate::infer::FrozenLinear::new(
            &host(&self.weight)?,
            &host(&self.bias)?,
        ))
    }
}

/// Output size of the 2×2 floor-mode pool (after padding dimensions below 2).
pub fn pool_size(h: usize, w: usize) -> (usize, usize) {
    (h.max(2) / 2, w.max(2) / 2)
}

/// 2×2 max pool, floor mode, dimensions below 2 zero-padded to 2 first.
///
/// # Shapes
/// `[b, c, h, w]` → `[b, c, max(h,2)/2, max(w,2)/2]`.
pub fn max_pool2(x: &Tensor) -> Result<Tensor> {
    let (_, _, h, w) = x.dims4()?;
    let mut x = x.clone();
    if h < 2 {
        x = x.pad_with_zeros(2, 0, 2 - h)?;
    }
    if w < 2 {
        x = x.pad_with_zeros(3, 0, 2 - w)?;
    }
    let (b, c, h, w) = x.dims4()?;
    let (ho, wo) = (h / 2, w / 2);
    let x = x.narrow(2, 0, ho * 2)?.narrow(3, 0, wo * 2)?;
    x.reshape((b, c, ho, 2, wo, 2))?.max(5)?.max(3)
}

/// [`max_pool2`] on channels-last activations (the hand-written kernel).
///
/// # Shapes
/// `[b, h, w, c]` → `[b, max(h,2)/2, max(w,2)/2, c]`.
pub fn max_pool2_nhwc(x: &Tensor) -> Result<Tensor> {
    crate::ops::max_pool2(x)
}

/// [`max_pool2_nhwc`] from candle's own ops: the reference in tests.
pub fn max_pool2_nhwc_composite(x: &Tensor) -> Result<Tensor> {
    let (_, h, w, _) = x.dims4()?;
    let mut x = x.clone();
    if h < 2 {
        x = x.pad_with_zeros(1, 0, 2 - h)?;
    }
    if w < 2 {
        x = x.pad_with_zeros(2, 0, 2 - w)?;
    }
    let (b, h, w, c) = x.dims4()?;
    let (ho, wo) = (h / 2, w / 2);
    let x = x.narrow(1, 0, ho * 2)?.narrow(2, 0, wo * 2)?;
    x.reshape((b, ho, 2, wo, 2, c))?.max(4)?.max(2)
}

/// Channels-first input `[b, c, h, w]` to channels-last, and the last activation back to
/// PyTorch's flatten order `(c, h, w)`.
fn to_nhwc(x: &Tensor) -> Result<Tensor> {
    x.permute((0, 2, 3, 1))?.contiguous()
}

fn flatten_nchw(x: &Tensor) -> Result<Tensor> {
    x.permute((0, 3, 1, 2))?.contiguous()?.flatten_from(1)
}

/// One stage of a network: an architecture is a list of these, from which both the
/// candle network (training) and its frozen copy (inference, [`crate::infer`]) are
/// built, so the two cannot drift apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// A `k×k` convolution to `out` channels with zero padding `pad`, then ReLU and a
    /// 2×2 max pool.
    ConvReluPool {
        /// Output channels.
        out: usize,
        /// Kernel size.
        k: usize,
        /// Zero padding.
        pad: usize,
    },
    /// Channels-last activations to PyTorch's `(c, h, w)` flatten order.
    Flatten,
    /// A fully connected layer to `out` features, then ReLU.
    LinearRelu {
        /// Output features.
        out: usize,
    },
    /// Dropout, in training only (the caller supplies the mask).
    Dropout,
    /// The last layer: fully connected to the network's outputs, no activation.
    Output,
}

/// The PPO actor or critic (Table 5): Conv2×2(32)–Pool–Conv2×2(64)–Pool–Flatten–FC128–
/// FC256–out, ReLU, padding 1.
pub const PPO_ARCH: [Stage; 6] = [
    Stage::ConvReluPool {
        out: 32,
        k: 2,
        pad: 1,
    },
    Stage::ConvReluPool {
        out: 64,
        k: 2,
        pad: 1,
    },
    Stage::Flatten,
    Stage::LinearRelu { out: 128 },
    Stage::LinearRelu { out: 256 },
    Stage::Output,
];

/// The DQN (Table 4): three Conv3×3 (32, 64, 128) each with a 2×2 pool, Flatten,
/// FC128, dropout, the Q-values.
pub const DQN_ARCH: [Stage; 7] = [
    Stage::ConvReluPool {
        out: 32,
        k: 3,
        pad: 1,
    },
    Stage::ConvReluPool {
        out: 64,
        k: 3,
        pad: 1,
    },
    Stage::ConvReluPool {
        out: 128,
        k: 3,
        pad: 1,
    },
    Stage::Flatten,
    Stage::LinearRelu { out: 128 },
    Stage::Dropout,
    Stage::Output,
];

/// A built stage.
#[derive(Debug, Clone)]
enum Built {
    ConvReluPool(Conv),
    Flatten,
    Linear(Linear, bool),
    Dropout,
}

/// A network built from an architecture ([`Stage`]s) for `[3, lanes, cells]` inputs:
/// convolutions named `c1, c2, …` and linear layers `l1, l2, …` in order, initialised
/// in that order from the seeded RNG (PyTorch's names and draw order).
#[derive(Debug, Clone)]
pub struct Net {
    stages: Vec<Built>,
    out: usize,
    lanes: usize,
    cells: usize,
    /// Side features joined after the flatten (the phase features; 0: none).
    extra: usize,
}

impl Net {
    /// Builds `arch` for `[3, lanes, cells]` inputs with `out` outputs, parameters named
    /// `{prefix}.c1.weight`, ….
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        arch: &[Stage],
        p: &mut Params,
        prefix: &str,
        lanes: usize,
        cells: usize,
        out: usize,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        Self::with_extra(arch, p, prefix, lanes, cells, 0, out, rng, dev)
    }

    /// [`Net::new`] with `extra` side features per input (the phase features), joined
    /// to the flattened convolution features: the first linear layer takes
    /// `flatten + extra` inputs. With `extra = 0` it is [`Net::new`] exactly (same
    /// draws, same weights).
    #[allow(clippy::too_many_arguments)]
    pub fn with_extra(
        arch: &[Stage],
        p: &mut Params,
        prefix: &str,
        lanes: usize,
        cells: usize,
        extra: usize,
        out: usize,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        let (mut c, mut h, mut w, mut feat) = (3, lanes, cells, 0);
        let (mut convs, mut linears) = (0, 0);
        let mut stages = Vec::with_capacity(arch.len());
        for st in arch {
            let mut linear = |p: &mut Params, inp: usize, to: usize, rng: &mut ChaCha8Rng| {
                linears += 1;
                Linear::new(p, &format!("{prefix}.l{linears}"), inp, to, rng, dev)
            };
            stages.push(match *st {
                Stage::ConvReluPool { out, k, pad } => {
                    convs += 1;
                    let conv =
                        Conv::new(p, &format!("{prefix}.c{convs}"), c, out, k, pad, rng, dev)?;
                    let (ho, wo) = conv.out_size(h, w);
                    (c, h, w) = (out, pool_size(ho, wo).0, pool_size(ho, wo).1);
                    Built::ConvReluPool(conv)
                }
                Stage::Flatten => {
                    feat = c * h * w + extra;
                    Built::Flatten
                }
                Stage::LinearRelu { out } => {
                    let l = linear(p, feat, out, rng)?;
                    feat = out;
                    Built::Linear(l, true)
                }
                Stage::Dropout => Built::Dropout,
                Stage::Output => Built::Linear(linear(p, feat, out, rng)?, false),
            });
        }
        Ok(Self {
            stages,
            out,
            lanes,
            cells,
            extra,
        })
    }

    /// Side features per input (0: none).
    pub fn extra(&self) -> usize {
        self.extra
    }

    /// The outputs; with `mask` (0 or 1/(1−p) per feature, drawn by the caller from a
    /// seeded host RNG) the dropout stages apply it, without they pass through.
    ///
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, out]`; with side features `[b, 3·lanes·cells +
    /// extra]` (each state flat, its side features after it) → `[b, out]`; `mask`
    /// `[b, features at the dropout]`.
    pub fn forward_masked(&self, x: &Tensor, mask: Option<&Tensor>) -> Result<Tensor> {
        let (img, side) = if x.rank() == 2 {
            let b = x.dim(0)?;
            let per = 3 * self.lanes * self.cells;
            let img = x
                .narrow(1, 0, per)?
                .reshape((b, 3, self.lanes, self.cells))?;
            (img, Some(x.narrow(1, per, self.extra)?))
        } else {
            (x.clone(), None)
        };
        let mut x = to_nhwc(&img)?;
        for st in &self.stages {
            x = match st {
                Built::ConvReluPool(c) => max_pool2_nhwc(&crate::ops::relu(&c.forward_nhwc(&x)?)?)?,
                Built::Flatten => match &side {
                    Some(s) => Tensor::cat(&[&flatten_nchw(&x)?, s], 1)?,
                    None => flatten_nchw(&x)?,
                },
                Built::Linear(l, true) => crate::ops::relu(&l.forward(&x)?)?,
                Built::Linear(l, false) => l.forward(&x)?,
                Built::Dropout => match mask {
                    Some(m) => x.mul(m)?,
                    None => x,
                },
            };
        }
        Ok(x)
    }

    /// A frozen copy of the current weights for fast inference ([`crate::infer`]; no
    /// dropout).
    pub fn freeze(&self, lanes: usize, cells: usize) -> Result<crate::infer::Frozen> {
        use crate::infer::Layer;
        let mut layers = Vec::with_capacity(self.stages.len());
        for st in &self.stages {
            match st {
                Built::ConvReluPool(c) => layers.push(Layer::ConvReluPool(c.freeze()?)),
                Built::Flatten => layers.push(Layer::Flatten),
                Built::Linear(l, relu) => layers.push(Layer::Linear(l.freeze()?, *relu)),
                Built::Dropout => {}
            }
        }
        Ok(crate::infer::Frozen::new(layers, lanes, cells, self.out).with_extra(self.extra))
    }
}

impl Module for Net {
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, out]` (no dropout).
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        self.forward_masked(x, None)
    }
}

/// The PPO actor or critic ([`PPO_ARCH`]).
#[derive(Debug, Clone)]
pub struct PpoNet(Net);

impl PpoNet {
    /// A network for `[3, lanes, cells]` inputs with `out` outputs, parameters named
    /// `{prefix}.c1.weight`, ….
    pub fn new(
        p: &mut Params,
        prefix: &str,
        lanes: usize,
        cells: usize,
        out: usize,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        Net::new(&PPO_ARCH, p, prefix, lanes, cells, out, rng, dev).map(Self)
    }

    /// [`PpoNet::new`] with `extra` side features after the flatten.
    #[allow(clippy::too_many_arguments)]
    pub fn with_extra(
        p: &mut Params,
        prefix: &str,
        lanes: usize,
        cells: usize,
        extra: usize,
        out: usize,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        Net::with_extra(&PPO_ARCH, p, prefix, lanes, cells, extra, out, rng, dev).map(Self)
    }

    /// A frozen copy of the current weights for fast inference ([`crate::infer`]).
    pub fn freeze(&self, lanes: usize, cells: usize) -> Result<crate::infer::Frozen> {
        self.0.freeze(lanes, cells)
    }
}

impl Module for PpoNet {
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, out]` (logits for the actor, value for the critic).
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        self.0.forward(x)
    }
}

/// The DQN ([`DQN_ARCH`]) with its Q-values, one per action (8 on the testbed).
#[derive(Debug, Clone)]
pub struct DqnNet {
    net: Net,
    /// Dropout probability before the last layer (applied only in training).
    pub dropout: f64,
}

impl DqnNet {
    /// A network for `[3, lanes, cells]` inputs, parameters named `{prefix}.c1.weight`, ….
    pub fn new(
        p: &mut Params,
        prefix: &str,
        lanes: usize,
        cells: usize,
        dropout: f64,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        Self::with_extra(p, prefix, lanes, cells, 0, dropout, rng, dev)
    }

    /// [`DqnNet::new`] with `extra` side features after the flatten.
    #[allow(clippy::too_many_arguments)]
    pub fn with_extra(
        p: &mut Params,
        prefix: &str,
        lanes: usize,
        cells: usize,
        extra: usize,
        dropout: f64,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        Self::with_actions(p, prefix, (lanes, cells, extra), 8, dropout, rng, dev)
    }

    /// [`DqnNet::with_extra`] for input shape `(lanes, cells, extra)` with `actions`
    /// Q-values (8 on the testbed).
    pub fn with_actions(
        p: &mut Params,
        prefix: &str,
        (lanes, cells, extra): (usize, usize, usize),
        actions: usize,
        dropout: f64,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        let net = Net::with_extra(&DQN_ARCH, p, prefix, lanes, cells, extra, actions, rng, dev)?;
        Ok(Self { net, dropout })
    }

    /// Q-values; with `mask` (a `[b, 128]` tensor of 0 or 1/(1−p), drawn by the caller
    /// from a seeded host RNG) dropout is applied before the last layer.
    ///
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, 8]`.
    pub fn forward_masked(&self, x: &Tensor, mask: Option<&Tensor>) -> Result<Tensor> {
        self.net.forward_masked(x, mask)
    }

    /// A frozen copy of the current weights for fast inference (no dropout).
    pub fn freeze(&self, lanes: usize, cells: usize) -> Result<crate::infer::Frozen> {
        self.net.freeze(lanes, cells)
    }
}

impl Module for DqnNet {
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, 8]` (no dropout).
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        self.net.forward(x)
    }
}

pub use crate::infer::argmax;

/// A seeded RNG for initialisation.
pub fn init_rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Softmax probabilities of `[b, n]` logits.
///
/// # Shapes
/// `[b, n]` → `[b, n]`.
pub fn softmax(logits: &Tensor) -> Result<Tensor> {
    candle_nn::ops::softmax(logits, D::Minus1)
}

/// A `[b, 3, lanes, cells]` f32 tensor from `b` flat states laid end to end.
pub fn states_tensor(data: &[f32], lanes: usize, cells: usize, dev: &Device) -> Result<Tensor> {
    let per = 3 * lanes * cells;
    Tensor::from_slice(data, (data.len() / per, 3, lanes, cells), dev)
}

/// The network input for `b` flat inputs laid end to end, each a state and its
/// `extra` side features: `[b, 3, lanes, cells]` without side features (as
/// [`states_tensor`]), `[b, 3·lanes·cells + extra]` with them.
pub fn inputs_tensor(
    data: &[f32],
    lanes: usize,
    cells: usize,
    extra: usize,
    dev: &Device,
) -> Result<Tensor> {
    if extra == 0 {
        return states_tensor(data, lanes, cells, dev);
    }
    let per = 3 * lanes * cells + extra;
    Tensor::from_slice(data, (data.len() / per, per), dev)
}

/// `DType::F32` everywhere.
pub const DTYPE: DType = DType::F32;

#[cfg(test)]
mod tests;
