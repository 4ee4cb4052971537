"""A sumo-rl script, as sumo-rl's README writes one: single-agent, the paper's
testbed exported as .net.xml/.rou.xml. The test runs it with only its import
changed (from sumo_rl → from vclight.sumo_rl)."""

import sys

from sumo_rl import SumoEnvironment

net, routes, csv = sys.argv[1], sys.argv[2], sys.argv[3]

env = SumoEnvironment(
    net_file=net,
    route_file=routes,
    out_csv_name=csv,
    single_agent=True,
    use_gui=False,
    num_seconds=900,
    delta_time=5,
    yellow_time=3,
    min_green=5,
    reward_fn="diff-waiting-time",
    sumo_seed=42,
)
obs, info = env.reset()
done = False
total = 0.0
steps = 0
while not done:
    action = env.action_space.sample()
    obs, reward, terminated, truncated, info = env.step(action)
    total += reward
    steps += 1
    done = terminated or truncated
env.close()
print(f"steps={steps} total_reward={total:.3f} sim_step={info['step']}")
