#!/bin/sh
# The fault suite's own checks (each quick fault is a ctest of its own, fault.NAME, by fault_test.sh): the
# ctest list is `ildvs fault list --quick`, and the command's bad-input paths exit 2 naming what is wrong.
# Usage: fault_suite_test.sh BUILD SOURCE QUICK_FAULT...
set -u
B=$1
S=$2
shift 2
. "$S/tests/support/shell_test.sh"

# The faults CMake registers as ctests are exactly the quick ones the tool lists: none is run by nobody.
printf '%s\n' "$@" | sort >"$dir/ctest.txt"
"$B/tools/ildvs" fault list --quick --names | sort >"$dir/quick.txt"
diff "$dir/ctest.txt" "$dir/quick.txt" >"$dir/diff.txt" ||
  fail "tests/integration/CMakeLists.txt's ILDVS_QUICK_FAULTS and 'ildvs fault list --quick' differ (< ctest, > tool): $(tr '\n' ' ' <"$dir/diff.txt")"
quick=$(wc -l <"$dir/quick.txt")
[ "$quick" -ge 20 ] || fail "only $quick quick faults listed"
"$B/tools/ildvs" fault list | grep -q "within [0-9]* ms" || fail "fault list shows no time bound"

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
