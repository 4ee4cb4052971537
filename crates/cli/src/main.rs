//! `vclight`: adaptive traffic-signal control with deep reinforcement learning.
//!
//! A thin binary over the library crates: training is `vclight-train`'s, evaluation
//! and the experiments' configurations `vclight-eval`'s; this crate parses arguments,
//! draws progress bars and plots, and words the reports. Each subcommand lives in its
//! own module under [`cmd`]. Errors travel as `anyhow` errors to `main`, which prints
//! them on one line; errors a user caused by their input (an infeasible partition, a
//! malformed config) exit with code 2, everything else 1.

mod cmd;
mod plot;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Adaptive traffic-signal control with deep RL: variable-cell-length road partition,
/// 3-channel state, DQN/PPO, the paper's testbed, evaluation and deployment.
#[derive(Parser, Debug)]
#[command(name = "vclight", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Partition a detection range into cells (the paper's Table 3).
    Partition(cmd::partition::Args),
    /// Generate random-walk demand on the testbed.
    Demand(cmd::demand::Args),
    /// Simulate the testbed under a classical controller.
    Simulate(cmd::simulate::Args),
    /// Write the testbed and its demand as SUMO files.
    Export(cmd::export::Args),
    /// Measure speed.
    Bench(cmd::bench::Args),
    /// Evaluate controllers on the paper's protocol (grid of flows × runs).
    Evaluate(cmd::evaluate::Args),
    /// Join the outputs of sharded evaluations.
    Merge(cmd::evaluate::MergeArgs),
    /// Train a DQN or PPO signal controller.
    Train(cmd::train::Args),
    /// The paper's experiments in one command each (compare, transfer, sumo-check).
    Experiment(cmd::experiment::Args),
    /// Serve a trained model's decisions over HTTP/JSON.
    Serve(cmd::serve::ServeArgs),
    /// One decision (or a stream of them) for raw sensor frames.
    Decide(cmd::serve::DecideArgs),
    /// A trained model driving node 9 in a live SUMO (or the native simulator).
    Control(cmd::serve::ControlArgs),
    /// What vclight makes of a SUMO scenario (`scenario info PATH`).
    Scenario(cmd::scenario::Args),
    /// Tune a classical controller's settings on training seeds under the comparison guard.
    Tune(cmd::tune::Args),
}

/// An error caused by the user's input: reported on one line, exit code 2.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// Says once per command, up front, that a green is below the pedestrian minimum
/// (README: "Pedestrian minimum green"); the runs that follow stay quiet about it.
pub fn warn_pedestrian(green_s: f64) {
    let crossing = vclight_core::testbed::Testbed::paper()
        .crossing_length_m(vclight_core::junction::Approach::N);
    if let Some(w) = vclight_core::junction::pedestrian_warning_once(green_s, crossing) {
        eprintln!("warning: {w} (see the README, \"Pedestrian minimum green\")");
    }
}

/// `vclight … | head` should end quietly when `head` has read enough, as Unix tools
/// do, instead of panicking on the closed pipe: restore SIGPIPE's default action
/// (Rust ignores it so that writes fail with EPIPE).
#[cfg(unix)]
fn default_sigpipe() {
    // SAFETY: installs the default disposition before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn default_sigpipe() {}

fn main() -> ExitCode {
    default_sigpipe();
    // SAFETY: first thing in main, before any thread exists.
    unsafe { vclight_rl::process::tune_for_networks() };
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_env("VCLIGHT_LOG")
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("warn")),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Partition(a) => cmd::partition::run(a),
        Command::Demand(a) => cmd::demand::run(a),
        Command::Simulate(a) => cmd::simulate::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::Bench(a) => cmd::bench::run(a),
        Command::Evaluate(a) => cmd::evaluate::run(a),
        Command::Merge(a) => cmd::evaluate::merge(a),
        Command::Train(a) => cmd::train::run(a),
        Command::Experiment(a) => cmd::experiment::run(a),
        Command::Serve(a) => cmd::serve::serve(a),
        Command::Decide(a) => cmd::serve::decide(a),
        Command::Control(a) => cmd::serve::control(a),
        Command::Scenario(a) => cmd::scenario::run(a),
        Command::Tune(a) => cmd::tune::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let msg: Vec<String> = e.chain().map(|c| c.to_string()).collect();
            eprintln!("error: {}", msg.join(": "));
            let lib_input = matches!(
                e.downcast_ref::<vclight_train::Error>(),
                Some(vclight_train::Error::Input(_))
            );
            if e.downcast_ref::<InputError>().is_some() || lib_input {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
