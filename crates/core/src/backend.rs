//! The contract between vclight and a traffic simulator.
//!
//! Both the native simulator (`vclight-sim`) and SUMO over TraCI (`vclight-sumo`)
//! implement [`Backend`]. A backend loads a [`Scenario`] (network, trips, seed), takes
//! the 16 link signals of node 9 and advances in 1 s steps; after each step it reports an
//! [`Observation`] with everything SPEC §9 lists, in plain Rust types. Signals set
//! before a step hold during it.
//!
//! Waiting time is vclight's own count (SPEC §5): seconds a vehicle has had speed
//! < 0.1 m/s since it entered its current edge, unbounded, so that both backends report
//! the same quantity whatever their simulator counts.

use crate::demand::Trip;
use crate::junction::{SignalState, N_INCOMING_LANES};
use crate::testbed::Testbed;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use thiserror::Error;

/// Speed below which a vehicle counts as halting / waiting (SUMO's 0.1 m/s).
pub const HALTING_SPEED_MPS: f64 = 0.1;

/// Number of exit lanes observed (4 exit edges of node 9 × 2 lanes), indexed
/// `approach·2 + lane` where the approach names the side the exit leads to.
pub const N_EXIT_LANES: usize = 8;

/// A failure of the simulation backend.
#[derive(Debug, Error)]
pub enum BackendError {
    /// Stepping or observing before a scenario was loaded.
    #[error("{backend}: no scenario loaded")]
    NotLoaded {
        /// Backend name.
        backend: &'static str,
    },
    /// The scenario cannot be simulated by this backend.
    #[error("{backend}: invalid scenario: {message}")]
    InvalidScenario {
        /// Backend name.
        backend: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The simulator failed (crashed, protocol error, I/O).
    #[error("{backend}: {message}")]
    Failed {
        /// Backend name.
        backend: &'static str,
        /// What happened.
        message: String,
        /// The underlying error.
        #[source]
        source: Option<Box<dyn std::error::Error + Send + Sync>>,
    },
}

/// What a backend simulates: the static network, the trips and the seed of every
/// random draw the simulator makes.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The network.
    pub testbed: Arc<Testbed>,
    /// Trips, sorted by departure.
    pub trips: Arc<Vec<Trip>>,
    /// Simulator seed (speed factors, dawdling).
    pub seed: u64,
}

/// One vehicle on an incoming lane of node 9.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VehicleObs {
    /// Trip id.
    pub id: u32,
    /// Distance of its front from the stop line (m, ≥ 0).
    pub distance_m: f64,
    /// Speed (m/s).
    pub speed_mps: f64,
    /// Length (m).
    pub length_m: f64,
    /// vclight's waiting time on this edge (s).
    pub waiting_s: f64,
    /// Fuel consumed during the last step (mL).
    pub fuel_ml: f64,
}

/// A vehicle that crossed node 9's stop line during the last step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// Trip id.
    pub id: u32,
    /// Incoming lane index (`approach·4 + sumo lane`).
    pub lane: u8,
    /// Its waiting time on the approach when it crossed (s).
    pub waiting_s: f64,
}

/// A trip that ended during the last step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Arrival {
    /// Trip id.
    pub id: u32,
    /// Desired departure (s).
    pub depart_s: f64,
    /// When it was actually inserted (s).
    pub inserted_s: f64,
    /// When it arrived (s).
    pub arrived_s: f64,
}

/// Everything a backend reports after a step.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Simulation time at the end of the step (s).
    pub time_s: f64,
    /// Vehicles on each incoming lane of node 9 (`approach·4 + sumo lane`), nearest the
    /// stop line first.
    pub incoming: Vec<Vec<VehicleObs>>,
    /// Halting vehicles (speed < 0.1 m/s) on each incoming lane.
    pub incoming_halting: Vec<u32>,
    /// Halting vehicles on each exit lane (see [`N_EXIT_LANES`]).
    pub exit_halting: Vec<u32>,
    /// Vehicles on each exit lane.
    pub exit_vehicles: Vec<u32>,
    /// Stop-line crossings at node 9 during the step.
    pub crossings: Vec<Crossing>,
    /// Trip ids inserted during the step.
    pub departed: Vec<u32>,
    /// Trips that ended during the step.
    pub arrived: Vec<Arrival>,
    /// Vehicles teleported during the step (jam teleport).
    pub teleports: u32,
    /// Vehicles on the network after the step.
    pub running: u32,
    /// Trips whose departure time has passed but that are not yet inserted.
    pub waiting_to_insert: u32,
    /// Fuel consumed by all vehicles on the network during the step (mL).
    pub network_fuel_ml: f64,
}

impl Observation {
    /// An empty observation with the per-lane vectors sized.
    pub fn empty() -> Self {
        Self {
            incoming: vec![Vec::new(); N_INCOMING_LANES],
            incoming_halting: vec![0; N_INCOMING_LANES],
            exit_halting: vec![0; N_EXIT_LANES],
            exit_vehicles: vec![0; N_EXIT_LANES],
            ..Self::default()
        }
    }

    /// The detections a sensor of range `range_m` reports on each controlled lane (state
    /// tensor row order, nearest first): what controllers and deployed frames see.
    pub fn controlled_detections(&self, range_m: f64) -> Vec<Vec<crate::state::Detection>> {
        (0..crate::junction::N_CONTROLLED_LANES)
            .map(|row| {
                self.incoming
                    .get(crate::junction::controlled_lane(row).index())
                    .map(|vs| {
                        vs.iter()
                            .filter(|v| v.distance_m < range_m)
                            .map(|v| crate::state::Detection {
                                distance_m: v.distance_m,
                                speed_mps: v.speed_mps,
                                length_m: v.length_m,
                            })
                            .collect()
                    })
                    .unwrap_or_default()
            })
            .collect()
    }

    /// Clears the per-step lists, keeping allocations.
    pub fn clear(&mut self) {
        for l in &mut self.incoming {
            l.clear();
        }
        self.incoming_halting.iter_mut().for_each(|x| *x = 0);
        self.exit_halting.iter_mut().for_each(|x| *x = 0);
        self.exit_vehicles.iter_mut().for_each(|x| *x = 0);
        self.crossings.clear();
        self.departed.clear();
        self.arrived.clear();
        self.teleports = 0;
        self.network_fuel_ml = 0.0;
    }
}

/// A traffic simulator vclight can drive.
pub trait Backend {
    /// Short name (`native`, `sumo`).
    fn name(&self) -> &'static str;

    /// Loads a scenario and resets time to 0 with every controlled movement red.
    fn load(&mut self, scenario: &Scenario) -> Result<(), BackendError>;

    /// Sets the signal of each of node 9's 16 incoming lanes (`approach·4 + sumo
    /// lane`); it holds from the next step on.
    fn set_signals(
        &mut self,
        signals: &[SignalState; N_INCOMING_LANES],
    ) -> Result<(), BackendError>;

    /// Advances one second and returns what happened.
    fn step(&mut self) -> Result<&Observation, BackendError>;

    /// The observation of the last step.
    fn observation(&self) -> &Observation;

    /// Current simulation time (s).
    fn time_s(&self) -> f64 {
        self.observation().time_s
    }
}

/// A boxed backend is a backend, so code generic over [`Backend`] also runs a backend
/// chosen at run time by name (`Box<dyn Backend + Send>`).
impl<B: Backend + ?Sized> Backend for Box<B> {
    fn name(&self) -> &'static str {
        (**self).name()
    }
    fn load(&mut self, scenario: &Scenario) -> Result<(), BackendError> {
        (**self).load(scenario)
    }
    fn set_signals(
        &mut self,
        signals: &[SignalState; N_INCOMING_LANES],
    ) -> Result<(), BackendError> {
        (**self).set_signals(signals)
    }
    fn step(&mut self) -> Result<&Observation, BackendError> {
        (**self).step()
    }
    fn observation(&self) -> &Observation {
        (**self).observation()
    }
    fn time_s(&self) -> f64 {
        (**self).time_s()
    }
}
