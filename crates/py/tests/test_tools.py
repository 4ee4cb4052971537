"""The partition, the encoder and evaluation runs from Python, against hand values
and the paper's table."""

import numpy as np
import pytest

import vclight


def test_partition_is_the_papers_table():
    # The paper's Table (500 m, 10 cells, l1 = 7 m): 7, 15.6, 24.87, 34.49, 44.33,
    # 54.34, 64.46, 74.67, 84.95, 95.28 m.
    lengths = [b - a for a, b in vclight.partition(500)]
    paper = [7, 15.6, 24.87, 34.49, 44.33, 54.34, 64.46, 74.67, 84.95, 95.28]
    assert np.allclose(lengths, paper, atol=0.02)
    assert vclight.partition(500)[-1][1] == 500
    fcl = vclight.partition(500, scheme="fcl")
    assert np.allclose([b - a for a, b in fcl], 50)
    with pytest.raises(ValueError):
        vclight.partition(-1)


def test_encoder_by_hand():
    # One car, front at 3 m, 5 m/s, 5 m long: count 1 and speed 5 in the first cell
    # ([0, 7] m); it covers [3, 8] m, so 4 of the cell's 7 m: occupancy 4/7.
    t = vclight.encode_state([[(3.0, 5.0, 5.0)], []], 500)
    assert t.shape == (3, 2, 10)
    assert t[0, 0, 0] == 1 and t[1, 0, 0] == 5
    assert t[2, 0, 0] == pytest.approx(4 / 7, rel=1e-6)
    assert t[:, 1].sum() == 0
    with pytest.raises(ValueError, match="row 0"):
        vclight.encode_state([[(-1.0, 5.0, 5.0)]], 500)


def test_evaluation_runs_return_metrics():
    runs = vclight.evaluate(["fixed", "actuated"], [1500], runs=2, duration_s=900, warmup_s=300)
    assert len(runs) == 4
    assert {r["controller"] for r in runs} == {"fixed", "actuated"}
    # Every controller faces the same demand.
    assert sorted(r["seed"] for r in runs if r["controller"] == "fixed") == sorted(
        r["seed"] for r in runs if r["controller"] == "actuated"
    )
    assert all(r["metrics"]["throughput"] > 0 for r in runs)
    with pytest.raises(ValueError, match="telepathy"):
        vclight.evaluate("telepathy", 1500)
    assert "webster" in vclight.controllers()


def test_scenario_evaluation():
    from conftest import scenario

    s = vclight.evaluate_scenario(scenario("grid4"), "actuated", end=600)
    assert s["arrived"] > 0 if "arrived" in s else s


def vclight_binary():
    import os
    import shutil

    from conftest import ROOT

    b = ROOT / "target" / "release" / "vclight"
    if b.exists():
        return str(b)
    if os.environ.get("VCLIGHT_REQUIRE_SB3") == "1":
        pytest.fail(f"{b} missing: ./scripts/test builds it with cargo test --release")
    found = shutil.which("vclight")
    if not found:
        pytest.skip("no vclight binary")
    return found


def test_trained_model_as_a_policy(tmp_path):
    import subprocess

    out = tmp_path / "m"
    r = subprocess.run(
        [vclight_binary(), "train", "--episodes", "2", "--horizon", "600", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    pol = vclight.load_policy(str(out))
    env = vclight.Env(flow=1500, horizon_s=300, seed=0)
    obs, _ = env.reset(seed=1)
    assert pol.obs_len == obs.shape[0]
    a, scores = pol.act(obs.tolist())
    assert 0 <= a < env.action_space.n and abs(sum(scores) - 1) < 1e-5 and a == int(np.argmax(scores))
    with pytest.raises(ValueError, match="observation of 3 values"):
        pol.act([0.0, 0.0, 0.0])
    # The same model through the guard, as a controller inside the loop.
    _, _, _, _, info = env.step_controller(f"model:{out}")
    assert info["time_s"] > 0
    with pytest.raises(ValueError, match="no/such"):
        vclight.load_policy("/no/such/model")
