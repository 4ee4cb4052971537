"""The rest of the toolkit: the VCL partition, the state encoder on raw detections,
and evaluation runs returning their metrics as dicts."""

from __future__ import annotations

import json
from typing import Optional, Sequence, Union

import numpy as np

from . import _vclight


def _spec(scheme: str, cells: int, first_cell_m: Optional[float], features: str) -> str:
    s = json.loads(_vclight.partition_spec())
    s.update({"scheme": scheme, "cells": int(cells), "features": features})
    if first_cell_m is not None:
        s["first_cell_m"] = float(first_cell_m)
    return json.dumps(s)


def partition(
    range_m: float, *, scheme: str = "vcl", cells: int = 10, first_cell_m: Optional[float] = None
) -> list:
    """The cells of a detection range as ``[(start_m, end_m), ...]`` from the stop
    line: the paper's variable cell lengths (``vcl``), fixed ones (``fcl``), or one
    cell per lane (``lane``)."""
    return [tuple(c) for c in _vclight.partition(_spec(scheme, cells, first_cell_m, "paper"), float(range_m))]


def encode_state(
    rows: Sequence[Sequence[tuple]],
    range_m: float,
    *,
    scheme: str = "vcl",
    cells: int = 10,
    first_cell_m: Optional[float] = None,
    features: str = "paper",
) -> np.ndarray:
    """The raw VCL state ``[3, rows, cells]`` of detections per row (lane), each
    ``(distance to the stop line m, speed m/s, length m)``, as a deployed controller
    encodes its sensors: counts (or, with ``features="physical"``, jam-relative
    densities), mean speeds and occupancies per cell."""
    raw, shape = _vclight.encode_state(
        [[tuple(map(float, d)) for d in row] for row in rows],
        _spec(scheme, cells, first_cell_m, features),
        float(range_m),
    )
    return np.frombuffer(raw, dtype=np.float32).reshape(shape).copy()


def controllers() -> list:
    """The classical controllers' names."""
    return list(_vclight.controllers())


def evaluate(
    controllers: Union[str, Sequence[str]],
    flows: Union[float, Sequence[float]] = (500, 1000, 1500, 2000, 2500, 3000),
    *,
    runs: int = 1,
    seed: int = 10000,
    backend: str = "native",
    duration_s: float = 7200.0,
    warmup_s: float = 1800.0,
    guard: str = "comparison",
    heavy_share: float = 0.1,
    range_m: float = 500.0,
) -> list:
    """Evaluation runs on the paper's testbed, as ``vclight evaluate`` runs them:
    every controller (classical names, or ``model:DIR`` for a trained vclight model)
    at every flow, ``runs`` each on the same seeds, under one guard; one dict per run
    (controller, flow, seed, run, metrics, teleports, wall_s)."""
    ctl = [controllers] if isinstance(controllers, str) else list(controllers)
    fl = [float(flows)] if isinstance(flows, (int, float)) else [float(f) for f in flows]
    return json.loads(
        _vclight.evaluate_testbed(
            ctl,
            fl,
            int(runs),
            int(seed),
            backend,
            (float(duration_s), float(warmup_s)),
            guard,
            float(heavy_share),
            float(range_m),
        )
    )


def evaluate_scenario(
    path: str,
    controller: str = "fixed",
    *,
    backend: str = "native",
    tls: Optional[Sequence[str]] = None,
    begin: Optional[float] = None,
    end: Optional[float] = None,
    warmup_s: float = 0.0,
    scale: float = 1.0,
    seed: Optional[int] = None,
    range_m: float = 500.0,
) -> dict:
    """One run of a classical controller at the lights of a SUMO scenario (``fixed``:
    the file's own programs) under the comparison guard: the network's metrics (trips,
    delay, waiting, travel time, teleports) as ``vclight simulate --scenario --json``
    reports them."""
    return json.loads(
        _vclight.evaluate_scenario(
            str(path),
            controller,
            backend,
            list(tls or []),
            begin,
            end,
            float(warmup_s),
            float(scale),
            seed,
            float(range_m),
        )
    )


def load_policy(path: str) -> "_vclight.Policy":
    """A trained vclight model (a ``vclight train`` output folder) as a greedy policy:
    ``policy.act(obs)`` on a ``vclight.Env`` observation (models with the physical
    state; a phase-scoring model on an environment made with ``incidence=True``),
    ``policy.act_state(raw, phase)`` on a raw state; both return ``(action,
    scores)``. ``policy.at_shape(rows, actions)`` runs a phase-scoring model at
    another junction's shape. Inside an environment, ``env.step_controller("model:" + path)`` runs it
    through the guard like any controller."""
    return _vclight.Policy(str(path))
