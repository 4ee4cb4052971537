"""Stable-Baselines3's PPO on vclight's testbed (node 9, native simulator), then the
trained policy against a random one and tuned actuated control on held-out seeds.

    pip install ./crates/py stable-baselines3
    python crates/py/examples/sb3_ppo.py --steps 50000

Every controller runs under the same guard (the comparison guard: minimum green 5 s,
yellow 3 s, maximum green 60 s, maximum red 120 s); the environment is vclight.Env
with its defaults (the vclight preset's state and 5 s green step).
"""

import argparse
import time

import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

import vclight


def episode(env, seed, act):
    obs, _ = env.reset(seed=seed)
    total = 0.0
    while True:
        obs, r, term, trunc, _ = act(env, obs)
        total += r
        if term or trunc:
            return total, env.metrics()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=50_000)
    ap.add_argument("--flow", type=float, nargs=2, default=(1000, 2500))
    ap.add_argument("--horizon", type=float, default=1800.0)
    ap.add_argument("--envs", type=int, default=4)
    ap.add_argument("--eval-episodes", type=int, default=5)
    a = ap.parse_args()
    kw = dict(flow=tuple(a.flow), horizon_s=a.horizon)
    venv = make_vec_env(lambda: vclight.Env(**kw), n_envs=a.envs, seed=0)
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=256, learning_rate=3e-4, seed=0, verbose=0)
    t = time.time()
    model.learn(total_timesteps=a.steps)
    wall = time.time() - t
    env = vclight.Env(**kw)
    rng = np.random.default_rng(0)
    ways = {
        "ppo": lambda e, o: e.step(int(model.predict(o, deterministic=True)[0])),
        "random": lambda e, o: e.step(int(rng.integers(e.action_space.n))),
        "actuated": lambda e, o: e.step_controller("actuated"),
    }
    print(f"trained {a.steps} steps in {wall:.1f} s ({a.steps / wall:.0f} steps/s)")
    for name, act in ways.items():
        res = [episode(env, 100_000 + i, act) for i in range(a.eval_episodes)]
        rew = np.array([r for r, _ in res])
        wait = np.array([m["cumulative_waiting_s"] for _, m in res])
        print(f"{name:9s} reward {rew.mean():8.2f} ± {rew.std():6.2f}   cumulative waiting {wait.mean():9.0f} ± {wait.std():8.0f} s")


if __name__ == "__main__":
    main()
