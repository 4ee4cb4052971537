//! vclight-deploy: a trained model at a real intersection.
//!
//! - [`decider`]: raw sensor frames → state → policy → phase guard → decision, for many
//!   intersections, with the watchdog fallback;
//! - [`control`]: a model driving a simulated node 9 through that same path;
//! - [`frame`]: the wire types (frames in, decisions out);
//! - [`site`]: a junction of any SUMO network, its layout fixed by a site file, its
//!   frames naming lanes by SUMO lane id;
//! - [`service`]: the HTTP/JSON service (`POST /v1/decide`, `GET /v1/health`,
//!   `GET /v1/model`).

pub mod control;
pub mod decider;
pub mod frame;
mod node9;
pub mod service;
pub mod site;
mod track;

pub use decider::{Decider, DeployConfig, DeployError, Health, MAX_TIME_S};
pub use frame::{DecisionOut, Frame, IntervalOut, LaneIn, Naming, VehicleIn};
pub use site::{SiteError, SiteSpec};
