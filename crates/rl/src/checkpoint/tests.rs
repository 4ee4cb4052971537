use super::*;
use crate::dqn::Ending;
use crate::nets::init_rng;
use rand::Rng;

fn meta(agent: &Agent) -> Meta {
    let (lanes, cells) = agent.shape();
    Meta {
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
        lanes,
        cells,
        normaliser: Normaliser {
            maxima: [3.0, 15.0, 1.2],
            frozen: false,
            clip: true,
        },
        episode: 7,
        rngs: vec![RngState::of(&init_rng(5))],
        optimizer_steps: 0,
        ppo: match agent {
            Agent::Ppo(a) => Some(a.cfg),
            _ => None,
        },
        dqn: match agent {
            Agent::Dqn(a) => Some(a.cfg),
            _ => None,
        },
        replay: match agent {
            Agent::Dqn(a) => Some((a.replay.len, a.replay.pos)),
            _ => None,
        },
        config: serde_json::json!({"note": "test"}),
        summary: serde_json::Value::Null,
    }
}

fn states() -> Vec<f32> {
    (0..4 * 360)
        .map(|i| ((i as f32) * 0.11).sin().abs())
        .collect()
}

#[test]
fn round_trip_gives_identical_actions_and_rng() {
    let tmp = tempfile::tempdir().unwrap();
    for agent in [
        Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 3).unwrap()),
        Agent::Dqn(
            DqnAgent::new(
                DqnConfig {
                    replay: 50,
                    ..Default::default()
                },
                12,
                10,
                3,
            )
            .unwrap(),
        ),
    ] {
        let dir = tmp.path().join(format!("{}", agent.algo()));
        let mut agent = agent;
        if let Agent::Dqn(a) = &mut agent {
            for k in 0..2 {
                let end = [Ending::Continues, Ending::Truncated][k];
                a.replay
                    .push(&vec![0.5; 360], 3, 1.0, &vec![0.25 * k as f32; 360], end);
            }
            // One step: the online net moves, the target stays behind.
            a.cfg.batch = 2;
            let norm = vclight_core::state::Normaliser::default();
            a.train_step(&norm, &mut init_rng(1)).unwrap().unwrap();
        }
        let mut m = meta(&agent);
        let mut rng = init_rng(9);
        let _: u64 = rng.random();
        m.rngs = vec![RngState::of(&rng)];
        save(&dir, &agent, &m).unwrap();
        // Saving again replaces the checkpoint.
        save(&dir, &agent, &m).unwrap();
        let (back, m2) = load(&dir).unwrap();
        assert_eq!(m2, m);
        assert_eq!(
            back.greedy(&states()).unwrap(),
            agent.greedy(&states()).unwrap()
        );
        let mut r2 = m2.rngs[0].restore().unwrap();
        assert_eq!(r2.random::<u64>(), rng.random::<u64>());
        if let (Agent::Dqn(a), Agent::Dqn(b)) = (&agent, &back) {
            assert_eq!(a.replay, b.replay);
            // The same TD loss: the target network came back too.
            let d = candle_core::Device::Cpu;
            let x = crate::nets::states_tensor(&states(), 12, 10, &d).unwrap();
            let x2 = (&x * 0.5).unwrap();
            let act = candle_core::Tensor::from_vec(vec![1u32, 2, 3, 4], 4, &d).unwrap();
            let r = candle_core::Tensor::from_vec(vec![0.5f32; 4], 4, &d).unwrap();
            let done = candle_core::Tensor::from_vec(vec![0f32; 4], 4, &d).unwrap();
            let loss = |g: &DqnAgent| {
                g.loss(&x, &act, &r, &x2, &done, None)
                    .unwrap()
                    .to_scalar::<f32>()
                    .unwrap()
            };
            assert_eq!(loss(a), loss(b));
        }
    }
}

#[test]
fn truncated_or_mismatched_files_are_clear_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ck");
    let agent = Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 3).unwrap());
    save(&dir, &agent, &meta(&agent)).unwrap();
    let w = dir.join("weights.safetensors");
    let bytes = std::fs::read(&w).unwrap();
    std::fs::write(&w, &bytes[..bytes.len() / 2]).unwrap();
    let e = load(&dir).unwrap_err().to_string();
    assert!(
        e.contains("weights.safetensors") && e.contains("unusable"),
        "{e}"
    );
    // A checkpoint of another shape than its metadata says.
    save(&dir, &agent, &meta(&agent)).unwrap();
    let mut m = meta(&agent);
    m.partition = PartitionSpec {
        cells: 16,
        ..m.partition
    };
    m.cells = 16;
    write_json(&dir.join("checkpoint.json"), &m).unwrap();
    let e = load(&dir).unwrap_err().to_string();
    assert!(e.contains("shape"), "{e}");
    assert!(load(&tmp.path().join("nothing"))
        .unwrap_err()
        .to_string()
        .contains("checkpoint.json"));
}

/// A checkpoint whose weights hold a NaN (or an infinity, in Adam's moments) is
/// refused, naming the file and the tensor.
#[test]
fn non_finite_tensors_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ck");
    let agent = Agent::Ppo(PpoAgent::new(PpoConfig::default(), 12, 10, 3).unwrap());
    for (file, bad) in [
        ("weights.safetensors", f32::NAN),
        ("optimizer.safetensors", f32::INFINITY),
    ] {
        save(&dir, &agent, &meta(&agent)).unwrap();
        assert!(load(&dir).is_ok());
        let path = dir.join(file);
        let mut map = load_tensors(&path).unwrap();
        let mut names: Vec<String> = map.keys().cloned().collect();
        names.sort();
        let name = names[0].clone();
        let t = &map[&name];
        let mut v: Vec<f32> = t.flatten_all().unwrap().to_vec1().unwrap();
        v[1] = bad;
        let poisoned = Tensor::from_vec(v, t.shape(), &Device::Cpu).unwrap();
        map.insert(name.clone(), poisoned);
        candle_core::safetensors::save(&map, &path).unwrap();
        let e = load(&dir).unwrap_err().to_string();
        assert!(
            e.contains(file) && e.contains(&name) && e.contains("non-finite"),
            "{e}"
        );
    }
}
