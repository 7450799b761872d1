#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds PDM Station like tools/test.sh, then opens the desktop application on the paper's 10-waypoint
# scenario. Without a display (no DISPLAY / WAYLAND_DISPLAY) it plans offscreen instead and writes a
# screenshot of the main window (pdm-station.png) plus the planner's answer from `pdm plan`.
# Arguments go to pdm-station (e.g. --plan beam). Works from any directory.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== dependencies" >&2
bash packaging/install-deps.sh >&2
echo "== configure (cmake --preset dev)" >&2
cmake --preset dev >&2
echo "== build (cmake --build --preset dev)" >&2
cmake --build --preset dev >&2

station=build/dev/app/station/pdm-station
scenario=scenarios/paper-10wp.json
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  echo "== $station $scenario $*" >&2
  exec "$station" "$scenario" "$@"
fi
echo "== no display: planning offscreen ($station $scenario --plan beam --screenshot pdm-station.png)" >&2
QT_QPA_PLATFORM=offscreen "$station" "$scenario" --plan beam --screenshot pdm-station.png "$@"
echo "== wrote pdm-station.png; the same plan on the command line:" >&2
exec build/dev/app/cli/pdm plan "$scenario" --planner beam
