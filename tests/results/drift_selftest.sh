#!/usr/bin/env bash
# check_results.py shown to fail: on a copy of docs/results.md and docs/data, a number of the
# figure 4 table changed, a paired cell unbolded, a table's marker removed, and an episode's
# AR changed (combine and paired remake every table from the episodes) and a tuning point's
# objective and best mark changed, and an exploitability cell changed must each be reported
# with the place named.
set -euo pipefail
advat=$1 root=$2 python=$3
tmp=$(mktemp -d) && trap 'rm -rf "$tmp"' EXIT
expect_failure() {  # name, check_results.py's extra flag ("" or --text-only), expected texts...
  local name=$1 flag=$2 text
  shift 2
  if out=$("$python" "$root/tests/results/check_results.py" "$advat" "$tmp/copy" $flag 2>&1); then
    echo "FAIL ($name): the check passed"; exit 1
  fi
  for text in "$@"; do
    grep -qF -- "$text" <<<"$out" || { echo "FAIL ($name): no '$text' in:"; echo "$out"; exit 1; }
  done
  echo "ok ($name)"
}
fresh() { rm -rf "$tmp/copy"; mkdir -p "$tmp/copy/docs"; cp -r "$root/docs/results.md" "$root/docs/data" "$tmp/copy/docs/"; }

fresh; "$python" "$root/tests/results/check_results.py" "$advat" "$tmp/copy" >/dev/null
echo "ok (the unchanged copy passes)"
fresh; sed -i 's/| DR room | Nav | 374 \[350, 395\]/| DR room | Nav | 375 [350, 395]/' "$tmp/copy/docs/results.md"
expect_failure number --text-only "DR room/Nav AR Ram says '375 [350, 395]', the data gives '374 [350, 395]'"
fresh; sed -i 's/| \*\*+28 \[+6, +52\]\*\* |/| +28 [+6, +52] |/' "$tmp/copy/docs/results.md"
expect_failure bold --text-only "Urban/Ram AD-VAT - Ram says '+28 [+6, +52]', the data gives '**+28 [+6, +52]**'"
fresh; sed -i '0,/^<!-- data: none/{/^<!-- data: none/d}' "$tmp/copy/docs/results.md"
expect_failure marker --text-only "table without a '<!-- data: ... -->' marker above it"
fresh; sed -i '2s/,1,0,419\./,1,0,519./' "$tmp/copy/docs/data/figure4_150k/scripted/eval.csv"
expect_failure episodes "" \
  "docs/data/figure4_150k/evaluation.csv: differs from what advat combine/paired make" \
  "docs/data/figure4_150k/evaluation_paired.csv: differs from what advat combine/paired make"
fresh; sed -i 's/| p0008 (best) | 4.14 | 0.153 | 226.0 \[222.6, 229.4\] |/| p0008 | 4.14 | 0.153 | 226.1 [222.6, 229.4] |/' "$tmp/copy/docs/results.md"
expect_failure tune --text-only "p0008 should be marked ['best']" \
  "p0008 auc_val_ar says '226.1 [222.6, 229.4]', the data gives '226.0 [222.6, 229.4]'"
fresh; sed -i 's/| Block | AD-VAT | 255.1 \[247.3, 259.1\] | 247.3 (/| Block | AD-VAT | 255.1 [247.3, 259.1] | 247.4 (/' "$tmp/copy/docs/results.md"
expect_failure exploit --text-only "Block/AD-VAT worst over all targets says '247.4', the data gives '247.3'"
