//! The stepped environments: seeds repeat, bad input is refused by name, and the
//! testbed environment's episode is the one training would run.

use super::*;

fn tjunction() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/tjunction/tjunction.sumocfg")
}

fn grid4() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/grid4/grid4.sumocfg")
}

/// A short testbed episode (600 s at 1500 veh/h).
fn short_testbed() -> TestbedEnvConfig {
    let mut c = TestbedEnvConfig::default();
    c.env.horizon_s = 600.0;
    c.flow_veh_h = [1500.0, 1500.0];
    c
}

/// Runs a testbed episode cycling the phases; every observation and reward.
fn testbed_episode(env: &mut TestbedEnv, seed: Option<u64>) -> (Vec<Vec<f32>>, Vec<f64>) {
    let mut obs = vec![env.reset(seed).unwrap()];
    let mut rewards = Vec::new();
    let mut k = 0;
    loop {
        let s = env.step(k % 4).unwrap();
        k += 1;
        obs.push(s.obs);
        rewards.push(s.reward);
        if s.truncated {
            break;
        }
    }
    (obs, rewards)
}

#[test]
fn testbed_seeds_repeat_and_streams_differ() {
    let mut env = TestbedEnv::new(short_testbed(), 7).unwrap();
    // The vclight preset: 12 rows, its cells, 2·8 + 1 phase features.
    let [c, rows, cells] = env.state_shape();
    assert_eq!((c, rows), (3, 12));
    assert_eq!(env.obs_len(), 3 * 12 * cells + 17);
    let (a, ra) = testbed_episode(&mut env, Some(3));
    let (b, rb) = testbed_episode(&mut env, None);
    let (a2, ra2) = testbed_episode(&mut env, Some(3));
    assert_eq!((&a, &ra), (&a2, &ra2), "a seeded reset repeats its episode");
    assert_ne!(ra, rb, "the next episode of the stream is another");
    // A fresh environment seeded alike gives the same episode.
    let mut other = TestbedEnv::new(short_testbed(), 99).unwrap();
    assert_eq!(testbed_episode(&mut other, Some(3)).1, ra);
    for o in a.iter().chain(&b) {
        assert_eq!(o.len(), env.obs_len());
        assert!(o.iter().all(|v| (0.0..=1.0).contains(v)), "{o:?}");
    }
    // Vehicles were seen, and the episode's length is its horizon.
    assert!(a
        .iter()
        .any(|o| o[..3 * 12 * cells].iter().any(|&v| v > 0.0)));
    assert!((env.time_s() - 600.0).abs() < 1e-9, "{}", env.time_s());
}

#[test]
fn testbed_refuses_bad_calls_by_name() {
    let mut env = TestbedEnv::new(short_testbed(), 0).unwrap();
    let e = env.step(0).unwrap_err().to_string();
    assert!(e.contains("reset"), "{e}");
    env.reset(Some(1)).unwrap();
    let e = env.step(8).unwrap_err().to_string();
    assert!(e.contains("action 8") && e.contains("8 phases"), "{e}");
    testbed_episode(&mut env, Some(1));
    let e = env.step(0).unwrap_err().to_string();
    assert!(e.contains("episode is over"), "{e}");
    let mut c = short_testbed();
    c.backend = "carla".into();
    let e = TestbedEnv::new(c, 0).err().unwrap().to_string();
    assert!(e.contains("carla"), "{e}");
    let mut c = short_testbed();
    c.flow_veh_h = [2000.0, 1000.0];
    let e = TestbedEnv::new(c, 0).err().unwrap().to_string();
    assert!(e.contains("flow"), "{e}");
}

/// A scenario episode on the native backend, each agent due taking `pick(agent,
/// step)`; every agent's rewards and the final observations.
fn scenario_episode(env: &mut ScenarioEnv, seed: u64) -> (Vec<Vec<f64>>, Vec<Vec<f32>>) {
    env.reset(Some(seed)).unwrap();
    let n = env.agents().len();
    let mut rewards = vec![Vec::new(); n];
    let mut i = 0;
    loop {
        let acts: Vec<(usize, usize)> = env
            .due()
            .into_iter()
            .map(|k| (k, (i / 3 + k) % env.valid_actions(k)))
            .collect();
        i += 1;
        let (out, done) = env.step(&acts).unwrap();
        for o in out {
            rewards[o.agent].push(o.reward);
        }
        if done {
            break;
        }
    }
    (rewards, env.observations().to_vec())
}

#[test]
fn scenario_env_repeats_and_pads() {
    let mut cfg = ScenarioEnvConfig::new(grid4());
    cfg.scenario.end = Some(400.0);
    let mut env = ScenarioEnv::new(cfg, 0).unwrap();
    let n = env.agents().len();
    assert!(n >= 4, "grid4's lights: {:?}", env.agents());
    let first = scenario_episode(&mut env, 5);
    assert_eq!(
        first,
        scenario_episode(&mut env, 5),
        "a seeded episode repeats"
    );
    assert!((env.time_s() - 400.0).abs() < 1e-9);
    for o in &first.1 {
        assert_eq!(o.len(), env.obs_len());
    }
    // Every agent decided more than once, and traffic was seen.
    assert!(first.0.iter().all(|r| r.len() > 3), "{:?}", first.0);
    assert!(first.1.iter().flatten().any(|&v| v > 0.0));
    // A padded action slot, an agent not due, a missing agent: refused.
    env.reset(Some(1)).unwrap();
    let all: Vec<(usize, usize)> = (0..n).map(|k| (k, 0)).collect();
    if let Some(k) = (0..n).find(|&k| env.valid_actions(k) < env.n_actions()) {
        let mut bad = all.clone();
        bad[k].1 = env.n_actions() - 1;
        let e = env.step(&bad).unwrap_err().to_string();
        assert!(e.contains("padding"), "{e}");
    }
    let e = env.step(&all[1..]).unwrap_err().to_string();
    assert!(e.contains("got no action"), "{e}");
}

#[test]
fn scenario_env_names_bad_input() {
    let mut cfg = ScenarioEnvConfig::new(tjunction());
    cfg.scenario.tls = vec!["nowhere".into()];
    let e = ScenarioEnv::new(cfg, 0).err().unwrap().to_string();
    assert!(e.contains("nowhere"), "{e}");
    let cfg = ScenarioEnvConfig::new("/no/such/file.sumocfg");
    let e = ScenarioEnv::new(cfg, 0).err().unwrap().to_string();
    assert!(e.contains("/no/such/file.sumocfg"), "{e}");
}

#[test]
fn scenario_env_ends_observations_with_the_incidence() {
    // The T junction's light C (tjunction.net.xml): rows, by NETWORKS §3's order
    // (arriving from the east, travel 270°; from the south, 0°; from the west, 90°;
    // leftmost lane first), are EC_1, EC_0, SC_0, WC_1, WC_0. Its two stages:
    // `GGgrrGGG` greens links 0–2 and 5–7, so rows EC_1, EC_0, WC_1, WC_0;
    // `rrrGGGrr` greens links 3–5: SC_0, and WC_0's right turn (link 5, green
    // throughout). Row-major, actions × rows:
    let by_hand = [1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0];
    let mut cfg = ScenarioEnvConfig::new(tjunction());
    cfg.scenario.end = Some(300.0);
    let mut plain = ScenarioEnv::new(cfg.clone(), 0).unwrap();
    cfg.incidence = true;
    let mut env = ScenarioEnv::new(cfg, 0).unwrap();
    assert_eq!(env.incidence(0), &by_hand[..]);
    assert!(plain.incidence(0).is_empty());
    assert_eq!(env.side_len(), plain.side_len() + by_hand.len());
    assert_eq!(env.obs_len(), plain.obs_len() + by_hand.len());
    // The same episode, the same observations but for the incidence at the end of each.
    let (r_plain, o_plain) = scenario_episode(&mut plain, 3);
    let (r, o) = scenario_episode(&mut env, 3);
    assert_eq!(r, r_plain);
    let n = plain.obs_len();
    assert_eq!(&o[0][..n], &o_plain[0][..]);
    assert_eq!(&o[0][n..], &by_hand[..]);
}
