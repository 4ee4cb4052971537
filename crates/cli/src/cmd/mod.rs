//! The subcommands, one module each.

pub mod demand;
pub mod partition;
pub mod simulate;
