//! vclight-core: the simulator-independent heart of vclight.
//!
//! - [`partition`]: the paper's variable-cell-length road partition (and fixed cells,
//!   and one cell per lane);
//! - [`state`]: detections → the 3-channel `[3, lanes, cells]` state and its normaliser;
//! - [`junction`]: approaches, lanes, movements and the 8 phases;
//! - [`layout`]: any traffic light of a SUMO network as an agent sees it;
//! - [`testbed_layout`]: node 9's tables (rows, links, the 8 phases) derived from the
//!   testbed's checked-in network and phase set;
//! - [`guard`]: the phase guard, the one place signal safety is decided;
//! - [`reward`]: the paper's weighted reward;
//! - [`rewards`]: the rewards of NETWORKS §4 (paper, diff-waiting, queue, pressure, delay, sums; throughput and network on the testbed) on any junction;
//! - [`testbed`]: the paper's 13-node network as data;
//! - [`demand`]: random-walk trips and demand sampling;
//! - [`backend`]: the contract every simulator implements;
//! - [`env`]: the signal-control environment over any backend;
//! - [`fsio`]: the atomic file write;
//! - [`controllers`]: fixed-time (also as plans through the guard), Webster, actuated,
//!   max-pressure and SOTL;
//! - [`signals`]: running a guard's signal plan on a backend;
//! - [`random`]: the one standard-normal draw (Box–Muller);
//! - [`metrics`]: node-9 metrics over a measurement window;
//! - [`phase_obs`]: the signal's own state (phase one-hot, elapsed green, time since
//!   each phase was served) as features beside the VCL tensor;
//! - [`program`]: a traffic light's own program replayed exactly (offsets included);
//! - [`netbackend`]: the contract of a simulation over any network;
//! - [`netcontrol`]: the classical controllers on any junction and the loop running them;
//! - [`netenv`]: the environment over many junctions, an agent per traffic light;
//! - [`netinfo`]: what vclight makes of a SUMO scenario (`scenario info`);
//! - [`netmetrics`]: the network metrics of NETWORKS §4 (delay, trip time, waiting).
//!
//! Plain Rust types only: tensors live in `vclight-rl`.

pub mod backend;
pub mod controllers;
pub mod demand;
pub mod env;
pub mod fsio;
pub mod guard;
pub mod junction;
pub mod layout;
pub mod metrics;
pub mod netbackend;
pub mod netcontrol;
pub mod netenv;
pub mod netinfo;
pub mod netmetrics;
pub mod netsummary;
pub mod padding;
pub mod partition;
pub mod phase_obs;
pub mod program;
pub mod random;
pub mod reward;
pub mod rewards;
pub mod signals;
pub mod state;
pub mod testbed;
pub mod testbed_layout;

/// A number as a person reads it: the shortest exact decimal within `[1e-4, 1e9)`
/// (so `500`, `0.25`), scientific notation outside it (`1e12`, `4e9`, not 309 digits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        let a = x.abs();
        if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// An error and its causes on one line (`what: because: because`), as `anyhow`'s
/// alternate form prints them.
pub fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cur = c.source();
    }
    s
}

pub use backend::{Backend, BackendError, Observation, Scenario};
pub use guard::{GuardConfig, PhaseGuard, SignalPlan};
pub use junction::{Approach, Movement, Phase, SignalState, Turn};
pub use partition::{Partition, PartitionError, PartitionSpec, Scheme};
pub use state::{Detection, Normaliser, StateTensor};
pub use testbed::Testbed;

/// Every error vclight-core can return.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A partition could not be built.
    #[error(transparent)]
    Partition(#[from] PartitionError),
    /// A frame of detections was malformed.
    #[error(transparent)]
    Frame(#[from] state::FrameError),
    /// The phase guard refused a configuration or request.
    #[error(transparent)]
    Guard(#[from] guard::GuardError),
    /// A reward configuration was invalid.
    #[error(transparent)]
    Reward(#[from] reward::RewardConfigError),
    /// Demand could not be generated.
    #[error(transparent)]
    Demand(#[from] demand::DemandError),
    /// The simulation backend failed.
    #[error(transparent)]
    Backend(#[from] BackendError),
    /// A configuration value is out of its domain.
    #[error("configuration: {0}")]
    Config(String),
    /// A controller could not decide (e.g. a model that cannot run at this range).
    #[error("controller {name} could not decide at t = {time_s} s: {message}")]
    Controller {
        /// The controller's name.
        name: String,
        /// Simulation time of the failed decision (s).
        time_s: f64,
        /// Why.
        message: String,
    },
}

#[cfg(test)]
mod tests {
    use super::Num;

    #[test]
    fn numbers_print_short() {
        assert_eq!(Num(500.0).to_string(), "500");
        assert_eq!(Num(0.25).to_string(), "0.25");
        assert_eq!(Num(1e308).to_string(), "1e308");
        assert_eq!(Num(-4e9).to_string(), "-4e9");
        assert_eq!(Num(604800.0).to_string(), "604800");
        assert_eq!(Num(1e-300).to_string(), "1e-300");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
    }
}
