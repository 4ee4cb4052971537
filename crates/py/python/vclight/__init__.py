"""vclight from Python: adaptive traffic-signal control environments on vclight's
native simulator (fast, SUMO-faithful) or on SUMO itself.

- :class:`Env` — one traffic light, a Gymnasium environment (the paper's testbed or a
  light of any SUMO scenario); registered as ``vclight/Testbed-v0``,
  ``vclight/TestbedSumo-v0`` and ``vclight/Scenario-v0`` (give ``scenario=path``);
- :func:`parallel_env`, :func:`env` — every light of a scenario as PettingZoo agents
  (parallel and AEC);
- :func:`vector_env` — n environments stepped on Rust threads;
- :mod:`vclight.sumo_rl` — a drop-in for sumo-rl's ``SumoEnvironment``;
- :func:`partition`, :func:`encode_state`, :func:`evaluate`,
  :func:`evaluate_scenario`, :func:`controllers`, :func:`load_policy` — the rest of
  the toolkit.

Errors are ``ValueError`` (bad input, with vclight's message) or ``RuntimeError``
(a run that failed).
"""

from __future__ import annotations

import gymnasium as _gym

from . import _vclight
from ._config import scenario_config, testbed_config
from .gym_env import Env
from .pz import ParallelEnv, env, parallel_env
from .tools import controllers, encode_state, evaluate, evaluate_scenario, load_policy, partition
from .vector import VectorEnv, vector_env

__version__ = _vclight.__version__

__all__ = [
    "Env",
    "ParallelEnv",
    "VectorEnv",
    "controllers",
    "encode_state",
    "env",
    "evaluate",
    "evaluate_scenario",
    "load_policy",
    "parallel_env",
    "partition",
    "scenario_config",
    "testbed_config",
    "vector_env",
]


def _register() -> None:
    ids = {
        "vclight/Testbed-v0": {"scenario": "testbed"},
        "vclight/TestbedSumo-v0": {"scenario": "testbed", "backend": "sumo"},
        "vclight/Scenario-v0": {},
    }
    for i, kw in ids.items():
        if i not in _gym.registry:
            _gym.register(id=i, entry_point="vclight.gym_env:Env", kwargs=kw, disable_env_checker=True)


_register()
