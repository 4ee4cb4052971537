//! PPO loss and gradients against PyTorch's, for the same weights and batch (the
//! fixtures were made by the reference script's `--parity` mode with PyTorch 2.15 and
//! are copied into `tests/data`).

use candle_core::{DType, Device, Tensor};
use vclight_rl::ppo::{PpoAgent, PpoConfig};

fn data(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn ppo_loss_and_gradients_match_pytorch() {
    let d = Device::Cpu;
    let agent = PpoAgent::new(PpoConfig::default(), 12, 10, 0).unwrap();
    let weights = candle_core::safetensors::load(data("parity_ppo.safetensors"), &d).unwrap();
    assert_eq!(weights.len(), agent.params.vars.len());
    for (name, var) in &agent.params.vars {
        let w = weights
            .get(name)
            .unwrap_or_else(|| panic!("fixture lacks {name}"));
        assert_eq!(w.dims(), var.dims(), "{name}");
        var.set(w).unwrap();
    }
    let inp = candle_core::safetensors::load(data("parity_inputs.safetensors"), &d).unwrap();
    let x = &inp["x"];
    let actions = inp["actions"].to_dtype(DType::U32).unwrap();
    let l = agent
        .loss(
            x,
            &actions,
            &inp["old_log_prob"],
            &inp["advantages"],
            &inp["returns"],
        )
        .unwrap();
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data("parity.json")).unwrap()).unwrap();
    let f = |t: &Tensor| t.to_scalar::<f32>().unwrap() as f64;
    for (got, key) in [
        (f(&l.total), "loss"),
        (f(&l.policy), "policy_loss"),
        (f(&l.value), "value_loss"),
        (f(&l.entropy), "entropy"),
    ] {
        let w = want[key].as_f64().unwrap();
        assert!(
            (got - w).abs() < 1e-5 * (1.0 + w.abs()),
            "{key}: {got} vs PyTorch {w}"
        );
    }
    let grads = l.total.backward().unwrap();
    let torch = candle_core::safetensors::load(data("parity_grads.safetensors"), &d).unwrap();
    for (name, var) in &agent.params.vars {
        let g: Vec<f32> = grads
            .get(var.as_tensor())
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1()
            .unwrap();
        let t: Vec<f32> = torch[name].flatten_all().unwrap().to_vec1().unwrap();
        let scale = t.iter().map(|x| x.abs()).fold(0.0f32, f32::max).max(1e-12);
        let worst = g
            .iter()
            .zip(&t)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(
            worst <= 1e-3 * scale,
            "{name}: max |Δgrad| {worst} vs max |grad| {scale}"
        );
        let sum_g: f32 = g.iter().map(|x| x.abs()).sum();
        let sum_t: f32 = t.iter().map(|x| x.abs()).sum();
        assert!(
            (sum_g - sum_t).abs() <= 1e-3 * sum_t,
            "{name}: Σ|g| {sum_g} vs {sum_t}"
        );
    }
}
