#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the `tsan` preset (gcc, -fsanitize=thread) and runs the whole suite under ThreadSanitizer: the
# planner runner thread, the PF workers, the baseline and flight threads and every later worker pool. A report stops its
# test (halt_on_error=1). tests/tsan.supp names the Qt-internal frames whose synchronisation TSan cannot
# see in Debian's Qt (not built with TSan); it never names our code (docs/hardening.md). Not part of CI.
# Extra arguments go to ctest (e.g. -L widgets, -R planner). Works from any directory.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== dependencies"
bash packaging/install-deps.sh
bash packaging/install-tool-deps.sh tsan
echo "== configure and build (cmake --preset tsan)"
cmake --preset tsan
cmake --build --preset tsan -j "${PDM_JOBS:-2}"
echo "== test (ctest --preset tsan)"
exec ctest --preset tsan --output-on-failure -j2 "$@"
