# SPDX-License-Identifier: GPL-3.0-or-later
"""pdm.simulate, predict, fly, battery: their command-line twins' JSON and CSV columns, and numpy arrays."""
import csv
import json
import math

import numpy as np

import pdm
from conftest import without_wall_time


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    cols = {n: [float(r[i]) if r[i] else math.nan for r in rows[1:]] for i, n in enumerate(names)}
    return names, cols


def test_simulate_gives_the_json_and_columns_of_pdm_simulate(paper10, scenarios, pdm_json, tmp_path):
    flight = pdm.simulate(paper10, route=[4, 8, 9, 7, 1])
    cli = pdm_json("simulate", scenarios / "paper-10wp.json", "--route", "4,8,9,7,1", "--json",
                   "--csv", tmp_path / "t.csv", "--legs", tmp_path / "l.csv")
    assert json.loads(flight.to_json()) == cli
    assert flight.status == cli["status"] and flight.reward == cli["reward"] and flight.events == cli["events"]
    assert flight.battery == cli["battery"] and flight.battery["cell"] == "bundled"  # the pack flown
    for table, name in ((flight.trajectory, "t.csv"), (flight.legs, "l.csv")):
        names, cols = read_csv(tmp_path / name)
        assert list(table) == names
        for n in names:
            assert table[n].dtype == np.float64
            np.testing.assert_array_equal(table[n], np.array(cols[n]))


def test_trajectory_arrays_are_not_copied(paper10):
    """Each array is a view of the core's column, owned by a capsule (python/numpy_table.cpp)."""
    flight = pdm.simulate(paper10)
    soc = flight.trajectory["soc"]
    assert not soc.flags.owndata
    assert type(soc.base).__name__ == "PyCapsule"
    assert soc[0] == 1.0 and len(soc) == len(flight.trajectory["t_s"])
    assert flight.failure is None or set(flight.failure) == {"reason", "t_s"}


def test_predict_gives_the_json_and_curves_of_pdm_predict(uncertain, scenarios, pdm_json, tmp_path):
    p = pdm.predict(uncertain, route=[4, 8, 9, 7, 1], samples=30, threads=2, curves=True)
    cli = pdm_json("predict", scenarios / "paper-10wp-uncertain.json", "--route", "4,8,9,7,1", "--samples", "30",
                   "--threads", "2", "--json", "--csv", tmp_path / "c.csv")
    assert without_wall_time(json.loads(p.to_json())) == without_wall_time(cli)
    assert p.p_failure == cli["p_failure"] and p.reward.p50 == cli["reward"]["p50"]
    names, cols = read_csv(tmp_path / "c.csv")
    assert list(p.curves) == names and names[0] == "t_s" and names[-1] == "alive_fraction"
    for n in names:
        assert p.curves[n].dtype == np.float64
        np.testing.assert_array_equal(p.curves[n], np.array(cols[n]))
    assert pdm.predict(uncertain, samples=5).curves is None


def test_fly_gives_the_json_of_pdm_fly(uncertain, scenarios, pdm_json):
    r = pdm.fly(uncertain, params={"samples": 10, "band_samples": 50}, threads=2)
    cli = pdm_json("fly", scenarios / "paper-10wp-uncertain.json", "--param", "samples=10",
                   "--param", "band_samples=50", "--threads", "2", "--json")
    assert without_wall_time(json.loads(r.to_json())) == without_wall_time(cli)
    assert r.outcome == cli["outcome"] and r.log and list(r.telemetry)[0] == "t_s"


def test_battery_gives_the_json_and_curve_of_pdm_battery(pdm_json, tmp_path):
    b = pdm.battery(4.0, dt_s=10.0, params={"Rs": 0.02})
    (tmp_path / "cell.json").write_text('{"Rs": 0.02}')
    assert json.loads(b.to_json()) == pdm_json("battery", "--current", "4", "--dt", "10", "--params",
                                               tmp_path / "cell.json", "--json")
    assert pdm.battery(4.0, dt_s=10.0, params=str(tmp_path / "cell.json")).eod_s == b.eod_s
    assert list(b.curve) == ["t_s", "voltage_v", "soc"] and b.curve["t_s"][-1] == b.eod_s
    sampled = pdm.battery(4.0, dt_s=10.0, samples=20, soc_sigma=0.05, initial_soc=0.9)
    assert sampled.eod_s.p5 <= sampled.eod_s.p50 <= sampled.eod_s.p95
    assert json.loads(sampled.to_json()) == pdm_json("battery", "--current", "4", "--dt", "10", "--samples", "20",
                                                     "--soc-sigma", "0.05", "--initial-soc", "0.9", "--json")
    try:
        pdm.battery(4.0, params={"qMax": -1.0})
    except pdm.ConfigurationError as e:
        assert e.where == "qMax"
    else:
        raise AssertionError("accepted qMax = -1")
