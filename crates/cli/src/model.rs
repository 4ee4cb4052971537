//! A trained model as a signal controller: detections → state (partition recomputed
//! for the evaluation range with the model's n and l1) → frozen normaliser → greedy
//! action → the model's fixed green, through the same environment as every controller.

use anyhow::{Context, Result};
use std::path::Path;
use vclight_core::controllers::{Controller, Decision};
use vclight_core::env::ControllerView;
use vclight_core::junction::Phase;
use vclight_core::partition::Partition;
use vclight_core::state::{encode_lane, Normaliser, StateTensor};
use vclight_rl::checkpoint::{self, Meta};
use vclight_rl::infer::Policy;

/// A loaded model driving node 9.
pub struct ModelController {
    name: String,
    /// The frozen greedy policy (plain-slice forward; see `vclight_rl::infer`).
    policy: Policy,
    meta: Meta,
    norm: Normaliser,
    partition: Option<(f64, Partition)>,
    buf: Vec<f32>,
}

impl ModelController {
    /// Loads the model in `dir` (a training output folder or its checkpoint folder).
    pub fn load(name: &str, dir: &Path) -> Result<Self> {
        let ck = crate::train::checkpoint_dir(dir);
        let (agent, meta) =
            checkpoint::load(&ck).with_context(|| format!("loading model {}", dir.display()))?;
        let policy = agent.freeze()?;
        let mut norm = meta.normaliser.clone();
        norm.frozen = true;
        Ok(Self {
            name: name.to_string(),
            policy,
            meta,
            norm,
            partition: None,
            buf: Vec::new(),
        })
    }

    fn partition_for(&mut self, range: f64) -> Result<&Partition> {
        if self.partition.as_ref().is_none_or(|(r, _)| *r != range) {
            let p = self
                .meta
                .partition
                .build(range)
                .map_err(|e| crate::InputError(format!("model {}: {e}", self.name)))?;
            self.partition = Some((range, p));
        }
        Ok(&self.partition.as_ref().expect("partition").1)
    }

    /// The greedy action and scores for a view.
    pub fn act(&mut self, view: &ControllerView) -> Result<(u32, Vec<f32>)> {
        let range = view.range_m;
        let (lanes, cells) = (self.meta.lanes, self.meta.cells);
        let p = self.partition_for(range)?.clone();
        let mut t = StateTensor::zeros(lanes, cells);
        for (row, dets) in view.lanes.iter().enumerate().take(lanes) {
            encode_lane(&mut t, row, dets, &p);
        }
        self.buf.resize(t.data.len(), 0.0);
        self.norm.normalise_slice(&t.data, &mut self.buf);
        let mut out = self.policy.greedy(&self.buf)?;
        Ok(out.remove(0))
    }
}

impl Controller for ModelController {
    fn name(&self) -> &str {
        &self.name
    }
    fn reset(&mut self) {}
    fn decide(&mut self, view: &ControllerView) -> Decision {
        // A model that cannot act (e.g. an infeasible range) is refused when loaded by
        // the evaluation; here a failure falls back to holding the running phase.
        let phase = match self.act(view) {
            Ok((a, _)) => Phase::new(a as usize).expect("action < 8"),
            Err(_) => view.running.map_or(Phase::ALL[0], |r| r.phase),
        };
        Decision {
            phase,
            green_s: self.meta.green_s,
        }
    }
}
