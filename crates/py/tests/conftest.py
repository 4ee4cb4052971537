"""Shared fixtures: the repository's scenarios, and whether SUMO is here."""

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"


def scenario(name: str) -> str:
    return str(SCENARIOS / name / f"{name}.sumocfg")


def sumo_present() -> bool:
    home = os.environ.get("SUMO_HOME")
    return bool(shutil.which("sumo") or (home and (Path(home) / "bin" / "sumo").exists()))


@pytest.fixture
def need_sumo():
    if not sumo_present():
        if os.environ.get("VCLIGHT_REQUIRE_SUMO") == "1":
            pytest.fail("SUMO is required (VCLIGHT_REQUIRE_SUMO=1) but not found")
        pytest.skip("SUMO not found")
