//! The phase-scoring design (issue 19, FRAP-style): a PPO actor and critic whose
//! parameters do not depend on a junction's row or action count, so one model serves
//! junctions of any layout without being shaped to the largest.
//!
//! - **Rows.** Each row's `3 × cells` VCL values go through one shared encoder
//!   (`rows.l1`, `rows.l2`: fully connected, ReLU) to an embedding of [`HIDDEN`] values.
//! - **Actions.** Each action is scored from the rows it gives a green: the mean of
//!   their embeddings, the junction's context (the mean over every row any action
//!   serves) and, with the phase features, its own three (running or not, time since
//!   served, the running phase's elapsed green), with the exit features how full the
//!   lanes it sends vehicles into are; `head.l1` (ReLU) and `head.l2` give its
//!   logit (one head for every action, so no parameter depends on their count).
//!   Which rows an action serves is an input, the phase–row incidence
//!   ([`vclight_core::padding::Padding::incidence`]), after the phase features.
//! - **Value.** The critic's head reads the context (and the elapsed green).
//!
//! A padded row (no action serves it) and a padded action (it serves no row) change no
//! other output, so padding a batch to a common shape is only batching: the tests
//! hold both forms (candle and [`FrozenScoring`]) to that and to each other.
//!
//! # Input
//! Per state, flat: the state `[3, lanes, cells]`, then the phase features (`2·actions
//! + 1`, [`vclight_core::phase_obs`]'s order: one-hot, elapsed, since served; or none),
//! then the exit features (`actions`, [`vclight_core::phase_obs::exit_features`]; or
//! none), then the incidence `[actions, lanes]`.

use crate::infer::FrozenLinear;
use crate::nets::{Linear, Params, Result};
use candle_core::{Device, Module, Tensor};
use rand_chacha::ChaCha8Rng;

/// Width of the row embeddings and of the heads' hidden layer.
pub const HIDDEN: usize = 64;

/// What a phase-scoring network reads and gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ScoringShape {
    /// Rows per state (the batch's padded count).
    pub lanes: usize,
    /// Cells per row.
    pub cells: usize,
    /// Actions per state (the batch's padded count).
    pub actions: usize,
    /// Whether the phase features come with the state.
    pub phase_obs: bool,
    /// Whether the exit features come after them.
    pub exit_obs: bool,
    /// The critic (one value) rather than the actor (one logit per action).
    pub critic: bool,
}

impl ScoringShape {
    /// The phase features' count (0 without them).
    pub fn phase_extra(&self) -> usize {
        if self.phase_obs {
            2 * self.actions + 1
        } else {
            0
        }
    }

    /// The exit features' count (0 without them).
    pub fn exit_extra(&self) -> usize {
        if self.exit_obs {
            self.actions
        } else {
            0
        }
    }

    /// Side inputs after the state: the phase features, the exit features and the
    /// incidence.
    pub fn extra(&self) -> usize {
        self.phase_extra() + self.exit_extra() + self.actions * self.lanes
    }

    /// Values per state.
    pub fn input_len(&self) -> usize {
        3 * self.lanes * self.cells + self.extra()
    }

    /// The shape for a PPO network with `extra` side inputs (the phase features or
    /// none, the exit features or none, then the incidence): an error when `extra` is
    /// none of these (the four counts differ for any action count).
    pub fn from_extra(
        lanes: usize,
        cells: usize,
        actions: usize,
        extra: usize,
        critic: bool,
    ) -> Result<Self> {
        let inc = actions * lanes;
        let phase = 2 * actions + 1;
        let (phase_obs, exit_obs) = match extra.checked_sub(inc) {
            Some(0) => (false, false),
            Some(e) if e == actions => (false, true),
            Some(e) if e == phase => (true, false),
            Some(e) if e == phase + actions => (true, true),
            _ => candle_core::bail!(
                "a phase-scoring network of {lanes} rows and {actions} actions takes {inc} incidence inputs (and {phase} phase features or none, {actions} exit features or none) after its state, not {extra}"
            ),
        };
        Ok(Self {
            lanes,
            cells,
            actions,
            phase_obs,
            exit_obs,
            critic,
        })
    }

    /// Per-action inputs to the head: running, since served, elapsed (the phase
    /// features), then the exit fill.
    fn per_action(&self) -> usize {
        3 * usize::from(self.phase_obs) + usize::from(self.exit_obs)
    }

    /// The head's inputs.
    fn head_in(&self) -> usize {
        if self.critic {
            HIDDEN + usize::from(self.phase_obs)
        } else {
            2 * HIDDEN + self.per_action()
        }
    }
}

/// The phase-scoring actor or critic on candle (training).
#[derive(Debug, Clone)]
pub struct ScoringNet {
    shape: ScoringShape,
    rows1: Linear,
    rows2: Linear,
    head1: Linear,
    head2: Linear,
}

impl ScoringNet {
    /// A network of `shape`, parameters `{prefix}.rows.l1.weight`, … drawn from `rng`
    /// in the order rows.l1, rows.l2, head.l1, head.l2.
    pub fn new(
        p: &mut Params,
        prefix: &str,
        shape: ScoringShape,
        rng: &mut ChaCha8Rng,
        dev: &Device,
    ) -> Result<Self> {
        let row_in = 3 * shape.cells;
        Ok(Self {
            shape,
            rows1: Linear::new(p, &format!("{prefix}.rows.l1"), row_in, HIDDEN, rng, dev)?,
            rows2: Linear::new(p, &format!("{prefix}.rows.l2"), HIDDEN, HIDDEN, rng, dev)?,
            head1: Linear::new(
                p,
                &format!("{prefix}.head.l1"),
                shape.head_in(),
                HIDDEN,
                rng,
                dev,
            )?,
            head2: Linear::new(p, &format!("{prefix}.head.l2"), HIDDEN, 1, rng, dev)?,
        })
    }

    /// Its shape.
    pub fn shape(&self) -> ScoringShape {
        self.shape
    }

    /// A frozen copy for fast inference.
    pub fn freeze(&self) -> Result<crate::infer::Frozen> {
        Ok(crate::infer::Frozen::scoring(FrozenScoring {
            shape: self.shape,
            rows1: self.rows1.freeze()?,
            rows2: self.rows2.freeze()?,
            head1: self.head1.freeze()?,
            head2: self.head2.freeze()?,
        }))
    }
}

impl Module for ScoringNet {
    /// # Shapes
    /// `[b, input_len]` → `[b, actions]` (the actor's logits) or `[b, 1]` (the critic's
    /// value).
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let s = self.shape;
        let (r, c, p) = (s.lanes, s.cells, s.actions);
        let b = x.dim(0)?;
        let st = 3 * r * c;
        let pe = s.phase_extra();
        // Rows: [b, 3, r, c] → [b·r, 3·c] (a row's channels, each over its cells).
        let rows = x
            .narrow(1, 0, st)?
            .reshape((b, 3, r, c))?
            .permute((0, 2, 1, 3))?
            .contiguous()?
            .reshape((b * r, 3 * c))?;
        let e = self.rows1.forward(&rows)?.relu()?;
        let e = self.rows2.forward(&e)?.relu()?.reshape((b, r, HIDDEN))?;
        let xe = s.exit_extra();
        let inc = x
            .narrow(1, st + pe + xe, p * r)?
            .reshape((b, p, r))?
            .contiguous()?;
        // The context: the mean embedding over the rows some action serves.
        let served = inc.sum_keepdim(1)?.clamp(0.0, 1.0)?; // [b, 1, r]
        let n = served.sum_keepdim(2)?.clamp(1.0, f64::MAX)?; // [b, 1, 1]
        let ctx = served.matmul(&e)?.broadcast_div(&n)?; // [b, 1, H]
        let elapsed = || x.narrow(1, st + p, 1); // [b, 1]
        if s.critic {
            let mut z = ctx.reshape((b, HIDDEN))?;
            if s.phase_obs {
                z = Tensor::cat(&[&z, &elapsed()?], 1)?;
            }
            let h = self.head1.forward(&z)?.relu()?;
            return self.head2.forward(&h);
        }
        // Each action: the mean embedding of its rows.
        let k = inc.sum_keepdim(2)?.clamp(1.0, f64::MAX)?; // [b, p, 1]
        let d = inc.matmul(&e)?.broadcast_div(&k)?; // [b, p, H]
        let mut parts = vec![d, ctx.broadcast_as((b, p, HIDDEN))?.contiguous()?];
        if s.phase_obs {
            let running = x.narrow(1, st, p)?.reshape((b, p, 1))?;
            let since = x.narrow(1, st + p + 1, p)?.reshape((b, p, 1))?;
            let el = elapsed()?.reshape((b, 1, 1))?.broadcast_as((b, p, 1))?;
            parts.extend([running, since, el.contiguous()?]);
        }
        if s.exit_obs {
            parts.push(x.narrow(1, st + pe, p)?.reshape((b, p, 1))?);
        }
        let z = Tensor::cat(&parts, 2)?.reshape((b * p, s.head_in()))?;
        let h = self.head1.forward(&z)?.relu()?;
        self.head2.forward(&h)?.reshape((b, p))
    }
}

/// [`ScoringNet`] frozen: the same computation on host buffers.
#[derive(Debug, Clone)]
pub struct FrozenScoring {
    shape: ScoringShape,
    rows1: FrozenLinear,
    rows2: FrozenLinear,
    head1: FrozenLinear,
    head2: FrozenLinear,
}

impl FrozenScoring {
    /// Its shape.
    pub fn shape(&self) -> ScoringShape {
        self.shape
    }

    /// The same weights for inputs of `lanes` rows and `actions` actions.
    pub fn at_shape(&self, lanes: usize, actions: usize) -> Self {
        Self {
            shape: ScoringShape {
                lanes,
                actions,
                ..self.shape
            },
            ..self.clone()
        }
    }

    /// # Shapes
    /// `[b, input_len]` (flat) → `[b, actions]` or `[b, 1]` (flat).
    pub fn forward(&self, states: &[f32]) -> Result<Vec<f32>> {
        let s = self.shape;
        let (r, c, p) = (s.lanes, s.cells, s.actions);
        let per = s.input_len();
        let b = states.len() / per;
        let (st, pe, xe) = (3 * r * c, s.phase_extra(), s.exit_extra());
        let mut rows = vec![0.0f32; b * r * 3 * c];
        for n in 0..b {
            let x = &states[n * per..];
            for l in 0..r {
                for ch in 0..3 {
                    rows[(n * r + l) * 3 * c + ch * c..][..c]
                        .copy_from_slice(&x[(ch * r + l) * c..][..c]);
                }
            }
        }
        let (mut e, mut tmp) = (Vec::new(), Vec::new());
        self.rows1.forward(&rows, b * r, &mut tmp)?;
        relu(&mut tmp);
        self.rows2.forward(&tmp, b * r, &mut e)?;
        relu(&mut e);
        let hin = s.head_in();
        let heads = if s.critic { b } else { b * p };
        let mut z = vec![0.0f32; heads * hin];
        for n in 0..b {
            let x = &states[n * per..(n + 1) * per];
            let inc = &x[st + pe + xe..];
            let emb = |l: usize| &e[(n * r + l) * HIDDEN..][..HIDDEN];
            let mut ctx = [0.0f32; HIDDEN];
            let mut count = 0.0f32;
            for l in 0..r {
                if (0..p).any(|j| inc[j * r + l] > 0.0) {
                    count += 1.0;
                    ctx.iter_mut().zip(emb(l)).for_each(|(a, &v)| *a += v);
                }
            }
            ctx.iter_mut().for_each(|a| *a /= count.max(1.0));
            let elapsed = x.get(st + p).copied().unwrap_or(0.0);
            if s.critic {
                let row = &mut z[n * hin..(n + 1) * hin];
                row[..HIDDEN].copy_from_slice(&ctx);
                if s.phase_obs {
                    row[HIDDEN] = elapsed;
                }
                continue;
            }
            for j in 0..p {
                let row = &mut z[(n * p + j) * hin..][..hin];
                let mut k = 0.0f32;
                for l in 0..r {
                    let a = inc[j * r + l];
                    if a != 0.0 {
                        k += a;
                        row[..HIDDEN]
                            .iter_mut()
                            .zip(emb(l))
                            .for_each(|(d, &v)| *d += a * v);
                    }
                }
                row[..HIDDEN].iter_mut().for_each(|d| *d /= k.max(1.0));
                row[HIDDEN..2 * HIDDEN].copy_from_slice(&ctx);
                if s.phase_obs {
                    row[2 * HIDDEN] = x[st + j];
                    row[2 * HIDDEN + 1] = x[st + p + 1 + j];
                    row[2 * HIDDEN + 2] = elapsed;
                }
                if s.exit_obs {
                    row[2 * HIDDEN + 3 * usize::from(s.phase_obs)] = x[st + pe + j];
                }
            }
        }
        self.head1.forward(&z, heads, &mut tmp)?;
        relu(&mut tmp);
        let mut out = Vec::new();
        self.head2.forward(&tmp, heads, &mut out)?;
        Ok(out)
    }
}

fn relu(v: &mut [f32]) {
    v.iter_mut().for_each(|x| *x = x.max(0.0));
}

#[cfg(test)]
mod tests;
