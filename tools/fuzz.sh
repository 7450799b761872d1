#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the `fuzz` preset (clang 14, libFuzzer, ASan + UBSan) and fuzzes every file reader in turn for
# SECONDS_PER_TARGET seconds (default 60), one process each (no -fork / -jobs), libFuzzer's own output on
# stdout. Targets are the fuzz_*.seeds files the build writes (tests/fuzz/CMakeLists.txt), so a new target
# needs no change here. New inputs libFuzzer finds go to build/fuzz/corpus/NAME (kept between runs); a crash,
# hang or leak is written to build/fuzz/artifacts/NAME/ and ends the script with libFuzzer's status: copy
# the input into tests/fuzz/regressions/NAME/ with the fix, so the replay test keeps it.
# Works from any directory.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: tools/fuzz.sh [SECONDS_PER_TARGET]" >&2
  exit 2
fi

echo "== dependencies" >&2
bash packaging/install-deps.sh >&2
bash packaging/install-tool-deps.sh fuzz >&2
echo "== configure and build (cmake --preset fuzz)" >&2
cmake --preset fuzz >&2
cmake --build --preset fuzz -j "${PDM_JOBS:-2}" >&2

bin=build/fuzz/tests/fuzz
shopt -s nullglob
seeds_files=("$bin"/fuzz_*.seeds)
if [ "${#seeds_files[@]}" -eq 0 ]; then
  echo "fuzz: no fuzz targets in $bin" >&2
  exit 1
fi
for seeds in "${seeds_files[@]}"; do
  target="$(basename "$seeds" .seeds)"
  name="${target#fuzz_}"
  corpus="build/fuzz/corpus/$name"
  artifacts="build/fuzz/artifacts/$name"
  mkdir -p "$corpus" "$artifacts"
  mapfile -t seed_dirs <"$seeds"
  dict=()
  [ -f "tests/fuzz/$name.dict" ] && dict=("-dict=tests/fuzz/$name.dict")
  echo "== $target: ${seconds}s, corpus $corpus, seeds ${seed_dirs[*]}"
  # The first directory is the one libFuzzer adds new inputs to; the seed folders are only read.
  # -timeout: an input that takes over 10 s is a hang; -rss_limit_mb: over 2 GiB is a memory blow-up.
  "$bin/$target" "$corpus" "${seed_dirs[@]}" "${dict[@]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" 2>&1
done
