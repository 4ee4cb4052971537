"""A drop-in for sumo-rl: ``from vclight.sumo_rl import SumoEnvironment`` in place of
``from sumo_rl import SumoEnvironment`` runs the same script on vclight (its native
simulator by default, ``backend="sumo"`` for SUMO itself).

The constructor takes sumo-rl 1.4's arguments with their meaning where vclight can
honour it:

- ``net_file``, ``route_file`` (comma-separated files allowed), ``begin_time``,
  ``num_seconds``, ``time_to_teleport``: the scenario and its window;
- ``delta_time``: the green step (re-choosing the running phase extends it by
  ``delta_time``; a switch runs ``yellow_time`` of yellow, then ``delta_time`` of
  the new green — sumo-rl instead counts the yellow inside ``delta_time``);
- ``yellow_time``, ``min_green``, ``max_green``: the guard's (vclight enforces
  ``max_green``; sumo-rl ignores it);
- ``single_agent``: a Gymnasium environment of the first traffic light (the others
  run their programs), else sumo-rl's multi-agent dictionaries; a light whose program
  has fewer than two green stages is no agent (it runs its program), where sumo-rl
  would list it in ``ts_ids``;
- ``reward_fn``: ``"diff-waiting-time"`` (vclight's ``diff-waiting``), ``"queue"``,
  ``"pressure"``, or any vclight reward (``"paper"``, ``"delay"``, sums such as
  ``"0.5*queue+0.5*diff-waiting"``);
- ``sumo_seed``: an int is every episode's seed (each episode the same, as in
  sumo-rl), ``"random"`` draws one per episode;
- ``out_csv_name``: per-episode CSV files named as sumo-rl names them, with the
  columns vclight measures (``step``, ``agents_total_stopped``, each light's
  ``{id}_stopped``);
- ``add_system_info``, ``add_per_agent_info``, ``sumo_warnings``,
  ``virtual_display``: accepted (the info carries the per-agent figures).

What vclight cannot honour raises ``ValueError`` naming it: ``use_gui`` or a
``render_mode`` (no GUI), a callable or per-light dict ``reward_fn`` and
``"average-speed"``, an ``observation_class`` (the observation is vclight's VCL
tensor and phase features), ``fixed_ts`` (run the programs with
``vclight.evaluate_scenario(controller="fixed")``), ``additional_sumo_cmd``, and a
``max_depart_delay`` or ``waiting_time_memory`` other than sumo-rl's defaults.

The observation differs from sumo-rl's default (phase one-hot, minimum-green flag,
lane densities and queues): it is vclight's flat observation (see
:class:`vclight.Env`), the same for both APIs.
"""

from __future__ import annotations

import csv
import os
import secrets
import tempfile
from pathlib import Path
from typing import Any, Callable, Optional, Tuple, Union
from xml.sax.saxutils import quoteattr

import gymnasium as gym
import numpy as np
from pettingzoo.utils.conversions import parallel_to_aec

from ._config import no_render, scenario_config
from .pz import ParallelEnv

REWARDS = {"diff-waiting-time": "diff-waiting", "queue": "queue", "pressure": "pressure"}


def _reward(reward_fn: Any) -> str:
    if callable(reward_fn) or isinstance(reward_fn, dict):
        raise ValueError(
            "reward_fn: a callable or per-light dict cannot run inside vclight's Rust environment; "
            "name a reward: diff-waiting-time, queue, pressure, or a vclight reward "
            "(paper, diff-waiting, delay, weighted sums)"
        )
    if reward_fn == "average-speed":
        raise ValueError(
            "reward_fn 'average-speed': not one of vclight's rewards "
            "(diff-waiting-time, queue, pressure, paper, delay, weighted sums)"
        )
    return REWARDS.get(reward_fn, reward_fn)


def _sumocfg(dir: str, net_file: str, route_file: str, begin: float, end: float, teleport: float) -> str:
    net = os.path.abspath(net_file)
    routes = ",".join(os.path.abspath(r.strip()) for r in str(route_file).split(",") if r.strip())
    for f in [net] + routes.split(","):
        if not os.path.exists(f):
            raise ValueError(f"{f}: no such file")
    path = os.path.join(dir, "scenario.sumocfg")
    with open(path, "w") as f:
        f.write(
            "<configuration>\n"
            f"  <input><net-file value={quoteattr(net)}/><route-files value={quoteattr(routes)}/></input>\n"
            f'  <time><begin value="{begin}"/><end value="{end}"/></time>\n'
            f'  <processing><time-to-teleport value="{teleport}"/></processing>\n'
            "</configuration>\n"
        )
    return path


def _settings(
    *,
    net_file: str,
    route_file: str,
    use_gui: bool,
    begin_time: int,
    num_seconds: int,
    max_depart_delay: int,
    waiting_time_memory: int,
    time_to_teleport: int,
    delta_time: int,
    yellow_time: int,
    min_green: int,
    max_green: int,
    reward_fn: Any,
    observation_class: Any,
    fixed_ts: bool,
    additional_sumo_cmd: Optional[str],
    render_mode: Optional[str],
    backend: str,
    tls: Optional[list],
    workdir: str,
) -> dict:
    if use_gui:
        raise ValueError("use_gui: vclight runs no GUI")
    no_render(render_mode)
    if observation_class is not None:
        raise ValueError(
            "observation_class: vclight's observation is its VCL tensor and phase features "
            "(see vclight.Env); a sumo-rl observation function cannot run on it"
        )
    if fixed_ts:
        raise ValueError(
            "fixed_ts: to run the scenario's own programs use "
            "vclight.evaluate_scenario(path, controller='fixed')"
        )
    if additional_sumo_cmd is not None:
        raise ValueError("additional_sumo_cmd: vclight starts SUMO itself and takes no extra options")
    if max_depart_delay != -1:
        raise ValueError(f"max_depart_delay {max_depart_delay}: vclight keeps every vehicle until it departs (-1 only)")
    if waiting_time_memory != 1000:
        raise ValueError(
            f"waiting_time_memory {waiting_time_memory}: vclight counts waiting without a memory window (1000 only)"
        )
    if delta_time <= yellow_time:
        raise ValueError(f"delta_time {delta_time} must be greater than yellow_time {yellow_time}")
    path = _sumocfg(
        workdir, net_file, route_file, float(begin_time), float(begin_time + num_seconds), float(time_to_teleport)
    )
    return scenario_config(
        path,
        backend=backend,
        tls=tls,
        green_s=delta_time,
        guard="comparison",
        yellow_s=yellow_time,
        min_green_s=min_green,
        max_green_s=max_green,
        max_red_s=None,
        reward=_reward(reward_fn),
        config={"env": {"guard": {"max_red_s": None}}},
    )


class SumoEnvironment(gym.Env):
    """sumo-rl's ``SumoEnvironment`` on vclight (see the module's notes)."""

    metadata = {"render_modes": []}
    CONNECTION_LABEL = 0

    def __init__(
        self,
        net_file: str,
        route_file: str,
        out_csv_name: Optional[str] = None,
        use_gui: bool = False,
        virtual_display: Tuple[int, int] = (3200, 1800),
        begin_time: int = 0,
        num_seconds: int = 20000,
        max_depart_delay: int = -1,
        waiting_time_memory: int = 1000,
        time_to_teleport: int = -1,
        delta_time: int = 5,
        yellow_time: int = 2,
        min_green: int = 5,
        max_green: int = 50,
        single_agent: bool = False,
        reward_fn: Union[str, Callable, dict] = "diff-waiting-time",
        observation_class: Any = None,
        add_system_info: bool = True,
        add_per_agent_info: bool = True,
        sumo_seed: Union[str, int] = "random",
        fixed_ts: bool = False,
        sumo_warnings: bool = True,
        additional_sumo_cmd: Optional[str] = None,
        render_mode: Optional[str] = None,
        backend: str = "native",
    ) -> None:
        self._tmp = tempfile.TemporaryDirectory(prefix="vclight-sumo-rl-")
        common = dict(
            net_file=net_file,
            route_file=route_file,
            use_gui=use_gui,
            begin_time=begin_time,
            num_seconds=num_seconds,
            max_depart_delay=max_depart_delay,
            waiting_time_memory=waiting_time_memory,
            time_to_teleport=time_to_teleport,
            delta_time=delta_time,
            yellow_time=yellow_time,
            min_green=min_green,
            max_green=max_green,
            reward_fn=reward_fn,
            observation_class=observation_class,
            fixed_ts=fixed_ts,
            additional_sumo_cmd=additional_sumo_cmd,
            render_mode=render_mode,
            backend=backend,
            workdir=self._tmp.name,
        )
        if sumo_seed != "random" and not isinstance(sumo_seed, int):
            raise ValueError(f"sumo_seed {sumo_seed!r}: an int or 'random'")
        self.sumo_seed = sumo_seed
        self.single_agent = single_agent
        self.out_csv_name = out_csv_name
        self.add_per_agent_info = add_per_agent_info
        self.delta_time = delta_time
        self.yellow_time = yellow_time
        self.min_green = min_green
        self.max_green = max_green
        self.begin_time = begin_time
        self.sim_max_time = begin_time + num_seconds
        self.label = str(SumoEnvironment.CONNECTION_LABEL)
        SumoEnvironment.CONNECTION_LABEL += 1
        cfg = _settings(tls=None, **common)
        seed0 = secrets.randbits(62) if sumo_seed == "random" else int(sumo_seed)
        self._par = ParallelEnv(cfg["scenario"]["path"], seed=seed0, config=cfg)
        self.ts_ids = list(self._par.possible_agents)
        if single_agent:
            # The first light as the only agent (the scenario loaded once more).
            cfg = _settings(tls=[self.ts_ids[0]], **common)
            self._par = ParallelEnv(cfg["scenario"]["path"], seed=seed0, config=cfg)
        self.config = cfg
        self._spaces = {a: self._par._obs_space["observation"] for a in self.ts_ids}
        self._actions = {
            a: gym.spaces.Discrete(v) for a, v in zip(self._par.possible_agents, self._par._core.valid_actions)
        }
        self.episode = 0
        self.metrics: list = []
        self._obs: dict = {}

    # sumo-rl's spaces.
    @property
    def observation_space(self) -> gym.Space:
        return self._spaces[self._par.possible_agents[0]]

    @property
    def action_space(self) -> gym.Space:
        return self._actions[self._par.possible_agents[0]]

    def observation_spaces(self, ts_id: str) -> gym.Space:
        return self._spaces[ts_id]

    def action_spaces(self, ts_id: str) -> gym.Space:
        return self._actions[ts_id]

    @property
    def sim_step(self) -> float:
        return self._par._core.time_s

    def _info(self) -> dict:
        info: dict = {"step": self.sim_step}
        halting = self._par._core.halting()
        stopped = {a: int(halting[k]) for k, a in enumerate(self._par.possible_agents)}
        if self.add_per_agent_info:
            for a, s in stopped.items():
                info[f"{a}_stopped"] = s
            info["agents_total_stopped"] = sum(stopped.values())
        self.metrics.append(dict(info))
        return info

    def reset(self, seed: Optional[int] = None, **kwargs: Any):
        super().reset(seed=seed)
        if self.episode != 0:
            self.save_csv(self.out_csv_name, self.episode)
        self.episode += 1
        self.metrics = []
        if seed is not None:
            self.sumo_seed = seed
        # As sumo-rl: an int seed runs every episode on that seed (the same episode).
        s = secrets.randbits(62) if self.sumo_seed == "random" else int(self.sumo_seed)
        obs, _ = self._par.reset(seed=s)
        self._obs = {a: o["observation"] for a, o in obs.items()}
        if self.single_agent:
            a = self._par.possible_agents[0]
            return self._obs[a], self._info()
        return dict(self._obs)

    def step(self, action: Union[dict, int]):
        agents = self._par.possible_agents
        due = [agents[k] for k in self._par._core.due()]
        if self.single_agent:
            actions = {agents[0]: int(action)}
        else:
            if not isinstance(action, dict):
                raise ValueError("action: a dict {traffic light id: phase} (single_agent=False)")
            # sumo-rl keeps a light's phase when it gets no action; vclight's agents
            # due without one extend their green.
            actions = {a: action.get(a, self._current(a)) for a in due}
        obs, rewards, _, truncations, _ = self._par.step(actions)
        now_due = set(agents[k] for k in self._par._core.due())
        done = any(truncations.values())
        acting = set(agents) if done else now_due
        self._obs = {a: o["observation"] for a, o in obs.items()}
        info = self._info()
        if self.single_agent:
            a = agents[0]
            return self._obs[a], rewards[a], False, done, info
        dones = {a: False for a in agents}
        dones["__all__"] = done
        return (
            {a: self._obs[a] for a in agents if a in acting},
            {a: rewards[a] for a in agents if a in acting},
            dones,
            info,
        )

    def _current(self, agent: str) -> int:
        # The phase features end the observation: the green phase's one-hot first.
        side = self._par._core.side_len
        if side:
            onehot = self._obs[agent][-side:][: (side - 1) // 2]
            if onehot.max() > 0:
                return int(np.argmax(onehot))
        return 0

    def save_csv(self, out_csv_name: Optional[str], episode: int) -> None:
        if out_csv_name is None or not self.metrics:
            return
        Path(out_csv_name).parent.mkdir(parents=True, exist_ok=True)
        path = out_csv_name + f"_conn{self.label}_ep{episode}" + ".csv"
        keys = list(self.metrics[0].keys())
        tmp = path + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(self.metrics)
        os.replace(tmp, path)

    def close(self) -> None:
        if self.episode != 0 and self.metrics:
            self.save_csv(self.out_csv_name, self.episode)
            self.metrics = []

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass


def parallel_env(**kwargs: Any) -> ParallelEnv:
    """sumo-rl's ``parallel_env(**kwargs)``: vclight's PettingZoo environment of the
    same scenario and settings."""
    e = SumoEnvironment(**kwargs)
    p = ParallelEnv(
        e.config["scenario"]["path"], config=e.config, seed=None if e.sumo_seed == "random" else e.sumo_seed
    )
    p._sumo_rl = e  # keeps the scenario's folder
    return p


def env(**kwargs: Any):
    """sumo-rl's ``env(**kwargs)``: the AEC form."""
    return parallel_to_aec(parallel_env(**kwargs))
