//! Checkpoints: everything a model needs to act, and a run needs to continue.
//!
//! A checkpoint is a folder:
//! - `weights.safetensors`: the parameters under PyTorch's names (readable by
//!   `safetensors.torch.load_file`);
//! - `optimizer.safetensors`: Adam's moments (`m.<name>`, `v.<name>`);
//! - DQN only: `target.safetensors` and `replay.safetensors`;
//! - `checkpoint.json`: algorithm, partition (scheme, n, l1), the range and green it
//!   was trained with, the frozen-able normaliser, the episode counter, the RNG states,
//!   Adam's step count, and the caller's configuration and summary.
//!
//! Saving is atomic: the new checkpoint is written to `<dir>.new`, then swapped in
//! (`<dir>` → `<dir>.old`, `<dir>.new` → `<dir>`, `<dir>.old` removed); loading falls
//! back to `<dir>.old` if a crash hit between the two renames. A missing, truncated or
//! mismatched file is a clear [`CheckpointError`].

use crate::dqn::{DqnAgent, DqnConfig};
use crate::nets::Params;
use crate::ppo::{PpoAgent, PpoConfig};
use candle_core::{Device, Tensor};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use thiserror::Error;
use vclight_core::partition::PartitionSpec;
use vclight_core::state::Normaliser;

/// The checkpoint folder of a model path: a training output folder (which holds
/// `checkpoint/`, or the `checkpoint.old/` of an interrupted save) or the checkpoint
/// folder itself. The one resolver that training, evaluation and deployment share.
pub fn checkpoint_dir(model: &Path) -> std::path::PathBuf {
    if model.join("checkpoint").join("checkpoint.json").is_file()
        || model.join("checkpoint.old").is_dir()
    {
        model.join("checkpoint")
    } else {
        model.to_path_buf()
    }
}

/// Checkpoint format version.
pub const FORMAT: u32 = 1;

/// Why a checkpoint could not be written or read.
#[derive(Debug, Error)]
pub enum CheckpointError {
    /// Reading or writing a file failed.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What happened.
        message: String,
    },
    /// A file is not what it should be (truncated, corrupt, wrong shapes or names).
    #[error("checkpoint {path} is unusable: {message}")]
    Corrupt {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A tensor operation failed.
    #[error("tensor: {0}")]
    Tensor(#[from] candle_core::Error),
}

type Result<T> = std::result::Result<T, CheckpointError>;

fn io(path: &Path, e: impl std::fmt::Display) -> CheckpointError {
    CheckpointError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn corrupt(path: &Path, e: impl std::fmt::Display) -> CheckpointError {
    CheckpointError::Corrupt {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

pub use crate::agent::{Agent, Algo};

/// A saved RNG state (ChaCha8: seed, stream, word position).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RngState {
    /// Seed bytes, hex.
    pub seed: String,
    /// Stream.
    pub stream: u64,
    /// Word position (decimal string: it is a u128).
    pub word_pos: String,
}

impl RngState {
    /// Captures `rng`.
    pub fn of(rng: &ChaCha8Rng) -> Self {
        let seed: String = rng.get_seed().iter().map(|b| format!("{b:02x}")).collect();
        Self {
            seed,
            stream: rng.get_stream(),
            word_pos: rng.get_word_pos().to_string(),
        }
    }

    /// Restores the RNG.
    pub fn restore(&self) -> std::result::Result<ChaCha8Rng, String> {
        use rand::SeedableRng;
        if self.seed.len() != 64 {
            return Err("rng seed must be 64 hex digits".into());
        }
        let mut seed = [0u8; 32];
        for (i, b) in seed.iter_mut().enumerate() {
            *b = u8::from_str_radix(&self.seed[2 * i..2 * i + 2], 16).map_err(|e| e.to_string())?;
        }
        let mut r = ChaCha8Rng::from_seed(seed);
        r.set_stream(self.stream);
        r.set_word_pos(self.word_pos.parse::<u128>().map_err(|e| e.to_string())?);
        Ok(r)
    }
}

/// Everything in `checkpoint.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Meta {
    /// Format version.
    pub format: u32,
    /// Algorithm.
    pub algo: Algo,
    /// Partition scheme, cell count and first-cell length.
    pub partition: PartitionSpec,
    /// Detection range trained on (m).
    pub range_m: f64,
    /// With range-randomised training, the interval the episodes' ranges were drawn
    /// from (m); running the model outside it warns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_interval_m: Option<[f64; 2]>,
    /// Fixed green of an action (s).
    pub green_s: f64,
    /// Input rows.
    pub lanes: usize,
    /// Input cells.
    pub cells: usize,
    /// Whether the networks take the phase features beside the state
    /// (`vclight_core::phase_obs`; left out: no).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub phase_obs: bool,
    /// Whether a phase-scoring model takes the exit features after the phase features
    /// (`vclight_core::phase_obs::exit_features`: per action, how full the lanes it
    /// sends vehicles into are; left out: no). Frames of a deployment carry no exits,
    /// so `serve` refuses such a model.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub exit_obs: bool,
    /// The junction layout a model trained on a SUMO scenario's traffic light reads and
    /// acts on (left out: the testbed's node 9, 12 rows, 8 phases).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layout: Option<vclight_core::layout::LayoutSignature>,
    /// A shared model over junctions of different layouts (NETWORKS.md §6): the
    /// layouts it was trained at, each junction's rows padded to `lanes` and its
    /// actions to the largest count, the rest masked (left out: one layout, `layout`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub layouts: Vec<vclight_core::layout::LayoutSignature>,
    /// State normaliser (per-channel maxima).
    pub normaliser: Normaliser,
    /// Episodes completed.
    pub episode: usize,
    /// RNG states of the run, in the caller's order.
    pub rngs: Vec<RngState>,
    /// Adam steps taken.
    pub optimizer_steps: u64,
    /// PPO settings (PPO only).
    pub ppo: Option<PpoConfig>,
    /// DQN settings and replay cursor (DQN only).
    pub dqn: Option<DqnConfig>,
    /// Replay `(len, pos)` (DQN only).
    pub replay: Option<(usize, usize)>,
    /// The caller's configuration (opaque here).
    pub config: serde_json::Value,
    /// The caller's training summary (opaque here).
    pub summary: serde_json::Value,
}

impl Meta {
    /// Side features per state the networks take (the phase features' count, or 0).
    pub fn extra(&self) -> usize {
        if self.layout.is_some() || !self.layouts.is_empty() {
            let inc = if self.phase_scoring() {
                self.actions() * self.lanes
            } else {
                0
            } + if self.exit_obs { self.actions() } else { 0 };
            if self.phase_obs {
                return vclight_core::phase_obs::n_phase_features(self.actions()) + inc;
            }
            return inc;
        }
        vclight_core::phase_obs::side_inputs(self.phase_obs)
    }

    /// How the model's rows and action slots map onto the junction `at`:
    /// [`Meta::map_layout`]; a phase-scoring model also runs at a layout it was not
    /// trained at (it scores each action from the rows it serves), reading that
    /// junction's rows and choosing between its actions in their own order.
    pub fn actions_at(
        &self,
        at: &vclight_core::layout::LayoutSignature,
    ) -> std::result::Result<vclight_core::layout::LayoutMap, String> {
        match self.map_layout(at) {
            Err(_) if self.phase_scoring() => Ok(vclight_core::layout::LayoutMap::identity(
                at.rows.len(),
                at.actions.len(),
            )),
            r => r,
        }
    }

    /// Whether the networks are the phase-scoring design ([`crate::scoring`]): they
    /// read the phase–row incidence after the phase features.
    pub fn phase_scoring(&self) -> bool {
        self.ppo
            .is_some_and(|p| p.design == crate::ppo::Design::PhaseScoring)
    }

    /// Actions the policy chooses between: its layout's, the most of its layouts' (a
    /// padded shared model), or the testbed's 8 phases.
    pub fn actions(&self) -> usize {
        if let Some(a) = self.layouts.iter().map(|l| l.actions.len()).max() {
            return a;
        }
        self.layout
            .as_ref()
            .map_or(vclight_core::junction::N_PHASES, |l| l.actions.len())
    }

    /// How the model's rows and actions map onto the junction `at`
    /// ([`LayoutSignature::mapping`]): per model row, `at`'s row (by approach rank and
    /// movement set), and per model action slot, `at`'s action (by the movements it
    /// serves); identical layouts map one to one. A padded model maps `at` onto the
    /// first of its layouts whose rows are `at`'s in order, else onto the first it maps
    /// onto in another order: trained at a junction and at another one turned (the
    /// spider's B1 and B2), it reads each as it was trained there. A junction none of
    /// its layouts maps onto is an error naming the difference (to the nearest layout:
    /// one with `at`'s row count if any). A model without a recorded layout is the
    /// testbed's and maps onto nothing else.
    ///
    /// [`LayoutSignature::mapping`]: vclight_core::layout::LayoutSignature::mapping
    pub fn map_layout(
        &self,
        at: &vclight_core::layout::LayoutSignature,
    ) -> std::result::Result<vclight_core::layout::LayoutMap, String> {
        if !self.layouts.is_empty() {
            let maps: Vec<_> = self
                .layouts
                .iter()
                .filter_map(|l| l.mapping(at).ok())
                .collect();
            if let Some(m) = maps.iter().find(|m| m.rows_in_order()).or(maps.first()) {
                return Ok(m.clone());
            }
            let near = self
                .layouts
                .iter()
                .find(|l| l.rows.len() == at.rows.len())
                .unwrap_or(&self.layouts[0]);
            let e = near.mapping(at).expect_err("no layout maps");
            return Err(format!(
                "none of the model's {} layouts maps onto {:?}; nearest: {e}",
                self.layouts.len(),
                at.tls
            ));
        }
        match &self.layout {
            Some(l) => l.mapping(at),
            None => Err(format!(
                "the model was trained on the testbed's node 9 (12 rows, 8 phases); {:?} has {} rows and {} actions",
                at.tls,
                at.rows.len(),
                at.actions.len()
            )),
        }
    }

    /// A warning when the model runs at `range_m` outside the interval its
    /// range-randomised training drew from (`None` inside it, and for a model trained
    /// at one range, whose transfer to another is the paper's study, not a misuse).
    pub fn range_warning(&self, range_m: f64) -> Option<String> {
        let [lo, hi] = self.range_interval_m?;
        (range_m < lo - 1e-9 || range_m > hi + 1e-9).then(|| {
            format!(
                "warning: the model was trained on detection ranges {lo}–{hi} m and runs at {range_m} m, outside them"
            )
        })
    }
}

fn save_tensors(map: &HashMap<String, Tensor>, path: &Path) -> Result<()> {
    candle_core::safetensors::save(map, path).map_err(|e| io(path, e))
}

fn load_tensors(path: &Path) -> Result<HashMap<String, Tensor>> {
    if !path.is_file() {
        return Err(corrupt(path, "file is missing"));
    }
    let bytes = std::fs::read(path).map_err(|e| io(path, e))?;
    // Parse with the safetensors crate first: it names truncation and bad headers.
    let st = safetensors::SafeTensors::deserialize(&bytes)
        .map_err(|e| corrupt(path, format!("not a valid safetensors file ({e})")))?;
    let _ = st.len();
    let map = candle_core::safetensors::load_buffer(&bytes, &Device::Cpu)
        .map_err(|e| corrupt(path, e))?;
    // A model with a NaN or an infinity in it gives NaN decisions: refuse it here, so
    // neither evaluation nor deployment ever runs one.
    let mut names: Vec<&String> = map.keys().collect();
    names.sort();
    for name in names {
        let t = &map[name];
        if !t.dtype().is_float() {
            continue;
        }
        let v: Vec<f64> = t
            .flatten_all()
            .and_then(|f| f.to_dtype(candle_core::DType::F64))
            .and_then(|f| f.to_vec1())
            .map_err(|e| corrupt(path, e))?;
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            let bad = v.iter().filter(|x| !x.is_finite()).count();
            return Err(corrupt(
                path,
                format!(
                    "tensor {name:?} holds {bad} non-finite value(s) (the first, at {i}, is {}): the training diverged; use an earlier checkpoint",
                    v[i]
                ),
            ));
        }
    }
    Ok(map)
}

fn params_map(p: &Params) -> HashMap<String, Tensor> {
    p.vars
        .iter()
        .map(|(n, v)| (n.clone(), v.as_tensor().clone()))
        .collect()
}

fn set_params(p: &Params, map: &HashMap<String, Tensor>, path: &Path) -> Result<()> {
    if map.len() != p.vars.len() {
        return Err(corrupt(
            path,
            format!("{} tensors, the network has {}", map.len(), p.vars.len()),
        ));
    }
    for (n, v) in &p.vars {
        let t = map
            .get(n)
            .ok_or_else(|| corrupt(path, format!("no tensor {n:?}")))?;
        if t.dims() != v.dims() {
            return Err(corrupt(
                path,
                format!(
                    "{n}: shape {:?}, the network needs {:?}",
                    t.dims(),
                    v.dims()
                ),
            ));
        }
        v.set(t)?;
    }
    Ok(())
}

fn write_json(path: &Path, v: &impl Serialize) -> Result<()> {
    let s = serde_json::to_string_pretty(v).map_err(|e| io(path, e))?;
    std::fs::write(path, s).map_err(|e| io(path, e))
}

/// Saves `agent` and `meta` as the checkpoint folder `dir`, atomically.
pub fn save(dir: &Path, agent: &Agent, meta: &Meta) -> Result<()> {
    let new = sibling(dir, "new");
    let old = sibling(dir, "old");
    if new.exists() {
        std::fs::remove_dir_all(&new).map_err(|e| io(&new, e))?;
    }
    std::fs::create_dir_all(&new).map_err(|e| io(&new, e))?;
    save_tensors(
        &params_map(agent.params()),
        &new.join("weights.safetensors"),
    )?;
    let (opt, extra) = match agent {
        Agent::Ppo(a) => (&a.opt, None),
        Agent::Dqn(a) => (&a.opt, Some(a)),
    };
    let mut om = HashMap::new();
    for (i, (n, var)) in agent.params().vars.iter().enumerate() {
        om.insert(
            format!("m.{n}"),
            Tensor::from_slice(&opt.m[i], var.shape(), &Device::Cpu)?,
        );
        om.insert(
            format!("v.{n}"),
            Tensor::from_slice(&opt.v[i], var.shape(), &Device::Cpu)?,
        );
    }
    save_tensors(&om, &new.join("optimizer.safetensors"))?;
    if let Some(a) = extra {
        save_tensors(
            &params_map(&a.target_params),
            &new.join("target.safetensors"),
        )?;
        let r = &a.replay;
        let per = r.per;
        let dev = Device::Cpu;
        let mut rm = HashMap::new();
        rm.insert(
            "states".to_string(),
            Tensor::from_slice(&r.states, (r.cap, per), &dev)?,
        );
        rm.insert(
            "next".to_string(),
            Tensor::from_slice(&r.next, (r.cap, per), &dev)?,
        );
        rm.insert(
            "actions".to_string(),
            Tensor::from_slice(&r.actions, r.cap, &dev)?,
        );
        rm.insert(
            "rewards".to_string(),
            Tensor::from_slice(&r.rewards, r.cap, &dev)?,
        );
        rm.insert(
            "dones".to_string(),
            Tensor::from_slice(&r.terminal, r.cap, &dev)?,
        );
        rm.insert(
            "truncated".to_string(),
            Tensor::from_slice(&r.truncated, r.cap, &dev)?,
        );
        rm.insert(
            "next_valid".to_string(),
            Tensor::from_slice(&r.next_valid, r.cap, &dev)?,
        );
        save_tensors(&rm, &new.join("replay.safetensors"))?;
    }
    write_json(&new.join("checkpoint.json"), meta)?;
    if dir.exists() {
        if old.exists() {
            std::fs::remove_dir_all(&old).map_err(|e| io(&old, e))?;
        }
        std::fs::rename(dir, &old).map_err(|e| io(dir, e))?;
    }
    std::fs::rename(&new, dir).map_err(|e| io(&new, e))?;
    if old.exists() {
        std::fs::remove_dir_all(&old).map_err(|e| io(&old, e))?;
    }
    Ok(())
}

fn sibling(dir: &Path, suffix: &str) -> PathBuf {
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "checkpoint".into());
    dir.with_file_name(format!("{name}.{suffix}"))
}

/// The folder holding `dir`'s checkpoint (`dir` or its `.old` twin after an interrupted
/// save), its `checkpoint.json` path and its checked metadata.
fn read_meta(dir: &Path) -> Result<(PathBuf, PathBuf, Meta)> {
    let dir = if dir.join("checkpoint.json").is_file() {
        dir.to_path_buf()
    } else if sibling(dir, "old").join("checkpoint.json").is_file() {
        sibling(dir, "old")
    } else {
        return Err(corrupt(
            dir,
            "no checkpoint.json here (not a checkpoint folder?)",
        ));
    };
    let mp = dir.join("checkpoint.json");
    let text = std::fs::read_to_string(&mp).map_err(|e| io(&mp, e))?;
    let meta: Meta = serde_json::from_str(&text).map_err(|e| corrupt(&mp, e))?;
    if meta.format != FORMAT {
        return Err(corrupt(
            &mp,
            format!("format {} (this vclight reads {FORMAT})", meta.format),
        ));
    }
    if meta.partition.n_cells() != meta.cells || meta.lanes == 0 {
        return Err(corrupt(&mp, "partition and input shape disagree"));
    }
    Ok((dir, mp, meta))
}

/// A fresh agent of the checkpoint's algorithm and shape; `replay` overrides the DQN's
/// replay capacity (a policy that only acts needs none).
fn new_agent(meta: &Meta, mp: &Path, replay: Option<usize>) -> Result<Agent> {
    Ok(match meta.algo {
        Algo::Ppo => {
            let cfg = meta
                .ppo
                .ok_or_else(|| corrupt(mp, "PPO checkpoint without PPO settings"))?;
            Agent::Ppo(PpoAgent::with_actions(
                cfg,
                meta.lanes,
                meta.cells,
                meta.extra(),
                meta.actions(),
                0,
            )?)
        }
        Algo::Dqn => {
            let mut cfg = meta
                .dqn
                .ok_or_else(|| corrupt(mp, "DQN checkpoint without DQN settings"))?;
            if let Some(r) = replay {
                cfg.replay = r;
            }
            Agent::Dqn(DqnAgent::with_actions(
                cfg,
                meta.lanes,
                meta.cells,
                meta.extra(),
                meta.actions(),
                0,
            )?)
        }
    })
}

/// Reads only the metadata of the checkpoint folder `dir` (or its `.old` twin): what a
/// run needs to know of a model before building the environments it feeds it (its
/// layouts, to read a junction in the model's row order).
pub fn load_meta(dir: &Path) -> Result<Meta> {
    Ok(read_meta(dir)?.2)
}

/// Loads only what acting needs from the checkpoint folder `dir` (or its `.old` twin):
/// the metadata and `weights.safetensors`, frozen into the greedy policy. Adam's
/// moments, the DQN's target network and its replay are not read.
pub fn load_policy(dir: &Path) -> Result<(crate::infer::Policy, Meta)> {
    let (dir, mp, meta) = read_meta(dir)?;
    let wp = dir.join("weights.safetensors");
    let weights = load_tensors(&wp)?;
    let agent = new_agent(&meta, &mp, Some(1))?;
    set_params(agent.params(), &weights, &wp)?;
    Ok((agent.freeze()?, meta))
}

/// Loads the checkpoint folder `dir` (or its `.old` twin after an interrupted save):
/// everything a run needs to continue.
pub fn load(dir: &Path) -> Result<(Agent, Meta)> {
    let (dir, mp, meta) = read_meta(dir)?;
    let weights = load_tensors(&dir.join("weights.safetensors"))?;
    let opt_map = load_tensors(&dir.join("optimizer.safetensors"))?;
    let mut agent = new_agent(&meta, &mp, None)?;
    set_params(agent.params(), &weights, &dir.join("weights.safetensors"))?;
    let op = dir.join("optimizer.safetensors");
    let names: Vec<String> = agent.params().vars.iter().map(|(n, _)| n.clone()).collect();
    let opt = match &mut agent {
        Agent::Ppo(a) => &mut a.opt,
        Agent::Dqn(a) => &mut a.opt,
    };
    for (i, n) in names.iter().enumerate() {
        let m = opt_map
            .get(&format!("m.{n}"))
            .ok_or_else(|| corrupt(&op, format!("no m.{n}")))?;
        let v = opt_map
            .get(&format!("v.{n}"))
            .ok_or_else(|| corrupt(&op, format!("no v.{n}")))?;
        let (m, v) = (
            m.flatten_all()?.to_vec1::<f32>()?,
            v.flatten_all()?.to_vec1::<f32>()?,
        );
        if m.len() != opt.m[i].len() || v.len() != opt.v[i].len() {
            return Err(corrupt(
                &op,
                format!("{n}: moment shapes differ from the network"),
            ));
        }
        opt.m[i] = m;
        opt.v[i] = v;
    }
    opt.t = meta.optimizer_steps;
    if let Agent::Dqn(a) = &mut agent {
        let tp = dir.join("target.safetensors");
        set_params(&a.target_params, &load_tensors(&tp)?, &tp)?;
        a.refresh_target()?;
        let rp = dir.join("replay.safetensors");
        let rm = load_tensors(&rp)?;
        let get = |k: &str| rm.get(k).ok_or_else(|| corrupt(&rp, format!("no {k}")));
        let r = &mut a.replay;
        let vec_f = |t: &Tensor| -> Result<Vec<f32>> { Ok(t.flatten_all()?.to_vec1::<f32>()?) };
        let states = vec_f(get("states")?)?;
        if states.len() != r.states.len() {
            return Err(corrupt(&rp, "replay size differs from the configuration"));
        }
        r.states = states;
        r.next = vec_f(get("next")?)?;
        r.actions = get("actions")?.to_vec1::<u32>()?;
        r.rewards = get("rewards")?.to_vec1::<f32>()?;
        r.terminal = get("dones")?.to_vec1::<f32>()?;
        // Checkpoints from before truncations were told apart have none marked.
        r.truncated = match rm.get("truncated") {
            Some(t) => t.to_vec1::<f32>()?,
            None => vec![0.0; r.cap],
        };
        // Checkpoints from before masks existed: every next state has every action.
        r.next_valid = match rm.get("next_valid") {
            Some(t) => t.to_vec1::<u32>()?,
            None => vec![crate::dqn::ALL_VALID; r.cap],
        };
        if r.terminal.len() != r.cap || r.truncated.len() != r.cap || r.next_valid.len() != r.cap {
            return Err(corrupt(&rp, "replay flags differ from its capacity"));
        }
        let (len, pos) = meta.replay.unwrap_or((0, 0));
        if len > r.cap || pos >= r.cap.max(1) {
            return Err(corrupt(&mp, "replay cursor out of range"));
        }
        r.len = len;
        r.pos = pos;
    }
    Ok((agent, meta))
}

#[cfg(test)]
mod tests;
