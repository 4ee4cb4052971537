//! The core environment over the native backend.

use std::sync::Arc;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::controllers::{by_name, movement_flows, run_controller};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::env::{Env, EnvConfig};
use vclight_core::guard::{IntervalKind, PhaseGuard, Running};
use vclight_core::junction::Phase;
use vclight_core::signals::run_plan;
use vclight_core::testbed::Testbed;
use vclight_sim::NativeBackend;

fn scenario(flow: f64, seed: u64) -> Scenario {
    let tb = Arc::new(Testbed::paper());
    let d = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: flow,
            duration_s: 1200.0,
            ..Default::default()
        },
        seed,
    )
    .unwrap();
    Scenario {
        testbed: tb,
        trips: Arc::new(d.trips),
        seed,
    }
}

fn fingerprint(o: &vclight_core::backend::Observation) -> (f64, Vec<(u32, u64, u64)>) {
    (
        o.time_s,
        o.incoming
            .iter()
            .flatten()
            .map(|v| (v.id, v.distance_m.to_bits(), v.speed_mps.to_bits()))
            .collect(),
    )
}

/// The environment's `step` equals the guard's plans applied directly to a backend.
#[test]
fn scripted_actions_equal_direct_signals() {
    let sc = scenario(1500.0, 3);
    let actions = [0usize, 0, 2, 2, 2, 5, 1, 1, 7, 3, 4, 4, 6, 0, 2];
    let cfg = EnvConfig {
        horizon_s: 1200.0,
        ..Default::default()
    };
    let mut env = Env::new(NativeBackend::default(), cfg).unwrap();
    env.reset(&sc).unwrap();
    let mut direct = NativeBackend::default();
    direct.load(&sc).unwrap();
    let guard = PhaseGuard::new(cfg.guard).unwrap();
    let mut running: Option<Running> = None;
    for &a in &actions {
        let p = Phase::new(a).unwrap();
        let t = env.step(p).unwrap();
        let plan = guard.plan(running, p, cfg.green_s).unwrap();
        run_plan(&mut direct, &plan, f64::INFINITY, |_| {}).unwrap();
        running = Some(match running {
            Some(r) if r.phase == p => Running {
                phase: p,
                green_elapsed_s: r.green_elapsed_s + plan.green_s(),
            },
            _ => Running {
                phase: p,
                green_elapsed_s: plan.green_s(),
            },
        });
        assert_eq!(
            fingerprint(env.backend().observation()),
            fingerprint(direct.observation())
        );
        assert_eq!(t.info.switched, plan.switched);
        // 15 s green, plus 3 s yellow exactly when the phase changed.
        assert_eq!(t.info.duration_s, if plan.switched { 18.0 } else { 15.0 });
        assert_eq!(t.state.lanes, 12);
        assert_eq!(t.state.cells, 10);
        assert!(t.reward <= 0.2 && t.reward >= -0.8);
    }
    // The timeline shows a yellow exactly between different consecutive phases.
    let tl = env.timeline();
    let greens: Vec<_> = tl
        .iter()
        .filter(|e| e.kind == IntervalKind::Green)
        .collect();
    let yellows = tl.iter().filter(|e| e.kind == IntervalKind::Yellow).count();
    let changes = actions.windows(2).filter(|w| w[0] != w[1]).count();
    assert_eq!(yellows, changes);
    assert_eq!(
        greens.len(),
        changes + 1,
        "repeated phases merge into one green"
    );
    for w in tl.windows(2) {
        assert_eq!(w[0].end_s, w[1].start_s);
    }
}

#[test]
fn every_controller_runs_and_measures_after_warmup() {
    let sc = scenario(1200.0, 4);
    let flows = movement_flows(&sc.testbed, &sc.trips, 1200.0);
    for name in vclight_core::controllers::NAMES {
        let cfg = EnvConfig {
            horizon_s: 900.0,
            warmup_s: 300.0,
            ..Default::default()
        };
        let mut env = Env::new(NativeBackend::default(), cfg).unwrap();
        env.reset(&sc).unwrap();
        let mut c = by_name(name, Some(&flows)).unwrap();
        run_controller(&mut env, c.as_mut()).unwrap();
        assert!(env.time_s() >= 900.0);
        let m = env.metrics().metrics();
        assert!(m.throughput > 50.0, "{name}: {m:?}");
        assert!(
            m.cumulative_queue_veh_s >= 0.0 && m.mean_travel_time_s > 0.0,
            "{name}: {m:?}"
        );
    }
}

#[test]
fn bad_config_is_refused() {
    let cfg = EnvConfig {
        range_m: 100.0,
        ..Default::default()
    };
    let err = Env::new(NativeBackend::default(), cfg)
        .err()
        .expect("infeasible partition");
    assert!(err.to_string().contains("143.55"), "{err}");
    let cfg = EnvConfig {
        warmup_s: 5000.0,
        ..Default::default()
    };
    assert!(Env::new(NativeBackend::default(), cfg).is_err());
}

/// Sensor noise is drawn from a stream seeded by the run's seed: a rerun of the same
/// seed on the same environment sees the same noise (it used to continue one stream
/// seeded 0 across runs).
#[test]
fn sensor_noise_is_seeded_by_the_run() {
    let cfg = EnvConfig {
        horizon_s: 1200.0,
        sensor_noise: vclight_core::env::SensorNoise::parse("position=2,speed=0.5,miss=0.1")
            .unwrap(),
        ..Default::default()
    };
    let noisy_views = |env: &mut Env<NativeBackend>, sc: &Scenario| {
        env.reset(sc).unwrap();
        let mut views = Vec::new();
        for _ in 0..20 {
            env.step(Phase::new(0).unwrap()).unwrap();
            let v = env.view();
            views.push(
                v.lanes
                    .iter()
                    .flatten()
                    .map(|d| (d.distance_m.to_bits(), d.speed_mps.to_bits()))
                    .collect::<Vec<_>>(),
            );
        }
        views
    };
    let mut env = Env::new(NativeBackend::default(), cfg).unwrap();
    let a = noisy_views(&mut env, &scenario(1500.0, 3));
    let again = noisy_views(&mut env, &scenario(1500.0, 3));
    assert_eq!(a, again, "the same run must see the same noise");
    // Another run seed (another run of the grid) draws its own noise.
    let mut env2 = Env::new(NativeBackend::default(), cfg).unwrap();
    let b = noisy_views(&mut env2, &scenario(1500.0, 4));
    assert!(
        a.iter().map(Vec::len).sum::<usize>() > 0,
        "vehicles are seen"
    );
    assert_ne!(a, b);
}

/// A controller that cannot decide stops its run with an error naming it (a trained
/// model's failures used to be turned into "hold the running phase" and reported).
#[test]
fn a_failing_controller_stops_the_run() {
    struct Broken;
    impl vclight_core::controllers::Controller for Broken {
        fn name(&self) -> &str {
            "broken"
        }
        fn reset(&mut self) {}
        fn decide(
            &mut self,
            _: &vclight_core::env::ControllerView,
        ) -> vclight_core::controllers::Decision {
            unreachable!("runs use try_decide")
        }
        fn try_decide(
            &mut self,
            _: &vclight_core::env::ControllerView,
        ) -> Result<vclight_core::controllers::Decision, String> {
            Err("no network".into())
        }
    }
    let mut env = Env::new(NativeBackend::default(), EnvConfig::default()).unwrap();
    env.reset(&scenario(500.0, 1)).unwrap();
    let e = run_controller(&mut env, &mut Broken)
        .unwrap_err()
        .to_string();
    assert!(e.contains("broken") && e.contains("no network"), "{e}");
}

/// The maximum red on the testbed: an agent that only ever asks for phase 0 (5 s
/// steps) still has every movement a phase serves turned green within `max_red_s`
/// plus one step and a yellow; without the maximum it never leaves phase 0.
#[test]
fn maximum_red_serves_every_movement_whatever_is_asked() {
    use vclight_core::guard::GuardConfig;
    use vclight_core::junction::N_MOVEMENTS;
    let sc = scenario(1200.0, 5);
    for max_red in [None, Some(40.0)] {
        let cfg = EnvConfig {
            horizon_s: 600.0,
            green_s: 5.0,
            guard: GuardConfig {
                max_red_s: max_red,
                max_green_s: None,
                ..GuardConfig::comparison()
            },
            ..Default::default()
        };
        let mut env = Env::new(NativeBackend::default(), cfg).unwrap();
        env.reset(&sc).unwrap();
        // Per movement: when it was last green, and its longest red.
        let mut last_green = [0.0f64; N_MOVEMENTS];
        let mut longest = [0.0f64; N_MOVEMENTS];
        let mut phases = std::collections::BTreeSet::new();
        while !env.done() {
            let tr = env.step(Phase::new(0).unwrap()).unwrap();
            phases.insert(tr.info.phase);
            let p = Phase::new(tr.info.phase as usize).unwrap();
            for (k, s) in p.signals().iter().enumerate() {
                if s.is_green() {
                    last_green[k] = tr.info.time_s;
                } else {
                    longest[k] = longest[k].max(tr.info.time_s - last_green[k]);
                }
            }
        }
        match max_red {
            None => assert_eq!(phases.len(), 1, "no maximum red: phase 0 only"),
            Some(m) => {
                assert!(phases.len() > 1, "the maximum red forced other phases");
                // Every movement but phase 0's starves at about the same time; the guard
                // serves them in turn, each phase a yellow (3 s) and a minimum green
                // (5 s). Four phases cover the 12 movements, so a movement waits at most
                // one decision step (5 s) past m, three other phases (3 × 8 s), and its
                // own yellow and green step (measured at the step's end, 8 s).
                for (k, &l) in longest.iter().enumerate() {
                    assert!(l <= m + 5.0 + 24.0 + 8.0 + 1e-6, "movement {k} red {l} s");
                }
                // And it does bind: the worst red is well below what phase 0 alone gives.
                let worst = longest.iter().cloned().fold(0.0, f64::max);
                assert!(worst > m, "a movement reached the maximum red: {worst}");
            }
        }
    }
}

/// The testbed's reward by name (NETWORKS §4's terms, one implementation with the
/// networks'), each checked against the observation it is computed from: `queue` is
/// minus the halting vehicles on node 9's 16 incoming lanes, `diff-waiting` the fall
/// of their total waiting over the interval / 100 (from zero at the first), `paper` the
/// SPEC §5 reward of the step's inputs, and a weighted sum the sum of its terms.
#[test]
fn rewards_by_name_on_the_testbed() {
    use vclight_core::reward::reward;
    use vclight_core::rewards::RewardSpec;
    let sc = scenario(2000.0, 4);
    let run = |spec: &str| {
        let cfg = EnvConfig {
            horizon_s: 600.0,
            reward_spec: RewardSpec::parse(spec).unwrap(),
            ..Default::default()
        };
        let mut env = Env::new(NativeBackend::default(), cfg).unwrap();
        env.reset(&sc).unwrap();
        let mut out = Vec::new();
        for k in 0..12 {
            let t = env.step(Phase::new(k % 3).unwrap()).unwrap();
            let o = env.backend().observation();
            let halting: u32 = o.incoming_halting.iter().sum();
            let waiting: f64 = o.incoming.iter().flatten().map(|v| v.waiting_s).sum();
            let paper = reward(&t.info.reward_inputs, &cfg.reward);
            out.push((t.reward, halting as f64, waiting, paper));
        }
        out
    };
    let paper = run("paper");
    let queue = run("queue");
    let diff = run("diff-waiting");
    let sum = run("0.5*queue+2*paper");
    let mut before = 0.0;
    for k in 0..paper.len() {
        // The same run whatever the reward (the reward does not act on traffic).
        assert_eq!(paper[k].1, queue[k].1);
        assert_eq!(paper[k].0, paper[k].3, "paper = SPEC §5 of the inputs");
        assert_eq!(queue[k].0, -queue[k].1);
        assert!((diff[k].0 - (before - diff[k].2) / 100.0).abs() < 1e-9);
        before = diff[k].2;
        assert!((sum[k].0 - (-0.5 * queue[k].1 + 2.0 * paper[k].3)).abs() < 1e-9);
    }
    assert!(queue.iter().any(|q| q.1 > 0.0), "some queue at 2000 veh/h");
}

/// A detection range changed between episodes changes the state's partition and only
/// it: the cells stay 10, and a range the partition cannot cut is refused.
#[test]
fn the_range_can_change_between_episodes() {
    let sc = scenario(1500.0, 5);
    let mut env = Env::new(NativeBackend::default(), EnvConfig::default()).unwrap();
    env.set_range(150.0).unwrap();
    let s = env.reset(&sc).unwrap();
    assert_eq!((s.lanes, s.cells), (12, 10));
    assert_eq!(env.partition().range_m(), 150.0);
    assert_eq!(env.exact_view().range_m, 150.0);
    let e = env.set_range(20.0).unwrap_err().to_string();
    assert!(e.contains("infeasible VCL partition"), "{e}");
    assert_eq!(
        env.partition().range_m(),
        150.0,
        "a refused range changes nothing"
    );
}
