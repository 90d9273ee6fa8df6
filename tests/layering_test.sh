#!/usr/bin/env bash
# The layering rule: core/ depends on nothing above it, and neither core/ nor cli/ names a
# plugin (extension points talk through the registry); lab/ sits on core/ alone. Run from the
# source root.
set -u
status=0
if grep -rnE '#include "(a3c|gridworld|odeworld|opponents|rewards|analysis|commands|advat/lab)[/.]' core; then
  echo "core/ includes a header from plugins/, lab/ or cli/"; status=1
fi
if grep -rnE '"(a3c|gridworld|odeworld|rambler|navigator|oracle|pzr|zero_sum)"' core cli lab; then
  echo "core/, lab/ or cli/ names a plugin"; status=1
fi
# lab/ (the experiment layer) sits on the core: no plugin or cli header (cli and python may
# include lab).
if grep -rnE '#include "(a3c|gridworld|odeworld|opponents|rewards|commands)[/.]' lab; then
  echo "lab/ includes a header from plugins/ or cli/"; status=1
fi
exit $status
