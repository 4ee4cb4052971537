"""The Gymnasium, PettingZoo and vector environments: the frameworks' own API checks,
determinism, and bad input raising ValueError with vclight's message."""

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import api_test, parallel_api_test

import vclight
from conftest import scenario


def short_testbed(**kw):
    return vclight.Env(flow=1500, horizon_s=300, seed=1, **kw)


def test_gymnasium_check_env_testbed():
    check_env(short_testbed(), skip_render_check=True)
    check_env(short_testbed(observation="dict"), skip_render_check=True)


def test_gymnasium_check_env_scenario_light():
    check_env(vclight.Env(scenario("tjunction"), end=300, seed=1), skip_render_check=True)


def test_registered_ids():
    import gymnasium as gym

    e = gym.make("vclight/Testbed-v0", flow=1000, horizon_s=120)
    obs, _ = e.reset(seed=0)
    assert e.observation_space.contains(obs)


def test_pettingzoo_parallel_and_aec_api():
    parallel_api_test(vclight.parallel_env(scenario("grid4"), end=600, seed=1), num_cycles=1000)
    api_test(vclight.env(scenario("grid4"), end=300, seed=1), num_cycles=300)


def test_multi_junction_of_different_layouts_is_padded_and_masked():
    # The testbed's nine lights: node 9 has the most rows; the others are padded.
    p = vclight.parallel_env(scenario("testbed9"), end=300, seed=1)
    parallel_api_test(p, num_cycles=200)
    obs, _ = p.reset(seed=2)
    masks = {a: o["action_mask"].sum() for a, o in obs.items()}
    assert len(set(obs[a]["observation"].shape for a in obs)) == 1
    assert min(masks.values()) < p.action_space(p.possible_agents[0]).n or len(set(masks.values())) == 1
    # A masked (padding) action is refused, naming it.
    short = [a for a, m in masks.items() if m < p.action_space(a).n]
    if short:
        acts = {a: 0 for a in p.agents}
        acts[short[0]] = p.action_space(short[0]).n - 1
        with pytest.raises(ValueError, match="padding"):
            p.step(acts)


def test_per_light_ranges_change_only_that_lights_sensors():
    # A0 with 150 m sensors sees no vehicle farther than 150 m; the observation shape
    # is the same (same cell count), the other lights' observations unchanged.
    plain = vclight.parallel_env(scenario("grid4"), end=300, seed=0)
    near = vclight.parallel_env(scenario("grid4"), end=300, seed=0, ranges={"A0": 150})
    assert near.observation_space("A0") == plain.observation_space("A0")

    def after(p, steps=40):
        obs, _ = p.reset(seed=4)
        for _ in range(steps):
            obs, *_ = p.step({a: 0 for a in p.agents})
        return obs

    a, b = after(plain), after(near)
    assert not np.array_equal(a["A0"]["observation"], b["A0"]["observation"])
    assert np.array_equal(a["B1"]["observation"], b["B1"]["observation"])


def test_native_simulator_settings_reach_the_engine():
    # The saturated T junction without dawdling (sigma 0) runs otherwise than with the
    # vTypes' sigma; a setting that does not exist is a ValueError naming it.
    def rewards(**kw):
        p = vclight.parallel_env(scenario("tjunction"), end=600, scale=2, seed=0, **kw)
        p.reset(seed=3)
        out = []
        for _ in range(60):
            _, r, *_ = p.step({a: 0 for a in p.agents})
            out.append(sum(r.values()))
        return out

    assert rewards() != rewards(sim={"sigma": 0.0})
    assert rewards(sim={"sigma": 0.0}) == rewards(sim={"sigma": 0.0})
    with pytest.raises(ValueError, match="sumo_inside_crosings"):
        vclight.parallel_env(scenario("tjunction"), sim={"sumo_inside_crosings": True})
    with pytest.raises(ValueError, match="sumo"):
        vclight.parallel_env(
            scenario("tjunction"), backend="sumo", sim={"sumo_inside_crossings": True}
        )


def run_single(env, seed, n=None):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    k = 0
    while True:
        obs, r, term, trunc, _ = env.step(k % env.action_space.n)
        out.append(obs)
        rewards.append(r)
        k += 1
        if trunc or (n and k >= n):
            return np.array(out), np.array(rewards)


def test_same_seed_same_episode():
    a = short_testbed()
    o1, r1 = run_single(a, 5)
    o2, r2 = run_single(a, 5)
    b = vclight.Env(flow=1500, horizon_s=300, seed=77)
    o3, r3 = run_single(b, 5)
    assert np.array_equal(o1, o2) and np.array_equal(r1, r2)
    assert np.array_equal(o1, o3) and np.array_equal(r1, r3)
    o4, _ = run_single(a, 6)
    assert not np.array_equal(o1[: len(o4)], o4[: len(o1)])
    # Traffic is seen.
    assert o1[:, : 3 * 12 * 10].max() > 0


def test_parallel_same_seed_same_episode():
    def run(p, seed):
        obs, _ = p.reset(seed=seed)
        seen = []
        k = 0
        while p.agents:
            acts = {a: (k + i) % int(obs[a]["action_mask"].sum()) for i, a in enumerate(p.agents)}
            obs, rew, term, trunc, info = p.step(acts)
            seen.append((sorted(rew.items()), [obs[a]["observation"].tobytes() for a in sorted(obs)]))
            k += 1
        return seen

    p = vclight.parallel_env(scenario("grid4"), end=400, seed=0)
    assert run(p, 3) == run(p, 3)
    q = vclight.parallel_env(scenario("grid4"), end=400, seed=99)
    assert run(q, 3) == run(p, 3)


def test_vector_env_is_n_single_envs_and_autoresets():
    n = 3
    v = vclight.vector_env(n, flow=1500, horizon_s=120, seed=10)
    obs, _ = v.reset(seed=10)
    singles = [vclight.Env(flow=1500, horizon_s=120, seed=0) for _ in range(n)]
    first = [s.reset(seed=10 + i)[0] for i, s in enumerate(singles)]
    assert np.array_equal(obs, np.stack(first))
    k = 0
    while True:
        obs, r, term, trunc, _ = v.step(np.full(n, k % 8))
        single = [s.step(k % 8) for s in singles]
        assert np.array_equal(obs, np.stack([s[0] for s in single]))
        assert np.allclose(r, [s[1] for s in single])
        k += 1
        if trunc.all():
            break
    # The next step resets every environment (reward 0) to its stream's next episode.
    obs, r, term, trunc, _ = v.step(np.zeros(n, dtype=int))
    assert (r == 0).all() and not trunc.any()
    assert np.array_equal(obs, np.stack([s.reset()[0] for s in singles]))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"backend": "carla"}, "carla"),
        ({"flow": (3000, 1000)}, "flow"),
        ({"guard": "lenient"}, "lenient"),
        ({"reward": "speedy"}, "speedy"),
        ({"range_m": -5}, "range"),
        ({"green_s": 0}, "green_s"),
    ],
)
def test_bad_settings_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        vclight.Env(**kwargs)


def test_bad_scenarios_and_calls_raise_value_error():
    with pytest.raises(ValueError, match="no/such"):
        vclight.Env("/no/such/file.sumocfg")
    with pytest.raises(ValueError, match="nowhere"):
        vclight.parallel_env(scenario("grid4"), tls=["nowhere"])
    with pytest.raises(ValueError, match="Z9"):
        vclight.parallel_env(scenario("grid4"), ranges={"Z9": 300})
    with pytest.raises(ValueError, match="single-agent environment drives one"):
        vclight.Env(scenario("grid4"))
    e = short_testbed()
    with pytest.raises(ValueError, match="reset"):
        e.step(0)
    e.reset(seed=0)
    with pytest.raises(ValueError, match="action 8"):
        e.step(8)
    with pytest.raises(ValueError, match="phase index"):
        e.step(-1)
    p = vclight.parallel_env(scenario("grid4"), end=200, seed=0)
    p.reset(seed=0)
    with pytest.raises(ValueError, match="without an action"):
        p.step({})


def test_classical_controller_inside_the_loop():
    e = vclight.Env(flow=1500, horizon_s=600, seed=0)
    e.reset(seed=4)
    while True:
        _, _, _, trunc, _ = e.step_controller("actuated")
        if trunc:
            break
    m = e.metrics()
    assert m["throughput"] > 100 and m["cumulative_waiting_s"] > 0
    with pytest.raises(ValueError, match="unknown controller"):
        e.reset(seed=4)
        e.step_controller("telepathy")


def test_sumo_backend_testbed_and_scenario(need_sumo):
    e = vclight.Env(backend="sumo", flow=1500, horizon_s=120, seed=1)
    o, r = run_single(e, 3)
    assert o.shape[1] == e.observation_space.shape[0] and np.isfinite(r).all()
    p = vclight.parallel_env(scenario("grid4"), backend="sumo", end=120, seed=1)
    parallel_api_test(p, num_cycles=50)
