#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A campaign on a Slurm cluster: one array task per shard, then the merge as a dependent job.
#   N=8; jid=$(sbatch --parsable --array=0-$((N-1)) --export=ALL,SHARDS=$N,OUT=/scratch/c1,\
#              SCENARIO=scenarios/paper-10wp-uncertain.json,ARGS="--runs 200 --seed 1" tools/campaign.sbatch)
#   sbatch --dependency=afterok:$jid --export=ALL,MERGE=1,SHARDS=$N,OUT=/scratch/c1 tools/campaign.sbatch
# Task I runs `pdm campaign SCENARIO ARGS --shard I/SHARDS --out OUT/shard-I` on the cores Slurm gave it;
# the MERGE=1 job joins OUT/shard-* into OUT (byte for byte the unsharded run's files). PDM names the pdm
# binary (default: pdm on PATH).
#SBATCH --job-name=pdm-campaign
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=pdm-campaign-%A_%a.out
set -euo pipefail

pdm="${PDM:-pdm}"
: "${SHARDS:?set SHARDS, the array size N}"
: "${OUT:?set OUT, the output directory}"

if [[ "${MERGE:-0}" == 1 ]]; then
  dirs=()
  for ((i = 0; i < SHARDS; i++)); do dirs+=("$OUT/shard-$i"); done
  exec "$pdm" campaign merge "${dirs[@]}" --out "$OUT"
fi

: "${SLURM_ARRAY_TASK_ID:?submit with --array=0-$((SHARDS - 1))}"
: "${SCENARIO:?set SCENARIO, the scenario file}"
# ARGS is split on spaces on purpose: it carries the campaign options (--runs N --seed S ...).
# shellcheck disable=SC2086
exec "$pdm" campaign "$SCENARIO" ${ARGS:-} --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shard-$SLURM_ARRAY_TASK_ID"
