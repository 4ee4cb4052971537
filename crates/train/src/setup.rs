//! Setting up a training run in its output folder: the configuration from a file, the
//! saved run (when resuming) and the settings given on top ([`Overrides`]); the
//! refusal of a resume whose settings differ from the saved run's; and clearing an old
//! run's outputs for a new one (`--force`).

use crate::preset::read_config;
use crate::{has_checkpoint, DemandSchedule, Error, Preset, Result, TrainConfig};
use std::collections::BTreeMap;
use std::path::Path;
use vclight_core::partition::Scheme;
use vclight_rl::checkpoint::Algo;

/// Settings given on top of a configuration (the command line's flags): each `Some`
/// replaces the configuration's value, each `None` leaves it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// The preset to start from (`None`: a file's own, else `vclight`).
    pub preset: Option<Preset>,
    /// PPO or DQN.
    pub algo: Option<Algo>,
    /// State partition scheme.
    pub scheme: Option<Scheme>,
    /// Detection range (m).
    pub range_m: Option<f64>,
    /// Cells per lane.
    pub cells: Option<usize>,
    /// First-cell length (m, VCL).
    pub first_cell_m: Option<f64>,
    /// Episodes.
    pub episodes: Option<usize>,
    /// Seed.
    pub seed: Option<u64>,
    /// A fixed demand (veh/h).
    pub flow: Option<f64>,
    /// The paper's stochastic-demand schedule.
    pub stochastic: bool,
    /// Parallel environments.
    pub envs: Option<usize>,
    /// Episode length (s).
    pub horizon_s: Option<f64>,
    /// Backend name.
    pub backend: Option<String>,
    /// A trained model to start from.
    pub init: Option<std::path::PathBuf>,
    /// Range-randomised training: the lowest and highest range (m); both or neither.
    pub range_min_m: Option<f64>,
    /// See `range_min_m`.
    pub range_max_m: Option<f64>,
    /// What the state's channels hold.
    pub features: Option<vclight_core::state::Features>,
    /// The reward.
    pub reward: Option<vclight_core::rewards::RewardSpec>,
    /// Feed the networks the phase features (`true` sets it; `false` leaves it).
    pub phase_obs: bool,
    /// Feed a phase-scoring network the exit features (`true` sets it).
    pub exit_obs: bool,
    /// PPO's networks: the CNN or the phase-scoring design.
    pub design: Option<vclight_rl::ppo::Design>,
    /// Train at a SUMO scenario's traffic light instead of the testbed.
    pub scenario: Option<crate::scenario::ScenarioTraining>,
}

impl Overrides {
    /// Applies the settings given (and only those) over `cfg`.
    pub fn apply(&self, cfg: &mut TrainConfig) {
        let p = &mut cfg.env.partition;
        set(&mut cfg.algo, self.algo);
        set(&mut p.scheme, self.scheme);
        set(&mut p.cells, self.cells);
        set(&mut p.first_cell_m, self.first_cell_m);
        set(&mut cfg.env.range_m, self.range_m);
        set(&mut cfg.episodes, self.episodes);
        set(&mut cfg.seed, self.seed);
        set(&mut cfg.envs, self.envs);
        set(&mut cfg.env.horizon_s, self.horizon_s);
        set(&mut cfg.backend, self.backend.clone());
        set(&mut cfg.env.partition.features, self.features);
        set(&mut cfg.env.reward_spec, self.reward);
        cfg.phase_obs |= self.phase_obs;
        cfg.exit_obs |= self.exit_obs;
        set(&mut cfg.ppo.design, self.design);
        if let (Some(lo), Some(hi)) = (self.range_min_m, self.range_max_m) {
            cfg.range_interval_m = Some([lo, hi]);
        }
        if let Some(d) = &self.init {
            cfg.init = Some(d.clone());
        }
        if let Some(s) = &self.scenario {
            cfg.scenario = Some(s.clone());
        }
        if let Some(flow) = self.flow {
            cfg.demand = DemandSchedule::Fixed { flow };
        }
        if self.stochastic {
            cfg.demand = DemandSchedule::Stochastic;
        }
    }
}

fn set<T>(slot: &mut T, v: Option<T>) {
    if let Some(v) = v {
        *slot = v;
    }
}

/// The configuration of a run into `out`: `overrides` over the file `config` (read
/// over its preset, or `overrides.preset`), or over `overrides.preset` alone (default
/// `vclight`), or when resuming over the run's saved `config.toml` — refusing, then,
/// settings that differ from it (`episodes` may extend a run). Not validated: call
/// [`TrainConfig::validate`].
pub fn resolve_config(
    out: &Path,
    resume: bool,
    config: Option<&Path>,
    overrides: &Overrides,
) -> Result<TrainConfig> {
    let saved_path = out.join("config.toml");
    let saved = if resume && saved_path.is_file() {
        Some(read_config(&saved_path, None).map_err(|e| e.context("--resume"))?)
    } else if resume && has_checkpoint(out) {
        return Err(Error::Input(format!(
            "--resume: {} has a checkpoint but no config.toml",
            out.display()
        )));
    } else {
        None
    };
    let mut cfg = match (config, &saved) {
        (Some(p), _) => read_config(p, overrides.preset)?,
        (None, Some(s)) => s.clone(),
        (None, None) => TrainConfig::for_preset(overrides.preset.unwrap_or(Preset::Vclight)),
    };
    if let (Some(p), Some(_)) = (overrides.preset, &saved) {
        cfg.preset = p;
    }
    if overrides.range_min_m.is_some() != overrides.range_max_m.is_some() {
        return Err(Error::Input(
            "--range-min and --range-max go together: give both (the interval each episode's detection range is drawn from)".into(),
        ));
    }
    overrides.apply(&mut cfg);
    if let Some(c) = overrides.cells {
        if cfg.env.partition.scheme == Scheme::Lane && c != 1 {
            return Err(Error::Input(format!(
                "--cells {c} does not apply to the lane state (one cell per lane): drop --cells \
                 or use --state vcl or fcl"
            )));
        }
    }
    if let Some(saved) = saved {
        let asked = TrainConfig {
            episodes: saved.episodes,
            ..cfg.clone()
        };
        let diff = differing_fields(&saved, &asked)?;
        if !diff.is_empty() {
            return Err(Error::Input(format!(
                "--resume: the settings given differ from the run saved in {} ({}); drop them \
                 to resume it as it was, or train into another --out",
                out.display(),
                diff.join("; ")
            )));
        }
    }
    Ok(cfg)
}

/// Readies `out` for a new run when it is not resumed: a folder holding a trained
/// model is refused unless `force`, which removes the old run's outputs first (the
/// checkpoints before the rest, so a kill cannot leave them beside a new config).
pub fn prepare_out(out: &Path, resume: bool, force: bool) -> Result<()> {
    if resume || !has_checkpoint(out) {
        return Ok(());
    }
    if !force {
        return Err(Error::Input(format!(
            "{} already holds a trained model: --resume to continue it, --force to train \
             a new one in its place, or choose another --out",
            out.display()
        )));
    }
    for f in ["checkpoint", "checkpoint.old", "checkpoint.new"] {
        let d = out.join(f);
        if d.is_dir() {
            std::fs::remove_dir_all(&d)?;
        }
    }
    for f in ["learning_curve.csv", "learning_curve.png", "summary.json"] {
        let p = out.join(f);
        if p.is_file() {
            std::fs::remove_file(&p)?;
        }
    }
    Ok(())
}

/// Every leaf of a JSON value as `(dotted.path, value)`.
fn leaves(prefix: &str, v: &serde_json::Value, out: &mut BTreeMap<String, String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                leaves(&p, x, out);
            }
        }
        other => {
            out.insert(prefix.to_string(), other.to_string());
        }
    }
}

/// The fields that differ between two configurations, as `field: saved X, now Y`.
pub fn differing_fields<T: serde::Serialize>(saved: &T, now: &T) -> Result<Vec<String>> {
    let (mut a, mut b) = (BTreeMap::new(), BTreeMap::new());
    leaves("", &serde_json::to_value(saved)?, &mut a);
    leaves("", &serde_json::to_value(now)?, &mut b);
    let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    Ok(keys
        .into_iter()
        .filter(|k| a.get(*k) != b.get(*k))
        .map(|k| {
            let show = |m: &BTreeMap<String, String>| m.get(k).cloned().unwrap_or("-".into());
            format!("{k}: saved {}, now {}", show(&a), show(&b))
        })
        .collect())
}

/// The moving average over the last `w` values (fewer at the start).
pub fn moving_average(xs: &[f64], w: usize) -> Vec<f64> {
    (0..xs.len())
        .map(|i| {
            let s = &xs[i.saturating_sub(w.max(1) - 1)..=i];
            s.iter().sum::<f64>() / s.len() as f64
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_average_by_hand() {
        // [1, 2, 3, 4] over 2: 1, (1+2)/2, (2+3)/2, (3+4)/2.
        assert_eq!(
            moving_average(&[1.0, 2.0, 3.0, 4.0], 2),
            [1.0, 1.5, 2.5, 3.5]
        );
    }

    #[test]
    fn overrides_apply_only_what_is_given() {
        let mut cfg = TrainConfig::default();
        let before = cfg.clone();
        Overrides::default().apply(&mut cfg);
        assert_eq!(cfg, before);
        Overrides {
            flow: Some(1600.0),
            episodes: Some(7),
            ..Default::default()
        }
        .apply(&mut cfg);
        assert_eq!(cfg.demand, DemandSchedule::Fixed { flow: 1600.0 });
        assert_eq!(cfg.episodes, 7);
        assert_eq!(
            differing_fields(&before, &cfg).unwrap(),
            [
                "demand.flow: saved -, now 1600.0",
                "demand.kind: saved \"paper\", now \"fixed\"",
                "episodes: saved 3000, now 7"
            ]
        );
    }

    #[test]
    fn a_trained_folder_is_kept_without_force() {
        let d = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(d.path().join("checkpoint")).unwrap();
        std::fs::write(d.path().join("checkpoint/checkpoint.json"), "{}").unwrap();
        std::fs::write(d.path().join("learning_curve.csv"), "x").unwrap();
        let e = prepare_out(d.path(), false, false).unwrap_err();
        assert!(
            e.to_string().contains("already holds a trained model"),
            "{e}"
        );
        prepare_out(d.path(), true, false).unwrap();
        assert!(d.path().join("learning_curve.csv").is_file());
        prepare_out(d.path(), false, true).unwrap();
        assert!(!d.path().join("checkpoint").exists());
        assert!(!d.path().join("learning_curve.csv").exists());
    }
}
