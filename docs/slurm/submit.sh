#!/bin/bash
# Submits sweep.sbatch as a job array of SHARES tasks, then sweep.sbatch --merge as a job that
# starts once every task has succeeded and is cancelled if one has not (docs/cluster.md).
# Usage: CONFIG=FILE OUT=DIR SHARES=N [ADVAT= JOBS= WORKERS= TIME_LIMIT= LOGS=DIR] \
#          docs/slurm/submit.sh [advat experiment arguments, given to both jobs]
set -euo pipefail
: "${CONFIG:?set CONFIG to the experiment config}" "${OUT:?set OUT to the output directory}"
: "${SHARES:?set SHARES to the number of array tasks}"
export CONFIG OUT ADVAT="${ADVAT:-./build/advat}" JOBS="${JOBS:-2}" WORKERS="${WORKERS:-1}" \
       TIME_LIMIT="${TIME_LIMIT:-710}"
script="$(dirname "$(readlink -f "$0")")/sweep.sbatch"
name=$(basename "$CONFIG" .yaml)
logs=${LOGS:-logs}
mkdir -p "$logs"
common=(--parsable --export=ALL --job-name="$name" --cpus-per-task=$((JOBS * WORKERS)))
array=$(sbatch "${common[@]}" --array=0-$((SHARES - 1)) --output="$logs/$name-%A_%a.out" \
        "$script" "$@")
array=${array%%;*}  # --parsable prints ID or ID;CLUSTER
merge=$(sbatch "${common[@]}" --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
        --output="$logs/$name-merge-%j.out" "$script" "$@" --merge)
echo "submitted array job $array ($SHARES tasks) and merge job ${merge%%;*}"
