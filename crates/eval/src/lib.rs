//! vclight-eval: evaluating signal controllers, as a library.
//!
//! - [`grid`]: the evaluation grid (controllers × flows × runs): jobs, seeds, shards,
//!   parallel runs, crash-safe per-run results and stale-result refusal;
//! - [`summary`]: reading results, summaries (`runs.csv`, `summary.csv`,
//!   `summary.md`) and merging shards;
//! - [`simulate`]: one run under a classical controller (the testbed, or any SUMO
//!   scenario), as `vclight simulate` reports it;
//! - [`bench`]: the speed measurements behind `vclight bench`;
//! - [`experiments`]: the paper's experiments (compare, transfer, sumo-check): their
//!   configurations and what they train and evaluate;
//! - [`range_study`]: `experiment transfer`'s study of one model for every detection
//!   range (gaps to per-range models);
//! - [`tune`]: the search of the classical controllers' settings on training seeds.
//!
//! Plots and report wording are the caller's (the command line's); this crate writes
//! data files only. Errors are `vclight_train`'s [`Error`].

#![warn(missing_docs)]

pub mod bench;
pub mod experiments;
pub mod grid;
pub mod range_study;
pub mod scenario_grid;
pub mod scenario_tune;
pub mod simulate;
pub mod summary;
pub mod tune;

pub use grid::{
    classical_factory, differing_fields, display_name, evaluate, model_fingerprint, run_job,
    BackendFactory, ControllerFactory, EvalConfig, GridObserver, Job, Quiet, RunResult, Shard,
};
pub use summary::{
    compare, mean_std, merge, read_results, summarise, summarise_eval, summary_series,
    write_outputs, ComparisonRow, Jams, Series, Summary,
};
/// A trained model as a signal controller (the one policy-as-controller, `vclight-rl`'s).
pub use vclight_rl::policy::ModelController;
pub use vclight_train::{chain, eval_seed, mix, Context, Error, Result, EVAL_SEED_BIT};

/// Classical controllers by name (with the settings for `guard`), trained models as
/// `model:DIR` or `model:LABEL=DIR`.
pub fn factory(
    name: &str,
    sc: &vclight_core::backend::Scenario,
    guard: &vclight_core::guard::GuardConfig,
) -> Result<Box<dyn vclight_core::controllers::Controller>> {
    match name.strip_prefix("model:") {
        Some(m) => Ok(Box::new(ModelController::load(
            &display_name(name),
            std::path::Path::new(m.split_once('=').map_or(m, |(_, d)| d)),
        )?)),
        None => classical_factory(name, sc, guard),
    }
}
