#!/bin/bash
# A workspace sweep as a Slurm job array: each array task runs one shard of the grid
# (fold-plan reads SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT
# with --shard auto), and a dependent job merges the shards (docs/cluster.md):
#
#   jobid=$(sbatch --parsable docs/cluster/sweep.sbatch)
#   sbatch --dependency=afterok:$jobid --wrap \
#     "fold-plan sweep merge shards/sweep-*.csv --x-f $X_F --cases $CASES --out sweep.csv"
#
# Tested by tests/cluster.rs, which runs this file with bash and the variables Slurm sets.
#SBATCH --job-name=fold-plan-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=shards/sweep-%A_%a.log
set -euo pipefail

# The grid: the same values go to `sweep merge`.
X_F=${X_F:--1.0:1.0:0.05}
CASES=${CASES:-0,1,2,3}
ROBOT=${ROBOT:-robots/clopema.urdf}
PROBLEM=${PROBLEM:-problems/towel.toml}

mkdir -p shards
fold-plan sweep --robot "$ROBOT" --problem "$PROBLEM" \
  --x-f "$X_F" --cases "$CASES" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard auto --quiet \
  --out "shards/sweep-${SLURM_ARRAY_TASK_ID}.csv"
