//! What a model learned at a junction depends on, and how it runs at another
//! (NETWORKS.md §6): the signature a checkpoint records, its exact check, and the
//! mapping of its actions by the movements they serve.

use serde::{Deserialize, Serialize};

/// What a model learned at a junction depends on (NETWORKS.md §6): its rows in tensor
/// order (each row's movement set) and its actions (the state strings it chooses
/// between). Recorded in a checkpoint, so applying the model at another layout is a
/// clear error rather than a silent misreading of its input.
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

    /// How a model with this signature runs at `other` (NETWORKS §6): the same rows
    /// (movement sets, in order), and each of its actions mapped to the action of
    /// `other` that serves the same movements, whatever `other`'s state strings and
    /// their order (another link numbering, phases listed in another order). Returns,
    /// per model action, `other`'s action; an action serving movements no action of
    /// `other` serves is an error naming it.
    pub fn mapping(&self, other: &LayoutSignature) -> Result<Vec<usize>, String> {
        let (a, b) = (self, other);
        let exact = a.check(b);
        if exact.is_ok() {
            return Ok((0..a.actions.len()).collect());
        }
        let rows_differ = a.rows != b.rows;
        if rows_differ || a.served.is_empty() || b.served.is_empty() {
            return exact.map(|_| Vec::new());
        }
        if a.served.len() != b.served.len() {
            return exact.map(|_| Vec::new());
        }
        let mut used = vec![false; b.served.len()];
        let mut map = Vec::with_capacity(a.served.len());
        for (j, s) in a.served.iter().enumerate() {
            match (0..b.served.len()).find(|&i| !used[i] && &b.served[i] == s) {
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
