//! Adam with global gradient-norm clipping, with its state exposed so checkpoints can
//! hold it (candle-nn's optimisers keep their moments private).

use crate::nets::{Params, Result};
use candle_core::{backprop::GradStore, Tensor};

/// `x`, or 0 where it is subnormal. The moments of a parameter whose gradient is 0
/// (a dead ReLU unit's weights) decay geometrically — m by 0.9 a step — and reach the
/// subnormal range after some hundred steps; x86 then takes ~100 cycles per operation
/// on them. Measured: Adam went from 3 % to 33 % of a DQN run's time after 20 000
/// steps, the step from 14 to 24 ms. A value below 1.2·10⁻³⁸ moves no parameter
/// (the update divides by √v̂ + 10⁻⁸), so flushing it changes nothing else.
#[inline]
fn flush(x: f32) -> f32 {
    if x.abs() < f32::MIN_POSITIVE {
        0.0
    } else {
        x
    }
}

/// Adam's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdamConfig {
    /// Learning rate.
    pub lr: f64,
    /// β1.
    pub beta1: f64,
    /// β2.
    pub beta2: f64,
    /// ε.
    pub eps: f64,
    /// Clip the global gradient norm to this (None: no clipping).
    pub max_grad_norm: Option<f64>,
}

impl AdamConfig {
    /// PyTorch's defaults with learning rate `lr`.
    pub fn with_lr(lr: f64) -> Self {
        Self {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            max_grad_norm: None,
        }
    }
}

/// Adam over a fixed parameter list. The update runs on host vectors: one pass per
/// parameter instead of a dozen tensor ops, each allocating.
#[derive(Debug, Clone)]
pub struct Adam {
    /// Settings.
    pub cfg: AdamConfig,
    /// Steps taken.
    pub t: u64,
    /// First moments, one per parameter (flattened), same order.
    pub m: Vec<Vec<f32>>,
    /// Second moments.
    pub v: Vec<Vec<f32>>,
}

impl Adam {
    /// Zero moments for `params`.
    pub fn new(params: &Params, cfg: AdamConfig) -> Result<Self> {
        let m: Vec<Vec<f32>> = params
            .vars
            .iter()
            .map(|(_, v)| vec![0.0; v.elem_count()])
            .collect();
        let v = m.clone();
        Ok(Self { cfg, t: 0, m, v })
    }

    /// One update from `grads`; returns the global gradient norm before clipping.
    pub fn step(&mut self, params: &Params, grads: &GradStore) -> Result<f64> {
        self.step_sum(params, &[grads])
    }

    /// One update from the sum of several gradient stores (parts of one loss whose
    /// backward passes ran apart: the actor and the critic, or halves of a batch),
    /// added in the order given so the result does not depend on thread timing.
    pub fn step_sum(&mut self, params: &Params, stores: &[&GradStore]) -> Result<f64> {
        let mut gs: Vec<Option<Vec<f32>>> = Vec::with_capacity(params.vars.len());
        let mut sq = 0.0f64;
        for (_, var) in &params.vars {
            let mut acc: Option<Vec<f32>> = None;
            for grads in stores {
                let Some(g) = grads.get(var.as_tensor()) else {
                    continue;
                };
                let g = g.flatten_all()?.to_vec1::<f32>()?;
                match &mut acc {
                    None => acc = Some(g),
                    Some(a) => a.iter_mut().zip(&g).for_each(|(x, y)| *x += y),
                }
            }
            if let Some(g) = &acc {
                sq += g.iter().map(|&x| (x as f64) * (x as f64)).sum::<f64>();
            }
            gs.push(acc);
        }
        let norm = sq.sqrt();
        let scale = match self.cfg.max_grad_norm {
            Some(max) if norm > max => (max / (norm + 1e-6)) as f32,
            _ => 1.0,
        };
        self.t += 1;
        let c = self.cfg;
        let bc1 = (1.0 - c.beta1.powi(self.t as i32)) as f32;
        let bc2 = (1.0 - c.beta2.powi(self.t as i32)) as f32;
        let (b1, b2, lr, eps) = (c.beta1 as f32, c.beta2 as f32, c.lr as f32, c.eps as f32);
        for (i, ((_, var), g)) in params.vars.iter().zip(gs).enumerate() {
            let Some(g) = g else { continue };
            let mut p = var.flatten_all()?.to_vec1::<f32>()?;
            let (m, v) = (&mut self.m[i], &mut self.v[i]);
            for k in 0..p.len() {
                let gk = g[k] * scale;
                m[k] = flush(b1 * m[k] + (1.0 - b1) * gk);
                v[k] = flush(b2 * v[k] + (1.0 - b2) * gk * gk);
                let mhat = m[k] / bc1;
                let vhat = v[k] / bc2;
                p[k] -= lr * mhat / (vhat.sqrt() + eps);
            }
            var.set(&Tensor::from_vec(p, var.shape(), var.device())?)?;
        }
        Ok(norm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};

    #[test]
    fn moments_of_a_parameter_without_gradient_flush_to_zero() {
        let mut p = Params::default();
        let w = p
            .add(
                "w".into(),
                Tensor::new(&[1.0f32, 2.0], &Device::Cpu).unwrap(),
            )
            .unwrap();
        let mut adam = Adam::new(&p, AdamConfig::with_lr(0.01)).unwrap();
        // One real gradient, then zeros: m = 0.1 · 0.9^t is subnormal (below 1.2e-38,
        // above 1.4e-45) for t in about 820 … 970; after 900 steps it is 6.9e-43.
        let grad = |g: [f32; 2], v: &Var| {
            (v.as_tensor() * Tensor::new(&g, &Device::Cpu).unwrap())
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap()
        };
        adam.step(&p, &grad([1.0, 0.5], &w)).unwrap();
        assert!(adam.m[0][0] > 0.09);
        for _ in 0..900 {
            adam.step(&p, &grad([0.0, 0.0], &w)).unwrap();
        }
        for x in adam.m[0].iter().chain(&adam.v[0]) {
            assert!(*x == 0.0 || x.is_normal(), "subnormal moment {x:e}");
        }
        assert_eq!(adam.m[0], vec![0.0, 0.0]);
    }
}
