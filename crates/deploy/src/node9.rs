//! Node 9 of the testbed in deployment: what an intersection served by a testbed
//! model keeps of its signals (the running plan as the 12 movements' signals, the
//! fixed-time fallback, the ends of each phase's and movement's greens) and its
//! decision through [`PhaseGuard::plan_tracked`](vclight_core::guard::PhaseGuard).

use crate::decider::{Decider, DeployError};
use crate::frame::{remainder, render, DecisionOut};
use crate::track::Track;
use vclight_core::controllers::{Controller, FixedTimeController};
use vclight_core::env::ControllerView;
use vclight_core::guard::{IntervalKind, Running, SignalPlan};
use vclight_core::junction::{Phase, N_MOVEMENTS, N_PHASES};
use vclight_core::partition::Partition;
use vclight_core::state::Detection;

/// What a node-9 intersection keeps of its signals.
#[derive(Debug, Clone)]
pub(crate) struct Node9 {
    /// The running sequence (last answered with mode `model` or `fallback`).
    pub plan: SignalPlan,
    /// The fixed-time plan used in fallback.
    pub fixed: FixedTimeController,
    /// The sequence of the last answer, from its frame's time.
    pub answer: SignalPlan,
    /// Per phase, when its green last ended (sensor time; planned greens included):
    /// the phase features' time since served, as the environment counts it.
    pub green_end_s: [f64; N_PHASES],
    /// Per movement, when its green last ended: the guard's maximum red, as the
    /// environment tracks it in training and evaluation.
    pub movement_green_end_s: [f64; N_MOVEMENTS],
}

impl Node9 {
    /// Records the greens of `plan`, started at `t` after `running`.
    fn record_greens(&mut self, plan: &SignalPlan, running: Option<Running>, t: f64) {
        let mut end = t;
        for iv in &plan.intervals {
            end += iv.duration_s;
            for (e, sig) in self.movement_green_end_s.iter_mut().zip(&iv.signals) {
                if sig.is_green() {
                    *e = end;
                }
            }
            match iv.kind {
                IntervalKind::Green => self.green_end_s[plan.phase.index()] = end,
                IntervalKind::Hold => {
                    if let Some(r) = running {
                        self.green_end_s[r.phase.index()] = end;
                    }
                }
                IntervalKind::Yellow | IntervalKind::AllRed => {}
            }
        }
    }

    /// Per movement, seconds since it was last green at `t`.
    fn red_s(&self, t: f64) -> [f64; N_MOVEMENTS] {
        since(self.movement_green_end_s, t)
    }

    /// The phase features at `t` (empty unless the model takes them).
    fn phase_features(&self, running: Option<Running>, t: f64, wanted: bool) -> Vec<f32> {
        let mut out = Vec::new();
        if wanted {
            let s = since(self.green_end_s, t);
            vclight_core::phase_obs::phase_features(running, &s, &mut out);
        }
        out
    }

    /// The answer while the running sequence has not ended: what is left of it.
    pub fn hold(&mut self, id: &str, skip_s: f64, remaining_s: f64) -> DecisionOut {
        self.answer = remainder(&self.plan, skip_s);
        DecisionOut {
            intersection: id.to_string(),
            phase: self.plan.phase.index() as u8,
            phase_name: self.plan.phase.name().to_string(),
            signal: render(&self.answer),
            probabilities: Vec::new(),
            mode: "hold".into(),
            remaining_s: Some(remaining_s),
        }
    }
}

/// Seconds from each green's end to `t` (0 for a green still running then).
pub(crate) fn since<const N: usize>(green_ends: [f64; N], t: f64) -> [f64; N] {
    green_ends.map(|e| (t - e).max(0.0))
}

impl Decider {
    /// [`Decider::next`] at node 9.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn next_node9(
        &mut self,
        id: &str,
        track: &mut Track,
        st: &mut Node9,
        elapsed: Option<f64>,
        t: f64,
        dets: &[Vec<Detection>],
        parts: &[Partition],
    ) -> Result<DecisionOut, DeployError> {
        let running = elapsed.map(|green_elapsed_s| Running {
            phase: st.plan.phase,
            green_elapsed_s,
        });
        let model = if track.restart_pending {
            None
        } else {
            let phase = st.phase_features(running, t, self.model.meta().phase_obs);
            match self.act(dets, parts, &phase) {
                Ok(a) => Some(a),
                Err(e) => {
                    tracing::error!(
                        "intersection {id}: decision at {t} s: {e}; fixed-time plan instead"
                    );
                    self.model_errors += 1;
                    None
                }
            }
        };
        let (phase, green, probs, mode) = match model {
            Some((action, scores)) => (
                Phase::new(action as usize).expect("action checked < 8"),
                self.model.meta().green_s,
                scores,
                "model",
            ),
            None => {
                let d = st.fixed.decide(&ControllerView::default());
                (d.phase, d.green_s, Vec::new(), "fallback")
            }
        };
        let plan = self
            .guard
            .plan_tracked(running, phase, green, &st.red_s(t))
            .map_err(|e| DeployError::Model(e.to_string()))?;
        let new_green = plan.switched || running.is_none();
        track.commit(
            t,
            plan.duration_s(),
            plan.green_s(),
            new_green,
            mode == "fallback",
        );
        st.record_greens(&plan, running, t);
        st.plan = plan.clone();
        st.answer = plan;
        Ok(DecisionOut {
            intersection: id.to_string(),
            phase: st.plan.phase.index() as u8,
            phase_name: st.plan.phase.name().to_string(),
            signal: render(&st.plan),
            probabilities: probs,
            mode: mode.into(),
            remaining_s: None,
        })
    }
}
