# shellcheck shell=sh
# Sourced by the shell tests (after `set -u`): what every one of them starts with.
#   $dir        a scratch directory of the test's own, removed at exit
#   $pids       background processes the test starts (append to it); killed and reaped at exit
#   fail TEXT   prints FAIL TEXT and counts it; finish NAME prints "NAME: all checks passed" when none failed and
#               exits with the count
#   wait_for FILE PATTERN SECONDS  polls until FILE has a line matching PATTERN (a condition with a deadline)
#   use_test_domain  sets $domain to a DDS domain of the test's own (tests/support/test_domain.sh under the
#               source tree $S) or exits 1
dir=$(mktemp -d)
pids=""
shell_test_cleanup() {
  for p in $pids; do kill "$p" 2>/dev/null; done
  for p in $pids; do wait "$p" 2>/dev/null; done
  rm -rf "$dir"
}
trap shell_test_cleanup EXIT
failures=0
fail() {
  echo "FAIL $1"
  failures=$((failures + 1))
}
finish() {
  [ "$failures" -eq 0 ] && echo "$1: all checks passed"
  exit "$failures"
}
wait_for() {
  end=$(($(date +%s) + $3))
  until grep -q "$2" "$1" 2>/dev/null; do
    [ "$(date +%s)" -lt "$end" ] || return 1
    sleep 0.1
  done
}
use_test_domain() {
  . "$S/tests/support/test_domain.sh"
  acquire_test_domain || { echo "FAIL: no DDS domain"; exit 1; }
}
