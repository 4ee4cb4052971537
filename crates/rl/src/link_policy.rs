//! A trained model driving one traffic light of any SUMO scenario (NETWORKS.md §3–§5):
//! the layout's rows encoded by the environment's own encoder
//! ([`vclight_core::netenv::LayoutEncoder`]), the phase features from what the guard
//! tracks ([`vclight_core::phase_obs::link_phase_features`]), the greedy action as a
//! [`LinkController`] — so a model runs through the same loop and the same guard as
//! the classical controllers on a scenario.
//!
//! A model runs at a junction whose layout maps onto one it was trained at: rows by
//! approach rank and movement set (the same rows in order, or the same approaches
//! starting from another one: the junction turned), and actions by the movements they
//! serve (NETWORKS §6, [`Meta::map_layout`]) — so another link numbering, another order
//! of the program's phases or another orientation is no obstacle; a layout that does
//! not map is refused when the controller is built, with the first difference named. A
//! shared model over several layouts runs at any of them, the junction's input padded
//! to the model's shape and its choice among the junction's own actions
//! ([`vclight_core::padding`], as in training).

use crate::checkpoint::Meta;
use crate::policy::{ModelError, ModelPolicy};
use vclight_core::guard::ActionSet;
use vclight_core::layout::JunctionLayout;
use vclight_core::netcontrol::{LinkController, LinkView};
use vclight_core::netenv::LayoutEncoder;
use vclight_core::padding::Padding;
use vclight_core::phase_obs::{exit_features, link_phase_features};
use vclight_core::state::StateTensor;

/// A loaded model at one junction of a scenario.
pub struct LinkModelController {
    name: String,
    model: ModelPolicy,
    actions: ActionSet,
    encoder: LayoutEncoder,
    pad: Padding,
    buf: Vec<f32>,
    /// Per model action slot, the junction's action serving the same movements.
    map: Vec<usize>,
    /// Per model row, the junction's row it reads (`None`: the junction's own order).
    rows: Option<Vec<usize>>,
    /// A phase-scoring model's input after the phase features: which rows each model
    /// slot serves (empty for the CNN).
    incidence: Vec<f32>,
}

impl LinkModelController {
    /// `model` at `layout` (its sensors of the layout's range), reported as `name`; a
    /// layout the model was not trained at, a range its partition cannot be built for
    /// or an action set the guard refuses is a [`ModelError`] saying which. A
    /// phase-scoring model runs at any junction, at the junction's own shape: at one
    /// it was not trained at it chooses between that junction's actions in their own
    /// order, each scored from the rows it serves.
    pub fn new(
        name: &str,
        model: ModelPolicy,
        layout: &JunctionLayout,
    ) -> Result<Self, ModelError> {
        let range_m = layout.range_m;
        let meta: &Meta = model.meta();
        let mapped = meta.actions_at(&layout.signature()).map_err(|e| {
            ModelError::Layout(format!("model {name} at traffic light {}: {e}", layout.id))
        })?;
        let rows = (!mapped.rows_in_order()).then(|| mapped.rows.clone());
        let map = mapped.actions;
        let partition = meta.partition.build(range_m).map_err(|e| {
            ModelError::Range(format!("model {name} cannot run at range {range_m} m: {e}"))
        })?;
        let actions = ActionSet::new(&layout.actions)
            .map_err(|e| ModelError::Layout(format!("traffic light {}: {e}", layout.id)))?;
        let own = (layout.rows.len(), layout.actions.len());
        // A phase-scoring model runs at the junction's own shape; the CNN's input is
        // the junction padded to the model's.
        let (model, pad) = match model.at_junction(own.0, own.1) {
            Some(m) => (m, Padding::identity(own.0, own.1)),
            None => {
                let pad = Padding::new(own, (meta.lanes, meta.actions()))
                    .map_err(|e| ModelError::Layout(format!("traffic light {}: {e}", layout.id)))?;
                (model, pad)
            }
        };
        let incidence = if model.meta().phase_scoring() {
            let in_model_order = rows.as_ref().map(|r| layout.reordered(r));
            let phase_rows = in_model_order.as_ref().unwrap_or(layout).phase_rows();
            pad.incidence(&phase_rows, &map)
        } else {
            Vec::new()
        };
        Ok(Self {
            incidence,
            pad,
            name: name.to_string(),
            encoder: LayoutEncoder::new(layout, partition),
            model,
            actions,
            buf: Vec::new(),
            map,
            rows,
        })
    }

    /// The model's metadata.
    pub fn meta(&self) -> &Meta {
        self.model.meta()
    }

    /// What the model reads at the junction now, before padding and normalising: the
    /// state `[3, rows, cells]` with the rows in the model's order, the phase features
    /// in the model's action order (or
    /// none), and what follows them as the model takes it — the exit features in the
    /// model's order (with `exit_obs`) and the phase–row incidence (phase-scoring).
    /// Training's environment builds the same (tested in lockstep).
    pub fn input(&self, v: &LinkView<'_>) -> (StateTensor, Vec<f32>, Vec<f32>) {
        let mut state = self.encoder.encode(&v.view.rows);
        if let Some(order) = &self.rows {
            state = state.rows_in(order);
        }
        let mut phase = Vec::new();
        if self.model.meta().phase_obs {
            let mut own = Vec::new();
            link_phase_features(&self.actions, v.running, &mut own);
            phase = model_order(&own, &self.map);
        }
        // A phase-scoring model (the only design with exit features) runs at the
        // junction's own shape, so its exits need no padding, only the model's order.
        let mut after = Vec::new();
        if self.model.meta().exit_obs {
            let mut own = Vec::new();
            exit_features(
                &self.actions,
                &v.layout.link_exit_m,
                &v.view.link_out_vehicles,
                &mut own,
            );
            after.extend(self.map.iter().map(|&k| own[k]));
        }
        after.extend_from_slice(&self.incidence);
        (state, phase, after)
    }
}

/// The phase features of the junction's actions (`n` one-hot, the elapsed green, `n`
/// times since served; [`link_phase_features`]) in the model's action order: model
/// slot `j` takes the junction's action `map[j]` ([`Meta::map_layout`]). Deployment
/// at a site runs the same.
pub fn model_order(own: &[f32], map: &[usize]) -> Vec<f32> {
    let n = map.len();
    debug_assert_eq!(own.len(), 2 * n + 1, "phase features of {n} actions");
    let mut out = Vec::with_capacity(own.len());
    out.extend(map.iter().map(|&k| own[k]));
    out.push(own[n]);
    out.extend(map.iter().map(|&k| own[n + 1 + k]));
    out
}

impl LinkController for LinkModelController {
    fn name(&self) -> &str {
        &self.name
    }
    fn actions(&self) -> &ActionSet {
        &self.actions
    }
    /// The infallible form holds the running action when the model fails; the run
    /// loop calls [`LinkController::try_decide`], which reports the failure instead.
    fn decide(&mut self, v: &LinkView<'_>) -> (usize, f64) {
        let green = self.model.meta().green_s;
        self.try_decide(v)
            .unwrap_or((v.running.map_or(0, |r| r.action), green))
    }
    fn try_decide(&mut self, v: &LinkView<'_>) -> Result<(usize, f64), String> {
        let (state, phase, after) = self.input(v);
        let (a, _) = self
            .model
            .act_padded(state, (phase, &after), &self.pad, &mut self.buf)
            .map_err(|e| format!("model {}: {e}", self.name))?;
        match self.map.get(a as usize) {
            Some(&own) => Ok((own, self.model.meta().green_s)),
            None => Err(format!(
                "model {} chose action {a} of {}",
                self.name,
                self.actions.len()
            )),
        }
    }
}
