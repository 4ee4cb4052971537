//! Finding SUMO: `SUMO_HOME/bin`, then `PATH`, then the location of the `eclipse-sumo`
//! pip package (`python3 -c "import sumo; print(sumo.SUMO_HOME)"`), then the project's
//! own `.venv` (where `scripts/test` installs it).

use crate::SumoError;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Where the SUMO binaries are.
#[derive(Debug, Clone, PartialEq)]
pub struct SumoTools {
    /// The `bin` folder holding `sumo` and `netconvert`.
    pub bin: PathBuf,
}

impl SumoTools {
    /// Path of a SUMO program (`sumo`, `netconvert`, `sumo-gui`).
    pub fn tool(&self, name: &str) -> PathBuf {
        self.bin.join(name)
    }

    /// Finds SUMO or says where it looked.
    pub fn find() -> Result<Self, SumoError> {
        let mut tried = Vec::new();
        let ok = |bin: PathBuf| bin.join("sumo").is_file() && bin.join("netconvert").is_file();
        if let Some(home) = std::env::var_os("SUMO_HOME") {
            let bin = Path::new(&home).join("bin");
            if ok(bin.clone()) {
                return Ok(Self { bin });
            }
            tried.push(format!("SUMO_HOME/bin = {}", bin.display()));
        }
        if let Some(path) = std::env::var_os("PATH") {
            for dir in std::env::split_paths(&path) {
                if ok(dir.clone()) {
                    return Ok(Self { bin: dir });
                }
            }
            tried.push("PATH".into());
        }
        let mut pythons = vec![PathBuf::from("python3")];
        // The project venv, from the workspace root or a crate folder.
        for up in [".", "..", "../.."] {
            pythons.push(
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join(up)
                    .join(".venv/bin/python"),
            );
        }
        for py in pythons {
            if let Ok(out) = Command::new(&py)
                .args(["-c", "import sumo; print(sumo.SUMO_HOME)"])
                .output()
            {
                if out.status.success() {
                    let home = String::from_utf8_lossy(&out.stdout).trim().to_string();
                    let bin = Path::new(&home).join("bin");
                    if ok(bin.clone()) {
                        return Ok(Self { bin });
                    }
                }
            }
            tried.push(format!("{} -c 'import sumo'", py.display()));
        }
        Err(SumoError::NotFound(format!(
            "looked in {}",
            tried.join(", ")
        )))
    }

    /// The first line of `sumo --version`.
    pub fn version(&self) -> Result<String, SumoError> {
        let out = Command::new(self.tool("sumo"))
            .arg("--version")
            .output()
            .map_err(|e| SumoError::io(&self.tool("sumo"), e))?;
        Ok(String::from_utf8_lossy(&out.stdout)
            .lines()
            .next()
            .unwrap_or("")
            .to_string())
    }
}
