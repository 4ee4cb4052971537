"""n single-agent environments stepped together on Rust threads, the GIL released:
a Gymnasium ``VectorEnv`` with next-step autoreset (an environment whose episode
ended is reset by the next ``step``, which returns its first observation with reward
0; Gymnasium's default mode)."""

from __future__ import annotations

import json
import secrets
from typing import Any, Optional, Sequence, Union

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from . import _vclight
from ._config import env_config


class VectorEnv(gym.vector.VectorEnv):
    """``vclight.vector_env(n, scenario="testbed" | path, ...)``: the keywords of
    :class:`vclight.Env`; flat observations."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(
        self,
        num_envs: int,
        scenario: str = "testbed",
        backend: str = "native",
        seed: Optional[int] = None,
        **settings: Any,
    ) -> None:
        if not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs {num_envs!r}: at least 1")
        kind, cfg = env_config(str(scenario), dict(settings, backend=backend))
        self.config = cfg
        base = secrets.randbits(62) if seed is None else int(seed)
        self._core = _vclight.VecEnv(kind, json.dumps(cfg), [base + i for i in range(num_envs)])
        self.num_envs = num_envs
        self._n = self._core.obs_len
        self.single_observation_space = gym.spaces.Box(0.0, 1.0, (self._n,), np.float32)
        self.single_action_space = gym.spaces.Discrete(self._core.n_actions)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._needs_reset = [False] * num_envs
        self.render_mode = None

    def _obs(self, raw: bytes) -> np.ndarray:
        return np.frombuffer(raw, dtype=np.float32).reshape(self.num_envs, self._n).copy()

    def reset(self, *, seed: Union[int, Sequence[Optional[int]], None] = None, options: Optional[dict] = None):
        if seed is None:
            seeds = None
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        else:
            seeds = [None if s is None else int(s) for s in seed]
        obs = self._core.reset(seeds)
        self._needs_reset = [False] * self.num_envs
        return self._obs(obs), {}

    def step(self, actions):
        acts = [int(a) for a in np.asarray(actions).reshape(-1)]
        if any(a < 0 for a in acts):
            raise ValueError(f"actions {acts!r}: phase indices ≥ 0")
        obs, rewards, truncated = self._core.step(acts, self._needs_reset)
        self._needs_reset = list(truncated)
        return (
            self._obs(obs),
            np.asarray(rewards, dtype=np.float64),
            np.zeros(self.num_envs, dtype=bool),
            np.asarray(truncated, dtype=bool),
            {},
        )


def vector_env(num_envs: int, scenario: str = "testbed", **kwargs: Any) -> VectorEnv:
    """``num_envs`` copies of :class:`vclight.Env`'s environment (each its own stream
    of episodes, seeds ``seed + i``) stepped in parallel."""
    return VectorEnv(num_envs, scenario, **kwargs)
