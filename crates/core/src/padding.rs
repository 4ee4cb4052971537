//! One shared model over junctions of different layouts (NETWORKS.md §6): each
//! junction's input is fitted to the model's padded shape — its rows first, in tensor
//! order (approach rank, then lane), the missing rows zero; its actions the first
//! slots, the rest masked (never sampled, never greedy, no probability in the loss).
//!
//! A junction whose layout is the padded shape pads nothing: [`Padding::state`] and
//! [`Padding::phase`] return their input unchanged, so a model over one layout trains
//! and runs exactly as it did before padding existed.

use crate::state::{StateTensor, N_CHANNELS};

/// How one junction's input maps onto a padded model's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Padding {
    /// The junction's rows.
    pub rows: usize,
    /// The junction's actions (the valid ones: slots `0..actions`).
    pub actions: usize,
    /// The model's rows.
    pub to_rows: usize,
    /// The model's actions.
    pub to_actions: usize,
}

impl Padding {
    /// A junction of `rows` rows and `actions` actions under a model of `to_rows` and
    /// `to_actions`; a junction larger than the model in either is an error saying so.
    pub fn new(
        (rows, actions): (usize, usize),
        (to_rows, to_actions): (usize, usize),
    ) -> Result<Self, String> {
        if rows > to_rows || actions > to_actions || actions == 0 {
            return Err(format!(
                "a junction of {rows} rows and {actions} actions does not fit a model of {to_rows} rows and {to_actions} actions"
            ));
        }
        Ok(Self {
            rows,
            actions,
            to_rows,
            to_actions,
        })
    }

    /// No padding: the junction is the model's shape.
    pub fn identity(rows: usize, actions: usize) -> Self {
        Self {
            rows,
            actions,
            to_rows: rows,
            to_actions: actions,
        }
    }

    /// Whether anything is padded.
    pub fn pads(&self) -> bool {
        self.rows != self.to_rows || self.actions != self.to_actions
    }

    /// The state `[3, rows, cells]` as `[3, to_rows, cells]`: each channel's rows
    /// first, the rest zero.
    ///
    /// # Panics
    /// When `t` is not of the junction's rows (an internal invariant: the encoder of
    /// this junction made it).
    pub fn state(&self, t: StateTensor) -> StateTensor {
        assert_eq!(t.lanes, self.rows, "a state of another junction");
        if self.rows == self.to_rows {
            return t;
        }
        let mut out = StateTensor::zeros(self.to_rows, t.cells);
        let block = self.rows * t.cells;
        for c in 0..N_CHANNELS {
            let to = c * self.to_rows * t.cells;
            out.data[to..to + block].copy_from_slice(&t.data[c * block..(c + 1) * block]);
        }
        out
    }

    /// Per-action values (one per junction action: the exit features,
    /// [`crate::phase_obs::exit_features`]) as the model's `to_actions`, the padded
    /// slots 0.
    ///
    /// # Panics
    /// When `f` is not of the junction's action count.
    pub fn per_action(&self, mut f: Vec<f32>) -> Vec<f32> {
        assert_eq!(
            f.len(),
            self.actions,
            "per-action values of another junction"
        );
        f.resize(self.to_actions, 0.0);
        f
    }

    /// The phase features (`2·actions + 1`: the running action's one-hot, the elapsed
    /// green, per action the time since served; [`crate::phase_obs`]) as the model's
    /// `2·to_actions + 1`, each per-action part padded with zeros.
    ///
    /// # Panics
    /// When `f` is not of the junction's action count.
    pub fn phase(&self, f: Vec<f32>) -> Vec<f32> {
        let a = self.actions;
        assert_eq!(f.len(), 2 * a + 1, "phase features of another junction");
        if a == self.to_actions {
            return f;
        }
        let pad = self.to_actions - a;
        let mut out = Vec::with_capacity(2 * self.to_actions + 1);
        out.extend_from_slice(&f[..a]);
        out.extend(std::iter::repeat_n(0.0, pad));
        out.push(f[a]);
        out.extend_from_slice(&f[a + 1..]);
        out.extend(std::iter::repeat_n(0.0, pad));
        out
    }
}

impl Padding {
    /// The phase–row incidence a phase-scoring model reads beside the state
    /// (`to_actions × to_rows`, row-major, 1 where model action slot `j` gives row `r`
    /// a green): slot `j` is the junction's action `map[j]`, whose green rows are
    /// `phase_rows[map[j]]` ([`crate::layout::JunctionLayout::phase_rows`]); the
    /// padded slots and rows stay 0, so a phase-scoring model ignores them.
    pub fn incidence(&self, phase_rows: &[Vec<usize>], map: &[usize]) -> Vec<f32> {
        let mut out = vec![0.0f32; self.to_actions * self.to_rows];
        for (j, &own) in map.iter().enumerate().take(self.actions) {
            for &r in &phase_rows[own] {
                assert!(r < self.rows, "a row of another junction");
                out[j * self.to_rows + r] = 1.0;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_rows_first_then_zeros() {
        // 2 rows × 2 cells, channel c row l cell k = 100c + 10l + k; padded to 3 rows:
        // channel 0 = [0, 1, 10, 11, 0, 0], channel 1 = [100, 101, 110, 111, 0, 0], …
        let mut t = StateTensor::zeros(2, 2);
        for c in 0..3 {
            for l in 0..2 {
                for k in 0..2 {
                    t.data[(c * 2 + l) * 2 + k] = (100 * c + 10 * l + k) as f32;
                }
            }
        }
        let p = Padding::new((2, 3), (3, 5)).unwrap();
        let o = p.state(t.clone());
        assert_eq!((o.lanes, o.cells), (3, 2));
        assert_eq!(
            o.data,
            vec![
                0., 1., 10., 11., 0., 0., //
                100., 101., 110., 111., 0., 0., //
                200., 201., 210., 211., 0., 0.
            ]
        );
        assert_eq!(Padding::identity(2, 3).state(t.clone()), t);
    }

    #[test]
    fn incidence_in_model_order_padded_with_zeros() {
        // A junction of 3 rows and 2 actions (action 0 greens rows 0 and 2, action 1
        // row 1), its actions swapped by the map, in a model of 4 rows and 3 slots:
        // slot 0 = action 1 → row 1; slot 1 = action 0 → rows 0, 2; slot 2 padded.
        let p = Padding::new((3, 2), (4, 3)).unwrap();
        let inc = p.incidence(&[vec![0, 2], vec![1]], &[1, 0]);
        assert_eq!(
            inc,
            vec![
                0., 1., 0., 0., //
                1., 0., 1., 0., //
                0., 0., 0., 0.
            ]
        );
    }

    #[test]
    fn phase_features_padded_per_part() {
        // 2 actions → 4: one-hot [0, 1] → [0, 1, 0, 0]; elapsed 0.5; since [0.25, 0]
        // → [0.25, 0, 0, 0]; 2·4 + 1 = 9 values.
        let p = Padding::new((1, 2), (1, 4)).unwrap();
        assert_eq!(
            p.phase(vec![0.0, 1.0, 0.5, 0.25, 0.0]),
            vec![0.0, 1.0, 0.0, 0.0, 0.5, 0.25, 0.0, 0.0, 0.0]
        );
        // 1 action → 3: [1], 0.75, [0] → [1, 0, 0], 0.75, [0, 0, 0].
        let p = Padding::new((1, 1), (1, 3)).unwrap();
        assert_eq!(
            p.phase(vec![1.0, 0.75, 0.0]),
            vec![1.0, 0.0, 0.0, 0.75, 0.0, 0.0, 0.0]
        );
        let f = vec![0.0, 1.0, 0.5, 0.25, 0.0];
        assert_eq!(Padding::identity(1, 2).phase(f.clone()), f);
    }

    #[test]
    fn a_junction_larger_than_the_model_is_refused() {
        let e = Padding::new((13, 4), (12, 8)).unwrap_err();
        assert!(e.contains("13 rows") && e.contains("12 rows"), "{e}");
        assert!(Padding::new((12, 9), (12, 8)).is_err());
        assert!(!Padding::new((12, 8), (12, 8)).unwrap().pads());
    }
}
