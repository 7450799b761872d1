#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds PDM Station like tools/test.sh, then replans the paper's 10-waypoint scenario after its motor fault;
# any arguments go to `pdm plan` (e.g. --planner bt, --json). Works from any directory.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== dependencies" >&2
bash packaging/install-deps.sh >&2
echo "== configure (cmake --preset dev)" >&2
cmake --preset dev >&2
echo "== build (cmake --build --preset dev)" >&2
cmake --build --preset dev >&2
echo "== pdm plan scenarios/paper-10wp.json $*" >&2
exec build/dev/app/cli/pdm plan scenarios/paper-10wp.json "$@"
