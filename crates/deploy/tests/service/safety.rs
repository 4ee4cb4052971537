//! Deployment safety over frame sequences: every answer, applied by the signal
//! controller as told (and its last interval kept until the next answer), realises a
//! signal timeline with no green→red without yellow, no yellow→green, no red→yellow,
//! every yellow exactly `yellow_s`, no green cut before `min_green_s`, every hold equal
//! to the rest of the previous answer, and no new decision before the running
//! sequence has ended — through clock jumps, silences and bad frames, for several
//! intersections at once; plus the service's bounds (intersection cap, eviction,
//! health) and refusals (absurd times, non-finite models).

use super::{model, post};
use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};
use tower::ServiceExt;
use vclight_core::guard::GuardConfig;
use vclight_deploy::{Decider, DecisionOut, DeployConfig};

/// A movement's signal, as far as safety is concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum C {
    G,
    Y,
    R,
}

fn class(s: &str) -> C {
    match s {
        "green" | "green-yield" => C::G,
        "yellow" => C::Y,
        "red" => C::R,
        other => panic!("unknown signal state {other:?}"),
    }
}

type Sig = Vec<C>;

fn intervals(out: &DecisionOut) -> Vec<(f64, Sig)> {
    out.signal
        .iter()
        .map(|iv| {
            assert_eq!(iv.movements.len(), 12);
            (
                iv.duration_s,
                iv.movements.values().map(|s| class(s)).collect(),
            )
        })
        .collect()
}

/// What one intersection's signal controller shows, applying every answer as told.
struct Client {
    yellow: f64,
    min_green: f64,
    seq: Vec<(f64, Sig)>,
    start: f64,
    applied: usize,
    cur: Sig,
    since: Vec<f64>,
    last_frame: f64,
    answers: usize,
}

impl Client {
    fn new(t: f64, g: &GuardConfig) -> Self {
        Self {
            yellow: g.yellow_s,
            min_green: g.min_green_s,
            seq: Vec::new(),
            start: t,
            applied: 0,
            cur: vec![C::R; 12],
            since: vec![t; 12],
            last_frame: t,
            answers: 0,
        }
    }

    fn end(&self) -> f64 {
        self.start + self.seq.iter().map(|i| i.0).sum::<f64>()
    }

    /// The signals change to `next` at `tau`.
    fn set(&mut self, tau: f64, next: &Sig) -> Result<(), String> {
        for (m, &b) in next.iter().enumerate() {
            let a = self.cur[m];
            if a == b {
                continue;
            }
            let held = tau - self.since[m];
            match (a, b) {
                (C::G, C::R) => return Err(format!("movement {m}: green -> red at {tau}")),
                (C::Y, C::G) => return Err(format!("movement {m}: yellow -> green at {tau}")),
                (C::R, C::Y) => return Err(format!("movement {m}: red -> yellow at {tau}")),
                _ => {}
            }
            if a == C::Y && (held - self.yellow).abs() > 1e-6 {
                return Err(format!("movement {m}: yellow lasted {held} s at {tau}"));
            }
            if a == C::G && held < self.min_green - 1e-6 {
                return Err(format!("movement {m}: green cut after {held} s at {tau}"));
            }
            self.cur[m] = b;
            self.since[m] = tau;
        }
        Ok(())
    }

    /// Realises the running sequence's intervals that start before `t`.
    fn advance(&mut self, t: f64) -> Result<(), String> {
        while self.applied < self.seq.len() {
            let at = self.start + self.seq[..self.applied].iter().map(|i| i.0).sum::<f64>();
            if at >= t - 1e-9 {
                break;
            }
            let sig = self.seq[self.applied].1.clone();
            self.set(at, &sig)?;
            self.applied += 1;
        }
        Ok(())
    }

    /// The sensor clock went back to `t`: the controller ran its sequence to the end;
    /// the timeline is shifted so that "now" is `t`.
    fn rebase(&mut self, t: f64) -> Result<(), String> {
        self.advance(f64::INFINITY)?;
        let delta = t - self.end().max(self.last_frame);
        self.start += delta;
        for s in &mut self.since {
            *s += delta;
        }
        self.last_frame = t;
        Ok(())
    }

    /// Applies an answer to a frame at `t`.
    fn apply(&mut self, t: f64, out: &DecisionOut) -> Result<(), String> {
        self.advance(t)?;
        let new = intervals(out);
        if new.is_empty() || new.iter().any(|i| !(i.0 > 0.0 && i.0.is_finite())) {
            return Err(format!("empty or bad durations: {out:?}"));
        }
        let total: f64 = new.iter().map(|i| i.0).sum();
        if out.mode == "hold" {
            // The rest of the running sequence, from `t`, exactly.
            let mut want = Vec::new();
            let mut at = self.start;
            for (d, s) in &self.seq {
                let end = at + d;
                if end > t + 1e-6 {
                    want.push((end - at.max(t), s.clone()));
                }
                at = end;
            }
            let same = want.len() == new.len()
                && want
                    .iter()
                    .zip(&new)
                    .all(|(a, b)| (a.0 - b.0).abs() < 1e-6 && a.1 == b.1);
            if !same {
                return Err(format!(
                    "hold at {t} is not the rest of the sequence: {want:?} vs {new:?}"
                ));
            }
            let rem = out.remaining_s.ok_or("hold without remaining_s")?;
            if (rem - total).abs() > 1e-6 {
                return Err(format!("remaining_s {rem} but the sequence lasts {total}"));
            }
        } else if self.answers > 0 && t < self.end() - 1e-6 {
            return Err(format!(
                "a new decision ({}) at {t} cuts the sequence running until {}",
                out.mode,
                self.end()
            ));
        }
        self.seq = new;
        self.start = t;
        self.applied = 0;
        self.last_frame = t;
        self.answers += 1;
        Ok(())
    }
}

/// A frame with random detections on every controlled lane.
fn random_frame(rng: &mut ChaCha8Rng, id: &str, t: f64) -> serde_json::Value {
    let range = [300.0, 400.0, 500.0][rng.random_range(0..3)];
    let mut lanes = Vec::new();
    for a in ["N", "E", "S", "W"] {
        for (movement, index) in [("left", 0), ("through", 0), ("through", 1)] {
            let n = rng.random_range(0..12);
            let vehicles: Vec<serde_json::Value> = (0..n)
                .map(|_| {
                    serde_json::json!({
                        "distance_m": rng.random_range(0.0..range),
                        "speed_mps": rng.random_range(0.0..15.0),
                        "length_m": 5.0,
                    })
                })
                .collect();
            lanes.push(serde_json::json!({"approach": a, "movement": movement, "index": index, "vehicles": vehicles}));
        }
    }
    serde_json::json!({"intersection": id, "time_s": t, "detection_range_m": range, "lanes": lanes})
}

/// One intersection's sensor clock: mostly steady, sometimes silent past the
/// watchdog, jumping back (beyond and within the tolerance), or repeating itself.
struct Clock {
    t: f64,
}

enum Event {
    Normal,
    Restart,
}

impl Clock {
    fn tick(&mut self, rng: &mut ChaCha8Rng, cfg: &DeployConfig) -> (f64, Event) {
        let r: f64 = rng.random();
        let (t, ev) = if r < 0.75 {
            (self.t + rng.random_range(0.3..20.0), Event::Normal)
        } else if r < 0.83 {
            (
                self.t + cfg.watchdog_s + rng.random_range(0.5..200.0),
                Event::Restart,
            )
        } else if r < 0.88 && self.t > cfg.clock_tolerance_s + 1.0 {
            let back = rng.random_range(cfg.clock_tolerance_s + 0.5..self.t.min(800.0) + 1.0);
            ((self.t - back).max(0.0), Event::Restart)
        } else if r < 0.94 {
            // Within the tolerance: read as the last frame's time.
            let back = rng.random_range(0.0..cfg.clock_tolerance_s * 0.9);
            return ((self.t - back).max(0.0), Event::Normal);
        } else {
            (self.t, Event::Normal)
        };
        let ev = match ev {
            Event::Restart if t < self.t - cfg.clock_tolerance_s || t - self.t > cfg.watchdog_s => {
                Event::Restart
            }
            _ => Event::Normal,
        };
        self.t = t;
        (t, ev)
    }
}

fn configs() -> Vec<DeployConfig> {
    vec![
        DeployConfig::default(),
        DeployConfig {
            guard: GuardConfig {
                yellow_s: 4.0,
                all_red_s: 2.0,
                min_green_s: 10.0,
                max_green_s: Some(30.0),
                ..Default::default()
            },
            watchdog_s: 20.0,
            clock_tolerance_s: 0.5,
            ..Default::default()
        },
    ]
}

/// The property at the decider: random frame sequences for 4 intersections at once.
#[test]
fn answers_applied_as_told_are_safe_and_consistent() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let mut modes: BTreeMap<String, usize> = BTreeMap::new();
    let mut restarts = 0usize;
    for (k, cfg) in configs().into_iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(7 + k as u64);
        for seq in 0..30 {
            let mut d = Decider::load(tmp.path(), cfg).unwrap();
            let ids: Vec<String> = (0..4).map(|i| format!("x{seq}-{i}")).collect();
            let mut clocks: Vec<Clock> = (0..4)
                .map(|_| Clock {
                    t: rng.random_range(0.0..1e5),
                })
                .collect();
            let mut clients: Vec<Option<Client>> = (0..4).map(|_| None).collect();
            for _ in 0..240 {
                let i = rng.random_range(0..4);
                let (t, ev) = if clients[i].is_none() {
                    (clocks[i].t, Event::Normal)
                } else {
                    clocks[i].tick(&mut rng, &cfg)
                };
                let f = serde_json::from_value(random_frame(&mut rng, &ids[i], t)).unwrap();
                let out = d.decide(&f).unwrap_or_else(|e| panic!("{t}: {e}"));
                let c = clients[i].get_or_insert_with(|| Client::new(t, &cfg.guard));
                let t_eff = t.max(c.last_frame);
                let res = match ev {
                    Event::Restart if t < c.last_frame => {
                        restarts += 1;
                        assert_eq!(
                            out.mode, "fallback",
                            "a clock jump back restarts on fixed time"
                        );
                        c.rebase(t).and_then(|_| c.apply(t, &out))
                    }
                    Event::Restart => {
                        restarts += 1;
                        if t >= c.end() - 1e-6 {
                            assert_eq!(out.mode, "fallback", "silence past the watchdog");
                        }
                        c.apply(t, &out)
                    }
                    Event::Normal => c.apply(t_eff, &out),
                };
                res.unwrap_or_else(|e| panic!("config {k} sequence {seq} {}: {e}", ids[i]));
                *modes.entry(out.mode.clone()).or_default() += 1;
            }
            for c in clients.iter_mut().flatten() {
                c.advance(f64::INFINITY).unwrap();
            }
        }
    }
    eprintln!("decider property: 60 sequences, 14400 frames, modes {modes:?}, restarts {restarts}");
    for m in ["model", "hold", "fallback"] {
        assert!(modes.get(m).copied().unwrap_or(0) > 50, "{modes:?}");
    }
}

/// The fuzz test at the service: valid and invalid frames, junk bodies, clock jumps and
/// silences for several intersections: never a 5xx or a panic, every 200 safe and
/// consistent with the previous answer for its intersection.
#[tokio::test]
async fn fuzzed_frame_sequences_through_the_service() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let mut statuses: BTreeMap<u16, usize> = BTreeMap::new();
    let (mut sequences, mut frames) = (0usize, 0usize);
    for (k, cfg) in configs().into_iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(100 + k as u64);
        for seq in 0..12 {
            sequences += 1;
            let (app, _) = vclight_deploy::service::router(Decider::load(tmp.path(), cfg).unwrap());
            let ids: Vec<String> = (0..3).map(|i| format!("f{seq}-{i}")).collect();
            let mut clocks: Vec<Clock> = (0..3).map(|_| Clock { t: 0.0 }).collect();
            let mut clients: Vec<Option<Client>> = (0..3).map(|_| None).collect();
            for _ in 0..120 {
                frames += 1;
                let i = rng.random_range(0..3);
                let junk: f64 = rng.random();
                if junk < 0.15 {
                    // An invalid frame: it must be refused and change nothing.
                    let mut f = random_frame(&mut rng, &ids[i], clocks[i].t);
                    match rng.random_range(0..6) {
                        0 => f["time_s"] = serde_json::json!(1e308),
                        1 => f["time_s"] = serde_json::json!(-5.0),
                        2 => {
                            f["lanes"][3]["vehicles"] = serde_json::json!([{"distance_m": -1.0, "speed_mps": 1.0, "length_m": 5.0}])
                        }
                        3 => f["detection_range_m"] = serde_json::json!(20.0),
                        4 => f["lanes"].as_array_mut().unwrap().truncate(11),
                        _ => f["intersection"] = serde_json::json!(""),
                    }
                    let mut body = f.to_string();
                    if rng.random_bool(0.3) {
                        body.truncate(rng.random_range(0..body.len()));
                    }
                    let (status, out) = post(&app, body).await;
                    assert_eq!(status, StatusCode::BAD_REQUEST, "{out}");
                    assert!(
                        out["error"].is_string() && out["field"].is_string(),
                        "{out}"
                    );
                    *statuses.entry(status.as_u16()).or_default() += 1;
                    continue;
                }
                let (t, ev) = if clients[i].is_none() {
                    (clocks[i].t, Event::Normal)
                } else {
                    clocks[i].tick(&mut rng, &cfg)
                };
                let (status, out) =
                    post(&app, random_frame(&mut rng, &ids[i], t).to_string()).await;
                *statuses.entry(status.as_u16()).or_default() += 1;
                assert_eq!(status, StatusCode::OK, "{out}");
                let out: DecisionOut = serde_json::from_value(out).unwrap();
                let c = clients[i].get_or_insert_with(|| Client::new(t, &cfg.guard));
                let t_eff = t.max(c.last_frame);
                let res = match ev {
                    Event::Restart if t < c.last_frame => {
                        c.rebase(t).and_then(|_| c.apply(t, &out))
                    }
                    Event::Restart => c.apply(t, &out),
                    Event::Normal => c.apply(t_eff, &out),
                };
                res.unwrap_or_else(|e| panic!("config {k} sequence {seq} {}: {e}", ids[i]));
            }
            for c in clients.iter_mut().flatten() {
                c.advance(f64::INFINITY).unwrap();
            }
        }
    }
    eprintln!(
        "service fuzz: {sequences} sequences, {frames} frames, answers by status {statuses:?}"
    );
    assert!(statuses.keys().all(|s| *s < 500), "{statuses:?}");
    assert!(
        statuses[&200] > 1000 && statuses[&400] > 100,
        "{statuses:?}"
    );
}

/// `time_s = 1e308` is refused up front and does not lock the intersection.
#[test]
fn an_absurd_time_is_refused_and_locks_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let mut d = Decider::load(tmp.path(), DeployConfig::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let at = |rng: &mut ChaCha8Rng, t: f64| serde_json::from_value(random_frame(rng, "a", t));
    assert_eq!(
        d.decide(&at(&mut rng, 10.0).unwrap()).unwrap().mode,
        "model"
    );
    let e = d
        .decide(&at(&mut rng, 1e308).unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("time_s") && e.contains("1e10"), "{e}");
    let next = d.decide(&at(&mut rng, 12.0).unwrap()).unwrap();
    assert_eq!(next.mode, "hold");
    // Unix time is fine.
    assert!(d.decide(&at(&mut rng, 1.8e9).unwrap()).is_ok());
}

/// Mid-yellow, a hold is the rest of the yellow then the new green — never the next
/// phase shown green at once — and not clamped to the minimum green.
#[test]
fn a_hold_mid_yellow_keeps_the_yellow() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let mut d = Decider::load(tmp.path(), DeployConfig::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut t = 0.0;
    // Decide at each sequence's end until one switches phase (starts with a hold or a
    // yellow): then ask again 1 s into its yellow.
    for _ in 0..200 {
        let f = serde_json::from_value(random_frame(&mut rng, "y", t)).unwrap();
        let out = d.decide(&f).unwrap();
        let kinds: Vec<&str> = out.signal.iter().map(|i| i.kind.as_str()).collect();
        if let Some(k) = kinds.iter().position(|k| *k == "yellow") {
            let before: f64 = out.signal[..k].iter().map(|i| i.duration_s).sum();
            let f = serde_json::from_value(random_frame(&mut rng, "y", t + before + 1.0)).unwrap();
            let hold = d.decide(&f).unwrap();
            assert_eq!(hold.mode, "hold");
            assert_eq!(hold.signal[0].kind, "yellow");
            assert_eq!(hold.signal[0].duration_s, 2.0);
            assert_eq!(hold.signal[0].movements, out.signal[k].movements);
            assert_eq!(hold.phase, out.phase);
            let total: f64 = out.signal.iter().map(|i| i.duration_s).sum();
            assert!((hold.remaining_s.unwrap() - (total - before - 1.0)).abs() < 1e-9);
            // 2 s before the end: the hold is 2 s of green, not the 5 s minimum.
            let f = serde_json::from_value(random_frame(&mut rng, "y", t + total - 2.0)).unwrap();
            let late = d.decide(&f).unwrap();
            assert_eq!(late.signal.len(), 1);
            assert!((late.signal[0].duration_s - 2.0).abs() < 1e-9);
            return;
        }
        t += out.signal.iter().map(|i| i.duration_s).sum::<f64>();
    }
    panic!("no switch in 200 decisions");
}

/// A cap on intersections (429 naming it), eviction of silent ones, and a bounded
/// health answer.
#[tokio::test]
async fn intersections_are_capped_evicted_and_health_is_bounded() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let cfg = DeployConfig {
        max_intersections: 5,
        evict_after_s: 60.0,
        ..Default::default()
    };
    let mut d = Decider::load(tmp.path(), cfg).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let t0 = Instant::now();
    for i in 0..5 {
        let f = serde_json::from_value(random_frame(&mut rng, &format!("c{i}"), 0.0)).unwrap();
        d.decide_at(&f, t0).unwrap();
    }
    let f6 = serde_json::from_value(random_frame(&mut rng, "c5", 0.0)).unwrap();
    let e = d.decide_at(&f6, t0 + Duration::from_secs(30)).unwrap_err();
    assert!(e.to_string().contains("maximum of 5 intersections"), "{e}");
    // c0 keeps talking; the rest fall silent: after 61 s they are forgotten.
    let f0 = serde_json::from_value(random_frame(&mut rng, "c0", 20.0)).unwrap();
    d.decide_at(&f0, t0 + Duration::from_secs(20)).unwrap();
    assert!(d.decide_at(&f6, t0 + Duration::from_secs(61)).is_ok());
    assert_eq!(d.intersections(), vec!["c0".to_string(), "c5".to_string()]);
    let h = d.health(t0 + Duration::from_secs(61), 100);
    assert_eq!((h.known, h.evicted), (2, 4));

    // Through the service: 429 with the field, and /v1/health stays small.
    let big = DeployConfig {
        max_intersections: 300,
        ..Default::default()
    };
    let (app, _) = vclight_deploy::service::router(Decider::load(tmp.path(), big).unwrap());
    for i in 0..301 {
        let (status, out) = post(
            &app,
            random_frame(&mut rng, &format!("h{i}"), 0.0).to_string(),
        )
        .await;
        if i < 300 {
            assert_eq!(status, StatusCode::OK, "{out}");
        } else {
            assert_eq!(status, StatusCode::TOO_MANY_REQUESTS, "{out}");
            assert_eq!(out["field"], "intersection");
            assert!(out["error"].as_str().unwrap().contains("300"), "{out}");
        }
    }
    let res = app
        .clone()
        .oneshot(Request::get("/v1/health").body(Body::empty()).unwrap())
        .await
        .unwrap();
    let bytes = res.into_body().collect().await.unwrap().to_bytes();
    let h: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(h["counts"]["known"], 300);
    assert_eq!(h["intersections"].as_array().unwrap().len(), 100);
    assert_eq!(h["intersections_omitted"], 200);
    assert!(bytes.len() < 8 * 1024, "{} bytes", bytes.len());
}

/// A model with a NaN weight is refused at load, naming the tensor; so is a model of
/// another row count than the testbed junction's 12.
#[test]
fn non_finite_or_misshapen_models_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path());
    let w = tmp.path().join("checkpoint").join("weights.safetensors");
    let mut map = candle_core::safetensors::load(&w, &candle_core::Device::Cpu).unwrap();
    let name = map.keys().min().unwrap().clone();
    let t = &map[&name];
    let mut v: Vec<f32> = t.flatten_all().unwrap().to_vec1().unwrap();
    v[0] = f32::NAN;
    let poisoned = candle_core::Tensor::from_vec(v, t.shape(), &candle_core::Device::Cpu).unwrap();
    map.insert(name.clone(), poisoned);
    candle_core::safetensors::save(&map, &w).unwrap();
    let e = Decider::load(tmp.path(), DeployConfig::default())
        .err()
        .expect("a NaN model is refused")
        .to_string();
    assert!(e.contains("non-finite") && e.contains(&name), "{e}");

    // 4 rows instead of 12.
    let tmp = tempfile::tempdir().unwrap();
    let (_, mut meta) = model(tmp.path());
    let agent = vclight_rl::checkpoint::Agent::Ppo(
        vclight_rl::ppo::PpoAgent::new(vclight_rl::ppo::PpoConfig::default(), 4, 10, 1).unwrap(),
    );
    meta.lanes = 4;
    vclight_rl::checkpoint::save(&tmp.path().join("checkpoint"), &agent, &meta).unwrap();
    let e = Decider::load(tmp.path(), DeployConfig::default())
        .err()
        .expect("a 4-row model is refused")
        .to_string();
    assert!(e.contains("4 lane rows") && e.contains("12"), "{e}");
    // A zero watchdog is a setting error, not the model's.
    let e = Decider::load(
        tmp.path(),
        DeployConfig {
            watchdog_s: 0.0,
            ..Default::default()
        },
    )
    .err()
    .unwrap()
    .to_string();
    assert!(e.contains("watchdog_s") && !e.contains("model"), "{e}");
}

/// The maximum red in deployment: an intersection whose frames are empty (so the model
/// asks for the same phase every time) still serves every movement within the bound,
/// as training and evaluation do; without a maximum red, some movement waits longer.
/// The bound (the model's green is 15 s, yellow 3 s, no hold since 15 s > the 5 s
/// minimum): the movements starving together pass `max_red` within one decision step
/// (3 + 15 s) of each other, are served in turn, at most three other phases first
/// (3 × 18 s), then their own yellow: 40 + 18 + 54 + 3 = 115 s.
#[test]
fn the_maximum_red_holds_in_deployment() {
    let tmp = tempfile::tempdir().unwrap();
    let (_, _) = model(tmp.path());
    let longest_red = |max_red_s: Option<f64>| {
        let cfg = DeployConfig {
            guard: GuardConfig {
                max_red_s,
                ..GuardConfig::deployment()
            },
            ..Default::default()
        };
        let mut d = Decider::load(tmp.path(), cfg).unwrap();
        let mut lanes = Vec::new();
        for a in ["N", "E", "S", "W"] {
            for (movement, index) in [("left", 0), ("through", 0), ("through", 1)] {
                lanes.push(serde_json::json!({"approach": a, "movement": movement, "index": index, "vehicles": []}));
            }
        }
        let (mut t, mut last_green, mut worst) = (0.0, [0.0f64; 12], 0.0f64);
        while t < 1800.0 {
            let f = serde_json::json!({"intersection": "n9", "time_s": t, "detection_range_m": 500.0, "lanes": lanes});
            let out = d.decide(&serde_json::from_value(f).unwrap()).unwrap();
            for (dur, sig) in intervals(&out) {
                t += dur;
                for (m, c) in sig.iter().enumerate() {
                    if *c == C::G {
                        worst = worst.max(t - dur - last_green[m]);
                        last_green[m] = t;
                    }
                }
            }
        }
        for lg in last_green {
            worst = worst.max(t - lg);
        }
        worst
    };
    let bounded = longest_red(Some(40.0));
    assert!(
        bounded <= 40.0 + 18.0 + 54.0 + 3.0 + 1e-6,
        "longest red {bounded} s"
    );
    let free = longest_red(None);
    assert!(
        free > bounded,
        "without a maximum red: {free} s, with: {bounded} s"
    );
}
