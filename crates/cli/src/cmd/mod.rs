//! The subcommands, one module each.

pub mod bench;
pub mod demand;
pub mod evaluate;
pub mod experiment;
pub mod export;
pub mod netsim;
pub mod partition;
pub mod scenario;
pub mod serve;
pub mod simulate;
pub mod train;
pub mod transfer;
pub mod tune;
