//! Training at a SUMO scenario's traffic light: a run resumed from its checkpoint ends
//! with exactly the weights of the same run uninterrupted (PPO and DQN, two parallel
//! SUMOs per round), and the checkpoint records the junction's layout.

use vclight_rl::checkpoint::Algo;
use vclight_train::scenario::{train_scenario, ScenarioTraining};
use vclight_train::{Observer, Quiet, Saving, TrainConfig};

fn sumo_present() -> bool {
    match vclight_sumo::locate::SumoTools::find() {
        Ok(_) => true,
        Err(e) => {
            assert!(
                std::env::var("VCLIGHT_REQUIRE_SUMO").is_err(),
                "SUMO required but missing: {e}"
            );
            eprintln!("skipping: {e}");
            false
        }
    }
}

fn cfg(algo: Algo, episodes: usize) -> TrainConfig {
    let mut c = TrainConfig::for_preset(vclight_train::Preset::Vclight);
    c.algo = algo;
    c.episodes = episodes;
    c.envs = 2;
    c.checkpoint_every = 2;
    c.backend = "sumo".into();
    c.dqn.batch = 8;
    c.dqn.replay = 256;
    c.dqn.train_steps_per_episode = 4;
    c.scenario = Some(ScenarioTraining {
        path: std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/tjunction/tjunction.sumocfg"),
        tls: Vec::new(),
        begin: Some(60.0),
        end: Some(300.0),
        scale: [0.8, 1.5],
    });
    c
}

/// Fails the checkpoint at `self.0` episodes: a run killed just before it.
struct StopAt(usize);

impl Observer for StopAt {
    fn saving(&mut self, s: &Saving<'_>) -> vclight_train::Result<()> {
        if s.episode >= self.0 {
            return Err(vclight_train::Error::Other("killed".into()));
        }
        Ok(())
    }
}

fn weights(dir: &std::path::Path) -> Vec<u8> {
    std::fs::read(dir.join("checkpoint/weights.safetensors")).unwrap()
}

#[test]
fn resumed_scenario_training_equals_uninterrupted() {
    if !sumo_present() {
        return;
    }
    for algo in [Algo::Ppo, Algo::Dqn] {
        let tmp = tempfile::tempdir().unwrap();
        let (whole, parts) = (tmp.path().join("whole"), tmp.path().join("parts"));
        let curve = train_scenario(&cfg(algo, 4), &whole, false, &mut Quiet).unwrap();
        assert_eq!(curve.len(), 4);
        // Episode demand: the scale drawn per episode, 1 200 veh/h × [0.8, 1.5).
        assert!(
            curve.iter().all(|r| r.flow > 700.0 && r.flow < 1900.0),
            "{curve:?}"
        );
        assert!(curve.windows(2).any(|w| w[0].flow != w[1].flow));
        // The same run killed after its checkpoint at episode 2 (the observer fails the
        // one at 4 before the model is written), then resumed.
        assert!(train_scenario(&cfg(algo, 4), &parts, false, &mut StopAt(4)).is_err());
        let meta = std::fs::read_to_string(parts.join("checkpoint/checkpoint.json")).unwrap();
        assert!(meta.contains("\"episode\": 2"), "{meta}");
        train_scenario(&cfg(algo, 4), &parts, true, &mut Quiet).unwrap();
        assert!(
            weights(&whole) == weights(&parts),
            "{algo}: resumed run differs"
        );
        let meta: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(whole.join("checkpoint/checkpoint.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(meta["layout"]["tls"], "C");
        assert_eq!(meta["layout"]["rows"].as_array().unwrap().len(), 5);
    }
}

/// One policy over the 4×4 grid's 16 lights (one layout): every light decides (at
/// least every 63 s: the maximum green plus a yellow, so ≥ 16 × 3 decisions in the
/// 180 s window), each light's transitions a trajectory, and the same seed gives the
/// same weights twice over. Lights of different layouts (the spider's) are refused,
/// naming the difference.
#[test]
fn one_policy_over_a_grid_of_lights() {
    if !sumo_present() {
        return;
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let grid = |c: &mut TrainConfig| {
        let s = c.scenario.as_mut().unwrap();
        s.path = root.join("grid4/grid4.sumocfg");
        s.begin = Some(0.0);
        s.end = Some(180.0);
    };
    let tmp = tempfile::tempdir().unwrap();
    let mut c = cfg(Algo::Ppo, 2);
    grid(&mut c);
    let a = train_scenario(&c, &tmp.path().join("a"), false, &mut Quiet).unwrap();
    let b = train_scenario(&c, &tmp.path().join("b"), false, &mut Quiet).unwrap();
    assert!(a.iter().all(|r| r.decisions >= 16 * 3), "{a:?}");
    assert_eq!(a, b);
    assert!(weights(&tmp.path().join("a")) == weights(&tmp.path().join("b")));
    let meta = std::fs::read_to_string(tmp.path().join("a/checkpoint/checkpoint.json")).unwrap();
    assert!(meta.contains("\"lanes\": 8"), "{meta}");
    let mut c = cfg(Algo::Ppo, 1);
    c.scenario.as_mut().unwrap().path = root.join("spider/spider.sumocfg");
    let e = train_scenario(&c, &tmp.path().join("c"), false, &mut Quiet)
        .unwrap_err()
        .to_string();
    assert!(e.contains("one layout") && e.contains("rows"), "{e}");
}
