#!/usr/bin/env bash
# Shows that layering_test.sh can fail: on small fake trees it must exit 1 for every kind of
# violation (`violations`) and 2, not 0, when a folder is missing or grep itself fails
# (`errors`). Usage: layering_selftest.sh violations|errors
set -u
here=$(cd "$(dirname "$0")" && pwd)
script=$here/layering_test.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# A clean tree: every layer with one source that includes only what it may.
clean_tree() {
  local t=$1
  mkdir -p "$t"/{core/src,plugins/gridworld,plugins/a3c/nn,cli,python/src,lab/src}
  echo '#include "advat/world.h"' >"$t/core/src/world.cc"
  printf '#include "advat/world.h"\n#include "a3c/nn/layers.h"\n' >"$t/plugins/a3c/nn/net.cc"
  echo '#include "gridworld/gridworld.h"' >"$t/plugins/gridworld/gridworld_test.cc"
  printf '#include "advat/config.h"\n#include "commands.h"\n#include "advat/lab/trials.h"\n' \
    >"$t/cli/main.cc"
  : >"$t/cli/commands.h"
  printf '#include "advat/picture.h"\n#include "vector_env.h"\n' >"$t/python/src/module.cc"
  : >"$t/python/src/vector_env.h"
  echo '#include "advat/match.h"' >"$t/lab/src/trials.cc"
}

# expect STATUS MESSAGE CASE ROOT [ENV...]: runs the script on ROOT and checks its status
# and that its output mentions MESSAGE.
expect() {
  local want=$1 message=$2 name=$3 root=$4
  shift 4
  local out got
  out=$(env "$@" bash "$script" "$root" 2>&1)
  got=$?
  if [[ $got != "$want" ]] || ! grep -qF -- "$message" <<<"$out"; then
    echo "FAIL $name: expected exit $want and '$message', got exit $got:"
    sed 's/^/    /' <<<"$out"
    failures=$((failures + 1))
  else
    echo "ok   $name (exit $got)"
  fi
}

# violation NAME FILE LINE MESSAGE: a clean tree plus LINE in FILE must fail with MESSAGE.
violation() {
  local t=$work/$1
  clean_tree "$t"
  mkdir -p "$(dirname "$t/$2")"
  echo "$3" >>"$t/$2"
  expect 1 "$4" "$1" "$t"
}

case ${1:-} in
  violations)
    clean_tree "$work/clean"
    expect 0 "" clean "$work/clean"
    rm -rf "$work/clean/lab"
    expect 0 "" "clean without lab/" "$work/clean"
    violation core_plugin core/src/a.cc '#include "odeworld/odeworld.h"' \
      "core/ includes a plugin header"
    violation core_nested_plugin core/include/advat/a.h '#include "a3c/nn/layers.h"' \
      "core/ includes a plugin header"
    violation core_lab core/src/a.cc '#include "advat/lab/stats.h"' "core/ includes a lab/ header"
    violation core_cli core/src/a.cc '#include "commands.h"' "core/ includes a cli/ or python/"
    violation core_python core/src/a.cc '#include "vector_env.h"' \
      "core/ includes a cli/ or python/"
    violation plugin_lab plugins/gridworld/g.cc '#include "advat/lab/nash.h"' \
      "plugins/ include a lab/ header"
    violation plugin_cli plugins/gridworld/g.cc '#include "commands.h"' \
      "plugins/ include a cli/ or python/"
    violation lab_plugin lab/src/x.cc '#include "gridworld/gridworld.h"' \
      "lab/ includes a plugin header"
    violation lab_cli lab/src/x.cc '#include "commands.h"' "lab/ includes a cli/ or python/"
    violation cli_plugin cli/x.cc '#include "a3c/checkpoint.h"' "cli/ includes a plugin header"
    violation python_plugin python/src/m.cc '#include "odeworld/odeworld.h"' \
      "python/ includes a plugin header"
    violation cli_names_plugin cli/x.cc 'auto p = get("gridworld");' "names a plugin"
    ;;
  errors)
    expect 2 "no such directory" "missing root" "$work/none"
    clean_tree "$work/no_python"
    rm -rf "$work/no_python/python"
    expect 2 "no such directory" "missing python/" "$work/no_python"
    clean_tree "$work/lab_file"
    rm -rf "$work/lab_file/lab"
    : >"$work/lab_file/lab"
    expect 2 "not a directory" "lab is a file" "$work/lab_file"
    # grep that fails (status 2, as on an unreadable file): the old script read it as
    # "no match" and passed.
    mkdir -p "$work/bin"
    printf '#!/bin/sh\necho "grep: fake read error" >&2\nexit 2\n' >"$work/bin/grep"
    chmod +x "$work/bin/grep"
    clean_tree "$work/grep_fails"
    expect 2 "grep failed" "grep exits 2" "$work/grep_fails" "PATH=$work/bin:$PATH"
    ;;
  *)
    echo "usage: $0 violations|errors" >&2
    exit 2
    ;;
esac
((failures == 0)) || { echo "$failures case(s) failed"; exit 1; }
