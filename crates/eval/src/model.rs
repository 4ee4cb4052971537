//! A trained model as a signal controller: detections → state (partition recomputed
//! for the evaluation range with the model's n and l1) → frozen normaliser → greedy
//! action → the model's fixed green, through the same environment as every controller.
//!
//! A model that cannot run is refused, never reported as a result: the evaluation
//! checks the model's partition at the evaluation range when it loads the model
//! ([`ModelController::check_range`], naming the smallest range that model can run
//! at), and a decision that fails anyway stops the run with its error
//! ([`Controller::try_decide`]).

use crate::{Context, Error, Result};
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
        let ck = checkpoint::checkpoint_dir(dir);
        let (agent, meta) =
            checkpoint::load(&ck).ctx(|| format!("loading model {}", dir.display()))?;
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

    /// Refuses a detection range this model's partition cannot be built for, naming
    /// the smallest range it can run at (e.g. n = 20, l1 = 7 m needs more than 381.7 m).
    pub fn check_range(&self, range_m: f64) -> Result<()> {
        let spec = self.meta.partition;
        spec.build(range_m).map(|_| ()).map_err(|e| {
            let min = spec.min_range();
            let need = if min > 0.0 {
                format!("; this model can run only at a range above {min:.1} m")
            } else {
                String::new()
            };
            Error::Input(format!(
                "model {} ({} partition, {} cells, first cell {} m) cannot run at range \
                 {} m: {e}{need}",
                self.name,
                spec.scheme,
                spec.cells,
                spec.first_cell_m,
                vclight_core::Num(range_m)
            ))
        })
    }

    fn partition_for(&mut self, range: f64) -> Result<&Partition> {
        if self.partition.as_ref().is_none_or(|(r, _)| *r != range) {
            self.check_range(range)?;
            let p = self.meta.partition.build(range)?;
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
    /// The infallible form holds the running phase when the model fails; runs use
    /// [`Controller::try_decide`], which reports the failure instead.
    fn decide(&mut self, view: &ControllerView) -> Decision {
        self.try_decide(view).unwrap_or(Decision {
            phase: view.running.map_or(Phase::ALL[0], |r| r.phase),
            green_s: self.meta.green_s,
        })
    }
    fn try_decide(&mut self, view: &ControllerView) -> std::result::Result<Decision, String> {
        let (a, _) = self.act(view).map_err(|e| e.to_string())?;
        let phase = Phase::new(a as usize)
            .ok_or_else(|| format!("model {} chose action {a}, not a phase", self.name))?;
        Ok(Decision {
            phase,
            green_s: self.meta.green_s,
        })
    }
}
