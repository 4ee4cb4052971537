//! vclight's native module for Python (`vclight._vclight`), under the pure-Python
//! package `vclight` (crates/py/python), which wraps it as Gymnasium and PettingZoo
//! environments and as a drop-in for sumo-rl.
//!
//! The module is thin: every environment is [`vclight_train::gym`]'s, every
//! evaluation `vclight_eval`'s. What lives here is the crossing itself:
//!
//! - **Configurations cross as JSON**: Python reads a default configuration
//!   (`testbed_config()`, `scenario_config(path)`), changes fields, and hands it back;
//!   serde's `deny_unknown_fields` and each configuration's `validate` name what is
//!   wrong.
//! - **Observations cross as bytes** of little-endian `f32`, which Python views with
//!   `numpy.frombuffer` (no copy there, no numpy dependency here).
//! - **Errors cross as exceptions** with vclight's message: bad input is a
//!   `ValueError`, a failed run (SUMO gone, a model that cannot run) a
//!   `RuntimeError`; a panic is caught at the boundary and raised as a
//!   `RuntimeError` naming it an internal error, so none reaches Python.
//! - **Stepping releases the GIL**, and the vector environment steps its
//!   environments on Rust threads.

mod envs;
mod tools;

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

/// The extension's allocator (see Cargo.toml): thread-local heaps, so stepping
/// environments on several threads does not contend on one lock.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// A vclight error as the Python exception of its kind.
fn py_err(e: vclight_train::Error) -> PyErr {
    match e {
        vclight_train::Error::Input(m) => PyValueError::new_err(m),
        other => PyRuntimeError::new_err(other.to_string()),
    }
}

/// Runs `f`, turning its error into an exception and a panic into a `RuntimeError`.
fn guarded<T>(f: impl FnOnce() -> vclight_train::Result<T>) -> PyResult<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => r.map_err(py_err),
        Err(p) => {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Err(PyRuntimeError::new_err(format!(
                "vclight internal error (please report it): {what}"
            )))
        }
    }
}

/// A configuration from its JSON text, a bad one a `ValueError` naming the field.
fn from_json<T: serde::de::DeserializeOwned>(what: &str, text: &str) -> PyResult<T> {
    serde_json::from_str(text).map_err(|e| PyValueError::new_err(format!("{what}: {e}")))
}

/// A value as JSON text (for Python's `json.loads`).
fn to_json<T: serde::Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// `f32`s as little-endian bytes.
fn f32_bytes(v: &[f32]) -> Vec<u8> {
    let mut out = Vec::with_capacity(v.len() * 4);
    for x in v {
        out.extend_from_slice(&x.to_le_bytes());
    }
    out
}

/// The module.
#[pymodule]
fn _vclight(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    envs::register(m)?;
    tools::register(m)?;
    Ok(())
}
