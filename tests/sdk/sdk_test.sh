#!/usr/bin/env bash
# Driver of the sdk ctest (tests/sdk/CMakeLists.txt). Arguments:
#   SOURCE_DIR BUILD_DIR WORK_DIR CMAKE CTEST CXX_COMPILER [COMPILER_LAUNCHER]
# Every step says what it checks; the first failure ends the test with its reason.
set -euo pipefail
src=$1 build=$2 work=$3 cmake=$4 ctest=$5 cxx=$6 launcher=${7:-}

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix advat=$work/prefix/bin/advat

step "install this build into $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log" || fail "cmake --install (log: $work/install.log)"
for f in bin/advat lib/libadvat.so lib/libadvat_lab.so include/advat/lab/stats.h lib/libadvat_conformance.a include/advat/plugin.h \
         include/advat/testing/world_conformance.h lib/cmake/advat/advatConfig.cmake \
         lib/cmake/advat/advatConfigVersion.cmake; do
  [[ -e $prefix/$f ]] || fail "not installed: $f"
done
api=$(sed -n 's/.*kPluginApiVersion = \([0-9]*\);.*/\1/p' "$prefix/include/advat/plugin.h")
[[ -n $api ]] || fail "no kPluginApiVersion in the installed plugin.h"

# configure_example DIR [cmake args...]: examples/plugin against the installed prefix only.
configure_example() {
  local dir=$1
  shift
  "$cmake" -S "$src/examples/plugin" -B "$dir" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
    ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} "$@" >"$dir.configure.log" 2>&1 ||
    fail "configuring the example in $dir (log: $dir.configure.log)"
  "$cmake" --build "$dir" -j2 >"$dir.build.log" 2>&1 || fail "building the example in $dir (log: $dir.build.log)"
}

step "build examples/plugin with find_package(advat) from the prefix"
ex=$work/example
configure_example "$ex"
grep -q "advat_DIR:PATH=$prefix/" "$ex/CMakeCache.txt" || fail "find_package(advat) did not use $prefix"
plugin=$ex/example_plugin.so
[[ -f $plugin && -f $ex/open_field.yaml ]] || fail "no example_plugin.so / open_field.yaml in $ex"

step "the example's tests: installed conformance harness on open_field, one eval"
"$ctest" --test-dir "$ex" --output-on-failure >"$work/example_ctest.log" 2>&1 ||
  { cat "$work/example_ctest.log"; fail "the example's tests"; }
grep -q "OpenField.ConformanceDefaultSize .*Passed" "$work/example_ctest.log" || fail "the conformance test did not run"

# check_eval DIR EPISODES: summary.csv has its header and one row for the open_field world,
# eval.csv one row per episode.
check_eval() {
  local out=$1 episodes=$2
  [[ -f $out/summary.csv ]] || fail "no $out/summary.csv"
  [[ $(wc -l <"$out/summary.csv") -eq 2 ]] || fail "$out/summary.csv: expected a header and 1 row"
  [[ $(sed -n 2p "$out/summary.csv" | cut -d, -f2) == open_field ]] || fail "$out/summary.csv: world is not open_field"
  [[ $(wc -l <"$out/eval.csv") -eq $((episodes + 1)) ]] || fail "$out/eval.csv: expected $episodes rows"
}

step "installed advat: --plugin, list and eval"
"$advat" --plugin "$plugin" list >"$work/list.txt" || fail "advat --plugin ... list"
for name in open_field gaussian zigzag chaser; do
  grep -q "^ *$name\b" "$work/list.txt" || fail "advat list does not show $name"
done
"$advat" --plugin "$plugin" eval "$src/scenarios/grid_block_nav.yaml" 'world={name: open_field, size: 30}' \
  tracker.policy=chaser target.policy=zigzag reward.name=gaussian --episodes 3 --out "$work/eval_flag" \
  >/dev/null || fail "advat --plugin ... eval"
check_eval "$work/eval_flag" 3

step "installed advat: the scenario's plugins: list"
"$advat" eval "$ex/open_field.yaml" --episodes 3 --out "$work/eval_scenario" >/dev/null ||
  fail "advat eval open_field.yaml"
check_eval "$work/eval_scenario" 3

step "installed advat: the out-of-tree world as a video, drawn through its view hook"
if "$advat" render "$ex/open_field.yaml" episode.max_steps=10 --out "$work/open_field.png" \
  --video "$work/open_field.gif" >"$work/video.txt" 2>&1; then
  steps=$(sed -n 's/^\([0-9]*\) steps, AR.*/\1/p' "$work/video.txt")
  grep -q "^wrote $((steps + 1)) frames to $work/open_field.gif" "$work/video.txt" ||
    fail "advat render --video open_field.yaml: $(cat "$work/video.txt")"
  [[ -s $work/open_field.gif ]] || fail "$work/open_field.gif is empty"
else
  grep -q "built without video support" "$work/video.txt" ||
    fail "advat render --video open_field.yaml: $(cat "$work/video.txt")"
fi

step "a plugin reporting API v$((api + 1)) is refused, both ways"
bad=$work/example_bad_api
configure_example "$bad" -DADVAT_EXAMPLE_API_VERSION_OFFSET=1
want="advat: error: plugin '$bad/example_plugin.so': built against advat plugin API v$((api + 1)), this advat has v$api; rebuild it"
# expect_refused WANT ARGS...: exit 2 and exactly the one line WANT on stderr.
expect_refused() {
  local want=$1 rc=0
  shift
  "$advat" "$@" >/dev/null 2>"$work/refused.err" || rc=$?
  [[ $rc -eq 2 ]] || fail "advat $*: exit $rc, expected 2"
  [[ $(cat "$work/refused.err") == "$want" ]] ||
    fail "advat $*: stderr was '$(cat "$work/refused.err")', expected '$want'"
}
expect_refused "$want" --plugin "$bad/example_plugin.so" list
expect_refused "advat: error: $bad/open_field.yaml:4:11: ${want#advat: error: }" eval "$bad/open_field.yaml" --episodes 1 --out "$work/eval_bad"
step "a program outside the tree links advat::lab from the prefix: the shard rule and a bootstrap"
lab=$work/labprog
mkdir -p "$lab"
cat >"$lab/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.22)
project(labprog CXX)
find_package(advat REQUIRED)
add_executable(labprog main.cc)
target_link_libraries(labprog PRIVATE advat::lab)
CM
cat >"$lab/main.cc" <<'CC'
#include <cstdio>
#include "advat/lab/stats.h"
#include "advat/lab/trials.h"
int main() {
  const advat::lab::Share s = advat::lab::parse_shard("2/4");
  const advat::lab::Interval iv = advat::lab::bootstrap_mean({1, 2, 3}, {});
  std::printf("%d %d %g\n", s.index, s.count, iv.mean);
}
CC
"$cmake" -S "$lab" -B "$lab/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  >"$lab.configure.log" 2>&1 || fail "configuring a program against advat::lab (log: $lab.configure.log)"
"$cmake" --build "$lab/build" >"$lab.build.log" 2>&1 || fail "building it (log: $lab.build.log)"
[[ $("$lab/build/labprog") == "1 4 2" ]] || fail "labprog printed '$("$lab/build/labprog")', expected '1 4 2'"
echo "sdk test passed"
