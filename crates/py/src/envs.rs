//! The environments as Python classes: one agent ([`SingleEnv`]), every light of a
//! scenario ([`MultiEnv`]), and n single-agent environments stepped on Rust threads
//! ([`VecEnv`]). Each holds its environment behind a mutex, so a class is shareable
//! between Python threads and the GIL is released while it steps.

use crate::{f32_bytes, from_json, guarded, to_json};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use std::sync::{Mutex, MutexGuard};
use vclight_core::controllers::Controller;
use vclight_train::gym::{
    GymStep, ScenarioEnv, ScenarioEnvConfig, SingleAgentEnv, TestbedEnv, TestbedEnvConfig,
};
use vclight_train::Error;

/// Registers the classes and the default configurations.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SingleEnv>()?;
    m.add_class::<MultiEnv>()?;
    m.add_class::<VecEnv>()?;
    m.add_function(wrap_pyfunction!(testbed_config, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_config, m)?)?;
    m.add_function(wrap_pyfunction!(guard_config, m)?)?;
    Ok(())
}

/// The guard `name` (`comparison` or `paper`) as JSON; another name is a `ValueError`.
#[pyfunction]
fn guard_config(name: &str) -> PyResult<String> {
    let g = vclight_core::guard::GuardConfig::by_name(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "guard {name:?}: comparison or paper, or a dict of its fields"
        ))
    })?;
    to_json(&g)
}

/// The testbed environment's default configuration (the vclight preset), as JSON.
#[pyfunction]
fn testbed_config() -> PyResult<String> {
    to_json(&TestbedEnvConfig::default())
}

/// A scenario environment's default configuration for the file at `path` (the vclight
/// preset's environment), as JSON.
#[pyfunction]
fn scenario_config(path: &str) -> PyResult<String> {
    to_json(&ScenarioEnvConfig::new(path))
}

/// Locks `m`; a mutex poisoned by a panic in an earlier call is used as it is (that
/// call already raised, and the next reset starts afresh).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// Builds one single-agent environment of `kind` from its JSON configuration.
fn single(kind: &str, config: &str, seed: u64) -> PyResult<SingleAgentEnv> {
    match kind {
        "testbed" => {
            let cfg: TestbedEnvConfig = from_json("testbed configuration", config)?;
            guarded(|| TestbedEnv::new(cfg, seed).map(|e| SingleAgentEnv::Testbed(Box::new(e))))
        }
        "scenario" => {
            let cfg: ScenarioEnvConfig = from_json("scenario configuration", config)?;
            guarded(|| SingleAgentEnv::scenario(cfg, seed))
        }
        other => Err(PyValueError::new_err(format!(
            "unknown environment kind {other:?} (testbed or scenario)"
        ))),
    }
}

/// A step's outcome for Python: observation bytes, reward, truncated, info.
type PyStep = (Py<PyBytes>, f64, bool, Py<PyDict>);

fn py_step(py: Python<'_>, s: GymStep) -> PyResult<PyStep> {
    let info = PyDict::new(py);
    for (k, v) in &s.info {
        info.set_item(*k, *v)?;
    }
    Ok((
        PyBytes::new(py, &f32_bytes(&s.obs)).unbind(),
        s.reward,
        s.truncated,
        info.unbind(),
    ))
}

/// What a single-agent environment holds: the environment, and the controller a
/// `step_controller` call built for this episode.
struct Single {
    env: SingleAgentEnv,
    controller: Option<(String, Box<dyn Controller>)>,
}

/// One traffic light as one agent: the testbed's node 9 or a scenario's one light.
#[pyclass(module = "vclight._vclight")]
pub struct SingleEnv {
    inner: Mutex<Single>,
}

#[pymethods]
impl SingleEnv {
    /// `kind` is `testbed` or `scenario`; `config` its configuration as JSON.
    #[new]
    fn new(kind: &str, config: &str, seed: u64) -> PyResult<Self> {
        Ok(Self {
            inner: Mutex::new(Single {
                env: single(kind, config, seed)?,
                controller: None,
            }),
        })
    }

    /// Values per observation.
    #[getter]
    fn obs_len(&self) -> usize {
        lock(&self.inner).env.obs_len()
    }

    /// The tensor's shape `(3, rows, cells)`.
    #[getter]
    fn state_shape(&self) -> (usize, usize, usize) {
        let [a, b, c] = lock(&self.inner).env.state_shape();
        (a, b, c)
    }

    /// Phase features after the tensor.
    #[getter]
    fn side_len(&self) -> usize {
        lock(&self.inner).env.side_len()
    }

    /// Actions.
    #[getter]
    fn n_actions(&self) -> usize {
        lock(&self.inner).env.n_actions()
    }

    /// The traffic light's SUMO id (`None` on the testbed).
    #[getter]
    fn agent(&self) -> Option<String> {
        match &lock(&self.inner).env {
            SingleAgentEnv::Testbed(_) => None,
            SingleAgentEnv::Scenario(e) => e.agents().first().map(|s| s.to_string()),
        }
    }

    /// Starts an episode; its first observation.
    #[pyo3(signature = (seed=None))]
    fn reset(&self, py: Python<'_>, seed: Option<u64>) -> PyResult<Py<PyBytes>> {
        let obs = py.detach(|| {
            guarded(|| {
                let mut g = lock(&self.inner);
                g.controller = None;
                g.env.reset(seed)
            })
        })?;
        Ok(PyBytes::new(py, &f32_bytes(&obs)).unbind())
    }

    /// One decision: `(observation, reward, truncated, info)`.
    fn step(&self, py: Python<'_>, action: usize) -> PyResult<PyStep> {
        let s = py.detach(|| guarded(|| lock(&self.inner).env.step(action)))?;
        py_step(py, s)
    }

    /// One decision of a classical controller (`fixed`, `webster`, `actuated`,
    /// `max-pressure`, `sotl`, with the settings tuned for the guard) or of a trained
    /// model (`model:DIR`), through the same guard; on the testbed only.
    fn step_controller(&self, py: Python<'_>, name: &str) -> PyResult<PyStep> {
        let s = py.detach(|| {
            guarded(|| {
                let mut g = lock(&self.inner);
                let Single { env, controller } = &mut *g;
                let SingleAgentEnv::Testbed(tb) = env else {
                    return Err(Error::Input(
                        "step_controller runs the testbed's controllers; on a scenario, evaluate with vclight.evaluate_scenario".into(),
                    ));
                };
                if controller.as_ref().is_none_or(|(n, _)| n != name) {
                    let sc = tb
                        .scenario()
                        .ok_or_else(|| Error::Input("step before reset: call reset first".into()))?;
                    let c = vclight_eval::factory(name, sc, &tb.config().env.guard)?;
                    *controller = Some((name.to_string(), c));
                }
                let (_, c) = controller.as_mut().expect("built above");
                tb.step_controller(c.as_mut())
            })
        })?;
        py_step(py, s)
    }

    /// The testbed episode's metrics so far (SPEC §7) as JSON; `None` on a scenario.
    fn metrics_json(&self) -> PyResult<Option<String>> {
        match &lock(&self.inner).env {
            SingleAgentEnv::Testbed(e) => to_json(&e.metrics()).map(Some),
            SingleAgentEnv::Scenario(_) => Ok(None),
        }
    }
}

/// Every chosen traffic light of a scenario as an agent, padded to one shape.
#[pyclass(module = "vclight._vclight")]
pub struct MultiEnv {
    inner: Mutex<ScenarioEnv>,
}

#[pymethods]
impl MultiEnv {
    /// `config`: a scenario configuration as JSON.
    #[new]
    fn new(config: &str, seed: u64) -> PyResult<Self> {
        let cfg: ScenarioEnvConfig = from_json("scenario configuration", config)?;
        Ok(Self {
            inner: Mutex::new(guarded(|| ScenarioEnv::new(cfg, seed))?),
        })
    }

    /// The agents' SUMO ids, in agent order.
    #[getter]
    fn agents(&self) -> Vec<String> {
        lock(&self.inner)
            .agents()
            .into_iter()
            .map(String::from)
            .collect()
    }

    /// Values per observation.
    #[getter]
    fn obs_len(&self) -> usize {
        lock(&self.inner).obs_len()
    }

    /// The padded tensor's shape `(3, rows, cells)`.
    #[getter]
    fn state_shape(&self) -> (usize, usize, usize) {
        let [a, b, c] = lock(&self.inner).state_shape();
        (a, b, c)
    }

    /// Phase features after the tensor.
    #[getter]
    fn side_len(&self) -> usize {
        lock(&self.inner).side_len()
    }

    /// Action slots (the most any agent has).
    #[getter]
    fn n_actions(&self) -> usize {
        lock(&self.inner).n_actions()
    }

    /// Per agent, its own actions (slots `0..n`).
    #[getter]
    fn valid_actions(&self) -> Vec<usize> {
        let g = lock(&self.inner);
        (0..g.agents().len()).map(|k| g.valid_actions(k)).collect()
    }

    /// The run window `(begin, end)` (s).
    #[getter]
    fn window(&self) -> (f64, f64) {
        lock(&self.inner).window()
    }

    /// Simulation time (s).
    #[getter]
    fn time_s(&self) -> f64 {
        lock(&self.inner).time_s()
    }

    /// Starts an episode; every agent's first observation.
    #[pyo3(signature = (seed=None))]
    fn reset(&self, py: Python<'_>, seed: Option<u64>) -> PyResult<Vec<Py<PyBytes>>> {
        let obs = py.detach(|| guarded(|| lock(&self.inner).reset(seed)))?;
        Ok(obs
            .iter()
            .map(|o| PyBytes::new(py, &f32_bytes(o)).unbind())
            .collect())
    }

    /// The agents due for a decision now.
    fn due(&self) -> Vec<usize> {
        lock(&self.inner).due()
    }

    /// Applies `(agent, action)` for exactly the agents due and runs to the next
    /// decision: `([(agent, reward)] of the agents due then, done)`.
    fn step(
        &self,
        py: Python<'_>,
        actions: Vec<(usize, usize)>,
    ) -> PyResult<(Vec<(usize, f64)>, bool)> {
        let (out, done) = py.detach(|| guarded(|| lock(&self.inner).step(&actions)))?;
        Ok((out.into_iter().map(|o| (o.agent, o.reward)).collect(), done))
    }

    /// Every agent's latest observation.
    fn observations(&self, py: Python<'_>) -> Vec<Py<PyBytes>> {
        lock(&self.inner)
            .observations()
            .iter()
            .map(|o| PyBytes::new(py, &f32_bytes(o)).unbind())
            .collect()
    }

    /// Per agent, the vehicles halting on its rows now.
    fn halting(&self) -> Vec<u32> {
        lock(&self.inner).halting()
    }
}

/// `f(0..n)` on rayon's threads and the calling one, results in order.
///
/// The calling thread takes the first share itself while the pool's workers take the
/// others: a decision costs about 0.1 ms, as long as waking a sleeping worker, so a
/// caller that only waited (`par_iter` from outside the pool) would pay two wake-ups
/// per step and not scale at all (measured: 2 environments on 2 threads slower than
/// one).
fn on_threads<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let workers = rayon::current_num_threads().clamp(1, n.max(1));
    let share = n.div_ceil(workers);
    let mut out: Vec<Option<T>> = (0..n).map(|_| None).collect();
    let (mine, theirs) = out.split_at_mut(share.min(n));
    rayon::in_place_scope(|s| {
        for (c, chunk) in theirs.chunks_mut(share).enumerate() {
            let f = &f;
            s.spawn(move |_| {
                let base = share * (c + 1);
                for (j, slot) in chunk.iter_mut().enumerate() {
                    *slot = Some(f(base + j));
                }
            });
        }
        for (j, slot) in mine.iter_mut().enumerate() {
            *slot = Some(f(j));
        }
    });
    out.into_iter()
        .map(|x| x.expect("every index ran"))
        .collect()
}

/// n single-agent environments of one configuration, stepped in parallel on Rust
/// threads with the GIL released.
#[pyclass(module = "vclight._vclight")]
pub struct VecEnv {
    envs: Vec<Mutex<SingleAgentEnv>>,
    obs_len: usize,
    n_actions: usize,
}

#[pymethods]
impl VecEnv {
    /// `seeds`: one per environment (each its own stream of episodes).
    #[new]
    fn new(kind: &str, config: &str, seeds: Vec<u64>) -> PyResult<Self> {
        if seeds.is_empty() {
            return Err(PyValueError::new_err(
                "a vector environment needs at least one environment",
            ));
        }
        let envs = seeds
            .iter()
            .map(|&s| single(kind, config, s).map(Mutex::new))
            .collect::<PyResult<Vec<_>>>()?;
        let (obs_len, n_actions) = {
            let e = lock(&envs[0]);
            (e.obs_len(), e.n_actions())
        };
        Ok(Self {
            envs,
            obs_len,
            n_actions,
        })
    }

    /// Environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.envs.len()
    }

    /// Values per observation.
    #[getter]
    fn obs_len(&self) -> usize {
        self.obs_len
    }

    /// Actions of each environment.
    #[getter]
    fn n_actions(&self) -> usize {
        self.n_actions
    }

    /// Resets every environment (`seeds[i]` restarting environment i's stream, `None`
    /// its next episode); the observations, environment-major.
    #[pyo3(signature = (seeds=None))]
    fn reset(&self, py: Python<'_>, seeds: Option<Vec<Option<u64>>>) -> PyResult<Py<PyBytes>> {
        let seeds = seeds.unwrap_or_else(|| vec![None; self.envs.len()]);
        if seeds.len() != self.envs.len() {
            return Err(PyValueError::new_err(format!(
                "{} seeds for {} environments",
                seeds.len(),
                self.envs.len()
            )));
        }
        let obs = py.detach(|| {
            guarded(|| {
                on_threads(self.envs.len(), |i| lock(&self.envs[i]).reset(seeds[i]))
                    .into_iter()
                    .collect::<vclight_train::Result<Vec<_>>>()
            })
        })?;
        Ok(PyBytes::new(py, &f32_bytes(&obs.concat())).unbind())
    }

    /// Steps every environment with its action, except those with `reset[i]` set,
    /// which start their next episode instead (reward 0, not truncated): Gymnasium's
    /// next-step autoreset. `(observations, rewards, truncated)`.
    fn step(
        &self,
        py: Python<'_>,
        actions: Vec<usize>,
        reset: Vec<bool>,
    ) -> PyResult<(Py<PyBytes>, Vec<f64>, Vec<bool>)> {
        if actions.len() != self.envs.len() || reset.len() != self.envs.len() {
            return Err(PyValueError::new_err(format!(
                "{} actions and {} reset flags for {} environments",
                actions.len(),
                reset.len(),
                self.envs.len()
            )));
        }
        let out = py.detach(|| {
            guarded(|| {
                on_threads(self.envs.len(), |i| {
                    let mut g = lock(&self.envs[i]);
                    if reset[i] {
                        Ok((g.reset(None)?, 0.0, false))
                    } else {
                        let s = g.step(actions[i])?;
                        Ok((s.obs, s.reward, s.truncated))
                    }
                })
                .into_iter()
                .collect::<vclight_train::Result<Vec<_>>>()
            })
        })?;
        let mut obs = Vec::with_capacity(out.len() * self.obs_len);
        let mut rewards = Vec::with_capacity(out.len());
        let mut truncated = Vec::with_capacity(out.len());
        for (o, r, t) in out {
            obs.extend_from_slice(&o);
            rewards.push(r);
            truncated.push(t);
        }
        Ok((
            PyBytes::new(py, &f32_bytes(&obs)).unbind(),
            rewards,
            truncated,
        ))
    }
}
