//! Presets: named starting points of a training configuration.
//!
//! - `paper` reproduces the paper exactly: a fixed 15 s green per action, its reward
//!   and state, its hyper-parameters (the DQN's included: [`vclight_rl::dqn::DqnConfig::paper`]),
//!   its demand (400·U{3..6} veh/h), the guard's
//!   paper settings (5 s minimum green, 3 s yellow, no maximum green or red), 3000
//!   episodes. It is [`TrainConfig::default`], so every configuration saved before
//!   presets existed reads as what it was.
//! - `vclight` (the command line's default) is the best configuration measured here
//!   (issue 15's notes): a 5 s green step (re-choosing the running phase extends it
//!   by 5 s, a switch runs yellow first, as SPEC §4 with a shorter step), the
//!   comparison guard every controller is evaluated under (5 s minimum green, 3 s
//!   yellow, 60 s maximum green, 120 s maximum red), and demand drawn uniformly over
//!   the whole evaluated range, 500–3000 veh/h, so the agent sees the saturated node 9
//!   evaluation will ask about; the DQN's stable settings (Double DQN, clipping, ε
//!   floor: `DqnConfig::default`); the physical state (densities, speed / 20 m/s,
//!   occupancy, a fixed normaliser) and the phase features beside it
//!   (`vclight_core::phase_obs`); a budget that trains in minutes on two cores.
//!
//! A configuration file names its preset (`preset = "vclight"`); the fields it leaves
//! out are that preset's ([`read_config`]).

use crate::{DemandSchedule, Error, Result, TrainConfig};
use serde::{Deserialize, Serialize};
use std::path::Path;
use vclight_core::guard::GuardConfig;

/// A named starting point of a training configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    /// The paper's setup, exactly.
    #[default]
    Paper,
    /// vclight's best configuration (see the module docs).
    Vclight,
}

impl Preset {
    /// Every preset's name.
    pub const NAMES: [&str; 2] = ["paper", "vclight"];
}

impl std::fmt::Display for Preset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Preset::Paper => "paper",
            Preset::Vclight => "vclight",
        })
    }
}

impl std::str::FromStr for Preset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "paper" => Ok(Preset::Paper),
            "vclight" => Ok(Preset::Vclight),
            o => Err(format!("unknown preset {o:?} (paper or vclight)")),
        }
    }
}

/// The green step of the vclight preset (s).
pub const VCLIGHT_GREEN_S: f64 = 5.0;

/// The training budget of the vclight preset (one-hour episodes).
pub const VCLIGHT_EPISODES: usize = 400;

impl TrainConfig {
    /// The configuration `preset` starts from.
    pub fn for_preset(preset: Preset) -> Self {
        let paper = TrainConfig::default();
        match preset {
            Preset::Paper => paper,
            Preset::Vclight => {
                let mut c = paper;
                c.preset = Preset::Vclight;
                c.episodes = VCLIGHT_EPISODES;
                c.demand = DemandSchedule::Range {
                    min_flow: 500.0,
                    max_flow: 3000.0,
                };
                c.env.green_s = VCLIGHT_GREEN_S;
                c.env.guard = GuardConfig::comparison();
                c.dqn = vclight_rl::dqn::DqnConfig::default();
                // Measured on two training seeds (issue 15's notes): lower cumulative
                // queue at every flow, lower waiting at 500–2500 veh/h, and a state
                // that transfers across detection ranges (docs/ranges.md).
                c.phase_obs = true;
                c.env.partition.features = vclight_core::state::Features::Physical;
                c
            }
        }
    }
}

/// Deep-merges TOML table `over` onto `base` (tables merge key by key, anything else
/// replaces).
fn merge(base: &mut toml::Value, over: toml::Value) {
    match (base, over) {
        (toml::Value::Table(b), toml::Value::Table(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(slot) => merge(slot, v),
                    None => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (b, o) => *b = o,
    }
}

/// Parses a TOML training configuration: its `preset` (or `preset` when given, which
/// wins; else `paper`, as files saved before presets are) supplies every field the
/// text leaves out.
pub fn parse_config(text: &str, preset: Option<Preset>) -> Result<TrainConfig, String> {
    let mut over: toml::Value = toml::from_str(text).map_err(|e| e.to_string())?;
    let named = over
        .get("preset")
        .map(|p| p.clone().try_into::<Preset>().map_err(|e| e.to_string()))
        .transpose()?;
    let p = preset.or(named).unwrap_or_default();
    if let Some(t) = over.as_table_mut() {
        t.insert("preset".into(), toml::Value::String(p.to_string()));
        saved_before_state_options(t);
    }
    let mut base = toml::Value::try_from(TrainConfig::for_preset(p)).map_err(|e| e.to_string())?;
    merge(&mut base, over);
    base.try_into().map_err(|e: toml::de::Error| e.to_string())
}

/// A `config.toml` that vclight saved (every field written, `checkpoint_every_s`
/// among them) before the state options existed reads them as it ran: no phase
/// features, the paper's state features — not as its preset has them now. A file a
/// person writes, naming only some fields, still takes the preset's.
fn saved_before_state_options(t: &mut toml::map::Map<String, toml::Value>) {
    if !t.contains_key("checkpoint_every_s") {
        return;
    }
    t.entry("phase_obs").or_insert(toml::Value::Boolean(false));
    let partition = t
        .get_mut("env")
        .and_then(|e| e.get_mut("partition"))
        .and_then(toml::Value::as_table_mut);
    if let Some(p) = partition {
        p.entry("features")
            .or_insert(toml::Value::String("paper".into()));
    }
}

/// Reads a TOML training configuration file ([`parse_config`]); an unreadable or
/// malformed file is an [`Error::Input`] naming it.
pub fn read_config(p: &Path, preset: Option<Preset>) -> Result<TrainConfig> {
    let bad = |e: &dyn std::fmt::Display| Error::Input(format!("{}: {e}", p.display()));
    let t = std::fs::read_to_string(p).map_err(|e| bad(&e))?;
    parse_config(&t, preset).map_err(|e| bad(&e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_read_over_its_own_preset() {
        let c = parse_config("episodes = 7\npreset = \"vclight\"\n", None).unwrap();
        assert_eq!(c.preset, Preset::Vclight);
        assert_eq!(c.episodes, 7);
        assert_eq!(c.env.green_s, 5.0);
        assert_eq!(c.env.guard.max_red_s, Some(120.0));
        // A file without a preset (saved before presets) is the paper's.
        let old = parse_config("episodes = 7\n[env]\nrange_m = 300.0\n", None).unwrap();
        assert_eq!(old.preset, Preset::Paper);
        assert_eq!(old.env.green_s, 15.0);
        assert_eq!(old.env.range_m, 300.0);
        assert_eq!(old.env.guard.max_red_s, None);
        // The flag wins over the file's name.
        let c = parse_config("preset = \"paper\"\n", Some(Preset::Vclight)).unwrap();
        assert_eq!((c.preset, c.env.green_s), (Preset::Vclight, 5.0));
        assert!(parse_config("preset = \"fast\"\n", None).is_err());
        assert!(
            parse_config("episodez = 3\n", None).is_err(),
            "unknown fields refused"
        );
    }

    /// A config.toml saved before the state options existed (every field written,
    /// none of these) reads them as it ran; a hand-written file takes the preset's.
    #[test]
    fn a_saved_file_from_before_the_state_options_reads_as_it_ran() {
        let saved = "preset = \"vclight\"\ncheckpoint_every_s = 60.0\n[env.partition]\nscheme = \"vcl\"\ncells = 10\nfirst_cell_m = 7.0\n";
        let c = parse_config(saved, None).unwrap();
        assert!(!c.phase_obs);
        assert_eq!(
            c.env.partition.features,
            vclight_core::state::Features::Paper
        );
        let hand = parse_config("preset = \"vclight\"\n", None).unwrap();
        let v = TrainConfig::for_preset(Preset::Vclight);
        assert_eq!(hand.phase_obs, v.phase_obs);
        assert_eq!(hand.env.partition, v.env.partition);
        // What is saved now names them, and reads back the same.
        let text = toml::to_string_pretty(&v).unwrap();
        assert!(
            text.contains("phase_obs = ") && text.contains("features = "),
            "{text}"
        );
        assert_eq!(parse_config(&text, None).unwrap(), v);
    }

    #[test]
    fn the_paper_preset_is_the_paper() {
        // SPEC §4 and §6: 15 s green, 3 s yellow, 5 s minimum green, no maximum,
        // 3000 episodes of the 400·U{3..6} demand.
        let p = TrainConfig::for_preset(Preset::Paper);
        assert_eq!(p, TrainConfig::default());
        assert_eq!((p.env.green_s, p.episodes), (15.0, 3000));
        assert_eq!(p.env.guard.max_green_s, None);
        assert_eq!(p.demand, DemandSchedule::Paper);
        let v = TrainConfig::for_preset(Preset::Vclight);
        assert_eq!(v.env.guard, GuardConfig::comparison());
        v.validate().unwrap();
    }
}
