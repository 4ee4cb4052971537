//! The contract of a simulation over any network (NETWORKS.md §7): step, set each
//! traffic light's per-link state, and see per traffic light what its sensors and
//! scoring need. The SUMO backend implements it (`vclight_sumo::driven`); the native
//! simulator will (the issue "The native simulator on any SUMO network").

use crate::rewards::ScoredVehicle;
use crate::state::Detection;

/// What one traffic light sees after a step.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TlsView {
    /// Per row, the detections on its detection lanes (distance along the road to the
    /// stop line), nearest first.
    pub rows: Vec<Vec<Detection>>,
    /// Per row, halting vehicles on the row's own lane.
    pub row_halting: Vec<u32>,
    /// Per link, halting vehicles on the lane it leaves.
    pub link_in_halting: Vec<u32>,
    /// Per link, vehicles on the lane it enters.
    pub link_out_vehicles: Vec<u32>,
    /// Vehicles on its scoring lanes.
    pub scored: Vec<ScoredVehicle>,
    /// Vehicles on its outgoing lanes.
    pub outgoing: usize,
    /// Waiting times (on the approach) of the vehicles that left its scoring lanes into
    /// the junction during the step.
    pub crossed_waiting: Vec<f64>,
}

/// What a step reports.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NetStep {
    /// Simulation time after the step (s).
    pub time_s: f64,
    /// Per traffic light, in the order of the layouts the run was started with.
    pub tls: Vec<TlsView>,
    /// Vehicles inserted during the step.
    pub departed: usize,
    /// Vehicles arrived during the step.
    pub arrived: usize,
    /// Teleports started during the step.
    pub teleports: usize,
}

/// A running simulation of a network, one second a step.
pub trait NetworkBackend {
    /// The error of a failed step.
    type Error: std::error::Error + Send + Sync + 'static;
    /// Simulation time (s).
    fn time_s(&self) -> f64;
    /// Sets traffic light `k`'s link states from the next step on.
    fn set_state(&mut self, k: usize, state: &str);
    /// Advances one second.
    fn step(&mut self) -> Result<NetStep, Self::Error>;
}
