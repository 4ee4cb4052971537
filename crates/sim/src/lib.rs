//! vclight-sim: the native microscopic traffic simulator, vclight's default backend.
//!
//! It reproduces the SUMO semantics the paper's measurements depend on (SPEC §9 and
//! Appendix A): 1 s Euler steps, SUMO's Krauss car following with per-vehicle speed
//! factors and seeded dawdling, lanes chosen for the next movement, signalised and
//! priority right of way with gap acceptance, SUMO's waiting/halting counts, HBEFA3
//! fuel and the 300 s jam teleport. It exists to make training fast; its fidelity is
//! checked against real SUMO by the `vclight-sumo` tests.
//!
//! - [`network`]: the static network, imported ([`import`]) from any SUMO `.net.xml`,
//!   the paper's testbed from its checked-in one ([`testbed`]);
//! - [`engine`]: the runtime state and the step function;
//! - [`scenario`]: any SUMO scenario run natively behind the core's network contract;
//! - [`krauss`], [`fuel`]: the pure models.

pub mod engine;
pub mod fuel;
pub mod import;
pub mod krauss;
pub mod network;
pub mod scenario;
pub mod testbed;

#[cfg(test)]
mod tests;

pub use engine::{Engine, SimConfig, Totals};
pub use scenario::NativeRun;

/// Runs the paper's fixed-time plan (SPEC §8: the core's `FixedTime` through the phase
/// guard, shown by the core's plan loop) on `engine` until `until_s`, calling `on_step`
/// after every step — for tests, benchmarks and calibration; the engine itself holds
/// no controller.
pub fn run_fixed_time(engine: &mut Engine, until_s: f64, mut on_step: impl FnMut(&Engine)) {
    let guard = vclight_core::guard::PhaseGuard::new(Default::default()).expect("default guard");
    let mut ctl = vclight_core::controllers::FixedTime::paper(guard);
    while engine.time() < until_s {
        let plan = ctl.next_plan().expect("the fixed plan");
        let Ok(ran) =
            vclight_core::signals::apply_plan(engine, &plan, until_s, |e| on_step(e), |_, _, _| {});
        if !ran {
            return;
        }
    }
}

use vclight_core::backend::{Backend, BackendError, Observation, Scenario};
use vclight_core::junction::{SignalState, N_INCOMING_LANES};

/// The native simulator behind the core [`Backend`] trait.
#[derive(Debug, Clone, Default)]
pub struct NativeBackend {
    cfg: SimConfig,
    engine: Option<Engine>,
    empty: Observation,
}

impl NativeBackend {
    /// A backend with the given behaviour parameters.
    pub fn new(cfg: SimConfig) -> Self {
        Self {
            cfg,
            engine: None,
            empty: Observation::empty(),
        }
    }

    /// The engine of the loaded scenario.
    pub fn engine(&self) -> Option<&Engine> {
        self.engine.as_ref()
    }
}

const NAME: &str = "native";

impl Backend for NativeBackend {
    fn name(&self) -> &'static str {
        NAME
    }

    fn load(&mut self, s: &Scenario) -> Result<(), BackendError> {
        let e = Engine::new(&s.testbed, &s.trips, s.seed, self.cfg).map_err(|message| {
            BackendError::InvalidScenario {
                backend: NAME,
                message,
            }
        })?;
        self.engine = Some(e);
        Ok(())
    }

    fn set_signals(
        &mut self,
        signals: &[SignalState; N_INCOMING_LANES],
    ) -> Result<(), BackendError> {
        self.engine
            .as_mut()
            .ok_or(BackendError::NotLoaded { backend: NAME })?
            .set_signals(signals);
        Ok(())
    }

    fn step(&mut self) -> Result<&Observation, BackendError> {
        let e = self
            .engine
            .as_mut()
            .ok_or(BackendError::NotLoaded { backend: NAME })?;
        e.step();
        Ok(e.observation())
    }

    fn observation(&self) -> &Observation {
        self.engine
            .as_ref()
            .map_or(&self.empty, |e| e.observation())
    }
}
