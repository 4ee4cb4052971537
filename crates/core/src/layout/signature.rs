//! What a model learned at a junction depends on, and how it runs at another
//! (NETWORKS.md §6): the signature a checkpoint records, its exact check, and the
//! mapping of its rows by approach rank and movement set and of its actions by the
//! movements they serve; a junction's layout read in a model's order.

use super::JunctionLayout;
use serde::{Deserialize, Serialize};

/// What a model learned at a junction depends on (NETWORKS.md §6): its rows in tensor
/// order (each row's movement set and approach rank) and its actions (the state strings
/// it chooses between). Recorded in a checkpoint, so applying the model at another
/// layout is a clear error rather than a silent misreading of its input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayoutSignature {
    /// The traffic light it was taken from (informative: a layout may be reused).
    pub tls: String,
    /// Per row, its movements (`s`, `l`, `r`, …), in tensor order.
    pub rows: Vec<Vec<String>>,
    /// The actions' state strings.
    pub actions: Vec<String>,
    /// Per action, the movements it makes green, as `{row}{direction}` (`0s`, `3l`,
    /// …), sorted: how actions map onto another junction's (empty in checkpoints saved
    /// before it was recorded: those map only onto identical actions).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub served: Vec<Vec<String>>,
    /// Per row, the rank of its approach (0 for the first incoming edge in the
    /// bearing order of NETWORKS §3, 1 for the next, …): how rows map onto a junction
    /// whose approaches are the same but start elsewhere in that order (the same T
    /// junction turned by 90°). Empty in checkpoints saved before it was recorded:
    /// those map only onto rows in the same order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub approaches: Vec<usize>,
}

/// How a model runs at a junction ([`LayoutSignature::mapping`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LayoutMap {
    /// Per model row, the junction's row it reads (the identity when the rows are in
    /// the same order).
    pub rows: Vec<usize>,
    /// Per model action slot, the junction's action serving the same movements.
    pub actions: Vec<usize>,
}

impl LayoutMap {
    /// The identity over `rows` rows and `actions` actions.
    pub fn identity(rows: usize, actions: usize) -> Self {
        Self {
            rows: (0..rows).collect(),
            actions: (0..actions).collect(),
        }
    }

    /// Whether the rows are read in the junction's own order.
    pub fn rows_in_order(&self) -> bool {
        self.rows.iter().enumerate().all(|(i, &r)| i == r)
    }

    /// Whether rows and actions are both read in the junction's own order.
    pub fn is_identity(&self) -> bool {
        self.rows_in_order() && self.actions.iter().enumerate().all(|(i, &a)| i == a)
    }
}

impl LayoutSignature {
    /// Whether a model with this signature can run at `other`: the same rows (movement
    /// sets, in order) and the same actions; the error names the first difference.
    pub fn check(&self, other: &LayoutSignature) -> Result<(), String> {
        let (a, b) = (self, other);
        if a.rows.len() != b.rows.len() {
            return Err(format!(
                "the model was trained at {:?} with {} rows; {:?} has {}",
                a.tls,
                a.rows.len(),
                b.tls,
                b.rows.len()
            ));
        }
        if let Some(i) = (0..a.rows.len()).find(|&i| a.rows[i] != b.rows[i]) {
            return Err(format!(
                "row {i}: the model's serves {:?} (at {:?}), {:?}'s serves {:?}",
                a.rows[i].join(""),
                a.tls,
                b.tls,
                b.rows[i].join("")
            ));
        }
        if a.actions.len() != b.actions.len() {
            return Err(format!(
                "the model chooses between {} actions (at {:?}); {:?} has {}",
                a.actions.len(),
                a.tls,
                b.tls,
                b.actions.len()
            ));
        }
        if let Some(i) = (0..a.actions.len()).find(|&i| a.actions[i] != b.actions[i]) {
            return Err(format!(
                "action {i}: the model's is {:?} (at {:?}), {:?}'s is {:?}",
                a.actions[i], a.tls, b.tls, b.actions[i]
            ));
        }
        Ok(())
    }

    /// How a model with this signature runs at `other` (NETWORKS §6):
    /// - **rows** by approach rank and movement set: the same rows in order, or else
    ///   `other`'s approaches taken from another starting approach (a rotation of the
    ///   bearing order: the same junction turned), each approach with the same rows
    ///   (movement sets, lane by lane) as the model's of the same rank;
    /// - **actions** by the movements they serve, counted in the model's rows: each
    ///   model action to the action of `other` that serves the same movements,
    ///   whatever `other`'s state strings and their order (another link numbering,
    ///   phases listed in another order).
    ///
    /// The rows in order are tried first, then the rotations by one approach, two, …. An
    /// `other` neither maps onto is an error naming the difference: the first row that
    /// differs, or the action whose movements no action of `other` serves.
    pub fn mapping(&self, other: &LayoutSignature) -> Result<LayoutMap, String> {
        let (a, b) = (self, other);
        let exact = a.check(b);
        if exact.is_ok() {
            return Ok(LayoutMap::identity(a.rows.len(), a.actions.len()));
        }
        let orders = a.row_orders(b);
        if orders.is_empty() || a.served.is_empty() || a.served.len() != b.served.len() {
            return Err(exact.expect_err("checked"));
        }
        let mut first_err = None;
        for rows in orders {
            match a.actions_by_movements(b, &rows) {
                Ok(actions) => return Ok(LayoutMap { rows, actions }),
                Err(e) => {
                    first_err.get_or_insert(e);
                }
            }
        }
        Err(first_err.expect("one order tried"))
    }

    /// The row orders under which `other`'s rows are the model's (per model row,
    /// `other`'s row): the identity when the rows are equal in order, then each other
    /// rotation of `other`'s approaches that gives every approach the model's rows (a
    /// symmetric junction has several).
    fn row_orders(&self, other: &LayoutSignature) -> Vec<Vec<usize>> {
        let (a, b) = (self, other);
        if a.rows.len() != b.rows.len() {
            return Vec::new();
        }
        let mut orders = Vec::new();
        if a.rows == b.rows {
            orders.push((0..a.rows.len()).collect());
        }
        let (ga, gb) = (a.approach_rows(), b.approach_rows());
        if ga.is_empty() || ga.len() != gb.len() {
            return orders;
        }
        let n = ga.len();
        orders.extend((1..n).filter_map(|k| {
            let mut order = Vec::with_capacity(a.rows.len());
            for (i, rows_a) in ga.iter().enumerate() {
                let rows_b = &gb[(i + k) % n];
                if rows_a.len() != rows_b.len()
                    || rows_a
                        .iter()
                        .zip(rows_b)
                        .any(|(&x, &y)| a.rows[x] != b.rows[y])
                {
                    return None;
                }
                order.extend(rows_b);
            }
            Some(order)
        }));
        orders
    }

    /// Per approach rank, its rows in tensor order (empty when the ranks were not
    /// recorded, or do not run 0, 1, … in tensor order as the layout writes them).
    fn approach_rows(&self) -> Vec<Vec<usize>> {
        if self.approaches.len() != self.rows.len() {
            return Vec::new();
        }
        let mut out: Vec<Vec<usize>> = Vec::new();
        for (r, &rank) in self.approaches.iter().enumerate() {
            if rank == out.len() {
                out.push(Vec::new());
            } else if rank + 1 != out.len() {
                return Vec::new();
            }
            out[rank].push(r);
        }
        out
    }

    /// Per model action, `other`'s action serving the same movements, the rows of
    /// `other` read as the model's under `rows` (per model row, `other`'s row).
    fn actions_by_movements(
        &self,
        other: &LayoutSignature,
        rows: &[usize],
    ) -> Result<Vec<usize>, String> {
        let (a, b) = (self, other);
        let mut model_row = vec![usize::MAX; rows.len()];
        for (i, &r) in rows.iter().enumerate() {
            model_row[r] = i;
        }
        // `other`'s served movements with its rows renumbered as the model's.
        let served: Vec<Vec<String>> = b
            .served
            .iter()
            .map(|ms| {
                let mut out: Vec<String> = ms
                    .iter()
                    .map(|m| {
                        let digits = m.bytes().take_while(u8::is_ascii_digit).count();
                        match m[..digits].parse::<usize>() {
                            Ok(r) if r < rows.len() => format!("{}{}", model_row[r], &m[digits..]),
                            _ => m.clone(),
                        }
                    })
                    .collect();
                out.sort();
                out
            })
            .collect();
        let mut used = vec![false; served.len()];
        let mut map = Vec::with_capacity(a.served.len());
        for (j, s) in a.served.iter().enumerate() {
            match (0..served.len()).find(|&i| !used[i] && &served[i] == s) {
                Some(i) => {
                    used[i] = true;
                    map.push(i);
                }
                None => {
                    return Err(format!(
                        "action {j} of the model (at {:?}) serves {}; no action of {:?} serves those movements",
                        a.tls,
                        s.join(" "),
                        b.tls
                    ))
                }
            }
        }
        Ok(map)
    }
}

impl JunctionLayout {
    /// The same junction with its rows in another order: row `i` of the result is row
    /// `order[i]` here (their sensors and the movements of each link follow them). How
    /// a model whose rows map onto this junction's in another order
    /// ([`LayoutSignature::mapping`]) reads it; the actions, links and scoring lanes do
    /// not change.
    ///
    /// # Panics
    /// If `order` is not a permutation of the rows (a broken mapping).
    pub fn reordered(&self, order: &[usize]) -> JunctionLayout {
        let n = self.rows.len();
        let mut new_index = vec![usize::MAX; n];
        for (i, &r) in order.iter().enumerate() {
            assert!(
                r < n && new_index[r] == usize::MAX,
                "{order:?} is not a row order of {n} rows"
            );
            new_index[r] = i;
        }
        assert_eq!(order.len(), n, "{order:?} is not a row order of {n} rows");
        let mut out = self.clone();
        out.rows = order.iter().map(|&r| self.rows[r].clone()).collect();
        if self.detection.len() == n {
            out.detection = order.iter().map(|&r| self.detection[r].clone()).collect();
        }
        for ms in &mut out.link_movements {
            for (row, _) in ms.iter_mut() {
                *row = new_index[*row];
            }
        }
        out
    }

    /// The same junction as a model whose rows and actions map onto it by `map`
    /// ([`LayoutSignature::mapping`]) sees it: its rows in the model's order
    /// ([`JunctionLayout::reordered`]) and its actions in the model's action slots. An
    /// environment over it feeds the model its own rows and takes its own action
    /// numbers: how a model is fine-tuned at a junction it maps onto (`train --init`).
    ///
    /// # Panics
    /// If `map` is not a permutation of the rows and of the actions.
    pub fn mapped(&self, map: &LayoutMap) -> JunctionLayout {
        let mut out = self.reordered(&map.rows);
        let mut seen = vec![false; self.actions.len()];
        for &a in &map.actions {
            assert!(
                a < seen.len() && !std::mem::replace(&mut seen[a], true),
                "{:?} is not an action order of {} actions",
                map.actions,
                seen.len()
            );
        }
        assert_eq!(
            map.actions.len(),
            seen.len(),
            "{:?} is not an action order",
            map.actions
        );
        out.actions = map
            .actions
            .iter()
            .map(|&a| self.actions[a].clone())
            .collect();
        out
    }
}
