//! Road partition: how an approach lane's detection range is cut into cells.
//!
//! The paper's variable cell length (VCL, §2.1, eqs. 1–5) gives cell `x = 1..n` (cell 1
//! at the stop line) the length `f(x) = a·ln(x+1) + b·x`, with `f(1) = l1` and
//! `Σ f(x) = d`. Solving the two conditions:
//!
//! ```text
//! S = Σ_{x=1..n} ln(x+1) = ln((n+1)!)      T = n(n+1)/2
//! a = (d − l1·T) / (S − ln2·T)             b = l1 − ln2·a
//! ```
//!
//! The state encoder uses the *computed* boundaries (exact, strictly increasing, the
//! last one equal to `d`); the *rounded* lengths (cells `1..n−1` rounded half away from
//! zero, the last cell `d` minus the others) are what a person configuring a sensor is
//! shown, as in the paper's Table 3.
//!
//! Feasibility: lengths must grow strictly with distance. The increment
//! `f(x+1) − f(x) = l1 + a·(ln((x+2)/(x+1)) − ln2)` is smallest at `x = n−1`, so VCL is
//! feasible exactly when `d > l1·T − l1·|S − ln2·T| / (ln2 − ln((n+1)/n))`; for n = 10,
//! l1 = 7 that bound is ≈ 143.55 m. Smaller ranges are rejected with an error naming it.
//!
//! Cells are half-open: cell `k` covers distances `[start_k, end_k)` from the stop line
//! (a vehicle's distance is its front bumper's), so a distance equal to `end_k` belongs
//! to cell `k+1`.

use crate::state::Features;
use serde::{Deserialize, Serialize};
use std::fmt;
use thiserror::Error;

/// The default first-cell length (m): one car plus a safe space headway (paper §2.1).
pub const DEFAULT_FIRST_CELL_M: f64 = 7.0;

/// The most cells a partition may have: far beyond any sensor's resolution (the paper
/// uses up to 20), small enough that a state tensor stays a few hundred KiB.
pub const MAX_CELLS: usize = 200;

/// The longest detection range accepted (m): far beyond any road sensor's.
pub const MAX_RANGE_M: f64 = 10_000.0;

/// Why a partition could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PartitionError {
    /// The detection range is not a positive finite number of at most [`MAX_RANGE_M`].
    #[error("detection range must be positive and at most {MAX_RANGE_M} m, got {}", crate::Num(*.0))]
    BadRange(f64),
    /// The first-cell length is not a positive finite number.
    #[error("first-cell length must be positive and shorter than the range, got {}", crate::Num(*.0))]
    BadFirstCell(f64),
    /// More cells than [`MAX_CELLS`].
    #[error("{cells} cells is too many: at most {MAX_CELLS} cells per lane")]
    TooManyCells {
        /// Cells asked for.
        cells: usize,
    },
    /// Zero cells, or one cell under VCL (its formula divides by zero at n = 1).
    #[error("{scheme} needs at least {min} cells, got {cells}")]
    TooFewCells {
        /// The scheme asked for.
        scheme: Scheme,
        /// Cells asked for.
        cells: usize,
        /// Fewest cells the scheme accepts.
        min: usize,
    },
    /// The range is too short for `n` strictly growing cells starting at `l1`.
    #[error(
        "infeasible VCL partition: range {} m with {cells} cells and first cell {} m \
         gives cell lengths that do not grow strictly with distance; the range must exceed \
         {min_range:.2} m for these cells (or use fewer cells or a shorter first cell)",
        crate::Num(*.range), crate::Num(*.first)
    )]
    Infeasible {
        /// Range asked for (m).
        range: f64,
        /// Cells asked for.
        cells: usize,
        /// First-cell length asked for (m).
        first: f64,
        /// The exclusive lower bound on the range for this `n` and `l1` (m).
        min_range: f64,
    },
}

/// How the range is cut into cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Variable cell length, the paper's method.
    Vcl,
    /// Fixed cell length: `n` equal cells of `d/n` (the paper's comparison).
    Fcl,
    /// One cell per lane covering the whole range (the paper's plain PPO).
    Lane,
}

impl fmt::Display for Scheme {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Scheme::Vcl => "vcl",
            Scheme::Fcl => "fcl",
            Scheme::Lane => "lane",
        })
    }
}

impl std::str::FromStr for Scheme {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "vcl" => Ok(Scheme::Vcl),
            "fcl" => Ok(Scheme::Fcl),
            "lane" | "none" => Ok(Scheme::Lane),
            other => Err(format!(
                "unknown partition scheme {other:?} (vcl, fcl or lane)"
            )),
        }
    }
}

/// A range-independent description of a partition: what a model is trained with and
/// carries, so that the partition can be recomputed for any sensor's range (the paper's
/// transfer property).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartitionSpec {
    /// Scheme.
    pub scheme: Scheme,
    /// Number of cells `n` (forced to 1 for [`Scheme::Lane`]).
    pub cells: usize,
    /// First-cell length `l1` in metres (used by VCL only).
    pub first_cell_m: f64,
    /// What the state's channels hold in each cell (left out, as in files saved before
    /// it existed: the paper's).
    #[serde(default)]
    pub features: Features,
}

impl Default for PartitionSpec {
    fn default() -> Self {
        Self {
            scheme: Scheme::Vcl,
            cells: 10,
            first_cell_m: DEFAULT_FIRST_CELL_M,
            features: Features::Paper,
        }
    }
}

impl PartitionSpec {
    /// Number of cells the tensor will have (1 for the one-cell-per-lane scheme).
    pub fn n_cells(&self) -> usize {
        match self.scheme {
            Scheme::Lane => 1,
            _ => self.cells,
        }
    }

    /// Builds the partition for detection range `range_m`.
    pub fn build(&self, range_m: f64) -> Result<Partition, PartitionError> {
        let p = match self.scheme {
            Scheme::Vcl => Partition::vcl(range_m, self.cells, self.first_cell_m),
            Scheme::Fcl => Partition::fcl(range_m, self.cells),
            Scheme::Lane => Partition::lane(range_m),
        }?;
        Ok(p.with_features(self.features))
    }

    /// The spec of `scheme` with `cells` as a user gives them: VCL and FCL need a
    /// count, the one-cell-per-lane scheme takes none (or 1); an error names the flag.
    pub fn from_flags(
        scheme: Scheme,
        cells: Option<usize>,
        first_cell_m: f64,
    ) -> Result<Self, String> {
        let cells = match (scheme, cells) {
            (Scheme::Lane, None | Some(1)) => 1,
            (Scheme::Lane, Some(c)) => {
                return Err(format!(
                    "--cells {c} does not apply to --scheme lane (one cell per lane): drop --cells or use --scheme vcl or fcl"
                ))
            }
            (_, Some(c)) => c,
            (s, None) => return Err(format!("--scheme {s} needs --cells")),
        };
        Ok(Self {
            scheme,
            cells,
            first_cell_m,
            features: Features::Paper,
        })
    }

    /// The exclusive lower bound on the range for this spec (0 for FCL and one cell).
    pub fn min_range(&self) -> f64 {
        match self.scheme {
            Scheme::Vcl if self.cells >= 2 => vcl_min_range(self.cells, self.first_cell_m),
            _ => 0.0,
        }
    }
}

/// A partition of one approach lane's detection range into cells.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Partition {
    scheme: Scheme,
    range_m: f64,
    /// VCL coefficients `(a, b)`; `None` for the other schemes.
    coefficients: Option<(f64, f64)>,
    /// `n + 1` boundaries from 0 to `range_m`, strictly increasing.
    bounds: Vec<f64>,
    /// Rounded lengths for display; they sum to `range_m` exactly when it is whole.
    rounded: Vec<f64>,
    /// What the encoder writes into the cells (left out: the paper's).
    #[serde(default, skip_serializing_if = "Features::is_paper")]
    features: Features,
}

fn check_range(range_m: f64) -> Result<(), PartitionError> {
    if range_m.is_finite() && range_m > 0.0 && range_m <= MAX_RANGE_M {
        Ok(())
    } else {
        Err(PartitionError::BadRange(range_m))
    }
}

/// `(S, T)` of the VCL formula for `n` cells.
fn vcl_sums(n: usize) -> (f64, f64) {
    let s: f64 = (1..=n).map(|x| ((x + 1) as f64).ln()).sum();
    let t = (n * (n + 1)) as f64 / 2.0;
    (s, t)
}

/// The exclusive lower bound on the range for which VCL with `n ≥ 2` cells and first
/// cell `l1` gives strictly growing lengths (see the module docs for the derivation).
pub fn vcl_min_range(n: usize, l1: f64) -> f64 {
    assert!(n >= 2, "vcl_min_range needs n >= 2");
    let (s, t) = vcl_sums(n);
    let ln2 = std::f64::consts::LN_2;
    let denom_abs = (s - ln2 * t).abs();
    let c = ln2 - ((n + 1) as f64 / n as f64).ln();
    l1 * t - l1 * denom_abs / c
}

impl Partition {
    /// Variable cell length (the paper's eqs. 1–5).
    pub fn vcl(range_m: f64, cells: usize, first_cell_m: f64) -> Result<Self, PartitionError> {
        check_range(range_m)?;
        if !(first_cell_m.is_finite() && first_cell_m > 0.0 && first_cell_m < range_m) {
            return Err(PartitionError::BadFirstCell(first_cell_m));
        }
        if cells < 2 {
            return Err(PartitionError::TooFewCells {
                scheme: Scheme::Vcl,
                cells,
                min: 2,
            });
        }
        if cells > MAX_CELLS {
            return Err(PartitionError::TooManyCells { cells });
        }
        let (s, t) = vcl_sums(cells);
        let ln2 = std::f64::consts::LN_2;
        let a = (range_m - first_cell_m * t) / (s - ln2 * t);
        let b = first_cell_m - ln2 * a;
        let lengths: Vec<f64> = (1..=cells)
            .map(|x| a * ((x + 1) as f64).ln() + b * x as f64)
            .collect();
        let infeasible = || PartitionError::Infeasible {
            range: range_m,
            cells,
            first: first_cell_m,
            min_range: vcl_min_range(cells, first_cell_m),
        };
        if lengths.windows(2).any(|w| w[1] <= w[0]) || lengths[0] <= 0.0 {
            return Err(infeasible());
        }
        let p = Self::from_lengths(Scheme::Vcl, range_m, Some((a, b)), &lengths);
        if p.rounded.iter().any(|&l| l <= 0.0) {
            return Err(infeasible());
        }
        Ok(p)
    }

    /// Fixed cell length: `cells` equal cells of `range_m / cells`.
    pub fn fcl(range_m: f64, cells: usize) -> Result<Self, PartitionError> {
        check_range(range_m)?;
        if cells < 1 {
            return Err(PartitionError::TooFewCells {
                scheme: Scheme::Fcl,
                cells,
                min: 1,
            });
        }
        if cells > MAX_CELLS {
            return Err(PartitionError::TooManyCells { cells });
        }
        let lengths = vec![range_m / cells as f64; cells];
        Ok(Self::from_lengths(Scheme::Fcl, range_m, None, &lengths))
    }

    /// One cell covering the whole range.
    pub fn lane(range_m: f64) -> Result<Self, PartitionError> {
        check_range(range_m)?;
        Ok(Self::from_lengths(Scheme::Lane, range_m, None, &[range_m]))
    }

    fn from_lengths(
        scheme: Scheme,
        range_m: f64,
        coefficients: Option<(f64, f64)>,
        lengths: &[f64],
    ) -> Self {
        let n = lengths.len();
        let mut bounds = Vec::with_capacity(n + 1);
        let mut acc = 0.0;
        bounds.push(0.0);
        for &l in &lengths[..n - 1] {
            acc += l;
            bounds.push(acc);
        }
        // The last boundary is the range itself, not a float sum that may drift.
        bounds.push(range_m);
        let mut rounded: Vec<f64> = lengths[..n - 1].iter().map(|l| l.round()).collect();
        let head: f64 = rounded.iter().sum();
        rounded.push(range_m - head);
        Self {
            scheme,
            range_m,
            coefficients,
            bounds,
            rounded,
            features: Features::Paper,
        }
    }

    /// The same cells, encoded with `features`.
    pub fn with_features(mut self, features: Features) -> Self {
        self.features = features;
        self
    }

    /// What the encoder writes into the cells.
    pub fn features(&self) -> Features {
        self.features
    }

    /// The scheme this partition was built with.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Detection range (m).
    pub fn range_m(&self) -> f64 {
        self.range_m
    }

    /// Number of cells.
    pub fn n_cells(&self) -> usize {
        self.bounds.len() - 1
    }

    /// VCL's `(a, b)`; `None` for FCL and one cell per lane.
    pub fn coefficients(&self) -> Option<(f64, f64)> {
        self.coefficients
    }

    /// The `n + 1` cell boundaries, distances from the stop line (m).
    pub fn bounds(&self) -> &[f64] {
        &self.bounds
    }

    /// Cell `k`'s (0-based) `[start, end)` distances from the stop line.
    pub fn cell_bounds(&self, k: usize) -> (f64, f64) {
        (self.bounds[k], self.bounds[k + 1])
    }

    /// The computed (unrounded) cell lengths.
    pub fn computed_lengths(&self) -> Vec<f64> {
        self.bounds.windows(2).map(|w| w[1] - w[0]).collect()
    }

    /// The rounded cell lengths a person configuring a sensor is shown (Table 3).
    pub fn rounded_lengths(&self) -> &[f64] {
        &self.rounded
    }

    /// The 0-based cell holding distance `distance_m` from the stop line, or `None`
    /// outside `[0, range)` (including non-finite distances).
    pub fn cell_of(&self, distance_m: f64) -> Option<usize> {
        if !(distance_m >= 0.0 && distance_m < self.range_m) {
            return None;
        }
        // First boundary strictly greater than the distance, minus one.
        let idx = self.bounds.partition_point(|&b| b <= distance_m);
        Some(idx - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The paper's Table 3 (d = 500, n = 10, l1 = 7). The paper prints 44.33 for the
    /// fifth cell; the formula gives 44.336, so the tolerance is 0.01.
    #[test]
    fn table3_computed_rounded_and_coefficients() {
        let p = Partition::vcl(500.0, 10, 7.0).unwrap();
        let paper = [
            7.0, 15.6, 24.87, 34.49, 44.33, 54.34, 64.46, 74.67, 84.95, 95.28,
        ];
        for (k, (c, want)) in p.computed_lengths().iter().zip(paper).enumerate() {
            assert!((c - want).abs() <= 0.01, "cell {}: {c} vs {want}", k + 1);
        }
        assert_eq!(
            p.rounded_lengths(),
            &[7.0, 16.0, 25.0, 34.0, 44.0, 54.0, 64.0, 75.0, 85.0, 96.0]
        );
        let (a, b) = p.coefficients().unwrap();
        assert!((a - -5.5769).abs() < 5e-5, "a = {a}");
        assert!((b - 10.8656).abs() < 5e-5, "b = {b}");
        assert_eq!(p.bounds()[10], 500.0);
    }

    /// Absurd sizes are refused up front (they used to abort on allocation).
    #[test]
    fn too_many_cells_and_absurd_ranges_are_refused() {
        assert_eq!(
            Partition::vcl(500.0, 4_000_000_000, 7.0),
            Err(PartitionError::TooManyCells {
                cells: 4_000_000_000
            })
        );
        assert!(matches!(
            Partition::fcl(500.0, MAX_CELLS + 1),
            Err(PartitionError::TooManyCells { .. })
        ));
        assert!(Partition::fcl(500.0, MAX_CELLS).is_ok());
        let e = Partition::lane(1e308).unwrap_err().to_string();
        assert!(e.contains("1e308") && e.len() < 100, "{e}");
        assert!(Partition::vcl(500.0, 10, 600.0).is_err());
    }

    #[test]
    fn min_range_matches_spec_value() {
        // SPEC §2: ≈ 143.55 m for n = 10, l1 = 7.
        let m = vcl_min_range(10, 7.0);
        assert!((m - 143.55).abs() < 0.01, "{m}");
        assert!(Partition::vcl(m + 0.01, 10, 7.0).is_ok());
        let err = Partition::vcl(m - 0.01, 10, 7.0).unwrap_err();
        assert!(err.to_string().contains("143.55"), "{err}");
    }

    #[test]
    fn infeasible_and_bad_inputs_are_rejected() {
        assert!(matches!(
            Partition::vcl(70.0, 10, 7.0),
            Err(PartitionError::Infeasible { .. })
        ));
        assert!(matches!(
            Partition::vcl(500.0, 1, 7.0),
            Err(PartitionError::TooFewCells { .. })
        ));
        assert!(matches!(
            Partition::vcl(f64::NAN, 10, 7.0),
            Err(PartitionError::BadRange(_))
        ));
        assert!(matches!(
            Partition::vcl(-5.0, 10, 7.0),
            Err(PartitionError::BadRange(_))
        ));
        assert!(matches!(
            Partition::vcl(500.0, 10, 0.0),
            Err(PartitionError::BadFirstCell(_))
        ));
        assert!(matches!(
            Partition::vcl(500.0, 10, f64::INFINITY),
            Err(PartitionError::BadFirstCell(_))
        ));
        assert!(matches!(
            Partition::fcl(500.0, 0),
            Err(PartitionError::TooFewCells { .. })
        ));
        assert!(matches!(
            Partition::lane(0.0),
            Err(PartitionError::BadRange(_))
        ));
    }

    #[test]
    fn cells_are_half_open() {
        let p = Partition::fcl(100.0, 4).unwrap();
        assert_eq!(p.cell_of(0.0), Some(0));
        assert_eq!(p.cell_of(24.999), Some(0));
        assert_eq!(p.cell_of(25.0), Some(1));
        assert_eq!(p.cell_of(99.999), Some(3));
        assert_eq!(p.cell_of(100.0), None);
        assert_eq!(p.cell_of(-0.1), None);
        assert_eq!(p.cell_of(f64::NAN), None);
        let v = Partition::vcl(500.0, 10, 7.0).unwrap();
        assert_eq!(v.cell_of(6.999), Some(0));
        assert_eq!(v.cell_of(7.0), Some(1));
        let end2 = v.cell_bounds(1).1;
        assert_eq!(v.cell_of(end2), Some(2));
    }

    #[test]
    fn fcl_and_lane() {
        let f = Partition::fcl(500.0, 10).unwrap();
        assert!(f.computed_lengths().iter().all(|l| (l - 50.0).abs() < 1e-9));
        assert_eq!(f.coefficients(), None);
        let l = Partition::lane(300.0).unwrap();
        assert_eq!(l.n_cells(), 1);
        assert_eq!(l.cell_of(299.0), Some(0));
    }

    proptest! {
        #[test]
        fn vcl_properties(n in 2usize..30, l1 in 1.0f64..15.0, extra in 0.01f64..2000.0) {
            let d = (vcl_min_range(n, l1).max(0.0) + extra).round().max(1.0);
            match Partition::vcl(d, n, l1) { Ok(p) => {
                let c = p.computed_lengths();
                prop_assert!((c[0] - l1).abs() < 1e-9);
                prop_assert!(c.windows(2).all(|w| w[1] > w[0]));
                prop_assert!((c.iter().sum::<f64>() - d).abs() < 1e-6);
                let r: f64 = p.rounded_lengths().iter().sum();
                prop_assert!((r - d).abs() < 1e-9, "rounded sum {} vs {}", r, d);
                prop_assert!(p.bounds().windows(2).all(|w| w[1] > w[0]));
                // Each boundary's distance falls into the cell it starts.
                for k in 0..n {
                    prop_assert_eq!(p.cell_of(p.bounds()[k]), Some(k));
                }
            } Err(e) => {
                // Above the bound only the rounded last cell can still refuse: it must
                // then really be non-positive.
                let infeasible = matches!(e, PartitionError::Infeasible { .. });
                prop_assert!(infeasible, "unexpected error");
                if d > vcl_min_range(n, l1) {
                    let (s, t) = vcl_sums(n);
                    let a = (d - l1 * t) / (s - std::f64::consts::LN_2 * t);
                    let b = l1 - std::f64::consts::LN_2 * a;
                    let head: f64 = (1..n).map(|x| (a * ((x + 1) as f64).ln() + b * x as f64).round()).sum();
                    prop_assert!(d - head <= 0.0);
                }
            } }
        }
    }
}
