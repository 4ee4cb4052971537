//! The rest of the toolkit from Python: the partition of a detection range, the
//! state encoder on raw detections, and evaluation runs (classical controllers and
//! trained models on the testbed, classical controllers on any scenario), whose
//! results return as JSON for Python's `json.loads`.

use crate::{f32_bytes, from_json, guarded, to_json};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use rayon::prelude::*;
use vclight_core::partition::PartitionSpec;
use vclight_core::state::{encode, Detection};

/// Registers the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(partition_spec, m)?)?;
    m.add_function(wrap_pyfunction!(partition, m)?)?;
    m.add_function(wrap_pyfunction!(encode_state, m)?)?;
    m.add_function(wrap_pyfunction!(controllers, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_testbed, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_scenario, m)?)?;
    m.add_class::<Policy>()?;
    Ok(())
}

/// A trained vclight model (a `vclight train` output folder) as a greedy policy.
#[pyclass(module = "vclight._vclight")]
pub struct Policy {
    inner: vclight_rl::policy::ModelPolicy,
}

#[pymethods]
impl Policy {
    /// Loads the model in `dir`; a missing or broken checkpoint is a `ValueError`.
    #[new]
    fn new(dir: &str) -> PyResult<Self> {
        let inner =
            vclight_rl::policy::ModelPolicy::load(std::path::Path::new(dir)).map_err(|e| {
                PyValueError::new_err(format!("model {dir}: {}", vclight_train::chain(&e)))
            })?;
        Ok(Self { inner })
    }

    /// The checkpoint's metadata (`checkpoint.json`) as JSON.
    fn meta_json(&self) -> PyResult<String> {
        to_json(self.inner.meta())
    }

    /// Values of the observation it takes: the tensor `3 · rows · cells`, then its
    /// phase features (and a phase-scoring model's phase–row incidence).
    #[getter]
    fn obs_len(&self) -> usize {
        self.inner.policy().input_len()
    }

    /// Rows of the state it takes.
    #[getter]
    fn rows(&self) -> usize {
        self.inner.lanes()
    }

    /// A phase-scoring model at a junction of `rows` rows and `actions` actions (no
    /// padding: its parameters depend on neither), e.g. another scenario's
    /// environment made with `incidence=True`; the padded CNN runs only at its own
    /// shape, a `ValueError`.
    fn at_shape(&self, rows: usize, actions: usize) -> PyResult<Self> {
        if rows == 0 || actions == 0 {
            return Err(PyValueError::new_err(format!(
                "a junction of {rows} rows and {actions} actions: both must be at least 1"
            )));
        }
        let m = self.inner.meta();
        self.inner
            .at_junction(rows, actions)
            .map(|inner| Self { inner })
            .ok_or_else(|| {
                PyValueError::new_err(format!(
                    "this model is the padded CNN of {} rows and {} actions, which runs at its own shape only (a phase-scoring model, `vclight train --design phase-scoring`, runs at any)",
                    m.lanes,
                    m.actions()
                ))
            })
    }

    /// The greedy action and per-action scores (PPO: probabilities; DQN: Q-values) for
    /// an environment's observation (`vclight.Env`'s flat one, of the model's shape).
    /// Only for models with the physical state: the paper's state is normalised by the
    /// maxima the model saw in training, which an environment's observation is not —
    /// give those models the raw state (`act_state`).
    fn act(&self, obs: Vec<f32>) -> PyResult<(u32, Vec<f32>)> {
        let m = self.inner.meta();
        if m.partition.features != vclight_core::state::Features::Physical {
            return Err(PyValueError::new_err(
                "this model takes the paper's state, normalised by its training maxima: use act_state(raw state, phase features), or env.step_controller('model:DIR')",
            ));
        }
        if obs.len() != self.obs_len() {
            let rows = self.inner.lanes();
            return Err(PyValueError::new_err(format!(
                "observation of {} values; the model takes {} (3 × {} rows × {} cells + {} side inputs{})",
                obs.len(),
                self.obs_len(),
                rows,
                m.cells,
                self.obs_len() - 3 * rows * m.cells,
                match (m.phase_scoring(), m.exit_obs) {
                    (true, true) => ": phase features, exit features and the phase–row incidence (an environment made with exit_obs=True, incidence=True)",
                    (true, false) => ": phase features, then the phase–row incidence (an environment made with incidence=True)",
                    _ => ": phase features",
                }
            )));
        }
        let mut out = self
            .inner
            .policy()
            .greedy(&obs)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(out.remove(0))
    }

    /// The greedy action and scores for a raw state (`[3, rows, cells]` flattened,
    /// as `encode_state` gives it) and the side inputs — the phase features, then for a
    /// phase-scoring model its phase–row incidence (`actions × rows`) — normalised as
    /// in training.
    #[pyo3(signature = (state, phase=Vec::new()))]
    fn act_state(&self, state: Vec<f32>, phase: Vec<f32>) -> PyResult<(u32, Vec<f32>)> {
        let m = self.inner.meta();
        let per = 3 * m.cells;
        if per == 0 || !state.len().is_multiple_of(per) {
            return Err(PyValueError::new_err(format!(
                "state of {} values: not 3 × rows × {} cells",
                state.len(),
                m.cells
            )));
        }
        let t = vclight_core::state::StateTensor {
            lanes: state.len() / per,
            cells: m.cells,
            data: state,
        };
        self.inner
            .act_state(&t, &phase, &mut Vec::new())
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }
}

/// The default partition (the paper's VCL, 10 cells) as JSON.
#[pyfunction]
fn partition_spec() -> PyResult<String> {
    to_json(&PartitionSpec::default())
}

fn built(spec: &str, range_m: f64) -> PyResult<vclight_core::partition::Partition> {
    let s: PartitionSpec = from_json("partition", spec)?;
    s.build(range_m)
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The cells of `spec` (JSON) over a sensor of range `range_m`: each cell's
/// `(start, end)` distance upstream of the stop line (m).
#[pyfunction]
fn partition(spec: &str, range_m: f64) -> PyResult<Vec<(f64, f64)>> {
    let p = built(spec, range_m)?;
    Ok((0..p.n_cells()).map(|k| p.cell_bounds(k)).collect())
}

/// The raw VCL state of detections per row — each `(distance to the stop line m,
/// speed m/s, length m)` — under `spec` at `range_m`: `(bytes of f32, (3, rows,
/// cells))`, channel-major. Detections beyond the range are left out; a negative or
/// non-finite value is a `ValueError` naming the row.
#[pyfunction]
fn encode_state(
    py: Python<'_>,
    rows: Vec<Vec<(f64, f64, f64)>>,
    spec: &str,
    range_m: f64,
) -> PyResult<(Py<PyBytes>, (usize, usize, usize))> {
    let p = built(spec, range_m)?;
    let mut lanes = Vec::with_capacity(rows.len());
    for (r, row) in rows.iter().enumerate() {
        let mut dets = Vec::with_capacity(row.len());
        for &(distance_m, speed_mps, length_m) in row {
            let ok = [distance_m, speed_mps, length_m]
                .iter()
                .all(|v| v.is_finite())
                && distance_m >= 0.0
                && speed_mps >= 0.0
                && length_m > 0.0;
            if !ok {
                return Err(PyValueError::new_err(format!(
                    "row {r}: detection ({distance_m}, {speed_mps}, {length_m}) needs a distance and speed ≥ 0 and a length > 0"
                )));
            }
            dets.push(Detection {
                distance_m,
                speed_mps,
                length_m,
            });
        }
        dets.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
        lanes.push(dets);
    }
    let t = encode(&lanes, &p);
    Ok((
        PyBytes::new(py, &f32_bytes(&t.data)).unbind(),
        (3, t.lanes, t.cells),
    ))
}

/// The classical controllers' names.
#[pyfunction]
fn controllers() -> Vec<&'static str> {
    vclight_core::controllers::NAMES.to_vec()
}

/// Evaluation runs on the testbed, as `vclight evaluate` runs them (`window_s`: the
/// run's duration and warm-up): every controller at every flow, `runs` each, on the same seeds for every controller, under the guard
/// named, in parallel with the GIL released; the runs' results as JSON, in grid
/// order. A bad setting is a `ValueError` naming it.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn evaluate_testbed(
    py: Python<'_>,
    controllers: Vec<String>,
    flows: Vec<f64>,
    runs: usize,
    seed: u64,
    backend: String,
    window_s: (f64, f64),
    guard: &str,
    heavy_share: f64,
    range_m: f64,
) -> PyResult<String> {
    let g = vclight_core::guard::GuardConfig::by_name(guard)
        .ok_or_else(|| PyValueError::new_err(format!("guard {guard:?}: comparison or paper")))?;
    let cfg = vclight_eval::EvalConfig {
        controllers,
        flows,
        runs,
        seed,
        backend,
        heavy_share,
        env: vclight_eval::EvalConfig::run_env(g, range_m, window_s.0, window_s.1),
        models: Default::default(),
    };
    let results = py.detach(|| {
        guarded(|| {
            cfg.validate()?;
            let settings = vclight_train::BackendSettings::default();
            cfg.jobs()
                .par_iter()
                .map(|job| {
                    let backend = vclight_train::make_backend(&cfg.backend, &settings)?;
                    vclight_eval::run_job(&cfg, job, backend, &vclight_eval::factory)
                        .map(|(r, _)| r)
                })
                .collect::<vclight_train::Result<Vec<_>>>()
        })
    })?;
    to_json(&results)
}

/// One run of a classical controller at every light of a scenario (`fixed`: the
/// file's own programs) under the comparison guard, on `backend`: its summary as
/// JSON (what `vclight simulate --scenario --json` prints).
#[pyfunction]
#[pyo3(signature = (path, controller="fixed", backend="native", tls=Vec::new(), begin=None, end=None, warmup=0.0, scale=1.0, seed=None, range_m=500.0))]
#[allow(clippy::too_many_arguments)]
fn evaluate_scenario(
    py: Python<'_>,
    path: &str,
    controller: &str,
    backend: &str,
    tls: Vec<String>,
    begin: Option<f64>,
    end: Option<f64>,
    warmup: f64,
    scale: f64,
    seed: Option<u64>,
    range_m: f64,
) -> PyResult<String> {
    let run = vclight_eval::simulate::ScenarioRun {
        path: path.into(),
        tls,
        begin,
        end,
        warmup,
        scale,
        sumo_seed: seed,
        range_m,
        ranges: Default::default(),
        sim: Default::default(),
    };
    let s = py.detach(|| {
        guarded(|| vclight_eval::simulate::simulate_scenario(&run, backend, controller))
    })?;
    to_json(&s)
}
