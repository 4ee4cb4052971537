"""vclight beside sumo-rl 1.4.5 (libsumo) on one scenario, measured side by side in
one run: environment steps per second with random actions (sumo-rl, vclight's
drop-in on the native simulator, vclight.vector_env(8)), and Stable-Baselines3 PPO
episodes per minute both ways.

    pip install ./crates/py sumo-rl==1.4.5 libsumo==1.28.0 stable-baselines3
    python crates/py/examples/bench_sumo_rl.py --net scenarios/testbed9/testbed9.net.xml \\
        --routes scenarios/testbed9/testbed9.rou.xml

Both drive the scenario's first traffic light (sumo-rl's single agent) with a 5 s
step, 3 s yellow and 5 s minimum green; each measurement runs in its own process
(libsumo is chosen by an environment variable at import).
"""

import argparse
import json
import os
import subprocess
import sys
import time

COMMON = dict(single_agent=True, delta_time=5, yellow_time=3, min_green=5, sumo_seed=7)


def one(kind, net, routes, seconds, ppo_steps):
    import numpy as np

    extra = {}
    if kind.startswith("sumo-rl"):
        from sumo_rl import SumoEnvironment

        if kind == "sumo-rl-lean":
            # sumo-rl without its per-step info (each vehicle's speed and waiting).
            extra = dict(add_system_info=False, add_per_agent_info=False)
    else:
        from vclight.sumo_rl import SumoEnvironment
    rng = np.random.default_rng(0)
    if kind == "vclight-vector":
        import vclight

        probe = SumoEnvironment(net_file=net, route_file=routes, num_seconds=seconds, **COMMON)
        v = vclight.vector_env(
            8,
            scenario=probe.config["scenario"]["path"],
            tls=probe.ts_ids[0],
            config=probe.config,
            seed=7,
        )
        v.reset(seed=7)
        steps, t = 0, time.perf_counter()
        while time.perf_counter() - t < 10.0:
            v.step(rng.integers(v.single_action_space.n, size=8))
            steps += 8
        return {"steps_per_s": steps / (time.perf_counter() - t)}
    env = SumoEnvironment(net_file=net, route_file=routes, num_seconds=seconds, **COMMON, **extra)
    env.reset()
    steps, episodes, t = 0, 0, time.perf_counter()
    while episodes < 1:
        _, _, term, trunc, _ = env.step(int(rng.integers(env.action_space.n)))
        steps += 1
        if term or trunc:
            episodes += 1
            env.reset()
    out = {"steps_per_s": steps / (time.perf_counter() - t), "steps_per_episode": steps}
    if ppo_steps:
        from stable_baselines3 import PPO
        from stable_baselines3.common.monitor import Monitor

        env = Monitor(SumoEnvironment(net_file=net, route_file=routes, num_seconds=seconds, **COMMON))
        model = PPO("MlpPolicy", env, n_steps=256, batch_size=64, seed=0, verbose=0)
        t = time.perf_counter()
        model.learn(total_timesteps=ppo_steps)
        wall = time.perf_counter() - t
        out["ppo_episodes_per_min"] = ppo_steps / steps * 60.0 / wall
        out["ppo_steps"] = ppo_steps
        out["ppo_wall_s"] = wall
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--net", default="scenarios/testbed9/testbed9.net.xml")
    ap.add_argument("--routes", default="scenarios/testbed9/testbed9.rou.xml")
    ap.add_argument("--seconds", type=int, default=3600)
    ap.add_argument("--ppo-steps", type=int, default=2048)
    ap.add_argument("--one", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.one:
        print(json.dumps(one(a.one, a.net, a.routes, a.seconds, a.ppo_steps)))
        return
    res = {}
    for kind in ["sumo-rl", "sumo-rl-lean", "vclight", "vclight-vector"]:
        env = dict(os.environ)
        if kind.startswith("sumo-rl"):
            env["LIBSUMO_AS_TRACI"] = "1"
        r = subprocess.run(
            [sys.executable, __file__, "--one", kind, "--net", a.net, "--routes", a.routes,
             "--seconds", str(a.seconds), "--ppo-steps", str(a.ppo_steps if kind in ("sumo-rl", "vclight") else 0)],
            capture_output=True, text=True, env=env,
        )
        if r.returncode != 0:
            sys.exit(f"{kind} failed:\n{r.stderr}")
        res[kind] = json.loads(r.stdout.strip().splitlines()[-1])
        print(kind, res[kind], flush=True)
    base = res["sumo-rl"]["steps_per_s"]
    print("\n| environment | steps/s | × sumo-rl | PPO episodes/min |")
    print("|---|---|---|---|")
    for k, v in res.items():
        ppo = v.get("ppo_episodes_per_min")
        print(f"| {k} | {v['steps_per_s']:.0f} | {v['steps_per_s'] / base:.1f} | {'' if ppo is None else f'{ppo:.1f}'} |")
    if "ppo_episodes_per_min" in res["vclight"]:
        print(f"\nPPO episodes/min ratio: {res['vclight']['ppo_episodes_per_min'] / res['sumo-rl']['ppo_episodes_per_min']:.1f}")


if __name__ == "__main__":
    main()
