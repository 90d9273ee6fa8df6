#!/usr/bin/env bash
# Driver of the ctest sdk.installed_program_draws_plots (tests/sdk/CMakeLists.txt): the
# installed advat draws its plots with the Python package installed beside it, from a prefix
# that was moved, with the source and build trees out of reach; and a run directory, moved
# again, still runs its notebook. Arguments: SOURCE_DIR BUILD_DIR CMAKE
# Every step says what it checks; the first failure ends the test with its reason.
set -euo pipefail
src=$(realpath "$1") build=$(realpath "$2") cmake=$3

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

# Everything outside the source and build trees, so that hiding them hides nothing we use.
work=$(mktemp -d "${TMPDIR:-/tmp}/advat_installed.XXXXXX")
trap 'rm -rf "$work"' EXIT

step "install this build into a prefix, then move the prefix"
"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log" || fail "cmake --install (log: $work/install.log)"
mv "$work/prefix" "$work/moved"
advat=$work/moved/bin/advat
for f in bin/advat lib/advat/python/advat/__init__.py lib/advat/python/advat/results/export.py; do
  [[ -e $work/moved/$f ]] || fail "not installed: $f"
done
# The exporter's location is relative to the program, not a path of the trees.
for tree in "$src/notebooks_export" "$src/python" "$build/python"; do
  ! grep -qaF "$tree" "$advat" || fail "the installed advat has the path $tree compiled in"
done

step "a tiny experiment's inputs, copied out of the source tree"
mkdir -p "$work/data/exp"
cp -r "$src/configs" "$src/scenarios" "$work/data/"
cat >"$work/data/exp/tiny.yaml" <<'EOF'
description: the installed program's plots (tests/sdk)
seeds: 2
runs:
  PZR: {config: ../configs/quick_2d.yaml, overrides: [validation.episodes=3, validation.every=50]}
evaluate:
  episodes: 3
  settings:
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
statistics: {bootstrap: 200, seed: 7}
EOF
mkdir -p "$work/home"

# isolated CMD...: CMD in $work/data with an empty environment (no PYTHONPATH, no PATH into
# either tree) and, where a private mount namespace is allowed (root), with the source and
# build trees hidden under empty file systems.
hide=""
if unshare -m --propagation private true 2>/dev/null; then
  hide="mount -t tmpfs none '$build' && mount -t tmpfs none '$src' && "
else
  echo "(no private mount namespace here: the trees stay visible, the environment is empty)"
fi
isolated() {
  local cmd
  cmd=$(printf '%q ' "$@")
  local run=(env -i HOME="$work/home" PATH=/usr/bin:/bin LANG=C.UTF-8 bash -c "cd '$work/data' && $cmd")
  if [[ -n $hide ]]; then
    unshare -m --propagation private bash -c "$hide$(printf '%q ' "${run[@]}")"
  else
    "${run[@]}"
  fi
}

step "installed advat experiment writes its plots and notebook"
isolated "$advat" experiment exp/tiny.yaml --budget 100 --workers 1 --jobs 2 --out runs/exp \
  >"$work/experiment.log" 2>&1 || { tail -20 "$work/experiment.log"; fail "advat experiment"; }
! grep -q "not drawn" "$work/experiment.log" || { grep "not drawn" "$work/experiment.log"; fail "the plots were not drawn"; }
for f in learning_curves.png evaluation.png experiment.ipynb; do
  [[ -s $work/data/runs/exp/$f ]] || fail "advat experiment wrote no $f"
done
[[ $(head -c 4 "$work/data/runs/exp/learning_curves.png" | od -An -c | tr -d ' ') == 211PNG ]] ||
  fail "learning_curves.png is not a PNG"

step "installed advat export draws a trial's learning curve"
isolated "$advat" export runs/exp/PZR/seed1 >"$work/export.log" 2>&1 || { cat "$work/export.log"; fail "advat export"; }
for f in learning_curve.png learning_curve.ipynb; do
  [[ -s $work/data/runs/exp/PZR/seed1/$f ]] || fail "advat export wrote no $f"
  grep -qxF "runs/exp/PZR/seed1/$f" "$work/export.log" || fail "advat export did not name $f"
done
rc=0
isolated "$advat" export runs/nothing >/dev/null 2>"$work/export.err" || rc=$?
[[ $rc -eq 2 && $(wc -l <"$work/export.err") -eq 1 ]] || fail "advat export of a missing directory: exit $rc, stderr $(cat "$work/export.err")"
grep -q "^advat: error: run directory runs/nothing does not exist$" "$work/export.err" || fail "unexpected error: $(cat "$work/export.err")"

step "the experiment directory, moved, runs its notebook (jupyter nbconvert --execute)"
if ! command -v jupyter >/dev/null || ! jupyter nbconvert --version >/dev/null 2>&1; then
  echo "SKIP: jupyter nbconvert is not installed (Debian jupyter-nbconvert python3-nbclient python3-ipykernel: bash .ci/install-deps)"
  exit 77
fi
mkdir -p "$work/data/elsewhere"
mv "$work/data/runs/exp" "$work/data/elsewhere/shared_exp"
nb_dir=elsewhere/shared_exp
isolated env PYTHONPATH="$work/moved/lib/advat/python" jupyter nbconvert --to notebook --execute \
  --output executed.ipynb "$nb_dir/experiment.ipynb" >"$work/nbconvert.log" 2>&1 ||
  { tail -30 "$work/nbconvert.log"; fail "executing the moved experiment.ipynb"; }
/usr/bin/python3 - "$work/data/$nb_dir/executed.ipynb" <<'EOF' || fail "the executed notebook"
import json, sys
cells = json.load(open(sys.argv[1]))["cells"]
outputs = [o for c in cells if c["cell_type"] == "code" for o in c.get("outputs", [])]
errors = [o for o in outputs if o["output_type"] == "error"]
images = [o for o in outputs if "image/png" in o.get("data", {})]
assert not errors, errors
assert len(images) >= 2, f"{len(images)} plots, expected learning curves and evaluation"
print(f"executed: {len(images)} plots, no error")
EOF
echo "installed plots test passed"
