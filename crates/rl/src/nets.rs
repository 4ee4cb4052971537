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
    fn freeze(&self) -> Result<crate::infer::FrozenLinear> {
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

/// The PPO actor or critic (Table 5): Conv2×2(32)–Pool–Conv2×2(64)–Pool–Flatten–FC128–
/// FC256–out, ReLU, padding 1.
#[derive(Debug, Clone)]
pub struct PpoNet {
    c1: Conv,
    c2: Conv,
    l1: Linear,
    l2: Linear,
    l3: Linear,
}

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
        let c1 = Conv::new(p, &format!("{prefix}.c1"), 3, 32, 2, 1, rng, dev)?;
        let c2 = Conv::new(p, &format!("{prefix}.c2"), 32, 64, 2, 1, rng, dev)?;
        let (h, w) = c1.out_size(lanes, cells);
        let (h, w) = pool_size(h, w);
        let (h, w) = c2.out_size(h, w);
        let (h, w) = pool_size(h, w);
        let flat = 64 * h * w;
        let l1 = Linear::new(p, &format!("{prefix}.l1"), flat, 128, rng, dev)?;
        let l2 = Linear::new(p, &format!("{prefix}.l2"), 128, 256, rng, dev)?;
        let l3 = Linear::new(p, &format!("{prefix}.l3"), 256, out, rng, dev)?;
        Ok(Self { c1, c2, l1, l2, l3 })
    }
}

impl PpoNet {
    /// A frozen copy of the current weights for fast inference ([`crate::infer`]).
    pub fn freeze(&self, lanes: usize, cells: usize) -> Result<crate::infer::Frozen> {
        use crate::infer::Layer;
        Ok(crate::infer::Frozen::new(
            vec![
                Layer::ConvReluPool(self.c1.freeze()?),
                Layer::ConvReluPool(self.c2.freeze()?),
                Layer::Flatten,
                Layer::Linear(self.l1.freeze()?, true),
                Layer::Linear(self.l2.freeze()?, true),
                Layer::Linear(self.l3.freeze()?, false),
            ],
            lanes,
            cells,
            self.l3.bias.elem_count(),
        ))
    }
}

impl Module for PpoNet {
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, out]` (logits for the actor, value for the critic).
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let x = max_pool2_nhwc(&crate::ops::relu(&self.c1.forward_nhwc(&to_nhwc(x)?)?)?)?;
        let x = max_pool2_nhwc(&crate::ops::relu(&self.c2.forward_nhwc(&x)?)?)?;
        let x = flatten_nchw(&x)?;
        let x = crate::ops::relu(&self.l1.forward(&x)?)?;
        let x = crate::ops::relu(&self.l2.forward(&x)?)?;
        self.l3.forward(&x)
    }
}

/// The DQN (Table 4): three Conv3×3 (32, 64, 128) each with a 2×2 pool, Flatten, FC128,
/// dropout, 8 linear outputs.
#[derive(Debug, Clone)]
pub struct DqnNet {
    c1: Conv,
    c2: Conv,
    c3: Conv,
    l1: Linear,
    l2: Linear,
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
        let c1 = Conv::new(p, &format!("{prefix}.c1"), 3, 32, 3, 1, rng, dev)?;
        let c2 = Conv::new(p, &format!("{prefix}.c2"), 32, 64, 3, 1, rng, dev)?;
        let c3 = Conv::new(p, &format!("{prefix}.c3"), 64, 128, 3, 1, rng, dev)?;
        let (mut h, mut w) = (lanes, cells);
        for c in [&c1, &c2, &c3] {
            let s = c.out_size(h, w);
            (h, w) = pool_size(s.0, s.1);
        }
        let l1 = Linear::new(p, &format!("{prefix}.l1"), 128 * h * w, 128, rng, dev)?;
        let l2 = Linear::new(p, &format!("{prefix}.l2"), 128, 8, rng, dev)?;
        Ok(Self {
            c1,
            c2,
            c3,
            l1,
            l2,
            dropout,
        })
    }

    /// Q-values; with `mask` (a `[b, 128]` tensor of 0 or 1/(1−p), drawn by the caller
    /// from a seeded host RNG) dropout is applied before the last layer.
    ///
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, 8]`.
    pub fn forward_masked(&self, x: &Tensor, mask: Option<&Tensor>) -> Result<Tensor> {
        let mut x = to_nhwc(x)?;
        for c in [&self.c1, &self.c2, &self.c3] {
            x = max_pool2_nhwc(&crate::ops::relu(&c.forward_nhwc(&x)?)?)?;
        }
        let x = flatten_nchw(&x)?;
        let mut x = crate::ops::relu(&self.l1.forward(&x)?)?;
        if let Some(m) = mask {
            x = x.mul(m)?;
        }
        self.l2.forward(&x)
    }
}

impl DqnNet {
    /// A frozen copy of the current weights for fast inference (no dropout).
    pub fn freeze(&self, lanes: usize, cells: usize) -> Result<crate::infer::Frozen> {
        use crate::infer::Layer;
        Ok(crate::infer::Frozen::new(
            vec![
                Layer::ConvReluPool(self.c1.freeze()?),
                Layer::ConvReluPool(self.c2.freeze()?),
                Layer::ConvReluPool(self.c3.freeze()?),
                Layer::Flatten,
                Layer::Linear(self.l1.freeze()?, true),
                Layer::Linear(self.l2.freeze()?, false),
            ],
            lanes,
            cells,
            self.l2.bias.elem_count(),
        ))
    }
}

impl Module for DqnNet {
    /// # Shapes
    /// `[b, 3, lanes, cells]` → `[b, 8]` (no dropout).
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        self.forward_masked(x, None)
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

/// `DType::F32` everywhere.
pub const DTYPE: DType = DType::F32;

#[cfg(test)]
mod tests {
    use super::*;

    fn dev() -> Device {
        Device::Cpu
    }

    #[test]
    fn output_shapes_for_any_partition() {
        for (lanes, cells) in [(12, 10), (12, 1), (12, 16)] {
            let mut p = Params::default();
            let mut rng = init_rng(1);
            let a = PpoNet::new(&mut p, "actor", lanes, cells, 8, &mut rng, &dev()).unwrap();
            let c = PpoNet::new(&mut p, "critic", lanes, cells, 1, &mut rng, &dev()).unwrap();
            let q = DqnNet::new(&mut p, "q", lanes, cells, 0.1, &mut rng, &dev()).unwrap();
            let x = Tensor::ones((4, 3, lanes, cells), DType::F32, &dev()).unwrap();
            assert_eq!(a.forward(&x).unwrap().dims(), &[4, 8]);
            assert_eq!(c.forward(&x).unwrap().dims(), &[4, 1]);
            assert_eq!(q.forward(&x).unwrap().dims(), &[4, 8]);
        }
        // Flatten sizes at 12×10 as in PyTorch: 576 (PPO) and 128 (DQN).
        let mut p = Params::default();
        let mut rng = init_rng(1);
        PpoNet::new(&mut p, "a", 12, 10, 8, &mut rng, &dev()).unwrap();
        DqnNet::new(&mut p, "q", 12, 10, 0.1, &mut rng, &dev()).unwrap();
        assert_eq!(p.get("a.l1.weight").unwrap().dims(), &[128, 576]);
        assert_eq!(p.get("q.l1.weight").unwrap().dims(), &[128, 128]);
    }

    #[test]
    fn conv_matches_direct_sum() {
        // A 2×2 conv, padding 1, on a 1×1×2×3 input, against the definition.
        let mut p = Params::default();
        let mut rng = init_rng(3);
        let conv = Conv::new(&mut p, "c", 1, 2, 2, 1, &mut rng, &dev()).unwrap();
        let xs = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0];
        let x = Tensor::from_slice(&xs, (1, 1, 2, 3), &dev()).unwrap();
        let y = conv.forward(&x).unwrap();
        assert_eq!(y.dims(), &[1, 2, 3, 4]);
        let w: Vec<f32> = conv.weight.flatten_all().unwrap().to_vec1().unwrap();
        let b: Vec<f32> = conv.bias.to_vec1().unwrap();
        let y: Vec<f32> = y.flatten_all().unwrap().to_vec1().unwrap();
        let at = |r: i64, c: i64| {
            if (0..2).contains(&r) && (0..3).contains(&c) {
                xs[(r * 3 + c) as usize]
            } else {
                0.0
            }
        };
        for o in 0..2 {
            for i in 0..3i64 {
                for j in 0..4i64 {
                    let mut s = b[o];
                    for ky in 0..2i64 {
                        for kx in 0..2i64 {
                            s += w[o * 4 + (ky * 2 + kx) as usize] * at(i - 1 + ky, j - 1 + kx);
                        }
                    }
                    let got = y[o * 12 + (i * 4 + j) as usize];
                    assert!((got - s).abs() < 1e-5, "o{o} ({i},{j}): {got} vs {s}");
                }
            }
        }
    }

    /// Finite-difference gradient check of every layer we wrote, on odd sizes.
    #[test]
    fn gradients_match_finite_differences() {
        let d = dev();
        let mut p = Params::default();
        let mut rng = init_rng(5);
        let conv = Conv::new(&mut p, "c", 2, 3, 3, 1, &mut rng, &d).unwrap();
        let lin = Linear::new(&mut p, "l", 6, 2, &mut rng, &d).unwrap(); // 3 channels × 2 × 1
        let xs: Vec<f32> = (0..2 * 5 * 3).map(|i| ((i as f32) * 0.37).sin()).collect();
        let x = Var::from_tensor(&Tensor::from_slice(&xs, (1, 2, 5, 3), &d).unwrap()).unwrap();
        let f = |x: &Tensor| -> Tensor {
            let y = max_pool2(&conv.forward(x).unwrap().relu().unwrap()).unwrap(); // [1,3,2,1]
            let y = lin.forward(&y.flatten_from(1).unwrap()).unwrap();
            (y.sqr().unwrap().sum_all().unwrap() * 0.5).unwrap()
        };
        let loss = f(x.as_tensor());
        let grads = loss.backward().unwrap();
        let check = |v: &Var, name: &str| {
            let g: Vec<f32> = grads
                .get(v.as_tensor())
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1()
                .unwrap();
            let base: Vec<f32> = v.flatten_all().unwrap().to_vec1().unwrap();
            let shape = v.shape().clone();
            for k in (0..base.len()).step_by(base.len().div_ceil(12)) {
                let eps = 1e-2f32;
                let mut up = base.clone();
                up[k] += eps;
                let mut dn = base.clone();
                dn[k] -= eps;
                v.set(&Tensor::from_vec(up, shape.clone(), &d).unwrap())
                    .unwrap();
                let lu: f32 = f(x.as_tensor()).to_scalar().unwrap();
                v.set(&Tensor::from_vec(dn, shape.clone(), &d).unwrap())
                    .unwrap();
                let ld: f32 = f(x.as_tensor()).to_scalar().unwrap();
                v.set(&Tensor::from_vec(base.clone(), shape.clone(), &d).unwrap())
                    .unwrap();
                let fd = (lu - ld) / (2.0 * eps);
                assert!(
                    (fd - g[k]).abs() <= 2e-2 * (1.0 + fd.abs()),
                    "{name}[{k}]: analytic {} vs numeric {fd}",
                    g[k]
                );
            }
        };
        check(&conv.weight, "conv.weight");
        check(&conv.bias, "conv.bias");
        check(&lin.weight, "lin.weight");
        check(&x, "input");
    }

    /// The hand-written im2col and pool kernels equal the composite-op versions, values
    /// and gradients, on odd and sub-2 sizes.
    #[test]
    fn kernels_equal_composite_ops() {
        let d = dev();
        for (h, w, c, k, pad) in [
            (5usize, 3usize, 2usize, 3usize, 1usize),
            (4, 1, 3, 2, 1),
            (1, 1, 2, 3, 1),
            (7, 6, 4, 2, 1),
        ] {
            let mut p = Params::default();
            let mut rng = init_rng(h as u64 * 31 + w as u64);
            let conv = Conv::new(&mut p, "c", c, 5, k, pad, &mut rng, &d).unwrap();
            let xs: Vec<f32> = (0..2 * h * w * c)
                .map(|i| ((i as f32) * 0.61).sin())
                .collect();
            let x = Var::from_tensor(&Tensor::from_slice(&xs, (2, h, w, c), &d).unwrap()).unwrap();
            let run = |fast: bool| {
                let y = if fast {
                    conv.forward_nhwc(x.as_tensor())
                } else {
                    conv.forward_nhwc_composite(x.as_tensor())
                }
                .unwrap();
                let y = y.relu().unwrap();
                let z = if fast {
                    max_pool2_nhwc(&y)
                } else {
                    max_pool2_nhwc_composite(&y)
                }
                .unwrap();
                let loss = (z.sqr().unwrap().sum_all().unwrap() * 0.5).unwrap();
                let g = loss.backward().unwrap();
                let flat = |t: &Tensor| t.flatten_all().unwrap().to_vec1::<f32>().unwrap();
                (
                    flat(&z),
                    flat(g.get(x.as_tensor()).unwrap()),
                    flat(g.get(conv.weight.as_tensor()).unwrap()),
                    flat(g.get(conv.bias.as_tensor()).unwrap()),
                )
            };
            let (a, b) = (run(true), run(false));
            let close = |u: &[f32], v: &[f32], what: &str| {
                assert_eq!(u.len(), v.len(), "{what}");
                for (x, y) in u.iter().zip(v) {
                    assert!(
                        (x - y).abs() <= 1e-5 * (1.0 + y.abs()),
                        "{what} ({h}x{w}x{c} k{k}): {x} vs {y}"
                    );
                }
            };
            close(&a.0, &b.0, "output");
            close(&a.1, &b.1, "input grad");
            close(&a.2, &b.2, "weight grad");
            close(&a.3, &b.3, "bias grad");
        }
    }

    #[test]
    fn pool_routes_gradient_like_pytorch() {
        // 3×3 input, floor mode: one 2×2 window over rows/cols 0–1; its max (value 5 at
        // (1,1)) gets gradient 1, everything else 0 (candle's max_pool2d would give 0.25).
        let d = dev();
        let x = Var::from_tensor(
            &Tensor::from_slice(
                &[1.0f32, 2.0, 9.0, 3.0, 5.0, 9.0, 9.0, 9.0, 9.0],
                (1, 1, 3, 3),
                &d,
            )
            .unwrap(),
        )
        .unwrap();
        let y = max_pool2(x.as_tensor()).unwrap();
        assert_eq!(y.dims(), &[1, 1, 1, 1]);
        let g = y.sum_all().unwrap().backward().unwrap();
        let g: Vec<f32> = g
            .get(x.as_tensor())
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1()
            .unwrap();
        assert_eq!(g, vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    }
}
