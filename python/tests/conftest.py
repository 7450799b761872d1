# SPDX-License-Identifier: GPL-3.0-or-later
"""Fixtures of the pdm module's tests: the repository's scenarios and the pdm binary (set by ctest)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("PDM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE_DIR / "scenarios"


@pytest.fixture(scope="session")
def scenarios():
    return SCENARIOS


@pytest.fixture(scope="session")
def paper10():
    import pdm
    return pdm.load_scenario(str(SCENARIOS / "paper-10wp.json"))


@pytest.fixture(scope="session")
def uncertain():
    import pdm
    return pdm.load_scenario(str(SCENARIOS / "paper-10wp-uncertain.json"))


@pytest.fixture(scope="session")
def pdm_json():
    """Runs the pdm binary and returns its stdout as parsed JSON."""
    binary = os.environ.get("PDM_BINARY")
    if not binary:
        pytest.skip("PDM_BINARY is not set (run through ctest)")

    def run(*args):
        out = subprocess.run([binary, *map(str, args)], capture_output=True, text=True, check=False)
        return json.loads(out.stdout)
    return run


def without_wall_time(obj):
    obj = dict(obj)
    obj.pop("wall_s", None)
    for replan in obj.get("replans", []):
        replan.pop("planner_wall_s", None)
    return obj
