"""RLlib's PPO training one shared policy for every traffic light of a SUMO scenario
(vclight's native simulator), across N env runners — on one machine or a Ray cluster.

    pip install ./crates/py "ray[rllib]" torch
    python crates/py/examples/rllib_ppo.py --scenario scenarios/grid4/grid4.sumocfg --runners 2 --iters 20

Each light is an agent of vclight.parallel_env. A light acts when its last
decision's green (and yellow) has run out, so this wrapper hands RLlib only the
agents due (``infos[agent]["due"]``), each reward covering the time since that
agent's last decision — the agents' own semi-Markov steps, as vclight's own
shared-policy training takes them. Lights of different layouts share one padded
shape; an action in a padded slot is taken modulo the agent's own actions.
"""

import argparse

from ray.rllib.algorithms.ppo import PPOConfig
from ray.rllib.env.multi_agent_env import MultiAgentEnv
from ray.tune.registry import register_env

import vclight


class VclightAgents(MultiAgentEnv):
    """vclight's parallel environment as an RLlib multi-agent environment."""

    def __init__(self, config=None):
        super().__init__()
        worker = getattr(config, "worker_index", 0)
        config = dict(config or {})
        seed = config.pop("seed", 0) + 1000 * worker
        self.par = vclight.parallel_env(config.pop("scenario"), seed=seed, **config)
        self.agents = self.possible_agents = list(self.par.possible_agents)
        a0 = self.possible_agents[0]
        obs_space = self.par.observation_space(a0)["observation"]
        self.observation_spaces = {a: obs_space for a in self.agents}
        self.action_spaces = {a: self.par.action_space(a) for a in self.agents}
        self.valid = dict(zip(self.agents, self.par._core.valid_actions))

    def reset(self, *, seed=None, options=None):
        obs, infos = self.par.reset(seed=seed)
        return {a: o["observation"] for a, o in obs.items() if infos[a]["due"]}, {}

    def step(self, action_dict):
        acts = {a: int(v) % self.valid[a] for a, v in action_dict.items()}
        obs, rewards, _, truncations, infos = self.par.step(acts)
        done = any(truncations.values())
        due = self.possible_agents if done else [a for a in self.possible_agents if infos[a]["due"]]
        return (
            {a: obs[a]["observation"] for a in due},
            {a: rewards[a] for a in due},
            {"__all__": False},
            {"__all__": done},
            {},
        )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="scenarios/grid4/grid4.sumocfg")
    ap.add_argument("--runners", type=int, default=2)
    ap.add_argument("--iters", type=int, default=20)
    ap.add_argument("--end", type=float, default=1800.0)
    a = ap.parse_args()
    register_env("vclight", lambda cfg: VclightAgents(cfg))
    config = (
        PPOConfig()
        .environment("vclight", env_config={"scenario": a.scenario, "end": a.end})
        .env_runners(num_env_runners=a.runners)
        .multi_agent(policies={"shared"}, policy_mapping_fn=lambda agent_id, *args, **kw: "shared")
        .training(train_batch_size_per_learner=4000, minibatch_size=256, lr=3e-4)
    )
    algo = config.build_algo()
    for i in range(a.iters):
        r = algo.train()
        ret = r.get("env_runners", {}).get("episode_return_mean")
        print(f"iteration {i + 1}: episode return {ret}")
    algo.stop()


if __name__ == "__main__":
    main()
