//! Speed measurements behind `vclight bench`: each returns what it measured (wall
//! times, latencies) and prints nothing, so the figures can be reported — never
//! asserted — by whoever calls them.
//!
//! - [`native_sim`]: the native simulator, one hour of the testbed at a flow, fixed
//!   time, seed 1; [`bare_sumo_testbed`] the same hour in bare `sumo`;
//! - [`scenario_sim`]: the native simulator on any SUMO scenario, beside bare `sumo` on
//!   the same files;
//! - [`sumo_backend`]: the SUMO backend over TraCI (full state each step) beside bare
//!   `sumo` on the same files;
//! - [`rl_steps`]: single-state inference and batch-64 training steps of the networks;
//! - [`deploy_latency`]: decisions of the deployment path on recorded frames.

use crate::simulate::{run_fixed, temp_dir, testbed_scenario};
use crate::{Error, Result};
use std::path::Path;
use std::time::Instant;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::demand::DemandConfig;

/// The testbed at `flow` veh/h for one hour, seed 1 (what every simulator bench runs).
fn hour(flow: f64) -> Result<Scenario> {
    let cfg = DemandConfig {
        flow_veh_h: flow,
        ..Default::default()
    };
    testbed_scenario(&cfg, 1)
}

/// Wall times of repeated runs and the vehicle-steps of one.
#[derive(Debug, Clone, PartialEq)]
pub struct Walls {
    /// The flow simulated (veh/h).
    pub flow_veh_h: f64,
    /// Seconds per run, sorted.
    pub walls_s: Vec<f64>,
    /// Vehicle-steps of a run.
    pub vehicle_steps: u64,
}

impl Walls {
    /// The median wall time (s).
    pub fn median_s(&self) -> f64 {
        self.walls_s[self.walls_s.len() / 2]
    }
}

/// The native simulator: `runs` (at least 1) simulated hours at `flow`, fixed time;
/// `progress` hears each run's wall time.
pub fn native_sim(flow: f64, runs: usize, progress: &mut dyn FnMut(usize, f64)) -> Result<Walls> {
    let sc = hour(flow)?;
    let mut walls_s = Vec::new();
    let mut vehicle_steps = 0;
    for k in 0..runs.max(1) {
        let s = run_fixed(&mut vclight_sim::NativeBackend::default(), &sc, 3600.0)?;
        progress(k, s.wall_s);
        walls_s.push(s.wall_s);
        vehicle_steps = s.vehicle_steps;
    }
    walls_s.sort_by(f64::total_cmp);
    Ok(Walls {
        flow_veh_h: flow,
        walls_s,
        vehicle_steps,
    })
}

/// Bare `sumo` on the testbed's export of the same hour: its version and wall time (s).
pub fn bare_sumo_testbed(flow: f64) -> Result<(String, f64)> {
    let tools = vclight_sumo::locate::SumoTools::find().map_err(Error::other)?;
    let dir = temp_dir("vclight-bench");
    let sc = hour(flow)?;
    let opts = vclight_sumo::export::RunOptions {
        end_s: 3600.0,
        seed: 1,
        tripinfo: false,
        edgedata: false,
    };
    let ex = vclight_sumo::export::export_scenario(&tools, &sc.testbed, &sc.trips, &opts, &dir)
        .map_err(Error::other)?;
    let t = Instant::now();
    let run = vclight_sumo::export::run_sumo(&tools, &ex).map_err(Error::other);
    let wall = t.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&dir);
    run?;
    Ok((tools.version().map_err(Error::other)?, wall))
}

/// The SUMO backend beside bare SUMO.
#[derive(Debug, Clone, PartialEq)]
pub struct SumoBench {
    /// SUMO's version.
    pub version: String,
    /// The backend (load + export + run, full state each step).
    pub backend: Walls,
    /// Bare `sumo` on the backend's own files, as many runs (s, sorted).
    pub bare_s: Vec<f64>,
}

/// The SUMO backend over TraCI, fixed time, full state every step, `runs` (1–3) hours
/// at `flow`, then bare `sumo` as often on the same files.
pub fn sumo_backend(
    flow: f64,
    runs: usize,
    progress: &mut dyn FnMut(usize, f64, u64),
) -> Result<SumoBench> {
    let sc = hour(flow)?;
    let tools = vclight_sumo::locate::SumoTools::find().map_err(Error::other)?;
    let mut backend =
        vclight_sumo::SumoBackend::with_tools(vclight_sumo::SumoConfig::default(), tools.clone());
    let mut walls_s = Vec::new();
    let mut vehicle_steps = 0;
    for k in 0..runs.clamp(1, 3) {
        let t = Instant::now();
        let s = run_fixed(&mut backend, &sc, 3600.0)?;
        let w = t.elapsed().as_secs_f64();
        progress(k, w, s.vehicle_steps);
        walls_s.push(w);
        vehicle_steps = s.vehicle_steps;
    }
    let dir = backend
        .run_dir()
        .cloned()
        .expect("a run folder after a run");
    drop(backend);
    let mut bare_s = Vec::new();
    for _ in 0..walls_s.len() {
        let t = Instant::now();
        let out = std::process::Command::new(tools.tool("sumo"))
            .args(["-c", "run.sumocfg", "--end", "3600"])
            .args(["--no-step-log", "true"])
            .current_dir(&dir)
            .output()?;
        if !out.status.success() {
            return Err(Error::Other(format!(
                "bare sumo failed: {}",
                String::from_utf8_lossy(&out.stderr)
            )));
        }
        bare_s.push(t.elapsed().as_secs_f64());
    }
    walls_s.sort_by(f64::total_cmp);
    bare_s.sort_by(f64::total_cmp);
    Ok(SumoBench {
        version: tools.version().map_err(Error::other)?,
        backend: Walls {
            flow_veh_h: flow,
            walls_s,
            vehicle_steps,
        },
        bare_s,
    })
}

/// The native simulator on a SUMO scenario beside bare `sumo` on the same files.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioBench {
    /// The scenario file.
    pub scenario: String,
    /// Its window (s).
    pub window_s: (f64, f64),
    /// Vehicles scheduled.
    pub vehicles: usize,
    /// Native runs (the programs at every light), seconds sorted.
    pub native_s: Vec<f64>,
    /// Vehicle-steps of a native run.
    pub vehicle_steps: u64,
    /// SUMO's version and its bare runs (s, sorted), when asked for.
    pub bare_sumo: Option<(String, Vec<f64>)>,
    /// Peak resident memory of this process after the native runs (MiB; Linux).
    pub peak_rss_mib: Option<f64>,
}

impl ScenarioBench {
    /// Native median (s).
    pub fn native_median_s(&self) -> f64 {
        self.native_s[self.native_s.len() / 2]
    }
    /// Bare SUMO's median (s).
    pub fn sumo_median_s(&self) -> Option<f64> {
        self.bare_sumo.as_ref().map(|(_, w)| w[w.len() / 2])
    }
}

/// Peak resident set of this process (MiB), from `/proc/self/status`.
fn peak_rss_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb: f64 = s
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()?;
    Some(kb / 1024.0)
}

/// `runs` native runs of a scenario's window with its programs (seed: the file's; the
/// simulator alone, no traffic-light views, as bare `sumo` computes none),
/// then, with `sumo`, as many runs of bare `sumo` on the files the SUMO backend would
/// write for it (no TraCI, tripinfo to `/dev/null`); `progress` hears each native run.
pub fn scenario_sim(
    path: &Path,
    runs: usize,
    sumo: bool,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<ScenarioBench> {
    use vclight_core::layout::{JunctionLayout, LayoutConfig};
    use vclight_core::netcontrol::{run, Control};
    let s = vclight_net::Scenario::load(path).map_err(|e| Error::Input(e.to_string()))?;
    let (begin, end) = s.window(None, None).map_err(Error::Input)?;
    let cfg = LayoutConfig::from_names(None, 300.0, false).map_err(Error::Input)?;
    let layouts = JunctionLayout::all(&s.net, &cfg, &Default::default())
        .map_err(|e| Error::Input(e.to_string()))?;
    let guard = vclight_core::guard::PhaseGuard::new(Default::default())?;
    let start = || {
        vclight_sim::NativeRun::start(
            &s,
            &layouts,
            (begin, end, 0.0),
            s.seed,
            vclight_sim::SimConfig::default(),
        )
        .map_err(Error::Input)
    };
    let mut native_s = Vec::new();
    let mut vehicle_steps = 0;
    for k in 0..runs.max(1) {
        let t = Instant::now();
        let mut sim = start()?.without_views();
        let controls = layouts.iter().map(|_| Control::Program).collect();
        // Vehicle-steps: Σ over steps of the vehicles inserted and not arrived (a few
        // integer operations a step, nothing beside the timed run).
        let (mut running, mut steps) = (0i64, 0u64);
        run(&mut sim, &s, &layouts, controls, &guard, end, |st| {
            running += st.departed as i64 - st.arrived as i64;
            steps += running.max(0) as u64;
        })
        .map_err(|e| Error::Other(e.to_string()))?;
        let _ = sim.finish();
        let w = t.elapsed().as_secs_f64();
        vehicle_steps = steps;
        progress(k, w);
        native_s.push(w);
    }
    native_s.sort_by(f64::total_cmp);
    let peak_rss_mib = peak_rss_mib();
    let bare_sumo = if sumo {
        let tools = vclight_sumo::locate::SumoTools::find().map_err(Error::other)?;
        let dir = temp_dir("vclight-bench-scenario");
        let files =
            vclight_sumo::scenario::write_run(&s, &dir, begin, end).map_err(Error::other)?;
        let mut walls = Vec::new();
        for _ in 0..native_s.len().min(3) {
            let t = Instant::now();
            let out = std::process::Command::new(tools.tool("sumo"))
                .arg("-c")
                .arg(&files.config)
                .args(["--no-step-log", "true", "--tripinfo-output", "/dev/null"])
                .current_dir(&dir)
                .output()?;
            if !out.status.success() {
                let _ = std::fs::remove_dir_all(&dir);
                return Err(Error::Other(format!(
                    "bare sumo failed: {}",
                    String::from_utf8_lossy(&out.stderr)
                )));
            }
            walls.push(t.elapsed().as_secs_f64());
        }
        let _ = std::fs::remove_dir_all(&dir);
        walls.sort_by(f64::total_cmp);
        Some((tools.version().map_err(Error::other)?, walls))
    } else {
        None
    };
    Ok(ScenarioBench {
        scenario: path.display().to_string(),
        window_s: (begin, end),
        vehicles: s.vehicles.len(),
        native_s,
        vehicle_steps,
        bare_sumo,
        peak_rss_mib,
    })
}

impl std::fmt::Display for ScenarioBench {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (b, e) = self.window_s;
        let hours = (e - b) / 3600.0;
        let med = self.native_median_s();
        write!(
            f,
            "{}: {} vehicles over {:.0} s (programs); native median {:.1} ms over {} runs ({:.1} ms per simulated hour, {} vehicle-steps)",
            self.scenario,
            self.vehicles,
            e - b,
            med * 1e3,
            self.native_s.len(),
            med * 1e3 / hours,
            self.vehicle_steps
        )?;
        if let Some(m) = self.peak_rss_mib {
            write!(f, "; peak RSS {m:.0} MiB")?;
        }
        if let (Some((v, _)), Some(s)) = (&self.bare_sumo, self.sumo_median_s()) {
            write!(
                f,
                "\n  bare sumo ({v}): {:.0} ms: native is {:.0}x faster",
                s * 1e3,
                s / med
            )?;
        }
        Ok(())
    }
}

/// The median of `iters` timed calls of `f` (ms), after 3 untimed ones.
fn median_ms(mut f: impl FnMut() -> Result<()>, iters: usize) -> Result<f64> {
    for _ in 0..3 {
        f()?;
    }
    let mut ts = Vec::with_capacity(iters);
    for _ in 0..iters {
        let t = Instant::now();
        f()?;
        ts.push(t.elapsed().as_secs_f64() * 1e3);
    }
    ts.sort_by(f64::total_cmp);
    Ok(ts[ts.len() / 2])
}

/// The networks' speed at the reference script's shapes (medians, ms).
#[derive(Debug, Clone, PartialEq)]
pub struct RlBench {
    /// One state through the candle actor (softmax) and critic.
    pub infer_b1_ms: f64,
    /// One state through the frozen actor, as deployed.
    pub infer_b1_frozen_ms: f64,
    /// A batch-64 PPO step: actor + critic forward, backward, Adam.
    pub ppo_train_b64_ms: f64,
    /// A batch-64 DQN step: online forward + backward, target forward, Adam.
    pub dqn_train_b64_ms: f64,
    /// The phase-scoring design (`vclight_rl::scoring`) at the same 12 rows and 8
    /// actions, with the phase features and the incidence: one state through its frozen
    /// actor, and a batch-64 PPO step.
    pub scoring_infer_b1_frozen_ms: f64,
    /// See `scoring_infer_b1_frozen_ms`.
    pub scoring_ppo_train_b64_ms: f64,
    /// `RAYON_NUM_THREADS` as set (or `default`).
    pub threads: String,
}

/// Deterministic inputs in `[0, 1]` (or `[-1, 1]` for `signed`).
fn wave(n: usize, step: f32, signed: bool) -> Vec<f32> {
    (0..n)
        .map(|i| {
            let x = ((i as f32) * step).sin();
            if signed {
                x
            } else {
                x.abs()
            }
        })
        .collect()
}

/// Single-state inference and one batch-64 training step of PPO's actor+critic and of
/// the DQN, at the testbed's 12×10 state; `runs` scales the repetitions.
pub fn rl_steps(runs: usize) -> Result<RlBench> {
    use candle_core::{Device, Tensor};
    use vclight_rl::dqn::{DqnAgent, DqnConfig};
    use vclight_rl::ppo::{PpoAgent, PpoConfig};
    let iters = runs.max(5) * 10;
    let d = Device::Cpu;
    let mut ppo = PpoAgent::new(PpoConfig::default(), 12, 10, 1)?;
    let one = wave(360, 0.3, false);
    let infer_b1_ms = median_ms(|| Ok(ppo.policy(&one).map(drop)?), iters * 10)?;
    let frozen =
        vclight_rl::checkpoint::Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 1)?)
            .freeze()?;
    let infer_b1_frozen_ms = median_ms(|| Ok(frozen.greedy(&one).map(drop)?), iters * 10)?;
    let x = Tensor::from_vec(wave(64 * 360, 0.17, false), (64, 3, 12, 10), &d)?;
    let acts = Tensor::from_vec((0..64u32).map(|i| i % 8).collect::<Vec<_>>(), 64, &d)?;
    let olp = Tensor::full(-(8f32.ln()), 64, &d)?;
    let adv = Tensor::from_vec(wave(64, 0.9, true), 64, &d)?;
    let ret = Tensor::from_vec((0..64).map(|i| ((i as f32) * 0.5).cos()).collect(), 64, &d)?;
    let ppo_train_b64_ms = median_ms(
        || {
            Ok(ppo
                .train_minibatch(&x, (&acts, None), &olp, &adv, &ret)
                .map(drop)?)
        },
        iters,
    )?;
    let cfg = DqnConfig {
        dropout: 0.0,
        ..Default::default()
    };
    let mut dqn = DqnAgent::new(cfg, 12, 10, 1)?;
    let r = Tensor::from_vec(wave(64, 0.7, true), 64, &d)?;
    let done = Tensor::zeros(64, candle_core::DType::F32, &d)?;
    let dqn_train_b64_ms = median_ms(
        || Ok(dqn.train_batch(&x, &acts, &r, &x, &done, None).map(drop)?),
        iters,
    )?;
    // The phase-scoring design: state, 17 phase features, 8 × 12 incidence (each
    // action serving rows 0–1 + its index, wrapped).
    let per = 360 + 17 + 96;
    let mut ps_one = wave(360, 0.3, false);
    ps_one.extend(wave(17, 0.5, false));
    ps_one.extend((0..96).map(|i| f32::from(u8::from((i % 12 + 12 - i / 12) % 12 < 2))));
    let scoring = PpoConfig {
        design: vclight_rl::ppo::Design::PhaseScoring,
        ..PpoConfig::default()
    };
    let mut ps = PpoAgent::with_actions(scoring, 12, 10, 113, 8, 1)?;
    let ps_frozen = vclight_rl::checkpoint::Agent::Ppo(ps.clone()).freeze()?;
    let scoring_infer_b1_frozen_ms =
        median_ms(|| Ok(ps_frozen.greedy(&ps_one).map(drop)?), iters * 10)?;
    let ps_x: Vec<f32> = (0..64).flat_map(|_| ps_one.iter().copied()).collect();
    let ps_x = Tensor::from_vec(ps_x, (64, per), &d)?;
    let scoring_ppo_train_b64_ms = median_ms(
        || {
            Ok(ps
                .train_minibatch(&ps_x, (&acts, None), &olp, &adv, &ret)
                .map(drop)?)
        },
        iters,
    )?;
    Ok(RlBench {
        scoring_infer_b1_frozen_ms,
        scoring_ppo_train_b64_ms,
        threads: std::env::var("RAYON_NUM_THREADS").unwrap_or_else(|_| "default".into()),
        infer_b1_ms,
        infer_b1_frozen_ms,
        ppo_train_b64_ms,
        dqn_train_b64_ms,
    })
}

/// Decision latencies of the deployment path.
#[derive(Debug, Clone, PartialEq)]
pub struct DeployBench {
    /// Microseconds per decision (frame JSON parse + validation + state + forward +
    /// guard + answer JSON), sorted.
    pub latencies_us: Vec<f64>,
    /// Detected vehicles per frame, on average.
    pub vehicles_per_frame: usize,
}

impl DeployBench {
    /// The `q` quantile (0–1) of the latencies (µs).
    pub fn quantile_us(&self, q: f64) -> f64 {
        let l = &self.latencies_us;
        l[((l.len() as f64 - 1.0) * q) as usize]
    }
}

/// In-process decision latency over frames taken from a native simulation at
/// 2000 veh/h, with the model in `model` (default: a freshly initialised VCL-PPO,
/// trained for one minute). With `frames_out`, up to 201 of the frames are also
/// written there as JSON lines, with the intersection `@ID@` and the time `12345.0`
/// as placeholders for a load generator to fill in (`scripts/loadtest` does).
pub fn deploy_latency(model: Option<&Path>, frames_out: Option<&Path>) -> Result<DeployBench> {
    let tmp = temp_dir("vclight-bench-model");
    let dir = match model {
        Some(d) => d.to_path_buf(),
        None => {
            let cfg = vclight_train::TrainConfig {
                episodes: 1,
                envs: 1,
                env: vclight_core::env::EnvConfig {
                    horizon_s: 60.0,
                    ..Default::default()
                },
                ..Default::default()
            };
            vclight_train::Trainer::new(&cfg, &tmp).run(
                &|_| Ok(vclight_sim::NativeBackend::default()),
                &mut vclight_train::Quiet,
            )?;
            tmp.clone()
        }
    };
    let deploy = vclight_deploy::DeployConfig::default();
    let mut d = vclight_deploy::Decider::load(&dir, deploy).map_err(Error::other)?;
    let cfg = DemandConfig {
        flow_veh_h: 2000.0,
        duration_s: 1800.0,
        ..Default::default()
    };
    let sc = testbed_scenario(&cfg, 3)?;
    let mut b = vclight_sim::NativeBackend::default();
    b.load(&sc)?;
    let mut frames = Vec::new();
    for k in 0..1800 {
        let o = b.step()?;
        if k % 3 == 0 && k > 300 {
            // A new intersection id per frame: every frame is a full model decision.
            let f = vclight_deploy::Frame::from_observation(o, &format!("b{k}"), k as f64, 350.0);
            frames.push(serde_json::to_string(&f)?);
        }
    }
    if let Some(path) = frames_out {
        let mut text = String::new();
        for f in frames.iter().take(201) {
            let mut frame: vclight_deploy::Frame = serde_json::from_str(f)?;
            frame.intersection = "@ID@".into();
            frame.time_s = 12345.0;
            text.push_str(&serde_json::to_string(&frame)?);
            text.push('\n');
        }
        vclight_core::fsio::write_atomic(path, text.as_bytes())?;
    }
    let mut lat = Vec::with_capacity(frames.len() * 4);
    for pass in 0..4 {
        for f in &frames {
            // A fresh intersection each time, so that every answer is a model decision.
            let f = f.replacen(
                "\"intersection\":\"b",
                &format!("\"intersection\":\"p{pass}b"),
                1,
            );
            let t = Instant::now();
            let frame: vclight_deploy::Frame = serde_json::from_str(&f)?;
            let out = d.decide(&frame).map_err(Error::other)?;
            if out.mode != "model" {
                return Err(Error::Other("bench frames must be model decisions".into()));
            }
            std::hint::black_box(serde_json::to_string(&out)?);
            lat.push(t.elapsed().as_secs_f64() * 1e6);
        }
    }
    if model.is_none() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    lat.sort_by(f64::total_cmp);
    let vehicles: usize = frames.iter().map(|f| f.matches("distance_m").count()).sum();
    Ok(DeployBench {
        latencies_us: lat,
        vehicles_per_frame: vehicles / frames.len().max(1),
    })
}

/// The report `vclight bench sim` prints.
impl std::fmt::Display for Walls {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let med = self.median_s();
        let flow = self.flow_veh_h;
        writeln!(
            f,
            "native: one simulated hour at {flow} veh/h (fixed time, seed 1)"
        )?;
        let (n, min) = (self.walls_s.len(), self.walls_s[0] * 1e3);
        writeln!(
            f,
            "  median wall {:.1} ms over {n} runs (min {min:.1} ms)",
            med * 1e3
        )?;
        let steps = self.vehicle_steps;
        let rate = steps as f64 / med / 1e6;
        write!(
            f,
            "  {:.0} simulated s per wall s, {rate:.2} M vehicle-updates/s ({steps} vehicle-steps)",
            3600.0 / med
        )
    }
}

/// The report `vclight bench sumo` prints.
impl std::fmt::Display for SumoBench {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (w, b) = (self.backend.median_s(), self.bare_s[self.bare_s.len() / 2]);
        let flow = self.backend.flow_veh_h;
        writeln!(
            f,
            "SUMO backend ({}), one hour at {flow} veh/h, fixed time, full state each step:",
            self.version
        )?;
        writeln!(
            f,
            "  backend (load + export + run): {w:.2} s = {:.0} steps/s",
            3600.0 / w
        )?;
        writeln!(
            f,
            "  bare sumo on the same files:   {b:.2} s = {:.0} steps/s",
            3600.0 / b
        )?;
        write!(f, "  backend / bare time: {:.2}", w / b)
    }
}

/// The report `vclight bench rl` prints.
impl std::fmt::Display for RlBench {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "candle 0.11 CPU, RAYON_NUM_THREADS={}", self.threads)?;
        writeln!(
            f,
            "  infer_b1 (actor softmax + critic): {:.3} ms",
            self.infer_b1_ms
        )?;
        writeln!(
            f,
            "  infer_b1_frozen (actor softmax, vclight_rl::infer, as deployed): {:.3} ms",
            self.infer_b1_frozen_ms
        )?;
        writeln!(
            f,
            "  ppo_train_b64 (actor+critic fwd+bwd+Adam): {:.2} ms",
            self.ppo_train_b64_ms
        )?;
        writeln!(
            f,
            "  dqn_train_b64 (online fwd+bwd, target fwd, Adam): {:.2} ms",
            self.dqn_train_b64_ms
        )?;
        writeln!(
            f,
            "  phase-scoring design (12 rows, 8 actions, phase features + incidence):"
        )?;
        writeln!(
            f,
            "    infer_b1_frozen: {:.3} ms",
            self.scoring_infer_b1_frozen_ms
        )?;
        write!(
            f,
            "    ppo_train_b64: {:.2} ms",
            self.scoring_ppo_train_b64_ms
        )
    }
}

/// The report `vclight bench deploy` prints.
impl std::fmt::Display for DeployBench {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.latencies_us.len();
        writeln!(
            f,
            "decision latency in-process ({n} decisions, {} vehicles per frame on average):",
            self.vehicles_per_frame
        )?;
        write!(
            f,
            "  p50 {:.0} µs  p99 {:.0} µs  max {:.0} µs  ({:.0} decisions/s on one thread)",
            self.quantile_us(0.5),
            self.quantile_us(0.99),
            self.quantile_us(1.0),
            1e6 / (self.latencies_us.iter().sum::<f64>() / n as f64)
        )
    }
}
