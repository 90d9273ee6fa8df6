"""Shared fixtures: tests run from the source root (ctest sets the working directory and
PYTHONPATH=build/python; ADVAT_BIN is the CLI built beside the module)."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
GRID = str(ROOT / "scenarios" / "grid_block_nav.yaml")
GRID_RAM = str(ROOT / "scenarios" / "grid_block_ram.yaml")
ODE = str(ROOT / "scenarios" / "ode_dr_room_ram.yaml")


@pytest.fixture
def advat_bin():
    path = os.environ.get("ADVAT_BIN") or str(ROOT / "build" / "advat")
    if not os.access(path, os.X_OK):
        pytest.fail(f"the advat program is needed at {path} (set ADVAT_BIN)")
    return path
