#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the build dependencies (idempotent), configures, builds and runs the whole test suite with the
# `dev` preset. Works from any directory; exits with ctest's status.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== dependencies"
bash packaging/install-deps.sh
echo "== configure (cmake --preset dev)"
cmake --preset dev
echo "== build (cmake --build --preset dev)"
cmake --build --preset dev
echo "== test (ctest --preset dev)"
status=0
ctest --preset dev --output-on-failure -j2 || status=$?
exit "$status"
