//! vclight-sumo: the real SUMO as vclight's reference backend.
//!
//! - [`export`]: the testbed and its demand as SUMO plain XML, built with `netconvert`,
//!   plus routes and a `.sumocfg` a user can open in `sumo-gui`;
//! - [`locate`]: finding the SUMO binaries (`SUMO_HOME`, `PATH`, the pip package);
//! - [`output`]: reading SUMO's tripinfo and edge-data outputs;
//! - [`scenario`]: any SUMO scenario with vclight's routed demand, run by SUMO, and its network metrics;
//! - [`driven`]: any scenario driven over TraCI, every traffic light set by vclight;
//! - [`simulate`]: one run of any scenario under a classical controller, with its metrics;
//! - [`traci`]: the TraCI client;
//! - [`backend`]: [`SumoBackend`], SUMO behind the core `Backend` trait.

pub use backend::{SumoBackend, SumoConfig};

pub mod backend;
pub mod driven;
pub mod export;
pub mod locate;
pub mod output;
mod process;
pub mod scenario;
pub mod simulate;
pub mod traci;

use thiserror::Error;

/// Petrol density (mg/mL): SUMO reports fuel in mg/s, vclight in mL (as the native
/// backend).
pub(crate) const PETROL_MG_PER_ML: f64 = 742.0;

/// Everything that can go wrong talking to SUMO.
#[derive(Debug, Error)]
pub enum SumoError {
    /// SUMO (or netconvert) could not be found.
    #[error(
        "SUMO not found: {0}. Install it with `pip install eclipse-sumo==1.28.0` or set SUMO_HOME"
    )]
    NotFound(String),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A SUMO tool exited with an error.
    #[error("{tool} failed ({status}): {stderr}")]
    Tool {
        /// Which program.
        tool: String,
        /// Its exit status.
        status: String,
        /// The end of what it printed.
        stderr: String,
    },
    /// A SUMO output could not be parsed.
    #[error("parsing {path}: {message}")]
    Parse {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
}

impl SumoError {
    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        SumoError::Io {
            path: path.display().to_string(),
            source,
        }
    }
}
