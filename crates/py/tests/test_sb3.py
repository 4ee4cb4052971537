"""A Stable-Baselines3 PPO smoke run: a few thousand steps on the testbed, and the
trained policy's mean episode reward beats a random policy's on held-out seeds."""

import os

import numpy as np
import pytest

import vclight

if os.environ.get("VCLIGHT_REQUIRE_SB3") == "1":
    import stable_baselines3  # noqa: F401  (scripts/test installs it: fail, never skip)
sb3 = pytest.importorskip("stable_baselines3")


def mean_reward(env, act, seeds):
    totals = []
    for s in seeds:
        obs, _ = env.reset(seed=s)
        total = 0.0
        while True:
            obs, r, term, trunc, _ = env.step(act(obs))
            total += r
            if term or trunc:
                break
        totals.append(total)
    return float(np.mean(totals)), float(np.std(totals))


def test_sb3_ppo_beats_random():
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    kw = dict(flow=(1000, 2500), horizon_s=900)
    venv = make_vec_env(lambda: vclight.Env(**kw), n_envs=4, seed=0)
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=256, seed=0, verbose=0)
    model.learn(total_timesteps=16384)
    env = vclight.Env(**kw)
    seeds = [100_000, 100_001, 100_002]
    trained, t_sd = mean_reward(env, lambda o: int(model.predict(o, deterministic=True)[0]), seeds)
    rng = np.random.default_rng(0)
    rand, r_sd = mean_reward(env, lambda o: int(rng.integers(env.action_space.n)), seeds)
    # Measured here: 13.8 ± 1.0 against 10.2 ± 1.1 (16 384 steps, 6 s of training).
    assert trained > rand + 1.0, (trained, t_sd, rand, r_sd)
