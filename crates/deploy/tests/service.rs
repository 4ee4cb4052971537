//! The deployment path end to end: frames from a simulator state, the HTTP service on
//! its router, arbitrary frames, and partitions per range.

use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use rand::{Rng, SeedableRng};
use std::sync::Arc;
use tower::ServiceExt;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::env::{Env, EnvConfig};
use vclight_core::junction::{controlled_lane, Phase};
use vclight_core::partition::{Partition, PartitionSpec};
use vclight_core::state::Normaliser;
use vclight_core::testbed::Testbed;
use vclight_deploy::{Decider, DeployConfig, Frame};
use vclight_rl::checkpoint::{self, Agent, Meta, RngState, FORMAT};
use vclight_rl::ppo::{PpoAgent, PpoConfig};

pub(crate) fn model(dir: &std::path::Path) -> (Agent, Meta) {
    let agent = Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 17).unwrap());
    let meta = Meta {
        format: FORMAT,
        algo: agent.algo(),
        partition: PartitionSpec::default(),
        range_m: 500.0,
        range_interval_m: None,
        phase_obs: false,
        exit_obs: false,
        layout: None,
        layouts: Vec::new(),
        green_s: 15.0,
        lanes: 12,
        cells: 10,
        normaliser: Normaliser {
            maxima: [4.0, 16.0, 1.1],
            frozen: false,
            clip: true,
        },
        episode: 1,
        rngs: vec![RngState::of(&rand_chacha::ChaCha8Rng::seed_from_u64(1))],
        optimizer_steps: 0,
        ppo: Some(PpoConfig::default()),
        dqn: None,
        replay: None,
        config: serde_json::Value::Null,
        summary: serde_json::Value::Null,
    };
    checkpoint::save(&dir.join("checkpoint"), &agent, &meta).unwrap();
    (agent, meta)
}

pub(crate) fn frame_json(
    env_obs: &vclight_core::backend::Observation,
    id: &str,
    t: f64,
    range: f64,
) -> serde_json::Value {
    let lanes: Vec<serde_json::Value> = (0..12)
        .map(|row| {
            let l = controlled_lane(row);
            let (movement, index) = match l.sumo_index {
                3 => ("left", 0),
                2 => ("through", 0),
                _ => ("through", 1),
            };
            let vehicles: Vec<serde_json::Value> = env_obs.incoming[l.index()]
                .iter()
                .filter(|v| v.distance_m < range)
                .map(|v| serde_json::json!({"distance_m": v.distance_m, "speed_mps": v.speed_mps, "length_m": v.length_m}))
                .collect();
            serde_json::json!({"approach": l.approach.name(), "movement": movement, "index": index, "vehicles": vehicles})
        })
        .collect();
    serde_json::json!({"intersection": id, "time_s": t, "detection_range_m": range, "lanes": lanes})
}

pub(crate) async fn post(app: &axum::Router, body: String) -> (StatusCode, serde_json::Value) {
    let req = Request::post("/v1/decide")
        .header("content-type", "application/json")
        .body(Body::from(body))
        .unwrap();
    let res = app.clone().oneshot(req).await.unwrap();
    let status = res.status();
    let bytes = res.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        serde_json::from_slice(&bytes).unwrap_or(serde_json::Value::Null),
    )
}

/// A frame built from a native-simulator state gets, through the HTTP service, the
/// same phase as the policy inside the environment for that state.
#[tokio::test]
async fn service_matches_policy_in_environment() {
    let tmp = tempfile::tempdir().unwrap();
    let (agent, meta) = model(tmp.path());
    let d = Decider::load(tmp.path(), DeployConfig::default()).unwrap();
    let (app, _) = vclight_deploy::service::router(d);
    let tb = Arc::new(Testbed::paper());
    let dem = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: 1800.0,
            duration_s: 900.0,
            ..Default::default()
        },
        3,
    )
    .unwrap();
    let sc = Scenario {
        testbed: tb,
        trips: Arc::new(dem.trips),
        seed: 3,
    };
    let mut env = Env::new(
        vclight_sim::NativeBackend::default(),
        EnvConfig {
            horizon_s: 900.0,
            ..Default::default()
        },
    )
    .unwrap();
    env.reset(&sc).unwrap();
    let mut norm = meta.normaliser.clone();
    norm.frozen = true;
    let mut checked = 0;
    for k in 0..30 {
        let state = env.state();
        let mut x = vec![0.0f32; state.data.len()];
        norm.normalise_slice(&state.data, &mut x);
        let want = agent.greedy(&x).unwrap()[0].0;
        // A fresh intersection id each time: the decision is the model's, not a hold.
        let f = frame_json(
            env.backend().observation(),
            &format!("n9-{k}"),
            env.time_s(),
            500.0,
        );
        let (status, out) = post(&app, f.to_string()).await;
        assert_eq!(status, StatusCode::OK, "{out}");
        assert_eq!(out["phase"].as_u64().unwrap() as u32, want, "step {k}");
        assert_eq!(out["mode"], "model");
        checked += 1;
        env.step(Phase::new(k % 8).unwrap()).unwrap();
        if env.done() {
            break;
        }
    }
    assert!(checked >= 20);
}

/// Arbitrary frames (random JSON values, truncations, wrong types, huge numbers,
/// missing and duplicated lanes): never a panic, never a 5xx.
#[tokio::test]
async fn arbitrary_frames_never_crash_or_5xx() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let (app, _) = vclight_deploy::service::router(
        Decider::load(tmp.path(), DeployConfig::default()).unwrap(),
    );
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(99);
    let base = {
        let mut o = vclight_core::backend::Observation::empty();
        o.incoming[1].push(vclight_core::backend::VehicleObs {
            id: 0,
            distance_m: 10.0,
            speed_mps: 2.0,
            length_m: 5.0,
            waiting_s: 0.0,
            fuel_ml: 0.0,
        });
        frame_json(&o, "fz", 0.0, 400.0)
    };
    let junk = [
        serde_json::json!(null),
        serde_json::json!(-1e308),
        serde_json::json!(f64::MAX),
        serde_json::json!("N"),
        serde_json::json!([]),
        serde_json::json!({}),
        serde_json::json!(-3),
        serde_json::json!(1e9),
        serde_json::json!(true),
    ];
    let mut statuses = std::collections::BTreeMap::new();
    for i in 0..400 {
        let mut f = base.clone();
        let n = rng.random_range(1..4);
        for _ in 0..n {
            let j = junk[rng.random_range(0..junk.len())].clone();
            match rng.random_range(0..7) {
                0 => f["time_s"] = j,
                1 => f["detection_range_m"] = j,
                2 => {
                    let k = rng.random_range(0..f["lanes"].as_array().unwrap().len().max(1));
                    if let Some(l) = f["lanes"].get_mut(k) {
                        l["vehicles"] = serde_json::json!([{"distance_m": j.clone(), "speed_mps": 1.0, "length_m": 5.0}]);
                    }
                }
                3 => {
                    let k = rng.random_range(0..f["lanes"].as_array().unwrap().len().max(1));
                    if let Some(l) = f["lanes"].get_mut(k) {
                        l["approach"] = j;
                    }
                }
                4 => {
                    let lanes = f["lanes"].as_array_mut().unwrap();
                    if !lanes.is_empty() {
                        let k = rng.random_range(0..lanes.len());
                        let dup = lanes[k].clone();
                        if rng.random_bool(0.5) {
                            lanes.remove(k);
                        } else {
                            lanes.push(dup);
                        }
                    }
                }
                5 => {
                    let k = rng.random_range(0..f["lanes"].as_array().unwrap().len().max(1));
                    if let Some(l) = f["lanes"].get_mut(k) {
                        l["detection_range_m"] = j;
                    }
                }
                _ => f["intersection"] = j,
            }
        }
        let mut body = f.to_string();
        if i % 17 == 0 {
            body.truncate(rng.random_range(0..body.len()));
        }
        let (status, out) = post(&app, body).await;
        assert!(!status.is_server_error(), "{status}: {out}");
        if status != StatusCode::OK {
            assert!(
                out["error"].is_string() && out["field"].is_string(),
                "{out}"
            );
        }
        *statuses.entry(status.as_u16()).or_insert(0) += 1;
    }
    assert!(
        statuses.contains_key(&400) && statuses.contains_key(&200),
        "{statuses:?}"
    );
    // Over the size limit: 413 with a JSON error.
    let mut big = base.clone();
    big["pad"] = serde_json::json!("x".repeat(vclight_deploy::service::BODY_LIMIT + 10));
    let (status, out) = post(&app, big.to_string()).await;
    assert_eq!(status, StatusCode::PAYLOAD_TOO_LARGE, "{out}");
    // Health and model still answer.
    let res = app
        .clone()
        .oneshot(Request::get("/v1/health").body(Body::empty()).unwrap())
        .await
        .unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    let res = app
        .clone()
        .oneshot(Request::get("/v1/model").body(Body::empty()).unwrap())
        .await
        .unwrap();
    assert_eq!(res.status(), StatusCode::OK);
}

/// A frame at 300 m and one at 500 m get the partitions SPEC §2 gives for those ranges.
#[test]
fn partitions_follow_the_frame_range() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let mut d = Decider::load(tmp.path(), DeployConfig::default()).unwrap();
    let o = vclight_core::backend::Observation::empty();
    for range in [300.0, 500.0] {
        let f: Frame = serde_json::from_value(frame_json(&o, "p", 0.0, range)).unwrap();
        let (_, parts) = d.parse(&f).unwrap();
        let want = Partition::vcl(range, 10, 7.0).unwrap();
        assert!(parts.iter().all(|p| p.bounds() == want.bounds()));
    }
    // Per-lane override, and a range below the model's feasible minimum names the field.
    let mut v = frame_json(&o, "p", 0.0, 500.0);
    v["lanes"][4]["detection_range_m"] = serde_json::json!(150.0);
    let f: Frame = serde_json::from_value(v.clone()).unwrap();
    let (_, parts) = d.parse(&f).unwrap();
    assert_eq!(
        parts[4].bounds(),
        Partition::vcl(150.0, 10, 7.0).unwrap().bounds()
    );
    v["lanes"][4]["detection_range_m"] = serde_json::json!(100.0);
    let f: Frame = serde_json::from_value(v).unwrap();
    let e = d.decide(&f).unwrap_err().to_string();
    assert!(
        e.contains("lanes[4].detection_range_m") && e.contains("143.55"),
        "{e}"
    );
}

/// Holding a running green, and the watchdog fallback.
#[test]
fn hold_and_watchdog_fallback() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let mut d = Decider::load(
        tmp.path(),
        DeployConfig {
            watchdog_s: 30.0,
            ..Default::default()
        },
    )
    .unwrap();
    let o = vclight_core::backend::Observation::empty();
    let at = |t: f64| -> Frame { serde_json::from_value(frame_json(&o, "w", t, 500.0)).unwrap() };
    let first = d.decide(&at(0.0)).unwrap();
    assert_eq!(first.mode, "model");
    let hold = d.decide(&at(6.0)).unwrap();
    assert_eq!(hold.mode, "hold");
    assert_eq!(hold.phase, first.phase);
    assert!((hold.remaining_s.unwrap() - 9.0).abs() < 1e-9);
    let fb = d.decide(&at(100.0)).unwrap();
    assert_eq!(fb.mode, "fallback");
    let back = d.decide(&at(200.0)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.mode, "fallback", "a second gap is a second fallback");
    let resumed = d.decide(&at(200.0 + 3.0 + 25.0 + 1.0)).unwrap();
    assert_eq!(resumed.mode, "model");
    // A clock that went back is a restart, not a lock: fixed time, then the model.
    let reset = d.decide(&at(10.0)).unwrap();
    assert_eq!(reset.mode, "fallback");
    let end: f64 = reset.signal.iter().map(|i| i.duration_s).sum();
    assert_eq!(d.decide(&at(10.0 + end)).unwrap().mode, "model");
}

#[path = "service/safety.rs"]
mod safety;

/// A model with the phase features decides the same in deployment as in evaluation:
/// the decider, fed a frame at every decision point, computes the same 17 features from
/// its own record of the answers as the environment does from the signal it ran, so
/// the two paths run the same phase after every one of 60 decisions, the guard's
/// maximum green included (on a random network whose side-input weights are scaled up
/// so that its choices follow the features: several phases run, and with the features
/// zeroed some choices differ).
#[test]
fn phase_features_are_the_same_in_deployment_and_evaluation() {
    use vclight_core::controllers::Controller;
    let tmp = tempfile::tempdir().unwrap();
    let (_, mut meta) = model(tmp.path());
    meta.phase_obs = true;
    let a = PpoAgent::with_extra(PpoConfig::default(), 12, 10, 17, 23).unwrap();
    // Make the 17 side inputs dominate the actor's first layer, so choices follow them.
    let l1 = a.params.get("actor.l1.weight").unwrap();
    let mut w: Vec<Vec<f32>> = l1.as_tensor().to_vec2().unwrap();
    for row in &mut w {
        for x in &mut row[576..] {
            *x *= 200.0;
        }
    }
    l1.set(&candle_core::Tensor::new(w, &candle_core::Device::Cpu).unwrap())
        .unwrap();
    let agent = Agent::Ppo(a);
    checkpoint::save(&tmp.path().join("checkpoint"), &agent, &meta).unwrap();
    let cfg = DeployConfig::default();
    let mut d = Decider::load(tmp.path(), cfg).unwrap();
    let mut c = vclight_rl::policy::ModelController::load("m", tmp.path()).unwrap();
    let tb = Arc::new(Testbed::paper());
    let dem = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: 1500.0,
            duration_s: 2400.0,
            ..Default::default()
        },
        4,
    )
    .unwrap();
    let sc = Scenario {
        testbed: tb,
        trips: Arc::new(dem.trips),
        seed: 4,
    };
    let env_cfg = EnvConfig {
        horizon_s: 2400.0,
        guard: cfg.guard,
        ..Default::default()
    };
    let mut env = Env::new(vclight_sim::NativeBackend::default(), env_cfg).unwrap();
    env.reset(&sc).unwrap();
    let (mut phases, mut moved) = (std::collections::BTreeSet::new(), 0);
    for k in 0..60 {
        let view = env.exact_view();
        let want = c.try_decide(&view).unwrap();
        let f = frame_json(env.backend().observation(), "n9", env.time_s(), 500.0);
        let out = d.decide(&serde_json::from_value(f).unwrap()).unwrap();
        assert_eq!(out.mode, "model", "step {k}");
        // The same state without the features: does the choice depend on them?
        let zeroed = vclight_core::env::ControllerView {
            running: None,
            since_served_s: [0.0; 8],
            ..view
        };
        if c.try_decide(&zeroed).unwrap().phase != want.phase {
            moved += 1;
        }
        // Both through the guard (its maximum green may override the choice).
        let ran = env.step_for(want.phase, want.green_s).unwrap();
        assert_eq!(out.phase, ran.info.phase, "step {k}");
        phases.insert(out.phase);
    }
    assert!(phases.len() >= 3, "phases chosen: {phases:?}");
    assert!(moved > 0, "the features never changed a choice");
}
