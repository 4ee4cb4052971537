//! Tests of the layers and networks against candle's own ops and PyTorch's shapes.
use super::*;

fn dev() -> Device {
    Device::Cpu
}

#[test]
fn output_shapes_for_any_partition() {
    for (lanes, cells) in [(12, 10), (12, 1), (12, 16)] {
        let mut p = Params::default();
        let mut rng = init_rng(1);
        let a = PpoNet::new(&mut p, "actor", lanes, cells, 8, &mut rng, &dev()).unwrap();
        let c = PpoNet::new(&mut p, "critic", lanes, cells, 1, &mut rng, &dev()).unwrap();
        let q = DqnNet::new(&mut p, "q", lanes, cells, 0.1, &mut rng, &dev()).unwrap();
        let x = Tensor::ones((4, 3, lanes, cells), DType::F32, &dev()).unwrap();
        assert_eq!(a.forward(&x).unwrap().dims(), &[4, 8]);
        assert_eq!(c.forward(&x).unwrap().dims(), &[4, 1]);
        assert_eq!(q.forward(&x).unwrap().dims(), &[4, 8]);
    }
    // Flatten sizes at 12×10 as in PyTorch: 576 (PPO) and 128 (DQN).
    let mut p = Params::default();
    let mut rng = init_rng(1);
    PpoNet::new(&mut p, "a", 12, 10, 8, &mut rng, &dev()).unwrap();
    DqnNet::new(&mut p, "q", 12, 10, 0.1, &mut rng, &dev()).unwrap();
    assert_eq!(p.get("a.l1.weight").unwrap().dims(), &[128, 576]);
    assert_eq!(p.get("q.l1.weight").unwrap().dims(), &[128, 128]);
}

#[test]
fn conv_matches_direct_sum() {
    // A 2×2 conv, padding 1, on a 1×1×2×3 input, against the definition.
    let mut p = Params::default();
    let mut rng = init_rng(3);
    let conv = Conv::new(&mut p, "c", 1, 2, 2, 1, &mut rng, &dev()).unwrap();
    let xs = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0];
    let x = Tensor::from_slice(&xs, (1, 1, 2, 3), &dev()).unwrap();
    let y = conv.forward(&x).unwrap();
    assert_eq!(y.dims(), &[1, 2, 3, 4]);
    let w: Vec<f32> = conv.weight.flatten_all().unwrap().to_vec1().unwrap();
    let b: Vec<f32> = conv.bias.to_vec1().unwrap();
    let y: Vec<f32> = y.flatten_all().unwrap().to_vec1().unwrap();
    let at = |r: i64, c: i64| {
        if (0..2).contains(&r) && (0..3).contains(&c) {
            xs[(r * 3 + c) as usize]
        } else {
            0.0
        }
    };
    for o in 0..2 {
        for i in 0..3i64 {
            for j in 0..4i64 {
                let mut s = b[o];
                for ky in 0..2i64 {
                    for kx in 0..2i64 {
                        s += w[o * 4 + (ky * 2 + kx) as usize] * at(i - 1 + ky, j - 1 + kx);
                    }
                }
                let got = y[o * 12 + (i * 4 + j) as usize];
                assert!((got - s).abs() < 1e-5, "o{o} ({i},{j}): {got} vs {s}");
            }
        }
    }
}

/// Finite-difference gradient check of every layer we wrote, on odd sizes.
#[test]
fn gradients_match_finite_differences() {
    let d = dev();
    let mut p = Params::default();
    let mut rng = init_rng(5);
    let conv = Conv::new(&mut p, "c", 2, 3, 3, 1, &mut rng, &d).unwrap();
    let lin = Linear::new(&mut p, "l", 6, 2, &mut rng, &d).unwrap(); // 3 channels × 2 × 1
    let xs: Vec<f32> = (0..2 * 5 * 3).map(|i| ((i as f32) * 0.37).sin()).collect();
    let x = Var::from_tensor(&Tensor::from_slice(&xs, (1, 2, 5, 3), &d).unwrap()).unwrap();
    let f = |x: &Tensor| -> Tensor {
        let y = max_pool2(&conv.forward(x).unwrap().relu().unwrap()).unwrap(); // [1,3,2,1]
        let y = lin.forward(&y.flatten_from(1).unwrap()).unwrap();
        (y.sqr().unwrap().sum_all().unwrap() * 0.5).unwrap()
    };
    let loss = f(x.as_tensor());
    let grads = loss.backward().unwrap();
    let check = |v: &Var, name: &str| {
        let g: Vec<f32> = grads
            .get(v.as_tensor())
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1()
            .unwrap();
        let base: Vec<f32> = v.flatten_all().unwrap().to_vec1().unwrap();
        let shape = v.shape().clone();
        for k in (0..base.len()).step_by(base.len().div_ceil(12)) {
            let eps = 1e-2f32;
            let mut up = base.clone();
            up[k] += eps;
            let mut dn = base.clone();
            dn[k] -= eps;
            v.set(&Tensor::from_vec(up, shape.clone(), &d).unwrap())
                .unwrap();
            let lu: f32 = f(x.as_tensor()).to_scalar().unwrap();
            v.set(&Tensor::from_vec(dn, shape.clone(), &d).unwrap())
                .unwrap();
            let ld: f32 = f(x.as_tensor()).to_scalar().unwrap();
            v.set(&Tensor::from_vec(base.clone(), shape.clone(), &d).unwrap())
                .unwrap();
            let fd = (lu - ld) / (2.0 * eps);
            assert!(
                (fd - g[k]).abs() <= 2e-2 * (1.0 + fd.abs()),
                "{name}[{k}]: analytic {} vs numeric {fd}",
                g[k]
            );
        }
    };
    check(&conv.weight, "conv.weight");
    check(&conv.bias, "conv.bias");
    check(&lin.weight, "lin.weight");
    check(&x, "input");
}

/// The hand-written im2col and pool kernels equal the composite-op versions, values
/// and gradients, on odd and sub-2 sizes.
#[test]
fn kernels_equal_composite_ops() {
    let d = dev();
    for (h, w, c, k, pad) in [
        (5usize, 3usize, 2usize, 3usize, 1usize),
        (4, 1, 3, 2, 1),
        (1, 1, 2, 3, 1),
        (7, 6, 4, 2, 1),
    ] {
        let mut p = Params::default();
        let mut rng = init_rng(h as u64 * 31 + w as u64);
        let conv = Conv::new(&mut p, "c", c, 5, k, pad, &mut rng, &d).unwrap();
        let xs: Vec<f32> = (0..2 * h * w * c)
            .map(|i| ((i as f32) * 0.61).sin())
            .collect();
        let x = Var::from_tensor(&Tensor::from_slice(&xs, (2, h, w, c), &d).unwrap()).unwrap();
        let run = |fast: bool| {
            let y = if fast {
                conv.forward_nhwc(x.as_tensor())
            } else {
                conv.forward_nhwc_composite(x.as_tensor())
            }
            .unwrap();
            let y = y.relu().unwrap();
            let z = if fast {
                max_pool2_nhwc(&y)
            } else {
                max_pool2_nhwc_composite(&y)
            }
            .unwrap();
            let loss = (z.sqr().unwrap().sum_all().unwrap() * 0.5).unwrap();
            let g = loss.backward().unwrap();
            let flat = |t: &Tensor| t.flatten_all().unwrap().to_vec1::<f32>().unwrap();
            (
                flat(&z),
                flat(g.get(x.as_tensor()).unwrap()),
                flat(g.get(conv.weight.as_tensor()).unwrap()),
                flat(g.get(conv.bias.as_tensor()).unwrap()),
            )
        };
        let (a, b) = (run(true), run(false));
        let close = |u: &[f32], v: &[f32], what: &str| {
            assert_eq!(u.len(), v.len(), "{what}");
            for (x, y) in u.iter().zip(v) {
                assert!(
                    (x - y).abs() <= 1e-5 * (1.0 + y.abs()),
                    "{what} ({h}x{w}x{c} k{k}): {x} vs {y}"
                );
            }
        };
        close(&a.0, &b.0, "output");
        close(&a.1, &b.1, "input grad");
        close(&a.2, &b.2, "weight grad");
        close(&a.3, &b.3, "bias grad");
    }
}

#[test]
fn pool_routes_gradient_like_pytorch() {
    // 3×3 input, floor mode: one 2×2 window over rows/cols 0–1; its max (value 5 at
    // (1,1)) gets gradient 1, everything else 0 (candle's max_pool2d would give 0.25).
    let d = dev();
    let x = Var::from_tensor(
        &Tensor::from_slice(
            &[1.0f32, 2.0, 9.0, 3.0, 5.0, 9.0, 9.0, 9.0, 9.0],
            (1, 1, 3, 3),
            &d,
        )
        .unwrap(),
    )
    .unwrap();
    let y = max_pool2(x.as_tensor()).unwrap();
    assert_eq!(y.dims(), &[1, 1, 1, 1]);
    let g = y.sum_all().unwrap().backward().unwrap();
    let g: Vec<f32> = g
        .get(x.as_tensor())
        .unwrap()
        .flatten_all()
        .unwrap()
        .to_vec1()
        .unwrap();
    assert_eq!(g, vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
}

#[test]
fn architectures_have_pytorchs_names_and_shapes() {
    // The reference networks at the testbed's [3, 12, 10] input (Tables 4–5;
    // PyTorch's flatten sizes: 64·3·3 = 576 for PPO after two k=2 p=1 conv+pool
    // stages 12×10 → 13×11 → 6×5 → 7×6 → 3×3, and 128·1·1 = 128 for the DQN after
    // three k=3 p=1 conv+pool stages 12×10 → 6×5 → 3×2 → 1×1).
    let shapes = |arch: &[Stage], out: usize| {
        let mut p = Params::default();
        Net::new(
            arch,
            &mut p,
            "n",
            12,
            10,
            out,
            &mut init_rng(0),
            &Device::Cpu,
        )
        .unwrap();
        p.vars
            .iter()
            .map(|(n, v)| (n.clone(), v.dims().to_vec()))
            .collect::<Vec<_>>()
    };
    let want = |v: &[(&str, &[usize])]| {
        v.iter()
            .map(|(n, d)| (format!("n.{n}"), d.to_vec()))
            .collect::<Vec<_>>()
    };
    assert_eq!(
        shapes(&PPO_ARCH, 8),
        want(&[
            ("c1.weight", &[32, 3, 2, 2]),
            ("c1.bias", &[32]),
            ("c2.weight", &[64, 32, 2, 2]),
            ("c2.bias", &[64]),
            ("l1.weight", &[128, 576]),
            ("l1.bias", &[128]),
            ("l2.weight", &[256, 128]),
            ("l2.bias", &[256]),
            ("l3.weight", &[8, 256]),
            ("l3.bias", &[8]),
        ])
    );
    assert_eq!(
        shapes(&DQN_ARCH, 8),
        want(&[
            ("c1.weight", &[32, 3, 3, 3]),
            ("c1.bias", &[32]),
            ("c2.weight", &[64, 32, 3, 3]),
            ("c2.bias", &[64]),
            ("c3.weight", &[128, 64, 3, 3]),
            ("c3.bias", &[128]),
            ("l1.weight", &[128, 128]),
            ("l1.bias", &[128]),
            ("l2.weight", &[8, 128]),
            ("l2.bias", &[8]),
        ])
    );
}
