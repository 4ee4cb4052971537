//! A single-threaded 2-D matrix product as a candle custom op.
//!
//! candle's own `matmul` asks `gemm` for as many threads as `RAYON_NUM_THREADS`; on the
//! small products of these networks (≤ 9 152 rows, ≤ 577 inner) the second thread buys
//! almost nothing (measured: PPO step 21.9 ms with one thread, 24–26 ms with two), while
//! the actor and the critic — or two halves of a DQN batch — are independent and can run
//! on one core each. This op calls `gemm` with `Parallelism::None` and reads both
//! operands through their strides, so the transposed views of the backward pass are free.

use candle_core::{CpuStorage, CustomOp2, Layout, Result, Shape, Tensor};

struct MatMul;

/// A strided read-only matrix operand: `data[r·rs + c·cs]` is element `(r, c)`.
#[derive(Debug, Clone, Copy)]
pub struct Operand<'a> {
    /// Storage from the first element on.
    pub data: &'a [f32],
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Row stride.
    pub rs: usize,
    /// Column stride.
    pub cs: usize,
}

impl<'a> Operand<'a> {
    /// A contiguous row-major `rows × cols` matrix.
    pub fn rows(data: &'a [f32], rows: usize, cols: usize) -> Self {
        Self {
            data,
            rows,
            cols,
            rs: cols,
            cs: 1,
        }
    }

    /// Whether every element the strides reach lies inside `data`.
    fn in_bounds(&self) -> bool {
        self.rows == 0
            || self.cols == 0
            || (self.rows - 1) * self.rs + (self.cols - 1) * self.cs < self.data.len()
    }
}

/// `dst (+)= a · b` on one thread, `dst` contiguous row-major `a.rows × b.cols`; with
/// `accumulate` the product is added to what `dst` holds (e.g. a bias), otherwise it
/// overwrites it.
pub fn gemm_into(dst: &mut [f32], a: Operand, b: Operand, accumulate: bool) -> Result<()> {
    let (m, k, n) = (a.rows, a.cols, b.cols);
    if b.rows != k || dst.len() != m * n || !a.in_bounds() || !b.in_bounds() {
        candle_core::bail!(
            "vclight matmul: [{m}, {k}] × [{}, {n}] into {} elements",
            b.rows,
            dst.len()
        );
    }
    if m == 0 || n == 0 {
        return Ok(());
    }
    if k == 0 {
        if !accumulate {
            dst.fill(0.0);
        }
        return Ok(());
    }
    // SAFETY: both operands' strided extents were checked to lie inside their slices,
    // and `dst` is a contiguous m×n buffer.
    unsafe {
        gemm::gemm(
            m,
            n,
            k,
            dst.as_mut_ptr(),
            1,
            n as isize,
            accumulate,
            a.data.as_ptr(),
            a.cs as isize,
            a.rs as isize,
            b.data.as_ptr(),
            b.cs as isize,
            b.rs as isize,
            if accumulate { 1.0 } else { 0.0 },
            1.0,
            false,
            false,
            false,
            gemm::Parallelism::None,
        );
    }
    Ok(())
}

/// The operand a 2-D f32 view of a candle storage is.
fn view<'a>(s: &'a CpuStorage, l: &Layout) -> Result<Operand<'a>> {
    let data = crate::ops::f32_storage(s)?;
    let (&[rows, cols], &[rs, cs]) = (l.dims(), l.stride()) else {
        candle_core::bail!("vclight matmul takes 2-D tensors, got {:?}", l.dims());
    };
    Ok(Operand {
        data: &data[l.start_offset().min(data.len())..],
        rows,
        cols,
        rs,
        cs,
    })
}

impl CustomOp2 for MatMul {
    fn name(&self) -> &'static str {
        "vclight-matmul"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (a, b) = (view(s1, l1)?, view(s2, l2)?);
        let mut dst = vec![0.0f32; a.rows * b.cols];
        gemm_into(&mut dst, a, b, false)?;
        Ok((CpuStorage::F32(dst), Shape::from((a.rows, b.cols))))
    }

    fn bwd(
        &self,
        a: &Tensor,
        b: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        // C = A·B: dA = dC·Bᵀ, dB = Aᵀ·dC (transposes are stride views).
        Ok((Some(matmul(grad, &b.t()?)?), Some(matmul(&a.t()?, grad)?)))
    }
}

/// `a · b` on one thread.
///
/// # Shapes
/// `[m, k] × [k, n]` → `[m, n]` (any strides).
pub fn matmul(a: &Tensor, b: &Tensor) -> Result<Tensor> {
    a.apply_op2(b, MatMul)
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};

    fn t(v: &[f32], r: usize, c: usize) -> Tensor {
        Tensor::from_slice(v, (r, c), &Device::Cpu).unwrap()
    }

    #[test]
    fn product_of_a_hand_example_and_of_transposed_views() {
        // [[1,2,3],[4,5,6]] · [[1,0],[0,1],[1,1]] = [[4,5],[10,11]] (by hand).
        let a = t(&[1., 2., 3., 4., 5., 6.], 2, 3);
        let b = t(&[1., 0., 0., 1., 1., 1.], 3, 2);
        let c = matmul(&a, &b).unwrap().to_vec2::<f32>().unwrap();
        assert_eq!(c, vec![vec![4., 5.], vec![10., 11.]]);
        // Through transposed views: (Bᵀ)ᵀ·... equals candle's own product.
        let bt = t(&[1., 0., 1., 0., 1., 1.], 2, 3);
        let c2 = matmul(&a, &bt.t().unwrap()).unwrap();
        let reference = a.matmul(&bt.t().unwrap()).unwrap();
        assert_eq!(
            c2.to_vec2::<f32>().unwrap(),
            reference.to_vec2::<f32>().unwrap()
        );
        assert!(matmul(&a, &a).is_err(), "[2,3]×[2,3] is rejected");
    }

    #[test]
    fn gradients_equal_candles_matmul() {
        let va = Var::from_tensor(&t(
            &(0..12).map(|i| (i as f32 * 0.7).sin()).collect::<Vec<_>>(),
            4,
            3,
        ))
        .unwrap();
        let vb = Var::from_tensor(&t(
            &(0..15).map(|i| (i as f32 * 0.3).cos()).collect::<Vec<_>>(),
            3,
            5,
        ))
        .unwrap();
        let w = t(
            &(0..20).map(|i| i as f32 * 0.1 - 1.0).collect::<Vec<_>>(),
            4,
            5,
        );
        let ours = (matmul(va.as_tensor(), vb.as_tensor()).unwrap() * &w)
            .unwrap()
            .sum_all()
            .unwrap()
            .backward()
            .unwrap();
        let theirs = (va.as_tensor().matmul(vb.as_tensor()).unwrap() * &w)
            .unwrap()
            .sum_all()
            .unwrap()
            .backward()
            .unwrap();
        for v in [&va, &vb] {
            let x = ours
                .get(v.as_tensor())
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1::<f32>()
                .unwrap();
            let y = theirs
                .get(v.as_tensor())
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1::<f32>()
                .unwrap();
            for (p, q) in x.iter().zip(&y) {
                assert!((p - q).abs() < 1e-5, "{p} vs {q}");
            }
        }
    }
}
