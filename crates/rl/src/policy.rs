//! A trained model acting: the one policy-as-controller that evaluation and the
//! deployment service share.
//!
//! [`ModelPolicy`] is detections → state (each row encoded with its partition) →
//! frozen normaliser → greedy action and scores, loaded with
//! [`checkpoint::load_policy`] (weights and metadata only). [`ModelController`] is the
//! same policy as a simulation [`Controller`]: the partition recomputed for the
//! evaluation range with the model's n and l1, the model's fixed green.
//!
//! A model that cannot run is refused, never reported as a result: evaluation checks
//! the model's partition at the evaluation range when it loads the model
//! ([`ModelController::check_range`], naming the smallest range that model can run
//! at), and a decision that fails anyway stops the run with its error
//! ([`Controller::try_decide`]).

use crate::checkpoint::{self, CheckpointError, Meta};
use crate::infer::Policy;
use std::path::Path;
use vclight_core::controllers::{Controller, Decision};
use vclight_core::env::ControllerView;
use vclight_core::junction::Phase;
use vclight_core::partition::Partition;
use vclight_core::phase_obs::phase_features;
use vclight_core::state::{encode_lane, Detection, Normaliser, StateTensor};

/// A trained model's greedy policy with its frozen normaliser.
#[derive(Debug, Clone)]
pub struct ModelPolicy {
    /// The frozen greedy policy (plain-slice forward; see [`crate::infer`]).
    policy: Policy,
    meta: Meta,
    norm: Normaliser,
    /// Rows and side inputs the policy takes: the model's, or a junction's for a
    /// phase-scoring model run at that junction's own shape ([`ModelPolicy::at_junction`]).
    lanes: usize,
    extra: usize,
}

impl ModelPolicy {
    /// Loads the model in `dir` (a training output folder or its checkpoint folder):
    /// weights and metadata only.
    pub fn load(dir: &Path) -> Result<Self, CheckpointError> {
        let (policy, meta) = checkpoint::load_policy(&checkpoint::checkpoint_dir(dir))?;
        let mut norm = meta.normaliser.clone();
        norm.frozen = true;
        let (lanes, extra) = (meta.lanes, meta.extra());
        Ok(Self {
            policy,
            meta,
            norm,
            lanes,
            extra,
        })
    }

    /// A phase-scoring model at a junction of `rows` rows and `actions` actions, run at
    /// exactly that shape (no padding: its parameters depend on neither), whether
    /// larger or smaller than the layouts it was trained at; `None` for the CNN, whose
    /// input size is its own.
    pub fn at_junction(&self, rows: usize, actions: usize) -> Option<Self> {
        let policy = self.policy.at_shape(rows, actions)?;
        let extra = policy.input_len() - 3 * rows * self.meta.cells;
        Some(Self {
            policy,
            meta: self.meta.clone(),
            norm: self.norm.clone(),
            lanes: rows,
            extra,
        })
    }

    /// Rows of the state it takes: the model's, or the junction's after
    /// [`ModelPolicy::at_junction`].
    pub fn lanes(&self) -> usize {
        self.lanes
    }

    /// The model's metadata.
    pub fn meta(&self) -> &Meta {
        &self.meta
    }

    /// The frozen policy.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// The greedy action and per-action scores for the detections of each lane row
    /// (in the model's row order), each row with its partition, and the signal's phase
    /// features (`vclight_core::phase_obs`; empty for a model without them). `buf` is
    /// scratch.
    pub fn act<'a>(
        &self,
        rows: impl IntoIterator<Item = (&'a [Detection], &'a Partition)>,
        phase: &[f32],
        buf: &mut Vec<f32>,
    ) -> candle_core::Result<(u32, Vec<f32>)> {
        if phase.len() != self.extra {
            candle_core::bail!(
                "the model takes {} phase features, {} given",
                self.extra,
                phase.len()
            );
        }
        let mut t = StateTensor::zeros(self.lanes, self.meta.cells);
        for (row, (dets, p)) in rows.into_iter().enumerate().take(self.lanes) {
            encode_lane(&mut t, row, dets, p);
        }
        self.act_state(&t, phase, buf)
    }

    /// [`ModelPolicy::act`] on a raw state already encoded (`[3, lanes, cells]`, the
    /// model's shape) and its phase features.
    pub fn act_state(
        &self,
        t: &StateTensor,
        phase: &[f32],
        buf: &mut Vec<f32>,
    ) -> candle_core::Result<(u32, Vec<f32>)> {
        if (t.lanes, t.cells) != (self.lanes, self.meta.cells) || phase.len() != self.extra {
            candle_core::bail!(
                "the model takes {} × {} states and {} side inputs (phase features, then a phase-scoring model's exit features and phase–row incidence), given {} × {} and {}",
                self.lanes,
                self.meta.cells,
                self.extra,
                t.lanes,
                t.cells,
                phase.len()
            );
        }
        buf.resize(t.data.len() + phase.len(), 0.0);
        self.norm.normalise_parts(&t.data, phase, buf);
        let mut out = self.policy.greedy(buf)?;
        Ok(out.remove(0))
    }
}

impl ModelPolicy {
    /// [`ModelPolicy::act_state`] at a junction fitted to the model by `pad` (a shared
    /// model over several layouts, NETWORKS.md §6): the junction's own state
    /// `[3, pad.rows, cells]` and phase features (`2·pad.actions + 1`, or none) padded
    /// to the model's, the greedy action among the junction's `pad.actions` (the first
    /// maximum) and their scores — PPO's probabilities renormalised over them, which is
    /// the masked softmax; DQN's Q-values as they are. Without padding it is
    /// `act_state` exactly. `after` follows the phase features, as the model takes it
    /// (in its slots' order, at its shape): for a phase-scoring model, its exit features
    /// (with `exit_obs`) and the junction's phase–row incidence
    /// ([`vclight_core::padding::Padding::incidence`]); empty for the CNN.
    pub fn act_padded(
        &self,
        t: StateTensor,
        (phase, after): (Vec<f32>, &[f32]),
        pad: &vclight_core::padding::Padding,
        buf: &mut Vec<f32>,
    ) -> candle_core::Result<(u32, Vec<f32>)> {
        let t = pad.state(t);
        let mut phase = if phase.is_empty() {
            phase
        } else {
            pad.phase(phase)
        };
        phase.extend_from_slice(after);
        let (a, mut scores) = self.act_state(&t, &phase, buf)?;
        if !pad.pads() {
            return Ok((a, scores));
        }
        scores.truncate(pad.actions);
        if self.meta.algo == checkpoint::Algo::Ppo {
            let s: f32 = scores.iter().sum();
            scores.iter_mut().for_each(|p| *p /= s);
        }
        Ok((crate::infer::argmax(&scores), scores))
    }
}

/// Why a model cannot drive a run.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The checkpoint could not be loaded.
    #[error("loading model {model}")]
    Load {
        /// The model folder.
        model: String,
        /// Why.
        #[source]
        source: CheckpointError,
    },
    /// The model's partition cannot be built for the detection range.
    #[error("{0}")]
    Range(String),
    /// The model was trained at another junction layout, or the layout's actions are
    /// not a valid set.
    #[error("{0}")]
    Layout(String),
    /// The forward pass failed.
    #[error(transparent)]
    Tensor(#[from] candle_core::Error),
}

/// A loaded model driving node 9 as a simulation controller.
pub struct ModelController {
    name: String,
    model: ModelPolicy,
    partition: Option<(f64, Partition)>,
    buf: Vec<f32>,
}

impl ModelController {
    /// Loads the model in `dir` (a training output folder or its checkpoint folder),
    /// reported as `name`.
    pub fn load(name: &str, dir: &Path) -> Result<Self, ModelError> {
        let model = ModelPolicy::load(dir).map_err(|source| ModelError::Load {
            model: dir.display().to_string(),
            source,
        })?;
        if let Some(l) = &model.meta.layout {
            return Err(ModelError::Layout(format!(
                "model {name} was trained at traffic light {:?} of a scenario ({} rows, {} actions), not at the testbed's node 9; evaluate it with --scenario",
                l.tls,
                l.rows.len(),
                l.actions.len()
            )));
        }
        Ok(Self {
            name: name.to_string(),
            model,
            partition: None,
            buf: Vec::new(),
        })
    }

    /// Refuses a detection range this model's partition cannot be built for, naming
    /// the smallest range it can run at (e.g. n = 20, l1 = 7 m needs more than 381.7 m).
    pub fn check_range(&self, range_m: f64) -> Result<(), ModelError> {
        let spec = self.model.meta.partition;
        spec.build(range_m).map(|_| ()).map_err(|e| {
            let min = spec.min_range();
            let need = if min > 0.0 {
                format!("; this model can run only at a range above {min:.1} m")
            } else {
                String::new()
            };
            ModelError::Range(format!(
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

    fn partition_for(&mut self, range: f64) -> Result<&Partition, ModelError> {
        if self.partition.as_ref().is_none_or(|(r, _)| *r != range) {
            self.check_range(range)?;
            let p = self
                .model
                .meta
                .partition
                .build(range)
                .map_err(|e| ModelError::Range(e.to_string()))?;
            self.partition = Some((range, p));
        }
        Ok(&self.partition.as_ref().expect("partition").1)
    }

    /// The greedy action and scores for a view.
    pub fn act(&mut self, view: &ControllerView) -> Result<(u32, Vec<f32>), ModelError> {
        let p = self.partition_for(view.range_m)?.clone();
        let rows = view.lanes.iter().map(|d| (d.as_slice(), &p));
        let mut phase = Vec::new();
        if self.model.meta.phase_obs {
            phase_features(view.running, &view.since_served_s, &mut phase);
        }
        Ok(self.model.act(rows, &phase, &mut self.buf)?)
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
            green_s: self.model.meta.green_s,
        })
    }
    fn try_decide(&mut self, view: &ControllerView) -> Result<Decision, String> {
        let (a, _) = self.act(view).map_err(|e| vclight_core::error_chain(&e))?;
        let phase = Phase::new(a as usize)
            .ok_or_else(|| format!("model {} chose action {a}, not a phase", self.name))?;
        Ok(Decision {
            phase,
            green_s: self.model.meta.green_s,
        })
    }
}
