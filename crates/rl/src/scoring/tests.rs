use super::*;
use crate::nets::init_rng;
use crate::ppo::{Design, PpoAgent, PpoConfig, Step};

const CELLS: usize = 4;

/// A net of `lanes` rows and `actions` actions, weights from seed 7 (the same weights
/// at every shape: no parameter's size depends on rows or actions).
fn net(lanes: usize, actions: usize, phase_obs: bool, critic: bool) -> ScoringNet {
    net_with(lanes, actions, (phase_obs, false), critic)
}

/// [`net`] with the phase features and the exit features each on or off.
fn net_with(
    lanes: usize,
    actions: usize,
    (phase_obs, exit_obs): (bool, bool),
    critic: bool,
) -> ScoringNet {
    let shape = ScoringShape {
        lanes,
        cells: CELLS,
        actions,
        phase_obs,
        exit_obs,
        critic,
    };
    let mut p = Params::default();
    ScoringNet::new(&mut p, "a", shape, &mut init_rng(7), &Device::Cpu).unwrap()
}

/// One junction: rows' values, per action its rows, phase features.
struct Junction {
    rows: Vec<[f32; 3 * CELLS]>,
    serves: Vec<Vec<usize>>,
    running: usize,
    elapsed: f32,
    since: Vec<f32>,
    exits: Vec<f32>,
}

fn junction() -> Junction {
    let rows = (0..3)
        .map(|l| std::array::from_fn(|i| ((l * 7 + i * 3) % 10) as f32 / 10.0))
        .collect();
    Junction {
        rows,
        serves: vec![vec![0, 2], vec![1]],
        running: 1,
        elapsed: 0.4,
        since: vec![0.7, 0.0],
        exits: vec![0.2, 0.9],
    }
}

/// The junction as the input of a model of `lanes` rows and `actions` actions (its own
/// rows and actions first, the rest zero), with the phase features or not.
fn input(j: &Junction, lanes: usize, actions: usize, phase_obs: bool) -> Vec<f32> {
    input_with(j, lanes, actions, (phase_obs, false))
}

/// [`input`] with the phase features and the exit features each on or off.
fn input_with(
    j: &Junction,
    lanes: usize,
    actions: usize,
    (phase_obs, exit_obs): (bool, bool),
) -> Vec<f32> {
    let mut x = vec![0.0f32; 3 * lanes * CELLS];
    for (l, row) in j.rows.iter().enumerate() {
        for ch in 0..3 {
            x[(ch * lanes + l) * CELLS..][..CELLS]
                .copy_from_slice(&row[ch * CELLS..(ch + 1) * CELLS]);
        }
    }
    if phase_obs {
        let mut f = vec![0.0f32; 2 * actions + 1];
        f[j.running] = 1.0;
        f[actions] = j.elapsed;
        f[actions + 1..actions + 1 + j.since.len()].copy_from_slice(&j.since);
        x.extend(f);
    }
    if exit_obs {
        let mut f = vec![0.0f32; actions];
        f[..j.exits.len()].copy_from_slice(&j.exits);
        x.extend(f);
    }
    let mut inc = vec![0.0f32; actions * lanes];
    for (a, rows) in j.serves.iter().enumerate() {
        for &r in rows {
            inc[a * lanes + r] = 1.0;
        }
    }
    x.extend(inc);
    x
}

fn candle(n: &ScoringNet, x: &[f32]) -> Vec<f32> {
    let per = n.shape().input_len();
    let t = Tensor::from_slice(x, (x.len() / per, per), &Device::Cpu).unwrap();
    n.forward(&t)
        .unwrap()
        .flatten_all()
        .unwrap()
        .to_vec1()
        .unwrap()
}

fn close(a: &[f32], b: &[f32]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() < 1e-5, "{a:?} vs {b:?}");
    }
}

#[test]
fn candle_and_frozen_agree() {
    for flags in [(false, false), (true, false), (false, true), (true, true)] {
        for critic in [false, true] {
            let n = net_with(5, 4, flags, critic);
            let j = junction();
            let mut x = input_with(&j, 5, 4, flags);
            let mut other = junction();
            other.serves = vec![vec![0], vec![1, 2], vec![0, 1]];
            other.running = 2;
            other.since = vec![0.1, 0.2, 0.0];
            other.exits = vec![1.0, 0.0, 0.5];
            x.extend(input_with(&other, 5, 4, flags));
            let frozen = n.freeze().unwrap();
            assert_eq!(frozen.input_len(), x.len() / 2);
            close(&candle(&n, &x), &frozen.forward(&x).unwrap());
            // The shape is read back from the side-input count alone.
            let extra = x.len() / 2 - 3 * 5 * CELLS;
            assert_eq!(
                ScoringShape::from_extra(5, CELLS, 4, extra, critic).unwrap(),
                n.shape()
            );
        }
    }
    let e = ScoringShape::from_extra(5, CELLS, 4, 21, false).unwrap_err();
    assert!(e.to_string().contains("not 21"), "{e}");
}

/// An action's exit fill reaches its own logit only: the actor's logit of an action
/// reads its served rows, the context and its own features, so changing action 1's
/// exit moves action 1's logit and leaves action 0's exactly as it was; padding the
/// junction still changes nothing.
#[test]
fn exit_features_reach_their_own_action() {
    let flags = (true, true);
    let n = net_with(3, 2, flags, false);
    let j = junction();
    let base = candle(&n, &input_with(&j, 3, 2, flags));
    let mut full = junction();
    full.exits[1] = 0.0;
    let changed = candle(&n, &input_with(&full, 3, 2, flags));
    assert_eq!(base[0], changed[0]);
    assert!((base[1] - changed[1]).abs() > 1e-5, "{base:?} {changed:?}");
    let big = candle(&net_with(5, 4, flags, false), &input_with(&j, 5, 4, flags));
    close(&base, &big[..2]);
}

/// The junction alone and padded into a model of 5 rows and 4 actions give the same
/// logits for its 2 actions and the same value: padding is only batching.
#[test]
fn padding_changes_no_output_of_the_junction() {
    for phase_obs in [false, true] {
        let j = junction();
        let own = net(3, 2, phase_obs, false);
        let big = net(5, 4, phase_obs, false);
        let a = candle(&own, &input(&j, 3, 2, phase_obs));
        let b = candle(&big, &input(&j, 5, 4, phase_obs));
        close(&a, &b[..2]);
        let fa = own.freeze().unwrap().forward(&input(&j, 3, 2, phase_obs));
        close(&a, &fa.unwrap());
        let v3 = candle(&net(3, 2, phase_obs, true), &input(&j, 3, 2, phase_obs));
        let v5 = candle(&net(5, 4, phase_obs, true), &input(&j, 5, 4, phase_obs));
        close(&v3, &v5);
    }
}

/// Listing the rows in another order (with the incidence's columns) changes nothing;
/// listing the actions in another order (incidence rows and phase features) permutes
/// the logits the same way. So a model reads a junction by what its actions serve,
/// whatever order its rows and phases come in.
#[test]
fn row_order_is_irrelevant_and_action_order_permutes() {
    let n = net(3, 2, true, false);
    let j = junction();
    let base = candle(&n, &input(&j, 3, 2, true));
    // Rows rotated: row l becomes row l + 1 (mod 3).
    let mut r = junction();
    r.rows.rotate_right(1);
    r.serves = vec![vec![1, 0], vec![2]];
    close(&base, &candle(&n, &input(&r, 3, 2, true)));
    // Actions swapped.
    let mut s = junction();
    s.serves.swap(0, 1);
    s.since.swap(0, 1);
    s.running = 0;
    let swapped = candle(&n, &input(&s, 3, 2, true));
    close(&base, &[swapped[1], swapped[0]]);
    // A row no action serves is not read.
    let mut u = junction();
    u.rows.push([9.0; 3 * CELLS]);
    let n4 = net(4, 2, true, false);
    close(&base, &candle(&n4, &input(&u, 4, 2, true)));
    // A served row is: changing row 1 changes action 1's logit.
    let mut c = junction();
    c.rows[1] = [1.0; 3 * CELLS];
    let changed = candle(&n, &input(&c, 3, 2, true));
    assert!((changed[1] - base[1]).abs() > 1e-4, "{base:?} {changed:?}");
}

/// The PPO agent with this design: its frozen actor and critic are the candle ones, a
/// padded junction's masked update stays finite and lowers the loss it was fitted to.
#[test]
fn ppo_trains_the_phase_scoring_networks() {
    let cfg = PpoConfig {
        design: Design::PhaseScoring,
        minibatch: 8,
        ..PpoConfig::default()
    };
    let (lanes, actions) = (5, 4);
    let extra = 2 * actions + 1 + actions * lanes;
    let mut agent = PpoAgent::with_actions(cfg, lanes, CELLS, extra, actions, 3).unwrap();
    let j = junction();
    let xs: Vec<f32> = (0..8)
        .flat_map(|k| {
            let mut x = input(&j, lanes, actions, true);
            x[k] = 1.0;
            x
        })
        .collect();
    let (p, v) = agent.policy(&xs).unwrap();
    let (fp, fv) = agent.freeze().unwrap().policy(&xs).unwrap();
    close(&v, &fv);
    for (a, b) in p.iter().zip(&fp) {
        close(a, b);
    }
    let per = xs.len() / 8;
    let steps: Vec<Step> = (0..8)
        .map(|k| Step {
            state: xs[k * per..(k + 1) * per].to_vec(),
            action: (k % 2) as u32,
            log_prob: 0.5f32.ln(),
            value: 0.0,
            reward: if k % 2 == 0 { 1.0 } else { -1.0 },
            done: k == 7,
            valid: 2,
        })
        .collect();
    let probs = |a: &PpoAgent| a.freeze().unwrap().policy_valid(&xs, &[2; 8]).unwrap().0;
    let before = probs(&agent);
    let mut rng = init_rng(1);
    for _ in 0..5 {
        let st = agent
            .update(std::slice::from_ref(&steps), &[0.0], &mut rng)
            .unwrap();
        assert!(st.loss.is_finite(), "{st:?}");
    }
    let after = probs(&agent);
    // Action 0 was rewarded: its probability rose on the states where it was taken.
    let gain: f32 = (0..8).step_by(2).map(|k| after[k][0] - before[k][0]).sum();
    assert!(gain > 0.0, "{before:?} -> {after:?}");
    assert_eq!(after[0].len(), 2);
    // A side-input count that is neither form is refused.
    let bad = PpoAgent::with_actions(cfg, lanes, CELLS, extra - 1, actions, 3);
    assert!(bad.unwrap_err().to_string().contains("incidence"));
}
