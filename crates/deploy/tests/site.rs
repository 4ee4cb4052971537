//! A site through the HTTP service: a model of the T junction's layout serving its
//! site file (as `vclight scenario site` writes it) answers lane-id frames with the
//! layout's state strings, names a bad lane entry with a 400, lists the site under
//! `/v1/model`, and never answers a mangled lane-id frame with a 5xx.

use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use rand::{Rng, SeedableRng};
use tower::ServiceExt;
use vclight_core::layout::LayoutConfig;
use vclight_core::partition::PartitionSpec;
use vclight_core::state::Normaliser;
use vclight_deploy::{Decider, DeployConfig, SiteSpec};
use vclight_rl::checkpoint::{self, Agent, Meta, RngState, FORMAT};
use vclight_rl::ppo::{PpoAgent, PpoConfig};

/// The T junction's site written to `dir` as a file, and a model of its layout.
fn site_and_model(dir: &std::path::Path) -> SiteSpec {
    let path = format!(
        "{}/../../scenarios/tjunction/tjunction.sumocfg",
        env!("CARGO_MANIFEST_DIR")
    );
    let site = vclight_core::netinfo::site(&path, "C", &LayoutConfig::default(), None).unwrap();
    let file = dir.join("c.site.json");
    std::fs::write(&file, serde_json::to_string_pretty(&site).unwrap()).unwrap();
    let sig = site.layout.signature();
    let (rows, actions) = (sig.rows.len(), sig.actions.len());
    let agent =
        Agent::Ppo(PpoAgent::with_actions(PpoConfig::default(), rows, 10, 0, actions, 5).unwrap());
    let meta = Meta {
        format: FORMAT,
        algo: agent.algo(),
        partition: PartitionSpec::default(),
        range_m: 500.0,
        range_interval_m: None,
        phase_obs: false,
        exit_obs: false,
        layout: Some(sig),
        layouts: Vec::new(),
        green_s: 15.0,
        lanes: rows,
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
    SiteSpec::from_arg(&format!("junction-c={}", file.display())).unwrap()
}

async fn call(app: &axum::Router, req: Request<Body>) -> (StatusCode, serde_json::Value) {
    let res = app.clone().oneshot(req).await.unwrap();
    let status = res.status();
    let bytes = res.into_body().collect().await.unwrap().to_bytes();
    (status, serde_json::from_slice(&bytes).unwrap_or_default())
}

async fn post(app: &axum::Router, body: String) -> (StatusCode, serde_json::Value) {
    let req = Request::post("/v1/decide")
        .header("content-type", "application/json")
        .body(Body::from(body))
        .unwrap();
    call(app, req).await
}

fn frame(t: f64) -> serde_json::Value {
    let lanes: Vec<serde_json::Value> = ["EC_1", "EC_0", "SC_0", "WC_1", "WC_0"]
        .iter()
        .map(|l| {
            serde_json::json!({"lane": l, "vehicles": [
                {"distance_m": 3.0, "speed_mps": 0.0, "length_m": 5.0},
                {"distance_m": 60.0, "speed_mps": 9.0, "length_m": 4.5}]})
        })
        .collect();
    serde_json::json!({"intersection": "junction-c", "time_s": t, "detection_range_m": 500.0, "lanes": lanes})
}

#[tokio::test]
async fn a_site_through_the_service() {
    let tmp = tempfile::tempdir().unwrap();
    let site = site_and_model(tmp.path());
    let d = Decider::load_sites(tmp.path(), DeployConfig::default(), vec![site]).unwrap();
    let (app, _) = vclight_deploy::service::router(d);
    let (status, out) = post(&app, frame(0.0).to_string()).await;
    assert_eq!(status, StatusCode::OK, "{out}");
    assert_eq!(out["mode"], "model");
    let a = out["phase"].as_u64().unwrap() as usize;
    let actions = ["GGgrrGGG", "rrrGGGrr"];
    assert_eq!(out["phase_name"], actions[a]);
    assert_eq!(out["signal"][0]["state"], actions[a]);
    assert_eq!(out["signal"][0]["duration_s"], 15.0);
    assert_eq!(out["probabilities"].as_array().unwrap().len(), 2);

    let mut bad = frame(1.0);
    bad["lanes"][1]["lane"] = "EC_7".into();
    let (status, out) = post(&app, bad.to_string()).await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{out}");
    assert_eq!(out["field"], "lanes[1].lane");
    assert!(out["error"].as_str().unwrap().contains("\"EC_7\""), "{out}");
    let mut both = frame(1.0);
    both["lanes"][0]["movement"] = "left".into();
    let (status, out) = post(&app, both.to_string()).await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{out}");
    assert_eq!(out["field"], "lanes[0].lane");

    let (status, m) = call(&app, Request::get("/v1/model").body(Body::empty()).unwrap()).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(m["sites"][0]["intersection"], "junction-c");
    assert_eq!(m["sites"][0]["traffic_light"], "C");
    assert_eq!(m["layout"]["tls"], "C");

    // Mangled lane-id frames: never a 5xx, always a JSON error naming a field.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let junk = [
        serde_json::json!(null),
        serde_json::json!(-1.0),
        serde_json::json!("SC_0"),
        serde_json::json!(1e300),
        serde_json::json!([]),
    ];
    let mut ok = 0;
    for i in 0..200 {
        let mut f = frame(2.0 + i as f64);
        let k = rng.random_range(0..5);
        let j = junk[rng.random_range(0..junk.len())].clone();
        match rng.random_range(0..5) {
            0 => f["lanes"][k]["lane"] = j,
            1 => f["lanes"][k]["vehicles"][0]["distance_m"] = j,
            2 => f["detection_range_m"] = j,
            3 => f["lanes"][k]["index"] = j,
            _ => {}
        }
        let (status, out) = post(&app, f.to_string()).await;
        assert!(!status.is_server_error(), "{status}: {out}");
        if status == StatusCode::OK {
            ok += 1;
        } else {
            assert!(
                out["error"].is_string() && out["field"].is_string(),
                "{out}"
            );
        }
    }
    assert!(ok > 0 && ok < 200, "{ok} of 200 answered");
}
