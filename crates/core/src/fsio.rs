//! Writing files so that a reader never sees half of one: the one atomic write.

use std::path::Path;

/// A file operation that failed: what was being done (`writing PATH`), and why.
#[derive(Debug, thiserror::Error)]
#[error("{what}")]
pub struct IoError {
    /// What was being done, e.g. `creating runs/x`.
    pub what: String,
    /// The operating system's error.
    #[source]
    pub source: std::io::Error,
}

/// Writes `bytes` to `path` atomically (a temporary file beside it, then a rename),
/// creating the parent folder first.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let fail = |what: String| move |source| IoError { what, source };
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(fail(format!("creating {}", d.display())))?;
    }
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(fail(format!("writing {}", tmp.display())))?;
    std::fs::rename(&tmp, path).map_err(fail(format!("renaming to {}", path.display())))?;
    Ok(())
}
