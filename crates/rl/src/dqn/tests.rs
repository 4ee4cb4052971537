//! The DQN agent's tests: targets, truncation, masks, replay, target syncs.

use super::*;

/// The agent's targets are [`td_targets`] of its two networks' Q-values: after a
/// step the online net differs from the target, and Double DQN takes the online
/// net's argmax.
#[test]
fn agent_targets_use_online_argmax_and_target_values() {
    let mut agent = DqnAgent::new(DqnConfig::default(), 12, 10, 5).unwrap();
    let d = Device::Cpu;
    let b = 4;
    let xs: Vec<f32> = (0..b * 360)
        .map(|j| (j as f32 * 0.37).cos().abs())
        .collect();
    let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
    let a = Tensor::from_vec(vec![0u32, 1, 2, 3], b, &d).unwrap();
    let r = Tensor::from_vec(vec![5.0f32, -5.0, 3.0, 1.0], b, &d).unwrap();
    let done = Tensor::from_vec(vec![0f32, 0.0, 1.0, 0.0], b, &d).unwrap();
    for _ in 0..3 {
        agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
    }
    let q_online: Vec<f32> = agent.q_values(&xs).unwrap().concat();
    let q_target = agent.target_frozen.forward(&xs).unwrap();
    assert_ne!(q_online, q_target);
    let y = agent
        .targets(&r, &x, &done)
        .unwrap()
        .to_vec1::<f32>()
        .unwrap();
    let rs = [5.0, -5.0, 3.0, 1.0];
    let want = td_targets(&rs, &[1.0, 1.0, 0.0, 1.0], &q_online, &q_target, 0.99, true);
    for (g, w) in y.iter().zip(&want) {
        assert!((g - w).abs() < 1e-4, "{y:?} vs {want:?}");
    }
    assert_eq!(y[2], 3.0);
}

/// Masked targets (a junction with the first `v` of a padded model's 8 actions):
/// each row's target is [`td_targets`] over its first `v` Q-values only — computed
/// here from the two networks' rows cut to those — for Double DQN and plain max
/// alike; with every action valid it is the unmasked target.
#[test]
fn masked_targets_take_the_junctions_own_actions() {
    for double in [true, false] {
        let cfg = DqnConfig {
            double,
            ..Default::default()
        };
        let mut agent = DqnAgent::new(cfg, 12, 10, 6).unwrap();
        let d = Device::Cpu;
        let b = 3;
        let xs: Vec<f32> = (0..b * 360)
            .map(|j| (j as f32 * 0.21).sin().abs())
            .collect();
        let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
        let a = Tensor::from_vec(vec![0u32, 1, 0], b, &d).unwrap();
        let r = Tensor::from_vec(vec![1.0f32, 2.0, 3.0], b, &d).unwrap();
        let done = Tensor::zeros(b, candle_core::DType::F32, &d).unwrap();
        for _ in 0..2 {
            agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
        }
        let q_online: Vec<f32> = agent.q_values(&xs).unwrap().concat();
        let q_target = agent.target_frozen.forward(&xs).unwrap();
        let valid = [2u32, 3, 8];
        let y = agent
            .targets_valid(&r, (&x, Some(&valid)), &done)
            .unwrap()
            .to_vec1::<f32>()
            .unwrap();
        for k in 0..b {
            let v = valid[k] as usize;
            let row = |q: &[f32]| q[k * 8..k * 8 + v].to_vec();
            let on = if double { row(&q_online) } else { Vec::new() };
            let rk = [1.0f32, 2.0, 3.0][k];
            let want = td_targets(&[rk], &[1.0], &on, &row(&q_target), 0.99, double);
            assert!(
                (y[k] - want[0]).abs() < 1e-5,
                "{double} {k}: {} vs {}",
                y[k],
                want[0]
            );
        }
        let all = agent
            .targets_valid(&r, (&x, Some(&[ALL_VALID; 3])), &done)
            .unwrap()
            .to_vec1::<f32>()
            .unwrap();
        let plain = agent
            .targets(&r, &x, &done)
            .unwrap()
            .to_vec1::<f32>()
            .unwrap();
        assert_eq!(all, plain);
    }
}

/// A transition the horizon cut bootstraps from s′ (the loss of the sampled batch
/// is the loss with `done` = 0); under `truncation = "terminal"` it does not
/// (`done` = 1); a terminal one never does.
#[test]
fn truncation_bootstraps_and_terminal_does_not() {
    assert!(DqnConfig::default().bootstraps(false, true));
    assert!(!DqnConfig::default().bootstraps(true, false));
    let old = DqnConfig {
        truncation: Truncation::Terminal,
        ..Default::default()
    };
    assert!(!old.bootstraps(false, true) && old.bootstraps(false, false));
    let norm = Normaliser {
        maxima: [1.0; 3],
        frozen: true,
        clip: true,
    };
    let d = Device::Cpu;
    let s: Vec<f32> = (0..360).map(|j| (j as f32 * 0.21).sin().abs()).collect();
    let s2: Vec<f32> = s.iter().map(|v| 1.0 - v).collect();
    let x = Tensor::from_slice(&s, (1, 3, 12, 10), &d).unwrap();
    let x2 = Tensor::from_slice(&s2, (1, 3, 12, 10), &d).unwrap();
    let act = Tensor::from_vec(vec![2u32], 1, &d).unwrap();
    let rew = Tensor::from_vec(vec![0.5f32], 1, &d).unwrap();
    let flag = |v: f32| Tensor::from_vec(vec![v], 1, &d).unwrap();
    for (truncation, end, done) in [
        (Truncation::Bootstrap, Ending::Truncated, 0.0),
        (Truncation::Terminal, Ending::Truncated, 1.0),
        (Truncation::Bootstrap, Ending::Terminal, 1.0),
    ] {
        let cfg = DqnConfig {
            truncation,
            batch: 1,
            replay: 4,
            dropout: 0.0,
            ..Default::default()
        };
        let mut agent = DqnAgent::new(cfg, 12, 10, 9).unwrap();
        agent.replay.push(&s, 2, 0.5, &s2, end);
        let want = agent
            .loss(&x, &act, &rew, &x2, &flag(done), None)
            .unwrap()
            .to_scalar::<f32>()
            .unwrap();
        let other = agent
            .loss(&x, &act, &rew, &x2, &flag(1.0 - done), None)
            .unwrap()
            .to_scalar::<f32>()
            .unwrap();
        assert!((want - other).abs() > 1e-6, "the two targets must differ");
        let got = agent.train_step(&norm, &mut init_rng(1)).unwrap().unwrap();
        assert!(
            (got - want).abs() < 1e-6,
            "{truncation:?} {end:?}: {got} vs {want}"
        );
    }
}

/// Clipping bounds the gradient norm that reaches Adam: after one step Adam's
/// first moment is (1 − β1)·g, so |m| / 0.1 is the norm of the gradient applied,
/// at most `max_grad_norm` while the raw norm is far above it; unclipped it is the
/// raw norm.
#[test]
fn clipping_bounds_the_gradient_norm() {
    let d = Device::Cpu;
    let b = 4;
    let xs: Vec<f32> = (0..b * 360)
        .map(|j| (j as f32 * 0.13).sin().abs())
        .collect();
    let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
    let a = Tensor::from_vec(vec![0u32, 1, 2, 3], b, &d).unwrap();
    let r = Tensor::from_vec(vec![100.0f32; 4], b, &d).unwrap();
    let done = Tensor::from_vec(vec![1.0f32; 4], b, &d).unwrap();
    for max in [1e-3, 0.0] {
        let cfg = DqnConfig {
            max_grad_norm: max,
            ..Default::default()
        };
        let mut agent = DqnAgent::new(cfg, 12, 10, 4).unwrap();
        agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
        let m: f64 = agent
            .opt
            .m
            .iter()
            .flatten()
            .map(|&v| (v as f64).powi(2))
            .sum();
        let applied = m.sqrt() / (1.0 - agent.opt.cfg.beta1);
        let raw = agent.last_grad_norm;
        assert!(raw > 0.1, "raw norm {raw}");
        if max > 0.0 {
            assert!(applied <= max * 1.001, "applied {applied} > {max}");
        } else {
            assert!((applied - raw).abs() <= 1e-3 * raw, "{applied} vs {raw}");
        }
    }
}

/// The target follows the online net every `target_sync_steps` gradient steps,
/// not before; with 0 it syncs only at the end of an episode's pass.
#[test]
fn target_syncs_every_n_steps() {
    let d = Device::Cpu;
    let b = 2;
    let xs: Vec<f32> = (0..b * 360)
        .map(|j| (j as f32 * 0.29).sin().abs())
        .collect();
    let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
    let a = Tensor::from_vec(vec![0u32, 5], b, &d).unwrap();
    let r = Tensor::from_vec(vec![1.0f32, -1.0], b, &d).unwrap();
    let done = Tensor::from_vec(vec![0.0f32; 2], b, &d).unwrap();
    let synced = |g: &DqnAgent| {
        g.target_frozen.forward(&xs).unwrap() == g.freeze().unwrap().forward(&xs).unwrap()
    };
    for every in [3usize, 0] {
        let cfg = DqnConfig {
            target_sync_steps: every,
            ..Default::default()
        };
        let mut agent = DqnAgent::new(cfg, 12, 10, 2).unwrap();
        assert!(synced(&agent));
        for step in 1..=3 {
            agent.train_batch(&x, &a, &r, &x, &done, None).unwrap();
            assert_eq!(
                synced(&agent),
                every == 3 && step == 3,
                "every {every} step {step}"
            );
        }
        agent.end_of_episode().unwrap();
        assert!(synced(&agent));
    }
}

#[test]
fn replay_ring_overwrites_oldest() {
    let mut r = Replay::new(3, 2);
    for i in 0..5 {
        r.push(
            &[i as f32, 0.0],
            i,
            i as f32,
            &[0.0, 0.0],
            Ending::Continues,
        );
    }
    assert_eq!(r.len, 3);
    assert_eq!(r.actions, vec![3, 4, 2]);
}

/// A two-action toy problem with a known best action: the state's first cell says
/// which action pays 1 (the other pays 0), every transition is terminal. DQN must
/// learn to pick the paying action in both states.
#[test]
fn learns_a_toy_problem() {
    let cfg = DqnConfig {
        lr: 1e-3,
        batch: 32,
        replay: 512,
        dropout: 0.0,
        ..Default::default()
    };
    let mut agent = DqnAgent::new(cfg, 2, 2, 7).unwrap();
    let mut rng = init_rng(11);
    let state = |k: usize| {
        let mut s = vec![0.0f32; 12];
        s[0] = k as f32; // channel 0, lane 0, cell 0
        s[4] = 1.0 - k as f32;
        s
    };
    let norm = Normaliser {
        maxima: [1.0; 3],
        frozen: true,
        clip: true,
    };
    for _ in 0..400 {
        let k = rng.random_range(0..2usize);
        let a = rng.random_range(0..2u32) * 3; // actions 0 and 3 only
        let r = if (a == 0) == (k == 0) { 1.0 } else { 0.0 };
        agent
            .replay
            .push(&state(k), a, r, &state(k), Ending::Terminal);
    }
    for _ in 0..300 {
        agent.train_step(&norm, &mut rng).unwrap();
    }
    for k in 0..2 {
        let q = &agent.q_values(&state(k)).unwrap()[0];
        let (q0, q3) = (q[0], q[3]);
        if k == 0 {
            assert!(q0 > q3 + 0.3, "state 0: {q:?}");
        } else {
            assert!(q3 > q0 + 0.3, "state 1: {q:?}");
        }
    }
}

#[test]
fn batch_halves_make_the_whole_batch_step() {
    // The training path (two halves forward and backward on two threads, masks
    // included) has the whole batch's loss and gradients.
    let cfg = DqnConfig::default();
    let mut whole = DqnAgent::new(cfg, 12, 10, 3).unwrap();
    let d = Device::Cpu;
    let b = 9; // odd: halves of 5 and 4
    let xs: Vec<f32> = (0..b * 360)
        .map(|j| (j as f32 * 0.11).sin().abs())
        .collect();
    let x = Tensor::from_slice(&xs, (b, 3, 12, 10), &d).unwrap();
    let x2 = (&x * 0.5).unwrap();
    let a = Tensor::from_vec((0..b as u32).map(|i| i % 8).collect::<Vec<_>>(), b, &d).unwrap();
    let r = Tensor::from_vec(
        (0..b).map(|i| i as f32 * 0.07 - 0.2).collect::<Vec<_>>(),
        b,
        &d,
    )
    .unwrap();
    let done = Tensor::from_vec(
        (0..b)
            .map(|i| (i % 3 == 0) as u8 as f32)
            .collect::<Vec<_>>(),
        b,
        &d,
    )
    .unwrap();
    let m: Vec<f32> = (0..b * 128)
        .map(|i| if i % 10 == 0 { 0.0 } else { 1.0 / 0.9 })
        .collect();
    let mask = Tensor::from_vec(m, (b, 128), &d).unwrap();
    let l = whole.loss(&x, &a, &r, &x2, &done, Some(&mask)).unwrap();
    let g = l.backward().unwrap();
    let (l2, parts) = whole
        .split_gradients(&x, &a, &r, (&x2, None), &done, Some(&mask))
        .unwrap();
    assert_eq!(parts.len(), 2);
    assert!((l.to_scalar::<f32>().unwrap() - l2).abs() < 1e-6);
    for (name, v) in &whole.params.vars {
        let flat = |g: &GradStore| {
            g.get(v.as_tensor())
                .unwrap()
                .flatten_all()
                .unwrap()
                .to_vec1::<f32>()
                .unwrap()
        };
        let want = flat(&g);
        let (h0, h1) = (flat(&parts[0]), flat(&parts[1]));
        for k in 0..want.len() {
            let got = h0[k] + h1[k];
            assert!(
                (got - want[k]).abs() <= 1e-6 + 1e-4 * want[k].abs(),
                "{name}[{k}]: {got} vs {want:?}",
                want = want[k]
            );
        }
    }
    // And train_batch steps with them.
    whole
        .train_batch(&x, &a, &r, &x2, &done, Some(&mask))
        .unwrap();
    assert_eq!(whole.opt.t, 1);
}
