#!/bin/sh
# DDS Security over real processes and real Cyclone DDS, on a DDS domain of the test's own: ildvs-controld runs
# secured with a set-up made here by `ildvs security init`. A participant without credentials, the observer's
# identity and perception's identity each try to send a command and features: the daemon never acts on them (its
# counters stay at zero). Then perception's features and the operator's commands run the loop secured. Last, a
# tampered permissions document and a certificate from another CA are refused at start-up.
# Usage: security_dds_test.sh BUILD SOURCE.
set -u
B=$(cd "$1" && pwd)
S=$(cd "$2" && pwd)
ildvs="$B/tools/ildvs"
controld="$B/daemon/ildvs-controld"
perception="$B/tests/integration/scripted_perception"
. "$S/tests/support/shell_test.sh"
use_test_domain
# status FIELD: that field of the newest status sample, read as the observer (the only right it has).
status() {
  timeout 10 "$ildvs" topic echo status --json --count 1 --dds-config "$dir/secure.yaml" 2>>"$dir/echo.err" |
    python3 -c "import json, sys; print(json.loads(sys.stdin.readline())['$1'])"
}
# configs NAME SECURITY_DIR: NAME.yaml (DDS settings; security off when SECURITY_DIR is empty) and
# NAME-controld.yaml (the shipped controller config on them).
configs() {
  {
    echo "domain_id: $domain"
    echo "cyclone_config: $S/config/cyclonedds-loopback.xml"
    [ -n "$2" ] && echo "security: {enabled: true, dir: $2}"
  } >"$dir/$1.yaml"
  sed "s|^  settings: dds.yaml.*|  settings: $dir/$1.yaml|; s|lock_memory: true|lock_memory: false|" \
    "$S/config/controld.yaml" >"$dir/$1-controld.yaml"
}

# --simulation: the scripted perception computes its boxes from the robot's pose in status.
"$ildvs" security init "$dir/sec" --simulation >/dev/null || fail "ildvs security init"
"$ildvs" security init "$dir/other" >/dev/null || fail "ildvs security init of another CA"
configs secure "$dir/sec"
configs plain ""

"$controld" --config "$dir/secure-controld.yaml" >"$dir/controld.log" 2>&1 &
controld_pid=$!
pids="$controld_pid"
wait_for "$dir/controld.log" "running at" 20 || fail "controld did not start: $(cat "$dir/controld.log")"
grep -q "DDS security on: identity controld" "$dir/controld.log" || fail "controld does not say it is secured"

# Intruders. Without credentials: unsecured on loopback, said so, and never matched by the secured daemon.
"$perception" --config "$dir/plain-controld.yaml" >"$dir/plain_features.out" 2>"$dir/plain_features.err" &
plain_features_pid=$!
pids="$pids $plain_features_pid"
"$ildvs" topic pub command arm --dds-config "$dir/plain.yaml" --timeout 3 >"$dir/plain_cmd.log" 2>&1
code=$?
[ "$code" -eq 1 ] || fail "an unsecured command: exit $code, expected 1 (no controller)"
grep -q "DDS security off: loopback only" "$dir/plain_cmd.log" || fail "unsecured pub does not say its mode"
grep -q "no controller subscribes" "$dir/plain_cmd.log" || fail "unsecured command: $(cat "$dir/plain_cmd.log")"
# The observer and perception may not write commands; the observer may not write features: access control
# refuses the topic or the writer in the intruder's own process.
for role in observer perception; do
  "$ildvs" topic pub command arm --dds-config "$dir/secure.yaml" --identity "$role" --timeout 3 \
    >"$dir/${role}_cmd.log" 2>&1
  code=$?
  [ "$code" -eq 1 ] || fail "a command as $role: exit $code, expected 1"
  grep -q "Not Allowed By Security" "$dir/${role}_cmd.log" || fail "$role command: $(cat "$dir/${role}_cmd.log")"
done
"$perception" --config "$dir/secure-controld.yaml" --identity observer >"$dir/observer_features.log" 2>&1
code=$?
[ "$code" -eq 1 ] || fail "features as the observer: exit $code, expected 1"
grep -q "(rt/ildvs/features): Not Allowed By Security" "$dir/observer_features.log" ||
  fail "observer features: $(cat "$dir/observer_features.log")"
wait "$plain_features_pid"
code=$?
[ "$code" -eq 1 ] || fail "unsecured features: exit $code, expected 1 (never matched)"
grep -q "DDS security off: loopback only" "$dir/plain_features.err" || fail "unsecured perception: no mode line"
grep -q "no features reader" "$dir/plain_features.err" || fail "unsecured features: $(cat "$dir/plain_features.err")"
# The daemon saw nothing of them.
[ "$(status commands_received)" = 0 ] || fail "the daemon received intruders' commands"
[ "$(status features_received)" = 0 ] || fail "the daemon received intruders' features"
[ "$(status state)" = 0 ] || fail "the daemon is not idle after the intruders"

# The legitimate roles run the loop secured: perception's features, the operator's arm and start.
"$perception" --config "$dir/secure-controld.yaml" >"$dir/features.out" 2>"$dir/features.err" &
pids="$pids $!"
wait_for "$dir/features.out" "publishing" 20 || fail "secured perception: $(cat "$dir/features.err")"
"$ildvs" topic pub command arm --dds-config "$dir/secure.yaml" >"$dir/arm.log" 2>&1 || fail "arm: $(cat "$dir/arm.log")"
"$ildvs" topic pub command start --dds-config "$dir/secure.yaml" >"$dir/start.log" 2>&1 ||
  fail "start: $(cat "$dir/start.log")"
grep -q "accepted" "$dir/start.log" || fail "start not accepted: $(cat "$dir/start.log")"
wait_for "$dir/controld.log" "armed -> servoing" 10 || fail "the loop did not servo: $(cat "$dir/controld.log")"
[ "$(status commands_received)" = 2 ] || fail "the daemon did not count exactly the operator's 2 commands"
received=$(status features_received)
[ "${received:-0}" -gt 0 ] || fail "the daemon received no features from perception"
[ "$(status features_rejected)" = 0 ] || fail "perception's features were rejected"
kill "$controld_pid"
wait "$controld_pid"
code=$?
[ "$code" -eq 0 ] || fail "controld exited $code after SIGTERM: $(tail -5 "$dir/controld.log")"

# Refused at start-up, with the reason: a tampered permissions document; another CA's certificate and key.
cp -a "$dir/sec" "$dir/tampered"
sed -i 's|<subscribe><topics><topic>rt/ildvs/features</topic>|<subscribe><topics><topic>*</topic>|' \
  "$dir/tampered/controld/permissions.p7s"
cp -a "$dir/sec" "$dir/foreign"
cp "$dir/other/controld/identity_cert.pem" "$dir/other/controld/identity_key.pem" "$dir/foreign/controld/"
for case in tampered foreign; do
  configs "$case" "$dir/$case"
  "$controld" --config "$dir/$case-controld.yaml" --run-for-s 5 >"$dir/$case.log" 2>&1
  code=$?
  [ "$code" -eq 1 ] || fail "controld with a $case set-up exited $code, expected 1"
  grep -q "dds_create_participant(ildvs-controld)" "$dir/$case.log" || fail "$case: $(cat "$dir/$case.log")"
  grep -q "running at" "$dir/$case.log" && fail "controld ran with a $case set-up"
  "$ildvs" security check "$dir/$case" >"$dir/$case-check.log" 2>&1 && fail "check passes a $case set-up"
done
# Cyclone's own reasons, before ildvs-controld's line.
grep -q "PKCS7_verify:signature failure" "$dir/tampered.log" || fail "tampered: no signature failure in the log"
grep -q "Certificate not valid: error: certificate signature failure; subject: /CN=controld" "$dir/foreign.log" ||
  fail "foreign: no certificate failure in the log"
# The start check (--check, the unit's ExecStartPre) names a missing identity file.
cp -a "$dir/sec" "$dir/keyless"
rm "$dir/keyless/controld/identity_key.pem"
configs keyless "$dir/keyless"
"$controld" --config "$dir/keyless-controld.yaml" --check >/dev/null 2>"$dir/keyless.log"
code=$?
[ "$code" -eq 2 ] || fail "--check without controld's key exited $code, expected 2"
grep -q "identity 'controld' needs $dir/keyless/controld/identity_key.pem" "$dir/keyless.log" ||
  fail "keyless: $(cat "$dir/keyless.log")"
"$controld" --config "$dir/secure-controld.yaml" --check >/dev/null 2>&1 || fail "--check of the secured config"
grep -q "controld/permissions.p7s: tampered" "$dir/tampered-check.log" || fail "check: $(cat "$dir/tampered-check.log")"
grep -q "controld/identity_cert.pem: signed by another CA" "$dir/foreign-check.log" ||
  fail "check: $(cat "$dir/foreign-check.log")"

finish "security DDS test"
