#!/usr/bin/env bash
# Runs fuzz targets of a -DADVAT_FUZZ=ON build (docs/testing.md "Fuzzing"), each for SECONDS
# on its seed corpus, one process per target, with the limits every run uses: 5 s per input
# (a hang), 2048 MB resident or in one allocation (a huge allocation); a finding is written
# to BUILD/fuzz/crashes/, new inputs to BUILD/fuzz/corpus/<name>/ (the seed corpus in git
# is only read), the whole output to BUILD/fuzz/<name>.log.
#   tests/fuzz/run.sh BUILD SECONDS [NAME ...]     (default: every target built)
# Prints per target the corpus read in, the last coverage line and the totals; exits
# non-zero at the first target with a finding.
set -euo pipefail
build=$1 seconds=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$build"/fuzz/*_fuzz; do names+=("$(basename "$f" _fuzz)"); done
fi
mkdir -p "$build/fuzz/crashes"
for n in "${names[@]}"; do
  dict=()
  case $n in scenario | config | netspec) dict=(-dict="$here/yaml.dict") ;; esac
  mkdir -p "$build/fuzz/corpus/$n"
  echo "== ${n}_fuzz for ${seconds} s"
  log="$build/fuzz/${n}.log" rc=0
  "$build/fuzz/${n}_fuzz" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="$build/fuzz/crashes/${n}-" \
      "$build/fuzz/corpus/$n" "$here/corpus/$n" >"$log" 2>&1 || rc=$?
  grep -E '^#[0-9]+[[:space:]]+INITED' "$log" || true
  grep -E '^#[0-9]+[[:space:]]+(pulse|NEW|REDUCE|DONE)' "$log" | tail -1 || true
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" || true
  if [ $rc -ne 0 ]; then
    grep -E '==[0-9]+==|SUMMARY|Test unit written|out-of-memory|timeout' "$log" | head -20 || true
    echo "${n}_fuzz failed (exit $rc): $log, the input in $build/fuzz/crashes/"
    exit 1
  fi
done
