"""Every traffic light of a SUMO scenario as a PettingZoo agent, one shared shape.

Agents are the lights' SUMO ids. Every agent's observation is padded to the shape
all share (the most rows and actions among them, as vclight's shared-policy training
pads it) and comes as ``{"observation": Box(0, 1, (n,)), "action_mask": (k,) int8}``:
an agent's own actions are the first slots, the rest masked. A light decides when its
last decision's green (and yellow) has run out, so agents are due at different
times: :meth:`ParallelEnv.step` takes an action for every agent, applies those of
the agents due (``infos[agent]["due"]`` says which are due next) and ignores the
rest; an agent's reward is what it earned since its last decision, 0 while it is not
due. A masked (padding) action is a ``ValueError``. Episodes end by truncation at the
scenario window's end. With ``incidence=True`` every observation ends with the
agent's padded phase–row incidence (actions × rows, 1 where an action gives a row a
green), the input of a phase-scoring model (``vclight.load_policy(dir).act``).
"""

from __future__ import annotations

import json
import secrets
from typing import Any, Optional

import gymnasium as gym
import numpy as np
from pettingzoo import ParallelEnv as _ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec

from . import _vclight
from ._config import no_render, scenario_config


class ParallelEnv(_ParallelEnv):
    """``vclight.parallel_env(scenario=path, backend="native" | "sumo", ...)``."""

    metadata = {"name": "vclight_parallel_v0", "render_modes": [], "is_parallelizable": True}

    def __init__(
        self,
        scenario: str,
        backend: str = "native",
        seed: Optional[int] = None,
        render_mode: Optional[str] = None,
        **settings: Any,
    ) -> None:
        no_render(render_mode)
        if scenario == "testbed":
            raise ValueError(
                'scenario "testbed": the paper\'s testbed has one agent (vclight.Env); '
                "its nine lights as agents are scenarios/testbed9/testbed9.sumocfg"
            )
        cfg = scenario_config(str(scenario), backend=backend, **settings)
        self.config = cfg
        self._core = _vclight.MultiEnv(json.dumps(cfg), secrets.randbits(63) if seed is None else int(seed))
        self.possible_agents = list(self._core.agents)
        self.agents: list[str] = []
        self._index = {a: k for k, a in enumerate(self.possible_agents)}
        n = self._core.n_actions
        self._masks = []
        for valid in self._core.valid_actions:
            m = np.zeros(n, dtype=np.int8)
            m[:valid] = 1
            self._masks.append(m)
        self._obs_space = gym.spaces.Dict(
            {
                "observation": gym.spaces.Box(0.0, 1.0, (self._core.obs_len,), np.float32),
                "action_mask": gym.spaces.Box(0, 1, (n,), np.int8),
            }
        )
        self._act_space = gym.spaces.Discrete(n)
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.action_spaces = {a: self._act_space for a in self.possible_agents}
        self.render_mode = None

    def observation_space(self, agent: str) -> gym.Space:
        return self._obs_space

    def action_space(self, agent: str) -> gym.Space:
        return self._act_space

    def _observations(self, raw: list) -> dict:
        return {
            a: {
                "observation": np.frombuffer(raw[k], dtype=np.float32).copy(),
                "action_mask": self._masks[k].copy(),
            }
            for a, k in self._index.items()
        }

    def _infos(self) -> dict:
        due = set(self._core.due())
        halting = self._core.halting()
        t = self._core.time_s
        return {
            a: {"due": k in due, "time_s": t, "halting": int(halting[k])}
            for a, k in self._index.items()
        }

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        raw = self._core.reset(None if seed is None else int(seed))
        self.agents = self.possible_agents[:]
        return self._observations(raw), self._infos()

    def step(self, actions: dict):
        if not self.agents:
            raise ValueError("the episode is over: call reset")
        due = self._core.due()
        missing = [self.possible_agents[k] for k in due if self.possible_agents[k] not in actions]
        if missing:
            raise ValueError(f"agents due without an action: {', '.join(missing)}")
        unknown = [a for a in actions if a not in self._index]
        if unknown:
            raise ValueError(f"no such agents: {', '.join(map(str, unknown))}")
        chosen = []
        for k in due:
            a = actions[self.possible_agents[k]]
            a = a.item() if isinstance(a, np.ndarray) else a
            chosen.append((k, int(a)))
        outcomes, done = self._core.step(chosen)
        rewards = {a: 0.0 for a in self.agents}
        for k, r in outcomes:
            rewards[self.possible_agents[k]] = float(r)
        obs = self._observations(self._core.observations())
        terminations = {a: False for a in self.agents}
        truncations = {a: bool(done) for a in self.agents}
        infos = self._infos()
        if done:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def close(self) -> None:
        pass


def parallel_env(scenario: str, **kwargs: Any) -> ParallelEnv:
    """Every traffic light of ``scenario`` as a PettingZoo ``ParallelEnv``."""
    return ParallelEnv(scenario, **kwargs)


def env(scenario: str, **kwargs: Any):
    """The same as an AEC environment (PettingZoo's ``parallel_to_aec``)."""
    return parallel_to_aec(ParallelEnv(scenario, **kwargs))
