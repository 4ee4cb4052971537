//! `vclight partition`: show how a detection range is cut into cells.

use crate::InputError;
use serde_json::json;
use vclight_core::partition::{PartitionSpec, Scheme, DEFAULT_FIRST_CELL_M};

/// Arguments of `vclight partition`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Detection range d (m).
    #[arg(long)]
    range: f64,
    /// Number of cells n (vcl and fcl; the lane scheme has one cell).
    #[arg(long)]
    cells: Option<usize>,
    /// First-cell length l1 (m), VCL only.
    #[arg(long, default_value_t = DEFAULT_FIRST_CELL_M)]
    first: f64,
    /// Partition scheme: vcl (the paper's), fcl (equal cells) or lane (one cell).
    #[arg(long, default_value = "vcl")]
    scheme: Scheme,
    /// Print JSON {"a", "b", "computed", "rounded", ...} instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let p = PartitionSpec::from_flags(a.scheme, a.cells, a.first)
        .map_err(InputError)?
        .build(a.range)
        .map_err(|e| InputError(e.to_string()))?;
    let computed = p.computed_lengths();
    let (ca, cb) = match p.coefficients() {
        Some((x, y)) => (Some(x), Some(y)),
        None => (None, None),
    };
    if a.json {
        let v = json!({
            "scheme": p.scheme(),
            "range": p.range_m(),
            "cells": p.n_cells(),
            "a": ca,
            "b": cb,
            "computed": computed,
            "rounded": p.rounded_lengths(),
            "bounds": p.bounds(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!(
        "{} partition of {} m into {} cells",
        p.scheme(),
        vclight_core::Num(p.range_m()),
        p.n_cells()
    );
    if let (Some(x), Some(y)) = (ca, cb) {
        println!("f(x) = a·ln(x+1) + b·x with a = {x:.4}, b = {y:.4}");
    }
    println!(
        "{:>5} {:>10} {:>8} {:>10} {:>10}",
        "cell", "computed", "rounded", "start", "end"
    );
    for (k, c) in computed.iter().enumerate() {
        let (s, e) = p.cell_bounds(k);
        println!(
            "{:>5} {:>10.2} {:>8.0} {:>10.2} {:>10.2}",
            k + 1,
            c,
            p.rounded_lengths()[k],
            s,
            e
        );
    }
    Ok(())
}
