//! The training loop's tests: truncation, divergence, init, range randomisation,
//! phase features.

use super::*;
use vclight_rl::checkpoint;

fn tiny(algo: Algo) -> TrainConfig {
    let mut c = TrainConfig {
        algo,
        episodes: 2,
        envs: 1,
        checkpoint_every: 1,
        ..Default::default()
    };
    c.env.horizon_s = 120.0;
    c.dqn.batch = 4;
    c.dqn.replay = 64;
    c.dqn.train_steps_per_episode = 2;
    c
}

fn native(_: usize) -> Result<vclight_sim::NativeBackend> {
    Ok(vclight_sim::NativeBackend::default())
}

/// The horizon truncates an episode: the DQN's last transition of each episode is
/// stored as truncated and non-terminal, so its target bootstraps from the next
/// state (it was stored as terminal, teaching the network that the world ends at
/// the horizon).
#[test]
fn dqn_stores_truncated_episodes_as_non_terminal() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tiny(Algo::Dqn);
    Trainer::new(&cfg, tmp.path())
        .run(&native, &mut Quiet)
        .unwrap();
    let (agent, _) = checkpoint::load(&tmp.path().join("checkpoint")).unwrap();
    let Agent::Dqn(a) = agent else {
        panic!("a DQN")
    };
    assert!(a.replay.len >= 2 * 8, "{} transitions", a.replay.len);
    assert!(a.replay.terminal[..a.replay.len].iter().all(|&d| d == 0.0));
    // Exactly the last transition of each of the two episodes is truncated.
    let cut: f32 = a.replay.truncated[..a.replay.len].iter().sum();
    assert_eq!(cut, 2.0);
}

/// A non-finite loss stops the run with an error naming it, and the checkpoint
/// on disk stays the last good one (it used to train on and save a NaN model).
#[test]
fn a_non_finite_loss_stops_training_and_keeps_the_last_good_checkpoint() {
    let tmp = tempfile::tempdir().unwrap();
    let good = tiny(Algo::Ppo);
    Trainer::new(&good, tmp.path())
        .run(&native, &mut Quiet)
        .unwrap();
    let before = std::fs::read(tmp.path().join("checkpoint/weights.safetensors")).unwrap();
    // Rewards of 1e30 per decision: the critic's squared error overflows f32, so
    // the next update's loss is not finite.
    let mut bad = good.clone();
    bad.episodes = 4;
    bad.env.reward.speed_weight = 1e30;
    let e = Trainer::new(&bad, tmp.path())
        .resume(true)
        .run(&native, &mut Quiet)
        .unwrap_err();
    let msg = format!("{e:#}");
    assert!(msg.contains("non-finite loss"), "{msg}");
    assert!(msg.contains("after episode 2"), "{msg}");
    let after = std::fs::read(tmp.path().join("checkpoint/weights.safetensors")).unwrap();
    assert_eq!(before, after);
    let (_, meta) = checkpoint::load(&tmp.path().join("checkpoint")).unwrap();
    assert_eq!(meta.episode, 2);
}

#[test]
fn check_loss_passes_finite_and_names_the_kept_checkpoint() {
    let d = Path::new("runs/x");
    assert!(check_loss(0.5, 3, d, None).is_ok());
    let e = check_loss(f64::NAN, 3, d, Some(2)).unwrap_err().to_string();
    assert!(e.contains("episode 2") && e.contains("runs/x"), "{e}");
}

/// `init`: a fresh run starts from the trained model's weights (its greedy scores
/// on a state are the model's, not a fresh network's); a model of another
/// algorithm, or a missing folder, is refused naming it.
#[test]
fn a_run_can_start_from_a_trained_model() {
    let tmp = tempfile::tempdir().unwrap();
    let a = tmp.path().join("a");
    let mut cfg = tiny(Algo::Ppo);
    cfg.episodes = 1;
    Trainer::new(&cfg, &a).run(&native, &mut Quiet).unwrap();
    let state: Vec<f32> = (0..3 * 12 * 10).map(|i| (i % 7) as f32 / 7.0).collect();
    let scores = |agent: &Agent| agent.freeze().unwrap().greedy(&state).unwrap();
    let (trained, _) = checkpoint::load(&a.join("checkpoint")).unwrap();
    let (fresh, _) = initial_agent(&cfg).unwrap();
    let with_init = TrainConfig {
        init: Some(a.clone()),
        seed: 9,
        ..cfg.clone()
    };
    let (started, norm) = initial_agent(&with_init).unwrap();
    assert_eq!(scores(&started), scores(&trained));
    assert_ne!(scores(&started), scores(&fresh));
    assert!(!norm.frozen, "the normaliser keeps adapting");
    let dqn = TrainConfig {
        algo: Algo::Dqn,
        ..with_init.clone()
    };
    let e = initial_agent(&dqn).unwrap_err();
    assert!(
        matches!(&e, Error::Input(m) if m.contains("the model is ppo")),
        "{e}"
    );
    let missing = TrainConfig {
        init: Some(tmp.path().join("nothing")),
        ..cfg
    };
    assert!(matches!(initial_agent(&missing), Err(Error::Input(_))));
}

/// Range-randomised training: each episode's range is drawn inside the interval,
/// the same on every call (a resumed run draws the same), differently per episode;
/// the run trains with the physical state and its fixed normaliser, and the
/// checkpoint records the interval, outside which the model warns.
#[test]
fn range_randomised_training_records_its_interval() {
    let mut cfg = tiny(Algo::Ppo);
    cfg.range_interval_m = Some([150.0, 600.0]);
    cfg.env.partition.features = vclight_core::state::Features::Physical;
    let draws: Vec<f64> = (0..20).map(|e| episode_range(&cfg, e).unwrap()).collect();
    assert!(
        draws.iter().all(|r| (150.0..600.0).contains(r)),
        "{draws:?}"
    );
    assert_eq!(draws[3], episode_range(&cfg, 3).unwrap());
    assert!(draws.windows(2).all(|w| w[0] != w[1]));
    assert_eq!(episode_range(&tiny(Algo::Ppo), 0), None);
    let tmp = tempfile::tempdir().unwrap();
    Trainer::new(&cfg, tmp.path())
        .run(&native, &mut Quiet)
        .unwrap();
    let (_, meta) = checkpoint::load(&tmp.path().join("checkpoint")).unwrap();
    assert_eq!(meta.range_interval_m, Some([150.0, 600.0]));
    assert_eq!(meta.normaliser, Normaliser::physical());
    assert_eq!(meta.range_warning(400.0), None);
    let w = meta.range_warning(800.0).unwrap();
    assert!(w.contains("150–600 m") && w.contains("800 m"), "{w}");
    // Bad intervals are refused naming the setting.
    for bad in [[600.0, 150.0], [20.0, 600.0], [150.0, f64::NAN]] {
        let c = TrainConfig {
            range_interval_m: Some(bad),
            ..cfg.clone()
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("range_interval_m"), "{bad:?}: {e}");
    }
}

/// The phase features: PPO and DQN train with them (17 side inputs), the model
/// records it and drives a run as a controller computing them from its view, and
/// `init` from it into a run without them is refused naming the difference.
#[test]
fn phase_features_train_drive_and_are_checked_at_init() {
    use vclight_core::controllers::Controller;
    for algo in [Algo::Ppo, Algo::Dqn] {
        let tmp = tempfile::tempdir().unwrap();
        let mut cfg = tiny(algo);
        cfg.phase_obs = true;
        Trainer::new(&cfg, tmp.path())
            .run(&native, &mut Quiet)
            .unwrap();
        let (agent, meta) = checkpoint::load(&tmp.path().join("checkpoint")).unwrap();
        assert!(meta.phase_obs);
        assert_eq!(agent.extra(), 17);
        let mut c = vclight_rl::policy::ModelController::load("m", tmp.path()).unwrap();
        let mut env = Env::new(vclight_sim::NativeBackend::default(), cfg.env).unwrap();
        let sc = Scenario {
            testbed: Arc::new(Testbed::paper()),
            trips: Arc::new(Vec::new()),
            seed: 1,
        };
        env.reset(&sc).unwrap();
        for _ in 0..3 {
            let d = c.try_decide(&env.exact_view()).unwrap();
            env.step_for(d.phase, d.green_s).unwrap();
        }
        assert_eq!(env.phase_features().len(), 17);
        let plain = TrainConfig {
            init: Some(tmp.path().to_path_buf()),
            phase_obs: false,
            ..cfg.clone()
        };
        let e = initial_agent(&plain).unwrap_err().to_string();
        assert!(e.contains("takes the phase features"), "{e}");
    }
}
