#!/usr/bin/env bash
# The layering rule, checked on the sources under ROOT (default: the current directory):
#   core/     includes nothing from plugins/, lab/, cli/ or python/
#   plugins/  includes nothing from lab/, cli/ or python/
#   lab/      includes no plugin header (a missing lab/ counts as empty)
#   cli/, python/  include no plugin header
# and neither core/ nor cli/ names a plugin (extension points talk through the registry).
# A plugin header is one under a folder of plugins/ ("gridworld/...", "a3c/nn/...") or of a
# built-in plugin family, present or not.
# Exit 0: clean; 1: a violation (listed); 2: the check itself failed (a missing folder, an
# unreadable file), so that an error is never mistaken for "no match".
set -u -o pipefail
root=${1:-.}
status=0

fail() { echo "layering_test: $*" >&2; exit 2; }

[[ -d $root ]] || fail "$root: no such directory"
for d in core plugins cli python; do [[ -d $root/$d ]] || fail "$root/$d: no such directory"; done

# Header names each layer owns. Plugins: the folder names under plugins/. cli/ and python/
# include their own headers without a folder ("commands.h"), lab/ as "advat/lab/...".
plugins=$( (cd "$root/plugins" && find . -mindepth 1 -maxdepth 1 -type d -printf '%f\n' &&
  printf '%s\n' a3c analysis gridworld odeworld opponents rewards) | sort -u) ||
  fail "cannot list $root/plugins"
local_headers=$(cd "$root" && find cli python -name '*.h' -printf '%f\n' | sort -u) ||
  fail "cannot list the headers of $root/cli and $root/python"
alternation() { tr '\n' '|' | sed 's/|$//; s/\./\\./g'; }
plugin_re='#include "('$(alternation <<<"$plugins")')/'
local_re='#include "('$(alternation <<<"$local_headers")')"'
lab_re='#include "advat/lab/'
[[ -n $plugins ]] || plugin_re='$^'  # no plugins: nothing to match
[[ -n $local_headers ]] || local_re='$^'

# check DESCRIPTION REGEX DIR...: reports matches in C/C++ sources; grep's status 2 (an
# error) ends the test with 2.
check() {
  local what=$1 re=$2
  shift 2
  grep -rnE --include='*.h' --include='*.hpp' --include='*.cc' --include='*.cpp' "$re" "$@"
  case $? in
    0) echo "layering violation: $what"; status=1 ;;
    1) ;;
    *) fail "grep failed on $* (see above)" ;;
  esac
}

cd "$root" || fail "cannot enter $root"
lab=()
[[ -e lab ]] && lab=(lab)  # lab/ may not exist yet; a lab that is not a folder is an error below

check "core/ includes a plugin header" "$plugin_re" core
check "core/ includes a lab/ header" "$lab_re" core
check "core/ includes a cli/ or python/ header" "$local_re" core
check "plugins/ include a lab/ header" "$lab_re" plugins
check "plugins/ include a cli/ or python/ header" "$local_re" plugins
if ((${#lab[@]})); then
  [[ -d lab ]] || fail "$root/lab is not a directory"
  check "lab/ includes a plugin header" "$plugin_re" lab
  check "lab/ includes a cli/ or python/ header" "$local_re" lab
fi
check "cli/ includes a plugin header" "$plugin_re" cli
check "python/ includes a plugin header" "$plugin_re" python
check "core/ or cli/ names a plugin" '"(a3c|gridworld|odeworld|rambler|navigator|oracle|pzr|zero_sum)"' core cli
exit $status
