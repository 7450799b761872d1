# SPDX-License-Identifier: GPL-3.0-or-later
"""What the Python layer adds to a plan: pdm.plan's time against the planner's own wall_s in the same call.

    PYTHONPATH=build/dev/python python3 bench/python_plan_overhead.py [SCENARIO] [RUNS]

The first call also flies the initial route up to the fault (the scenario's replanning start, built once per
pdm.Scenario and shared afterwards; `pdm plan` does the same before its wall_s starts), so it is shown apart.
"""
import pathlib
import statistics
import sys
import time

import pdm

scenario_path = sys.argv[1] if len(sys.argv) > 1 else str(pathlib.Path(__file__).parents[1] / "scenarios/paper-10wp.json")
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 50
scenario = pdm.load_scenario(scenario_path)
rows = []
for _ in range(runs):
    started = time.perf_counter()
    report = pdm.plan(scenario)
    total = time.perf_counter() - started
    rows.append((total, report.wall_s))
first_total, first_wall = rows[0]
print(f"{scenario.name}, planner {report.planner}: {runs} calls of pdm.plan")
print(f"  first call: {first_total * 1e3:.2f} ms, wall_s {first_wall * 1e3:.2f} ms, "
      f"outside the planner {(first_total - first_wall) * 1e3:.2f} ms (with the replanning start)")
rest = rows[1:]
overhead = sorted(t - w for t, w in rest)
print(f"  then: median {statistics.median(t for t, _ in rest) * 1e3:.2f} ms, wall_s "
      f"{statistics.median(w for _, w in rest) * 1e3:.2f} ms; outside the planner median "
      f"{statistics.median(overhead) * 1e3:.3f} ms, 90th percentile {overhead[int(0.9 * len(overhead))] * 1e3:.3f} ms, "
      f"max {overhead[-1] * 1e3:.3f} ms")
