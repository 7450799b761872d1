# SPDX-License-Identifier: GPL-3.0-or-later
"""pdm.plan: the JSON of `pdm plan --json`, the candidates, what stopped a search, the GIL and Ctrl-C."""
import json
import os
import signal
import subprocess
import sys
import threading
import time

import pdm
from conftest import without_wall_time

# A search that runs for hours: exact before take-off on 50 waypoints (bounded by its call budget).
LONG = "preflight-50wp-s1.json"


def test_the_default_planner_gives_the_json_of_pdm_plan(paper10, scenarios, pdm_json):
    report = pdm.plan(paper10)
    assert report.planner == "exact" and report.status == "optimal" and report.termination == "optimal"
    cli = pdm_json("plan", scenarios / "paper-10wp.json", "--json")
    assert without_wall_time(json.loads(report.to_json())) == without_wall_time(cli)
    assert report.route == cli["route"] and report.reward == cli["reward"]
    assert report.summary().startswith("exact: optimal, route ")


def test_parameters_of_any_python_type_as_on_the_command_line(scenarios, pdm_json):
    s = pdm.load_scenario(str(scenarios / "paper-09wp.json"))
    report = pdm.plan(s, planner="pf", params={"particles": 6, "iterations": 3, "memoize": True}, seed=3)
    cli = pdm_json("plan", scenarios / "paper-09wp.json", "--planner", "pf", "--particles", "6",
                   "--iterations", "3", "--param", "memoize=true", "--seed", "3", "--json")
    assert without_wall_time(json.loads(report.to_json())) == without_wall_time(cli)


def test_risk_aware_planning_and_its_evaluation(uncertain, scenarios, pdm_json):
    report = pdm.plan(uncertain, planner="beam", risk=0.1, samples=10, eval_samples=20, threads=2)
    assert report.risk == 0.1 and report.samples == 10 and report.allowed == 1
    assert report.eval["samples"] == 20
    cli = pdm_json("plan", scenarios / "paper-10wp-uncertain.json", "--planner", "beam", "--risk", "0.1",
                   "--samples", "10", "--eval-samples", "20", "--threads", "2", "--json")
    assert without_wall_time(json.loads(report.to_json())) == without_wall_time(cli)


def test_the_chosen_route_leads_the_candidates(paper10):
    report = pdm.plan(paper10, planner="beam")
    assert report.candidates[0].route == report.route
    assert report.best.reward == report.reward
    assert all(c.feasible and c.route[-1] == 1 and c.failure is None for c in report.candidates)
    assert report.energy_index_end == report.best.energy_index_end


def test_a_stopped_search_says_what_stopped_it(scenarios):
    s = pdm.load_scenario(str(scenarios / "random-15wp-s1.json"))
    assert pdm.plan(s, max_calls=3).termination == "calls"
    assert pdm.plan(s, max_legs=3).termination == "legs"
    assert pdm.plan(s, time_limit=1e-9).termination == "time"
    cancel = pdm.Cancel()
    cancel.request()
    report = pdm.plan(s, cancel=cancel)
    assert report.status == "stopped" and report.termination == "cancelled"
    assert "cancel" in report.summary()


def test_a_progress_callback_sees_the_search_and_can_stop_it(scenarios):
    s = pdm.load_scenario(str(scenarios / "random-15wp-s1.json"))
    seen = []

    def progress(p):
        seen.append(p.calls)
        return False
    report = pdm.plan(s, max_calls=200000, progress=progress)
    assert seen and report.termination == "cancelled" and report.calls < 200000


def test_an_exception_in_the_progress_callback_is_raised(scenarios):
    s = pdm.load_scenario(str(scenarios / "random-15wp-s1.json"))

    def progress(p):
        raise RuntimeError("from the callback")
    try:
        pdm.plan(s, max_calls=200000, progress=progress)
    except RuntimeError as e:
        assert "from the callback" in str(e)
    else:
        raise AssertionError("no exception")


def test_the_gil_is_released_while_planning(scenarios):
    """The main thread runs Python while another thread plans; only it can cancel the plan, so a plan that
    ends cancelled (not on its call budget) proves the GIL was free during the search."""
    s = pdm.load_scenario(str(scenarios / LONG))
    started = threading.Event()
    cancel = pdm.Cancel()
    out = {}

    def work():
        out["report"] = pdm.plan(s, max_calls=200000, cancel=cancel, progress=lambda p: started.set())
    worker = threading.Thread(target=work)
    worker.start()
    assert started.wait(timeout=600)
    total = sum(i * i for i in range(20000))  # Python bytecode: needs the GIL
    cancel.request()
    worker.join(timeout=600)
    assert total > 0 and not worker.is_alive()
    assert out["report"].termination == "cancelled"


CHILD = r"""
import signal, sys, pdm
signal.signal(signal.SIGINT, signal.default_int_handler)  # even where the test runner ignores SIGINT
s = pdm.load_scenario(sys.argv[1])
print("planning", flush=True)
try:
    pdm.plan(s, max_calls=10**9)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


def test_ctrl_c_cancels_a_plan(scenarios):
    """SIGINT to a script in a search of hours: KeyboardInterrupt within the timeout, not at the end."""
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(scenarios / LONG)], stdout=subprocess.PIPE,
                             text=True, env=dict(os.environ))
    assert child.stdout.readline().strip() == "planning"
    time.sleep(1.0)  # into pdm.plan: it has nothing left to load
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=300)
    assert child.returncode == 3, out
    assert "interrupted" in out
