#!/usr/bin/env bash
# Slurm job array for a large `dz sim part1` campaign (docs/sim-output.md, section "Slurm").
# Each array task runs one shard; the last step merges them (submit it with a dependency):
#   sbatch --array=1-100 sim/campaigns/part1.sbatch
#   sbatch --dependency=afterok:<JOBID> --wrap \
#     'dz sim merge results/part1-shard-* --out results/part1'
# Tune RUNS/SHARDS/SEED; SHARDS must equal the array size. Output does not depend on the
# number of shards or on --jobs: the merged folder is byte-identical to one unsharded run.
#SBATCH --job-name=dz-part1
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=results/logs/part1-%A_%a.log
set -euo pipefail
RUNS="${RUNS:-1000000}"
SHARDS="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-100}}"
SEED="${SEED:-1}"
DZ="${DZ:-dz}"
mkdir -p results/logs
"$DZ" sim part1 --runs "$RUNS" --seed "$SEED" --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plots --out "results/part1-shard-${SLURM_ARRAY_TASK_ID}"
