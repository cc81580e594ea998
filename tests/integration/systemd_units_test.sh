#!/bin/sh
# The shipped systemd units: systemd-analyze verify finds nothing to say about them (it exits 0 on most mistakes,
# so any output is a failure), and each unit's ExecStartPre check accepts the shipped config.
# Usage: systemd_units_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() {
  echo "FAIL $1"
  failures=$((failures + 1))
}

for unit in "$S"/systemd/*.service; do
  name=$(basename "$unit")
  # The units name the installed binaries; verify needs them to exist, so point them at this build.
  sed -e "s#/usr/local/bin/ildvs-controld#$B/daemon/ildvs-controld#g" \
    -e "s#/usr/local/bin/ildvs-perception#$B/perception_proc/ildvs-perception#g" "$unit" >"$dir/$name"
  out=$(systemd-analyze verify "$dir/$name" 2>&1)
  rc=$?
  [ "$rc" -eq 0 ] && [ -z "$out" ] || fail "$name: systemd-analyze verify (exit $rc): $out"
  grep -q "^RestartPreventExitStatus=2" "$unit" || fail "$name: config errors (exit 2) must not be restarted"
done

# ExecStartPre of ildvs-controld.service with the shipped config.
"$B/daemon/ildvs-controld" --check-config "$S/config/controld.yaml" >"$dir/check.log" 2>&1 ||
  fail "ildvs-controld --check-config config/controld.yaml: $(tail -3 "$dir/check.log")"
# ExecStartPre of ildvs-perception.service: the shipped config names the CenterNet model that tools/fetch-models
# converts (tools/test runs it); without it the check must fail with exit 2 and name the model.
"$B/perception_proc/ildvs-perception" --config "$S/config/perception.yaml" --check >"$dir/check.log" 2>&1
rc=$?
if [ -f "$S/third_party_models/centernet/centernet.pb" ]; then
  [ "$rc" -eq 0 ] || fail "ildvs-perception --check with the fetched model: exit $rc: $(tail -3 "$dir/check.log")"
else
  [ "$rc" -eq 2 ] && grep -q "centernet" "$dir/check.log" ||
    fail "ildvs-perception --check without the model: exit $rc, expected 2 naming it: $(tail -3 "$dir/check.log")"
fi

[ "$failures" -eq 0 ] && echo "systemd units: all checks passed"
exit "$failures"
