//! Adam with global gradient-norm clipping, with its state exposed so checkpoints can
//! hold it (candle-nn's optimisers keep their moments private).

use crate::nets::{Params, Result};
use candle_core::{backprop::GradStore, Tensor};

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
                m[k] = b1 * m[k] + (1.0 - b1) * gk;
                v[k] = b2 * v[k] + (1.0 - b2) * gk * gk;
                let mhat = m[k] / bc1;
                let vhat = v[k] / bc2;
                p[k] -= lr * mhat / (vhat.sqrt() + eps);
            }
            var.set(&Tensor::from_vec(p, var.shape(), var.device())?)?;
        }
        Ok(norm)
    }
}
