"""Environment configurations from keyword arguments.

The native module hands out each configuration's defaults (the vclight preset) as
JSON; these helpers set what the caller named and hand it back, where Rust checks
every field and names the one that is wrong. ``config=`` takes a dict of any further
fields, merged last, key by key.
"""

from __future__ import annotations

import json
from typing import Any, Optional, Sequence, Union

from . import _vclight

Number = Union[int, float]

def no_render(render_mode: Optional[str]) -> None:
    """vclight's environments draw nothing: a render mode is a ``ValueError``."""
    if render_mode is not None:
        raise ValueError(f"render_mode {render_mode!r}: vclight's environments do not render")


def guard_preset(name: str) -> dict:
    """The guard ``name``'s fields: ``comparison`` (every controller's in
    comparisons, the default) or ``paper`` (no maximum green or red)."""
    return json.loads(_vclight.guard_config(name))


def _merge(base: dict, over: dict, where: str = "") -> None:
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            _merge(base[k], v, f"{where}{k}.")
        else:
            base[k] = v


def _env_fields(
    env: dict,
    *,
    green_s: Optional[Number],
    guard: Union[str, dict, None],
    yellow_s: Optional[Number],
    all_red_s: Optional[Number],
    min_green_s: Optional[Number],
    max_green_s: Optional[Number],
    max_red_s: Optional[Number],
    reward: Optional[str],
    range_m: Optional[Number],
    features: Optional[str],
    cells: Optional[int],
) -> None:
    if guard is not None:
        if isinstance(guard, str):
            env["guard"] = guard_preset(guard)
        elif isinstance(guard, dict):
            _merge(env["guard"], guard)
        else:
            raise ValueError(f"guard {guard!r}: comparison or paper, or a dict of its fields")
    for name, value in (
        ("yellow_s", yellow_s),
        ("all_red_s", all_red_s),
        ("min_green_s", min_green_s),
        ("max_green_s", max_green_s),
        ("max_red_s", max_red_s),
    ):
        if value is not None:
            env["guard"][name] = float(value)
    if green_s is not None:
        env["green_s"] = float(green_s)
    if reward is not None:
        if not isinstance(reward, str):
            raise ValueError(
                f"reward {reward!r}: a name or weighted sum of paper, diff-waiting, queue, pressure, delay, throughput, network"
            )
        env["reward_spec"] = reward
    if range_m is not None:
        env["range_m"] = float(range_m)
    if features is not None:
        env["partition"]["features"] = features
    if cells is not None:
        env["partition"]["cells"] = int(cells)


def _pair(name: str, v: Union[Number, Sequence[Number]]) -> list:
    if isinstance(v, (int, float)):
        return [float(v), float(v)]
    try:
        lo, hi = v
    except (TypeError, ValueError):
        raise ValueError(f"{name} {v!r}: a number or a (min, max) pair") from None
    return [float(lo), float(hi)]


# Keywords both environments take (their environment's fields).
SHARED = (
    "green_s",
    "guard",
    "yellow_s",
    "all_red_s",
    "min_green_s",
    "max_green_s",
    "max_red_s",
    "reward",
    "range_m",
    "features",
    "cells",
)


def _finish(c: dict, phase_obs: Optional[bool], shared: dict, config: Optional[dict]) -> dict:
    unknown = sorted(set(shared) - set(SHARED))
    if unknown:
        raise TypeError(f"unexpected keyword argument(s): {', '.join(unknown)}")
    if phase_obs is not None:
        c["phase_obs"] = bool(phase_obs)
    _env_fields(c["env"], **{k: shared.get(k) for k in SHARED})
    if config:
        _merge(c, config)
    return c


def testbed_config(
    *,
    backend: str = "native",
    flow: Union[Number, Sequence[Number], None] = None,
    heavy_share: Optional[float] = None,
    horizon_s: Optional[Number] = None,
    warmup_s: Optional[Number] = None,
    phase_obs: Optional[bool] = None,
    config: Optional[dict] = None,
    **shared: Any,
) -> dict:
    """The testbed environment's configuration: the vclight preset with what is
    named (``flow`` a number or a (min, max) drawn per episode; the keywords of
    ``SHARED``; ``config`` any further fields)."""
    c = json.loads(_vclight.testbed_config())
    c["backend"] = backend
    if flow is not None:
        c["flow_veh_h"] = _pair("flow", flow)
    if heavy_share is not None:
        c["heavy_share"] = float(heavy_share)
    if horizon_s is not None:
        c["env"]["horizon_s"] = float(horizon_s)
    if warmup_s is not None:
        c["env"]["warmup_s"] = float(warmup_s)
    return _finish(c, phase_obs, shared, config)


def scenario_config(
    path: str,
    *,
    backend: str = "native",
    tls: Union[str, Sequence[str], None] = None,
    begin: Optional[Number] = None,
    end: Optional[Number] = None,
    scale: Union[Number, Sequence[Number], None] = None,
    ranges: Optional[dict] = None,
    sim: Optional[dict] = None,
    phase_obs: Optional[bool] = None,
    incidence: Optional[bool] = None,
    exit_obs: Optional[bool] = None,
    config: Optional[dict] = None,
    **shared: Any,
) -> dict:
    """A scenario environment's configuration: the vclight preset's environment on
    the ``.sumocfg`` (or ``.net.xml``) at ``path`` with what is named (``ranges``: per
    traffic light id, its sensors' own range in metres; the others ``range_m``;
    ``sim``: the native simulator's settings, ``SimConfig``'s fields as ``--sim`` takes
    them, e.g. ``{"sumo_inside_crossings": True}``;
    ``incidence``: each observation ends with the light's phase–row incidence, the
    input of a phase-scoring model; ``exit_obs``: per action, how full the lanes it
    sends vehicles into are, after the phase features, for a model trained with
    ``--exit-obs``)."""
    c = json.loads(_vclight.scenario_config(str(path)))
    c["backend"] = backend
    if incidence is not None:
        c["incidence"] = bool(incidence)
    if exit_obs is not None:
        c["exit_obs"] = bool(exit_obs)
    if tls is not None:
        c["scenario"]["tls"] = [tls] if isinstance(tls, str) else list(tls)
    if begin is not None:
        c["scenario"]["begin"] = float(begin)
    if end is not None:
        c["scenario"]["end"] = float(end)
    if scale is not None:
        c["scenario"]["scale"] = _pair("scale", scale)
    if ranges is not None:
        if not isinstance(ranges, dict):
            raise ValueError(f"ranges {ranges!r}: a dict of traffic light id → metres")
        c["scenario"]["ranges"] = {str(k): float(v) for k, v in ranges.items()}
    if sim is not None:
        if not isinstance(sim, dict):
            raise ValueError(f"sim {sim!r}: a dict of the native simulator's settings")
        c["scenario"]["sim"].update(sim)
    return _finish(c, phase_obs, shared, config)


def env_config(scenario: str, settings: dict[str, Any]) -> tuple[str, dict]:
    """``(kind, configuration)`` for ``scenario`` (``"testbed"`` or a file)."""
    if scenario == "testbed":
        return "testbed", testbed_config(**settings)
    return "scenario", scenario_config(scenario, **settings)
