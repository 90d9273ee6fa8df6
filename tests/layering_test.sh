#!/usr/bin/env bash
# The layering rule: core/ depends on nothing above it, and neither core/ nor cli/ names a
# plugin (extension points talk through the registry). Run from the source root.
set -u
status=0
if grep -rnE '#include "(a3c|gridworld|odeworld|opponents|rewards|analysis|commands)[/.]' core; then
  echo "core/ includes a header from plugins/ or cli/"; status=1
fi
if grep -rnE '"(a3c|gridworld|odeworld|rambler|navigator|oracle|pzr|zero_sum)"' core cli; then
  echo "core/ or cli/ names a plugin"; status=1
fi
exit $status
