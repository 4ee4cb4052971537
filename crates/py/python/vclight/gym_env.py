"""One traffic light as a Gymnasium environment: the paper's testbed (node 9) or one
light of any SUMO scenario, on vclight's native simulator or in SUMO.

Observation (``observation="flat"``, the default): a ``Box(0, 1, (n,), float32)``,
the VCL tensor ``[3, rows, cells]`` (channel-major: counts or densities, speeds,
occupancies per cell) normalised as vclight's training normalises it, then the phase
features (one-hot of the green phase, its elapsed green / 60 s, per phase the time
since it was served / 120 s) when ``phase_obs`` is on, then (a scenario with
``incidence=True``) the phase–row incidence, 1 where a phase gives a row a green — what
a phase-scoring model reads. ``observation="dict"`` gives ``{"vcl": Box(0, 1, (3,
rows, cells)), "phase": Box(0, 1, (k,))}`` instead, with ``"exits": (phases,)``
when ``exit_obs`` is on (per phase, how full the lanes it sends vehicles into are)
and ``"incidence": (phases, rows)`` with the incidence.

Action: ``Discrete(phases)``, the next green phase; the guard (minimum and maximum
green, yellow, all-red, maximum red) stands between it and the signal, as in every
vclight run. Episodes end by truncation only (a time limit: the testbed's horizon or
the scenario's window); ``terminated`` is always False.
"""

from __future__ import annotations

import json
import secrets
from typing import Any, Optional

import gymnasium as gym
import numpy as np

from . import _vclight
from ._config import env_config, no_render


def _fresh_seed() -> int:
    return secrets.randbits(63)


class Env(gym.Env):
    """``vclight.Env(scenario="testbed" | path, backend="native" | "sumo", ...)``.

    Every keyword of :func:`vclight.testbed_config` (``flow``, ``heavy_share``,
    ``horizon_s``, …) or :func:`vclight.scenario_config` (``tls``, ``begin``,
    ``end``, ``scale``, …) and the shared ones (``green_s``, ``guard``, ``yellow_s``,
    ``min_green_s``, ``max_green_s``, ``max_red_s``, ``reward``, ``range_m``,
    ``features``, ``phase_obs``, ``config``) set the environment. Bad values raise
    ``ValueError`` with vclight's message.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        scenario: str = "testbed",
        backend: str = "native",
        observation: str = "flat",
        seed: Optional[int] = None,
        render_mode: Optional[str] = None,
        **settings: Any,
    ) -> None:
        no_render(render_mode)
        if observation not in ("flat", "dict"):
            raise ValueError(f"observation {observation!r}: flat or dict")
        kind, cfg = env_config(str(scenario), dict(settings, backend=backend))
        self.config = cfg
        self._core = _vclight.SingleEnv(kind, json.dumps(cfg), _fresh_seed() if seed is None else int(seed))
        self._shape = tuple(self._core.state_shape)
        # A single agent's shape is its own: the incidence is its actions × rows.
        self._incidence = (self._core.n_actions, self._shape[1]) if cfg.get("incidence") else (0, 0)
        self._exits = self._core.n_actions if cfg.get("exit_obs") else 0
        self._side = self._core.side_len - self._incidence[0] * self._incidence[1] - self._exits
        self._observation = observation
        self.action_space = gym.spaces.Discrete(self._core.n_actions)
        if observation == "flat":
            self.observation_space = gym.spaces.Box(0.0, 1.0, (self._core.obs_len,), np.float32)
        else:
            spaces = {
                "vcl": gym.spaces.Box(0.0, 1.0, self._shape, np.float32),
                "phase": gym.spaces.Box(0.0, 1.0, (self._side,), np.float32),
            }
            if self._exits:
                spaces["exits"] = gym.spaces.Box(0.0, 1.0, (self._exits,), np.float32)
            if cfg.get("incidence"):
                spaces["incidence"] = gym.spaces.Box(0.0, 1.0, self._incidence, np.float32)
            self.observation_space = gym.spaces.Dict(spaces)
        self.render_mode = None

    @property
    def agent(self) -> Optional[str]:
        """The traffic light's SUMO id (``None`` on the testbed)."""
        return self._core.agent

    def _obs(self, raw: bytes):
        x = np.frombuffer(raw, dtype=np.float32).copy()
        if self._observation == "flat":
            return x
        n = int(np.prod(self._shape))
        out = {"vcl": x[:n].reshape(self._shape), "phase": x[n : n + self._side]}
        n += self._side
        if self._exits:
            out["exits"] = x[n : n + self._exits]
            n += self._exits
        if "incidence" in self.observation_space.spaces:
            out["incidence"] = x[n:].reshape(self._incidence)
        return out

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        obs = self._core.reset(None if seed is None else int(seed))
        return self._obs(obs), {}

    def step(self, action):
        if isinstance(action, np.ndarray):
            if action.size != 1:
                raise ValueError(f"action {action!r}: one phase index")
            action = action.item()
        if isinstance(action, (bool, np.bool_)) or not float(action).is_integer() or action < 0:
            raise ValueError(f"action {action!r}: a phase index in 0..{self.action_space.n}")
        obs, reward, truncated, info = self._core.step(int(action))
        return self._obs(obs), float(reward), False, bool(truncated), info

    def step_controller(self, name: str):
        """One decision of a classical controller (``fixed``, ``webster``,
        ``actuated``, ``max-pressure``, ``sotl``; tuned for the guard) or of a trained
        vclight model (``model:DIR``) through the same guard — a baseline inside the
        same loop. Testbed only."""
        obs, reward, truncated, info = self._core.step_controller(name)
        return self._obs(obs), float(reward), False, bool(truncated), info

    def metrics(self) -> Optional[dict]:
        """The testbed episode's metrics so far (SPEC §7: cumulative queue and
        waiting, travel time, throughput, fuel); ``None`` on a scenario."""
        m = self._core.metrics_json()
        return None if m is None else json.loads(m)
