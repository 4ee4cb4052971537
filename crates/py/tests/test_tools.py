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


def _train_scenario(tmp_path, name, design):
    import subprocess

    from conftest import scenario

    out = tmp_path / f"{name}-{design}"
    r = subprocess.run(
        [vclight_binary(), "train", "--scenario", scenario(name), "--end", "300", "--episodes", "2",
         "--design", design, "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    return str(out)


def test_phase_scoring_model_acts_on_an_incidence_observation(tmp_path):
    from conftest import scenario

    pol = vclight.load_policy(_train_scenario(tmp_path, "tjunction", "phase-scoring"))
    env = vclight.parallel_env(scenario("tjunction"), incidence=True, end=300)
    obs, _ = env.reset(seed=1)
    x = obs["C"]["observation"]
    # The T junction: 5 rows, 2 actions, so the observation ends with 2 × 5 incidence
    # values (scenario_env_ends_observations_with_the_incidence has them by hand).
    assert pol.obs_len == x.shape[0]
    assert list(x[-10:]) == [1, 1, 0, 1, 1, 0, 0, 1, 0, 1]
    a, scores = pol.act(x.tolist())
    assert len(scores) == 2 and a == int(np.argmax(scores)) and abs(sum(scores) - 1) < 1e-5
    # Without the incidence, the error says where it comes from.
    plain, _ = vclight.parallel_env(scenario("tjunction"), end=300).reset(seed=1)
    with pytest.raises(ValueError, match="incidence=True"):
        pol.act(plain["C"]["observation"].tolist())
    # At its own shape, reshaping changes nothing; at grid4's lights (more rows and
    # actions than it was trained at) it scores each light's own actions.
    same = pol.at_shape(pol.rows, 2)
    assert same.act(x.tolist()) == (a, scores)
    grid = vclight.parallel_env(scenario("grid4"), incidence=True, end=120)
    g, _ = grid.reset(seed=0)
    agent = grid.possible_agents[0]
    n = grid.action_space(agent).n
    # 3 × rows × 10 cells, 2n + 1 phase features, n × rows incidence values.
    length = g[agent]["observation"].shape[0]
    rows, rest = divmod(length - 2 * n - 1, 3 * 10 + n)
    assert rest == 0 and rows > 5 and n > 2
    big = pol.at_shape(rows, n)
    assert big.obs_len == g[agent]["observation"].shape[0]
    b, bs = big.act(g[agent]["observation"].tolist())
    assert len(bs) == n and 0 <= b < n
    with pytest.raises(ValueError, match="at least 1"):
        pol.at_shape(0, 2)
    # The exit features come between the phase features and the incidence: one per
    # action, each in [0, 1]; in the dict observation, under their own key.
    both = vclight.parallel_env(scenario("tjunction"), incidence=True, exit_obs=True, end=300)
    y = both.reset(seed=1)[0]["C"]["observation"]
    assert y.shape[0] == x.shape[0] + 2 and list(y[-10:]) == list(x[-10:])
    single = vclight.Env(scenario("tjunction"), incidence=True, exit_obs=True, end=300, observation="dict")
    d, _ = single.reset(seed=1)
    assert d["exits"].shape == (2,) and d["incidence"].shape == (2, 5) and d["phase"].shape == (5,)
    assert single.observation_space.contains(d)


def test_a_padded_cnn_runs_at_its_own_shape_only(tmp_path):
    pol = vclight.load_policy(_train_scenario(tmp_path, "tjunction", "cnn"))
    with pytest.raises(ValueError, match="padded CNN of 5 rows and 2 actions"):
        pol.at_shape(8, 4)
