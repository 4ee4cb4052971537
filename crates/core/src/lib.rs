//! vclight-core: the simulator-independent heart of vclight.
//!
//! - [`partition`]: the paper's variable-cell-length road partition (and fixed cells,
//!   and one cell per lane);
//! - [`state`]: detections → the 3-channel `[3, lanes, cells]` state and its normaliser;
//! - [`junction`]: approaches, lanes, movements and the 8 phases;
//! - [`layout`]: any traffic light of a SUMO network as an agent sees it;
//! - [`guard`]: the phase guard, the one place signal safety is decided;
//! - [`reward`]: the paper's weighted reward;
//! - [`testbed`]: the paper's 13-node network as data;
//! - [`demand`]: random-walk trips and demand sampling;
//! - [`backend`]: the contract every simulator implements;
//! - [`env`]: the signal-control environment over any backend;
//! - [`controllers`]: fixed-time, Webster, actuated, max-pressure and SOTL;
//! - [`control`]: the fixed-time plan and running signal plans on a backend;
//! - [`metrics`]: node-9 metrics over a measurement window;
//! - [`netinfo`]: what vclight makes of a SUMO scenario (`scenario info`).
//!
//! Plain Rust types only: tensors live in `vclight-rl`.

pub mod backend;
pub mod control;
pub mod controllers;
pub mod demand;
pub mod env;
pub mod guard;
pub mod junction;
pub mod layout;
pub mod metrics;
pub mod netinfo;
pub mod partition;
pub mod reward;
pub mod state;
pub mod testbed;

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
}
