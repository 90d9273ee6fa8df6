#!/bin/bash
# One advat sweep on Slurm (docs/cluster.md). As an array task it trains that task's share of
# the trials (advat takes it from SLURM_ARRAY_TASK_ID, _MIN and _COUNT by itself); submitted
# after the array with the argument --merge it evaluates every trial and writes the tables.
# submit.sh, next to it, submits both; tests/slurm_test.py runs exactly these two files.
#
# Settings, from the environment (submit.sh exports them):
#   CONFIG, OUT     the experiment config and its --out, on a file system every node sees
#   ADVAT           the advat program (default ./build/advat, from the submit directory)
#   JOBS, WORKERS   trials at once and threads per trial (default 2 and 1: bit-reproducible)
#   TIME_LIMIT      minutes after which advat stops cleanly, exit 4 (default 710, 10 minutes
#                   before the --time below); a resubmission continues
# Arguments: passed on to `advat experiment` (overrides, --budget, --merge).
#SBATCH --time=12:00:00
set -euo pipefail
: "${CONFIG:?set CONFIG to the experiment config}" "${OUT:?set OUT to the output directory}"
cd "$SLURM_SUBMIT_DIR"
# The batch step is advat itself, so the SIGTERM of scancel or of the time limit reaches it:
# its running trials stop cleanly and keep their last checkpoint.
exec "${ADVAT:-./build/advat}" experiment "$CONFIG" "$@" --out "$OUT" \
     --jobs "${JOBS:-2}" --workers "${WORKERS:-1}" --time-limit "${TIME_LIMIT:-710}"
