# SPDX-License-Identifier: GPL-3.0-or-later
"""Plan paper-10 after its motor fault, then plot the predicted state of charge of the three best candidates.

    PYTHONPATH=build/dev/python python3 python/examples/candidates_soc.py scenarios/paper-10wp.json soc.png
"""
import sys

import matplotlib
matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import pdm

scenario = pdm.load_scenario(sys.argv[1])
report = pdm.plan(scenario, planner="beam")
print(report.summary())

fig, ax = plt.subplots(figsize=(8, 4.5))
for candidate in report.candidates[:3]:
    flight = pdm.simulate(scenario, route=candidate.route)
    t = flight.trajectory["t_s"] / 60.0  # numpy arrays, named as the columns of `pdm simulate --csv`
    label = "route " + ",".join(map(str, candidate.route)) + f" (reward {candidate.reward:g})"
    ax.plot(t, flight.trajectory["soc"], label=label)
fault_s = next(e["t_s"] for e in flight.events if e["type"] == "fault_onset")
ax.axvline(fault_s / 60.0, color="grey", linestyle=":", label="motor fault")
ax.set_xlabel("mission time (min)")
ax.set_ylabel("state of charge")
ax.set_title(f"{scenario.name}: predicted SoC of the three best candidates")
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
