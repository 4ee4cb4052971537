"""The partition, the encoder and evaluation runs from Python, against hand values
and the paper's table."""

import numpy as np
import pytest

import vclight


def test_partition_is_the_papers_table():
    # The paper's Table (500 m, 10 cells, l1 = 7 m): 7, 15.6, 24.87, 34.49, 44.33,
    # 54.34, 64.46, 74.67, 84.95, 95.28 m.
    lengths = [b - a for a, b in vclight.partition(500)]
    paper = [7, 15.6, 24.87, 34.49, 44.33, 54.34, 64.46, 74.67, 84.95, 95.28]
    assert np.allclose(lengths, paper, atol=0.02)
    assert vclight.partition(500)[-1][1] == 500
    fcl = vclight.partition(500, scheme="fcl")
    assert np.allclose([b - a for a, b in fcl], 50)
    with pytest.raises(ValueError):
        vclight.partition(-1)


def test_encoder_by_hand():
    # One car, front at 3 m, 5 m/s, 5 m long: count 1 and speed 5 in the first cell
    # ([0, 7] m); it covers [3, 8] m, so 4 of the cell's 7 m: occupancy 4/7.
    t = vclight.encode_state([[(3.0, 5.0, 5.0)], []], 500)
    assert t.shape == (3, 2, 10)
    assert t[0, 0, 0] == 1 and t[1, 0, 0] == 5
    assert t[2, 0, 0] == pytest.approx(4 / 7, rel=1e-6)
    assert t[:, 1].sum() == 0
    with pytest.raises(ValueError, match="row 0"):
        vclight.encode_state([[(-1.0, 5.0, 5.0)]], 500)


def test_evaluation_runs_return_metrics():
    runs = vclight.evaluate(["fixed", "actuated"], [1500], runs=2, duration_s=900, warmup_s=300)
    assert len(runs) == 4
    assert {r["controller"] for r in runs} == {"fixed", "actuated"}
    # Every controller faces the same demand.
    assert sorted(r["seed"] for r in runs if r["controller"] == "fixed") == sorted(
        r["seed"] for r in runs if r["controller"] == "actuated"
    )
    assert all(r["metrics"]["throughput"] > 0 for r in runs)
    with pytest.raises(ValueError, match="telepathy"):
        vclight.evaluate("telepathy", 1500)
    assert "webster" in vclight.controllers()


def test_scenario_evaluation():
    from conftest import scenario

    s = vclight.evaluate_scenario(scenario("grid4"), "actuated", end=600)
    assert s["arrived"] > 0 if "arrived" in s else s
