#!/bin/sh
# The exposure `systemd-analyze security --offline=true` gives each configured unit, both as `cmake --install`
# installs it (BUILD/install) and as the Debian package ships it (BUILD/package): above MAX (default 3.0, "OK")
# fails, and prints the settings that still count against the unit. docs/deploy.md explains each of them.
# Usage: unit_exposure_test.sh BUILD [MAX]
set -u
B=$1
max=${2:-3.0}
failures=0
for unit in "$B"/install/ildvs-controld.service "$B"/install/ildvs-perception.service \
  "$B"/package/ildvs-controld.service "$B"/package/ildvs-perception.service; do
  if [ ! -f "$unit" ]; then
    echo "FAIL $unit: not configured (cmake/IldvsInstall.cmake)"
    failures=$((failures + 1))
    continue
  fi
  report=$(systemd-analyze security --offline=true --no-pager "$unit" 2>&1)
  exposure=$(echo "$report" | sed -n 's/^→ Overall exposure level for .*: \([0-9.]*\) .*/\1/p')
  if [ -z "$exposure" ]; then
    echo "FAIL $unit: no exposure in systemd-analyze's output:"
    echo "$report"
    failures=$((failures + 1))
    continue
  fi
  echo "$unit: exposure $exposure (limit $max)"
  if awk -v e="$exposure" -v m="$max" 'BEGIN { exit !(e > m) }'; then
    echo "FAIL $unit: exposure $exposure is above $max; what counts against it:"
    echo "$report" | grep '^✗'
    failures=$((failures + 1))
  fi
done
[ "$failures" -eq 0 ] && echo "unit exposure: all units at or below $max"
exit "$failures"
