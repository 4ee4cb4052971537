//! The `.sumocfg` parser: the options vclight honours, with paths resolved relative
//! to the configuration file (as SUMO resolves them).

use crate::xml;
use crate::NetError;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// What a `.sumocfg` says.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SumoConfig {
    /// The configuration file.
    pub file: PathBuf,
    /// `net-file`.
    pub net: Option<PathBuf>,
    /// `route-files`, in order.
    pub routes: Vec<PathBuf>,
    /// `additional-files`, in order.
    pub additional: Vec<PathBuf>,
    /// `begin` (s; SUMO's default 0).
    pub begin: Option<f64>,
    /// `end` (s).
    pub end: Option<f64>,
    /// `step-length` (s; default 1).
    pub step_length: Option<f64>,
    /// `time-to-teleport` (s; SUMO's default 300, negative disables).
    pub time_to_teleport: Option<f64>,
    /// `seed`.
    pub seed: Option<u64>,
    /// `lateral-resolution` (the sublane model, refused).
    pub lateral_resolution: Option<f64>,
    /// Options read but not honoured, by name.
    pub ignored: Vec<String>,
}

const HONOURED: [&str; 10] = [
    "net-file",
    "route-files",
    "additional-files",
    "begin",
    "end",
    "step-length",
    "time-to-teleport",
    "seed",
    "lateral-resolution",
    "configuration",
];

/// Reads a `.sumocfg`.
pub fn read(path: &Path) -> Result<SumoConfig, NetError> {
    let text = xml::read(path)?;
    let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let files = |v: &str| -> Vec<PathBuf> {
        v.split([',', ' '])
            .filter(|s| !s.is_empty())
            .map(|s| dir.join(s))
            .collect()
    };
    let mut c = SumoConfig {
        file: path.to_path_buf(),
        ..Default::default()
    };
    let mut saw_root = false;
    xml::walk(path, &text, |e| {
        if e.parents.is_empty() {
            if e.name != "configuration" && e.name != "sumoConfiguration" {
                return Err(e.err("expected <configuration> (a SUMO configuration file)"));
            }
            saw_root = true;
            return Ok(());
        }
        if e.parents.len() < 2 {
            return Ok(()); // a section: <input>, <time>, …
        }
        let v = e.get("value").unwrap_or("");
        let num = || e.num("value");
        match e.name {
            "net-file" => c.net = files(v).into_iter().next(),
            "route-files" => c.routes = files(v),
            "additional-files" => c.additional = files(v),
            "begin" => c.begin = Some(num()?),
            "end" => c.end = Some(num()?),
            "step-length" => c.step_length = Some(num()?),
            "time-to-teleport" => c.time_to_teleport = Some(num()?),
            "lateral-resolution" => c.lateral_resolution = Some(num()?),
            "seed" => {
                c.seed = Some(
                    v.trim()
                        .parse::<u64>()
                        .map_err(|_| e.err(format!("seed {v:?} is not a non-negative integer")))?,
                )
            }
            other if !HONOURED.contains(&other) => c.ignored.push(other.to_string()),
            _ => {}
        }
        Ok(())
    })?;
    if !saw_root {
        return Err(NetError::Parse {
            file: path.display().to_string(),
            line: 1,
            message: "empty configuration".into(),
        });
    }
    Ok(c)
}
