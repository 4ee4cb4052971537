//! vclight-rl: the paper's CNNs, the DQN and PPO agents, replay and checkpoints.
//!
//! Tensors stay inside this crate: agents take and return plain Rust types
//! (`vclight_core::StateTensor`, phases, `f32` slices).

#![warn(missing_docs)]

pub mod agent;
pub mod checkpoint;
pub mod dqn;
pub mod infer;
pub mod link_policy;
pub mod matmul;
pub mod nets;
pub mod ops;
pub mod optim;
pub mod policy;
pub mod ppo;
pub mod process;
pub mod scoring;
pub mod settings;
