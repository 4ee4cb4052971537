//! vclight-deploy: a trained model at a real intersection.
//!
//! - [`decider`]: raw sensor frames → state → policy → phase guard → decision, for many
//!   intersections, with the watchdog fallback;
//! - [`control`]: a model driving a simulated node 9 through that same path;
//! - [`frame`]: the wire types (frames in, decisions out);
//! - [`service`]: the HTTP/JSON service (`POST /v1/decide`, `GET /v1/health`,
//!   `GET /v1/model`).

pub mod control;
pub mod decider;
pub mod frame;
pub mod service;

pub use decider::{Decider, DeployConfig, DeployError, Health, MAX_TIME_S};
pub use frame::{DecisionOut, Frame, IntervalOut, LaneIn, VehicleIn};
