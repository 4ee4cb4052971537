//! Hand-written CPU kernels, as candle custom ops with their own backward passes, for
//! the two layers whose composite-op versions spend most of a training step copying:
//! - [`im2col`]: channels-last input `[b, h, w, c]` → rows `[b·ho·wo, k·k·c + 1]`
//!   (window-major, channel-minor, plus a trailing 1 for the bias); backward is the
//!   col2im accumulation;
//! - [`max_pool2`]: 2×2 floor-mode max pool on `[b, h, w, c]`, dimensions below 2 padded
//!   with zeros; backward routes each gradient to the first maximum of its window, as
//!   PyTorch does.
//!
//! Both are checked against the composite-op versions and finite differences in the
//! tests, and end to end by the PyTorch parity test.

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};

/// The f32 values of a CPU storage (every vclight kernel takes f32).
pub(crate) fn f32_storage(s: &CpuStorage) -> Result<&[f32]> {
    match s {
        CpuStorage::F32(v) => Ok(v.as_slice()),
        _ => candle_core::bail!("vclight ops take f32 tensors"),
    }
}

fn contiguous<'a>(s: &'a CpuStorage, l: &Layout) -> Result<&'a [f32]> {
    let data = f32_storage(s)?;
    match l.contiguous_offsets() {
        Some((a, b)) => Ok(&data[a..b]),
        None => candle_core::bail!("vclight ops need contiguous inputs"),
    }
}

/// im2col with padding `pad` and window `k`.
#[derive(Debug, Clone, Copy)]
struct Im2Col {
    k: usize,
    pad: usize,
}

impl Im2Col {
    fn dims(&self, l: &Layout) -> Result<(usize, usize, usize, usize, usize, usize)> {
        let (b, h, w, c) = l.shape().dims4()?;
        let ho = h + 2 * self.pad + 1 - self.k;
        let wo = w + 2 * self.pad + 1 - self.k;
        Ok((b, h, w, c, ho, wo))
    }
}

impl Im2Col {
    /// Calls `f(row, column offset, input offset)` for every in-bounds window position:
    /// the `c` values at `input offset` belong at `row · cols + column offset`.
    fn visit(
        &self,
        (b, h, w, c, ho, wo): (usize, usize, usize, usize, usize, usize),
        mut f: impl FnMut(usize, usize, usize),
    ) {
        let (k, pad) = (self.k, self.pad as isize);
        for bi in 0..b {
            for oy in 0..ho {
                for ox in 0..wo {
                    let row = (bi * ho + oy) * wo + ox;
                    for ky in 0..k {
                        let iy = oy as isize + ky as isize - pad;
                        if iy < 0 || iy >= h as isize {
                            continue;
                        }
                        for kx in 0..k {
                            let ix = ox as isize + kx as isize - pad;
                            if ix < 0 || ix >= w as isize {
                                continue;
                            }
                            f(
                                row,
                                (ky * k + kx) * c,
                                ((bi * h + iy as usize) * w + ix as usize) * c,
                            );
                        }
                    }
                }
            }
        }
    }
}

impl CustomOp1 for Im2Col {
    fn name(&self) -> &'static str {
        "vclight-im2col"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = contiguous(s, l)?;
        let dims @ (b, _, _, c, ho, wo) = self.dims(l)?;
        let cols = self.k * self.k * c + 1;
        let mut out = vec![0.0f32; b * ho * wo * cols];
        self.visit(dims, |row, col, src| {
            let dst = row * cols + col;
            out[dst..dst + c].copy_from_slice(&x[src..src + c]);
        });
        for row in 0..b * ho * wo {
            out[row * cols + cols - 1] = 1.0;
        }
        Ok((CpuStorage::F32(out), Shape::from((b * ho * wo, cols))))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        let g = grad.contiguous()?;
        Ok(Some(arg.apply_op2_no_bwd(&g, &Col2Im { op: *self })?))
    }
}

/// The backward of [`Im2Col`]: `(input, grad of the rows)` → grad of the input.
struct Col2Im {
    op: Im2Col,
}

impl CustomOp2 for Col2Im {
    fn name(&self) -> &'static str {
        "vclight-col2im"
    }

    fn cpu_fwd(
        &self,
        _s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let g = contiguous(s2, l2)?;
        let dims @ (b, h, w, c, _, _) = self.op.dims(l1)?;
        let cols = self.op.k * self.op.k * c + 1;
        let mut out = vec![0.0f32; b * h * w * c];
        self.op.visit(dims, |row, col, dst| {
            let src = row * cols + col;
            for (o, gv) in out[dst..dst + c].iter_mut().zip(&g[src..src + c]) {
                *o += gv;
            }
        });
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }
}

/// Rows of the im2col matrix of a channels-last input.
///
/// # Shapes
/// `[b, h, w, c]` → `[b·ho·wo, k·k·c + 1]` with `ho = h + 2·pad − k + 1` (same for w).
pub fn im2col(x: &Tensor, k: usize, pad: usize) -> Result<Tensor> {
    x.contiguous()?.apply_op1(Im2Col { k, pad })
}

#[derive(Debug, Clone, Copy)]
struct Pool;

fn pool_dims(l: &Layout) -> Result<(usize, usize, usize, usize, usize, usize)> {
    let (b, h, w, c) = l.shape().dims4()?;
    Ok((b, h, w, c, h.max(2) / 2, w.max(2) / 2))
}

/// For output `(bi, oy, ox, ci)`: the input index of the first maximum of its window,
/// or `None` when that maximum is a padding zero.
#[inline]
fn argmax(
    x: &[f32],
    (b, h, w, c): (usize, usize, usize, usize),
    bi: usize,
    oy: usize,
    ox: usize,
    ci: usize,
) -> (f32, Option<usize>) {
    let _ = b;
    let mut best = f32::NEG_INFINITY;
    let mut at = None;
    for dy in 0..2 {
        for dx in 0..2 {
            let (iy, ix) = (2 * oy + dy, 2 * ox + dx);
            let (v, idx) = if iy < h && ix < w {
                let i = ((bi * h + iy) * w + ix) * c + ci;
                (x[i], Some(i))
            } else {
                (0.0, None)
            };
            if v > best {
                best = v;
                at = idx;
            }
        }
    }
    (best, at)
}

impl CustomOp1 for Pool {
    fn name(&self) -> &'static str {
        "vclight-maxpool2"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = contiguous(s, l)?;
        let (b, h, w, c, ho, wo) = pool_dims(l)?;
        let mut out = vec![0.0f32; b * ho * wo * c];
        for bi in 0..b {
            for oy in 0..ho {
                for ox in 0..wo {
                    let o = ((bi * ho + oy) * wo + ox) * c;
                    for ci in 0..c {
                        out[o + ci] = argmax(x, (b, h, w, c), bi, oy, ox, ci).0;
                    }
                }
            }
        }
        Ok((CpuStorage::F32(out), Shape::from((b, ho, wo, c))))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        let g = grad.contiguous()?;
        Ok(Some(arg.contiguous()?.apply_op2_no_bwd(&g, &PoolBwd)?))
    }
}

struct PoolBwd;

impl CustomOp2 for PoolBwd {
    fn name(&self) -> &'static str {
        "vclight-maxpool2-bwd"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let x = contiguous(s1, l1)?;
        let g = contiguous(s2, l2)?;
        let (b, h, w, c, ho, wo) = pool_dims(l1)?;
        let mut out = vec![0.0f32; b * h * w * c];
        for bi in 0..b {
            for oy in 0..ho {
                for ox in 0..wo {
                    let o = ((bi * ho + oy) * wo + ox) * c;
                    for ci in 0..c {
                        if let (_, Some(i)) = argmax(x, (b, h, w, c), bi, oy, ox, ci) {
                            out[i] += g[o + ci];
                        }
                    }
                }
            }
        }
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }
}

/// 2×2 floor-mode max pool on channels-last activations (dimensions below 2 padded
/// with zeros), gradient to the first maximum of each window.
///
/// # Shapes
/// `[b, h, w, c]` → `[b, max(h,2)/2, max(w,2)/2, c]`.
pub fn max_pool2(x: &Tensor) -> Result<Tensor> {
    x.contiguous()?.apply_op1(Pool)
}

struct Relu;

impl CustomOp1 for Relu {
    fn name(&self) -> &'static str {
        "vclight-relu"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = contiguous(s, l)?;
        Ok((
            CpuStorage::F32(x.iter().map(|&v| v.max(0.0)).collect()),
            l.shape().clone(),
        ))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        Ok(Some(
            arg.contiguous()?
                .apply_op2_no_bwd(&grad.contiguous()?, &ReluBwd)?,
        ))
    }
}

struct ReluBwd;

impl CustomOp2 for ReluBwd {
    fn name(&self) -> &'static str {
        "vclight-relu-bwd"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let x = contiguous(s1, l1)?;
        let g = contiguous(s2, l2)?;
        // PyTorch's convention: no gradient at exactly 0.
        let out = x
            .iter()
            .zip(g)
            .map(|(&v, &gv)| if v > 0.0 { gv } else { 0.0 })
            .collect();
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }
}

/// ReLU in one pass forward and backward (candle's needs a comparison and a product).
///
/// # Shapes
/// any → same.
pub fn relu(x: &Tensor) -> Result<Tensor> {
    x.contiguous()?.apply_op1(Relu)
}
