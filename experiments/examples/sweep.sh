#!/bin/bash
#SBATCH --array=1-8 --cpus-per-task=4 --time=02:00:00
# One shard of the sweep per array task. SHARDS is the array's size, given here and not read
# from SLURM_ARRAY_TASK_COUNT, which is 1 in a task resubmitted alone (sbatch --array=5).
config=${CONFIG:-experiments/configs/figures/step-size.yaml}
shards=${SHARDS:-8}
name=$(basename "$config" .yaml)
mkdir -p results
build/bin/sensepath experiment "$config" \
    --shard ${SLURM_ARRAY_TASK_ID}/$shards --jobs ${SLURM_CPUS_PER_TASK} \
    --db results/$name-${SLURM_ARRAY_TASK_ID}.sqlite
