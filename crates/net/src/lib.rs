//! vclight-net: SUMO's network model, as vclight reads it (NETWORKS.md §2).
//!
//! A static, read-only description of a scenario, apart from any simulation state
//! (A/B Street's `map_model`): [`model::Network`] (edges, lanes, junctions with their
//! `<request>` rows, connections, traffic-light programs) with typed indices and no
//! back-pointers; the parsers for `.net.xml` ([`netxml`]), route files ([`routes`]) and
//! `.sumocfg` ([`sumocfg`]); the routing of trips ([`routing`]: fastest free-flow path,
//! ties by edge id, done once so both backends run the same routes); and
//! [`scenario::Scenario`], a whole scenario with what was warned about. Depends on no
//! other vclight crate.
//!
//! Every error names the file, the line and what was expected.

pub mod model;
pub mod netxml;
pub mod routes;
pub mod routing;
pub mod scenario;
pub mod sumocfg;
pub mod xml;

pub use model::{
    ConnIdx, Connection, Edge, EdgeFunction, EdgeIdx, Junction, JunctionIdx, JunctionKind, Lane,
    LaneIdx, Network, Request, TlLogic, TlPhase, TlsIdx,
};
pub use scenario::Scenario;

use thiserror::Error;

/// What a network, route or configuration file can do wrong.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NetError {
    /// The file could not be read.
    #[error("{file}: {message}")]
    Io {
        /// The file.
        file: String,
        /// The system's message.
        message: String,
    },
    /// Malformed XML, a missing or bad attribute, an unknown reference.
    #[error("{file}:{line}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong and what was expected.
        message: String,
    },
    /// Something vclight does not support (NETWORKS.md §2's refusal list).
    #[error("{file}:{line}: unsupported: {message}")]
    Unsupported {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// What, and why.
        message: String,
    },
    /// A trip or route that cannot be driven.
    #[error("{file}: {message}")]
    Route {
        /// The route file.
        file: String,
        /// Which vehicle and why.
        message: String,
    },
}

#[cfg(test)]
mod tests;
