# SPDX-License-Identifier: GPL-3.0-or-later
"""The module as a script sees it: version, scenarios, planners, errors."""
import os
import subprocess

import pytest

import pdm


def test_version_is_the_second_word_of_pdm_version():
    binary = os.environ.get("PDM_BINARY")
    if not binary:
        pytest.skip("PDM_BINARY is not set")
    line = subprocess.run([binary, "--version"], capture_output=True, text=True, check=True).stdout
    assert line.split()[1] == pdm.__version__


def test_a_scenario_and_its_waypoints(paper10):
    assert paper10.name
    ids = [w.id for w in paper10.waypoints]
    assert 1 in ids and len(ids) == 10
    assert paper10.initial_route[0] == 1
    assert paper10.fault_count == 1
    assert not paper10.stochastic
    again = pdm.parse_scenario(paper10.to_json())
    assert again.to_json() == paper10.to_json()


def test_planners_are_listed_with_their_parameters():
    names = [p.name for p in pdm.planners()]
    assert names == ["bt", "bt-safe", "pf", "exact", "beam", "alns"]
    assert pdm.default_planner() == "exact"
    pf = next(p for p in pdm.planners() if p.name == "pf")
    particles = next(q for q in pf.parameters if q.name == "particles")
    assert particles.type == "int" and particles.default == "10" and particles.min >= 1


def test_a_bad_scenario_names_the_json_path(tmp_path, paper10):
    text = paper10.to_json().replace('"airspeed_mps": ', '"airspeed_mps": -5, "x_speed": ', 1)
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    with pytest.raises(pdm.InputError) as caught:
        pdm.load_scenario(str(bad))
    error = caught.value
    assert isinstance(error, ValueError) and isinstance(error, pdm.Error)
    assert error.where.startswith("/waypoints/")
    assert error.where in str(error) and str(bad) in str(error)
    assert error.issues[0][0] == error.where


def test_a_bad_parameter_is_a_configuration_error_naming_it(paper10):
    with pytest.raises(pdm.ConfigurationError) as caught:
        pdm.plan(paper10, planner="pf", params={"particles": 0})
    assert caught.value.where == "particles"
    assert "'particles'" in str(caught.value)
    with pytest.raises(pdm.ConfigurationError) as caught:
        pdm.plan(paper10, planner="nosuch")
    assert caught.value.where == "planner"
    with pytest.raises(ValueError):
        pdm.simulate(paper10, route=[4, 5])


def test_saving_where_there_is_no_directory_is_a_file_error(tmp_path, paper10):
    with pytest.raises(pdm.FileError) as caught:
        paper10.save(str(tmp_path / "no" / "such.json"))
    assert isinstance(caught.value, OSError)
    assert caught.value.where.endswith("such.json")
    paper10.save(str(tmp_path / "ok.json"))
    assert pdm.load_scenario(str(tmp_path / "ok.json")).to_json() == paper10.to_json()
