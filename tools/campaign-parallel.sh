#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A campaign on one machine split into shards run side by side by GNU parallel, then merged:
#   tools/campaign-parallel.sh SHARDS OUT SCENARIO --runs N [any other pdm campaign option...]
# runs `pdm campaign SCENARIO ... --shard I/SHARDS --threads 1 --out OUT/shard-I` for I = 0..SHARDS-1,
# at most PDM_JOBS at a time (default: the number of cores), then `pdm campaign merge` into OUT, whose
# runs.csv and summary.json are byte for byte those of one unsharded run. PDM names the pdm binary
# (default: pdm on PATH). Without GNU parallel it falls back to xargs -P, and says so.
set -euo pipefail

if [[ $# -lt 3 ]]; then
  echo "usage: $0 SHARDS OUT SCENARIO --runs N [pdm campaign options...]" >&2
  exit 2
fi
shards="$1"; out="$2"; shift 2
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: SHARDS must be an integer >= 1 (found '$shards')" >&2
  exit 2
fi
pdm="${PDM:-pdm}"
jobs="${PDM_JOBS:-$(nproc)}"
mkdir -p "$out"

# Each shard's command, its arguments quoted, one per line.
commands="$(mktemp)"
trap 'rm -f "$commands"' EXIT
for ((i = 0; i < shards; i++)); do
  printf '%q campaign' "$pdm" >> "$commands"
  printf ' %q' "$@" --shard "$i/$shards" --threads 1 --out "$out/shard-$i" >> "$commands"
  printf '\n' >> "$commands"
done

if command -v parallel > /dev/null; then
  parallel --will-cite --halt now,fail=1 --jobs "$jobs" < "$commands"
else
  echo "$0: GNU parallel not found; running the shards with xargs -P $jobs" >&2
  xargs -d '\n' -n 1 -P "$jobs" bash -c < "$commands"
fi

shard_dirs=()
for ((i = 0; i < shards; i++)); do shard_dirs+=("$out/shard-$i"); done
"$pdm" campaign merge "${shard_dirs[@]}" --out "$out"
echo "$out/runs.csv and $out/summary.json written from $shards shards" >&2
