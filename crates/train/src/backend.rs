//! The simulation backend by name: `native` (vclight-sim) or `sumo` (SUMO over TraCI),
//! the one factory that training, evaluation and the command line share.

use crate::{Error, Result};
use std::path::PathBuf;
use vclight_core::backend::Backend;

/// A backend chosen at run time.
pub type BoxedBackend = Box<dyn Backend + Send>;

/// The backends by name.
pub const NAMES: [&str; 2] = ["native", "sumo"];

/// What a backend needs besides its name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BackendSettings {
    /// Where SUMO writes its per-run files (`None`: a temporary folder).
    pub sumo_work_dir: Option<PathBuf>,
}

/// A fresh backend of the given name; an unknown name is an [`Error::Input`].
pub fn make_backend(name: &str, settings: &BackendSettings) -> Result<BoxedBackend> {
    match name {
        "native" => Ok(Box::new(vclight_sim::NativeBackend::default())),
        "sumo" => Ok(Box::new(
            vclight_sumo::SumoBackend::new(vclight_sumo::SumoConfig {
                work_dir: settings.sumo_work_dir.clone(),
                ..Default::default()
            })
            .map_err(Error::other)?,
        )),
        other => Err(Error::Input(format!(
            "unknown backend {other:?} (native or sumo)"
        ))),
    }
}
