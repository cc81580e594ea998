#!/bin/sh
# One fault of `ildvs fault run` on its own rig of real processes, as one ctest: exit 0 when it met its
# expectation (within its time bound, the motion within the limits), 1 when not, 77 when it cannot be injected
# on this host (ctest shows it as skipped, with the reason printed). Usage: fault_test.sh BUILD SOURCE FAULT.
set -u
B=$1
S=$2
name=$3
. "$S/tests/support/shell_test.sh"
use_test_domain

"$B/tools/ildvs" fault run --only "$name" --out "$dir/run" --domain "$domain" --source-dir "$S" >"$dir/run.log" 2>&1
code=$?
cat "$dir/run.log"
# The row of the report: expected, measured, reaction and its bound, the motion, the verdict.
grep "^| $name |" "$dir/run/faults.md" 2>/dev/null
case $code in
  0 | 77) ;;
  *) tail -n 30 "$dir/run/$name/controld.log" 2>/dev/null ;;
esac
exit "$code"
