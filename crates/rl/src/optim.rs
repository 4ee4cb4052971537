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

/// Adam over a fixed parameter list.
#[derive(Debug, Clone)]
pub struct Adam {
    /// Settings.
    pub cfg: AdamConfig,
    /// Steps taken.
    pub t: u64,
    /// First moments, one per parameter, same order.
    pub m: Vec<Tensor>,
    /// Second moments.
    pub v: Vec<Tensor>,
}

impl Adam {
    /// Zero moments for `params`.
    pub fn new(params: &Params, cfg: AdamConfig) -> Result<Self> {
        let m = params
            .vars
            .iter()
            .map(|(_, v)| v.zeros_like())
            .collect::<Result<Vec<_>>>()?;
        let v = m.clone();
        Ok(Self { cfg, t: 0, m, v })
    }

    /// One update from `grads`; returns the global gradient norm before clipping.
    pub fn step(&mut self, params: &Params, grads: &GradStore) -> Result<f64> {
        let mut sq = 0.0f64;
        let gs: Vec<Option<Tensor>> = params
            .vars
            .iter()
            .map(|(_, v)| grads.get(v.as_tensor()).cloned())
            .collect();
        for g in gs.iter().flatten() {
            sq += g.sqr()?.sum_all()?.to_scalar::<f32>()? as f64;
        }
        let norm = sq.sqrt();
        let scale = match self.cfg.max_grad_norm {
            Some(max) if norm > max => max / (norm + 1e-6),
            _ => 1.0,
        };
        self.t += 1;
        let c = &self.cfg;
        let bc1 = 1.0 - c.beta1.powi(self.t as i32);
        let bc2 = 1.0 - c.beta2.powi(self.t as i32);
        for (i, ((_, var), g)) in params.vars.iter().zip(gs).enumerate() {
            let Some(g) = g else { continue };
            let g = if scale != 1.0 { (g * scale)? } else { g };
            self.m[i] = ((&self.m[i] * c.beta1)? + (&g * (1.0 - c.beta1))?)?;
            self.v[i] = ((&self.v[i] * c.beta2)? + (g.sqr()? * (1.0 - c.beta2))?)?;
            let mhat = (&self.m[i] / bc1)?;
            let vhat = (&self.v[i] / bc2)?;
            let upd = (mhat / (vhat.sqrt()? + c.eps)?)?;
            var.set(&(var.as_tensor() - (upd * c.lr)?)?)?;
        }
        Ok(norm)
    }
}
