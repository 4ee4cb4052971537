//! vclight-train: training a signal controller, as a library.
//!
//! - [`config`]: what a run is ([`TrainConfig`], [`DemandSchedule`]), its learning
//!   curve ([`CurveRow`]) and wall-time breakdown ([`Timing`]);
//! - [`trainer`]: the training loop ([`Trainer`]), which reports its progress to an
//!   [`Observer`] and draws nothing;
//! - [`backend`]: the simulation backend by name (`native` | `sumo`), shared by
//!   training, evaluation and the command line;
//! - [`setup`]: a run's configuration from file, saved run and flags; its output
//!   folder readied;
//! - [`gym`]: the testbed and any scenario as environments stepped from outside, one
//!   decision at a time (the Python package's);
//! - [`preset`]: the `paper` and `vclight` starting points of a configuration;
//! - [`seeds`]: the derivation of training and evaluation seeds.
//!
//! Errors are [`Error`]s: [`Error::Input`] for what the user asked wrongly, the other
//! variants for what went wrong running it.

#![warn(missing_docs)]

pub mod backend;
pub mod config;
pub mod gym;
pub mod preset;
pub mod scenario;
pub mod seeds;
pub mod setup;
pub mod trainer;

pub use vclight_rl::checkpoint::checkpoint_dir;

pub use backend::{make_backend, BackendSettings, BoxedBackend};
pub use config::{
    block_demand, has_checkpoint, read_curve, CurveRow, DemandSchedule, Timing, TrainConfig,
};
pub use preset::Preset;
pub use seeds::{eval_seed, mix, train_seed, EVAL_SEED_BIT};
pub use setup::{moving_average, Overrides};
pub use trainer::{check_loss, Observer, Progress, Quiet, Saving, Trainer};

/// Every error of training (and, re-exported, of evaluation).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The user's input cannot be run: a bad setting, a missing or mismatched file.
    #[error("{0}")]
    Input(String),
    /// Training diverged (a non-finite loss); the last good checkpoint is kept.
    #[error("{0}")]
    Diverged(String),
    /// Anything else, with its causes, as one line.
    #[error("{0}")]
    Other(String),
}

/// The result type of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

pub use vclight_core::error_chain as chain;

impl Error {
    /// The same error with `what` in front (`what: error`), of the same kind.
    pub fn context(self, what: impl std::fmt::Display) -> Self {
        match self {
            Error::Input(m) => Error::Input(format!("{what}: {m}")),
            Error::Diverged(m) => Error::Diverged(format!("{what}: {m}")),
            Error::Other(m) => Error::Other(format!("{what}: {m}")),
        }
    }

    /// Any error as [`Error::Other`], causes included.
    pub fn other(e: impl std::error::Error) -> Self {
        Error::Other(chain(&e))
    }
}

macro_rules! other_from {
    ($($t:ty),*) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error::other(e)
            }
        }
    )*};
}

other_from!(
    std::io::Error,
    vclight_core::Error,
    vclight_core::BackendError,
    vclight_core::guard::GuardError,
    vclight_core::demand::DemandError,
    vclight_core::PartitionError,
    vclight_core::fsio::IoError,
    vclight_rl::checkpoint::CheckpointError,
    vclight_rl::policy::ModelError,
    candle_core::Error,
    toml::ser::Error,
    serde_json::Error,
    rayon::ThreadPoolBuildError
);

/// Adds a description to the errors of a fallible call (`reading PATH: …`).
pub trait Context<T> {
    /// On error, `what` in front of the error's own words, as [`Error::Other`] (or
    /// the same kind, for an [`Error`]).
    fn ctx<D: std::fmt::Display>(self, what: impl FnOnce() -> D) -> Result<T>;
}

impl<T, E: Into<Error>> Context<T> for std::result::Result<T, E> {
    fn ctx<D: std::fmt::Display>(self, what: impl FnOnce() -> D) -> Result<T> {
        self.map_err(|e| e.into().context(what()))
    }
}
