//! vclight-deploy: a trained model at a real intersection.
//!
//! - [`decider`]: raw sensor frames → state → policy → phase guard → decision, for many
//!   intersections, with the watchdog fallback;
//! - [`service`]: the HTTP/JSON service (`POST /v1/decide`, `GET /v1/health`,
//!   `GET /v1/model`).

pub mod decider;
pub mod service;

pub use decider::{Decider, DecisionOut, DeployConfig, DeployError, Frame};
