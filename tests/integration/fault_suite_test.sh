#!/bin/sh
# `ildvs fault run --quick`: every quick fault injected into its own set of real processes, each must meet its
# expectation (docs/faults.md); then the command's bad-input paths. Usage: fault_suite_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
. "$S/tests/support/shell_test.sh"
use_test_domain

"$B/tools/ildvs" fault run --quick --out "$dir/run" --domain "$domain" --source-dir "$S" >"$dir/run.log" 2>&1
code=$?
cat "$dir/run.log"
[ "$code" -eq 0 ] || fail "ildvs fault run --quick exited $code (0: every fault met its expectation)"
quick=$("$B/tools/ildvs" fault list --quick | grep -c '^[a-z]')
[ "$quick" -ge 20 ] || fail "only $quick quick faults listed"
grep -q "^[0-9]* of $quick faults met their expectation" "$dir/run/faults.md" || fail "faults.md has no summary line"
# Every row passed, or says why the fault cannot be injected on this host (a privilege: CAP_SYS_ADMIN, ...).
rows=$(tail -n +2 "$dir/run/faults.csv" | grep -c -E ',(pass|skipped),[0-9.]*$')
[ "$rows" -eq "$quick" ] || fail "faults.csv has $rows passing or skipped rows, expected $quick"
grep -q ',skipped,' "$dir/run/faults.csv" && echo "note: skipped here: $(grep ',skipped,' "$dir/run/faults.csv" | cut -d, -f1 | tr '\n' ' ')"
# Every fault that ran with the robot moving judged the motion, and none exceeded a limit.
if grep -q ',no,' "$dir/run/faults.csv"; then fail "a fault's motion exceeded the gate's limits or the controller died"; fi
[ -s "$dir/run/features_nan/controld.log" ] || fail "no per-fault logs"

# Bad input: exit 2, naming what is wrong.
"$B/tools/ildvs" fault run --only no_such_fault --out "$dir/bad" >"$dir/bad.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "an unknown fault exited $code, expected 2"
grep -q "no_such_fault" "$dir/bad.log" || fail "the unknown fault is not named: $(cat "$dir/bad.log")"
"$B/tools/ildvs" fault run --quick >"$dir/bad.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "a run without --out exited $code, expected 2"
grep -q "\-\-out" "$dir/bad.log" || fail "the missing --out is not named"
"$B/tools/ildvs" fault jump >"$dir/bad.log" 2>&1
[ $? -eq 2 ] || fail "an unknown verb did not exit 2"

finish "fault suite"
