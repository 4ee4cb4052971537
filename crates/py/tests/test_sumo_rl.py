"""sumo-rl compatibility: a sumo-rl script runs unchanged but for its import; the
arguments vclight cannot honour raise ValueError naming them."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
from vclight.sumo_rl import SumoEnvironment

NET = str(ROOT / "scenarios/testbed9/testbed9.net.xml")
ROUTES = str(ROOT / "scenarios/testbed9/testbed9.rou.xml")


def test_sumo_rl_script_runs_unchanged_but_for_the_import(tmp_path):
    text = (Path(__file__).parent / "sumo_rl_script.py").read_text()
    assert text.count("from sumo_rl import SumoEnvironment") == 1
    script = tmp_path / "script.py"
    script.write_text(text.replace("from sumo_rl import SumoEnvironment", "from vclight.sumo_rl import SumoEnvironment"))
    csv = tmp_path / "out" / "run"
    r = subprocess.run(
        [sys.executable, str(script), NET, ROUTES, str(csv)], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stderr
    assert "sim_step=900.0" in r.stdout, r.stdout
    files = list((tmp_path / "out").glob("run_conn*_ep1.csv"))
    assert files, os.listdir(tmp_path / "out")
    assert files[0].read_text().startswith("step,")


def test_multi_agent_dicts_like_sumo_rl():
    env = SumoEnvironment(net_file=NET, route_file=ROUTES, num_seconds=300, sumo_seed=1)
    obs = env.reset()
    # The testbed's four corner lights have one green stage: they run their programs
    # (sumo-rl would list them too); the other five are agents.
    assert set(obs) == set(env.ts_ids) == {"6", "8", "9", "10", "12"}
    done = False
    while not done:
        obs, rewards, dones, info = env.step({ts: env.action_spaces(ts).sample() for ts in obs})
        assert set(obs) == set(rewards)
        done = dones["__all__"]
    assert info["step"] == 300


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"use_gui": True}, "use_gui"),
        ({"reward_fn": lambda ts: 0.0}, "reward_fn"),
        ({"reward_fn": "average-speed"}, "average-speed"),
        ({"observation_class": object}, "observation_class"),
        ({"fixed_ts": True}, "fixed_ts"),
        ({"additional_sumo_cmd": "--step-length 0.5"}, "additional_sumo_cmd"),
        ({"max_depart_delay": 10}, "max_depart_delay"),
        ({"waiting_time_memory": 5}, "waiting_time_memory"),
        ({"delta_time": 2, "yellow_time": 3}, "delta_time"),
        ({"route_file": "/no/such.rou.xml"}, "no/such"),
    ],
)
def test_what_cannot_be_honoured_is_named(kwargs, name):
    args = dict(net_file=NET, route_file=ROUTES)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        SumoEnvironment(**args)


def test_an_int_sumo_seed_repeats_the_episode_as_in_sumo_rl():
    env = SumoEnvironment(net_file=NET, route_file=ROUTES, num_seconds=200, single_agent=True, sumo_seed=5)

    def episode():
        obs, _ = env.reset()
        seen = [obs]
        done = False
        k = 0
        while not done:
            obs, r, term, trunc, _ = env.step(k % 2)
            seen.append(obs)
            k += 1
            done = trunc
        return np.array(seen)

    assert np.array_equal(episode(), episode())
