#!/bin/sh
# `ildvs security init` and `ildvs security check` as real processes on real files: a fresh set-up is sound and
# init refuses to overwrite it; then, each in a copy of it, every problem `check` names is made and must be named
# (file and what is wrong) with exit 1. Usage: security_check_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
ildvs="$B/tools/ildvs"
. "$S/tests/support/shell_test.sh"

"$ildvs" security init "$dir/sec" >"$dir/init.log" 2>&1 || fail "init exited $?: $(cat "$dir/init.log")"
# One progress line per artifact: the CA's key and certificate, the governance, three files per role.
[ "$(grep -c '^wrote ' "$dir/init.log")" -eq 15 ] || fail "init: not 15 'wrote' lines: $(cat "$dir/init.log")"
for role in controld perception operator observer; do
  mode=$(stat -c %a "$dir/sec/$role/identity_key.pem")
  [ "$mode" = 600 ] || fail "$role's private key has mode $mode, expected 600"
  subject=$(openssl x509 -in "$dir/sec/$role/identity_cert.pem" -noout -subject)
  [ "$subject" = "subject=CN = $role" ] || fail "$role's certificate subject is '$subject'"
  # The documents are S/MIME signed by the CA: openssl itself verifies them.
  openssl smime -verify -in "$dir/sec/$role/permissions.p7s" -CAfile "$dir/sec/ca/ca_cert.pem" -text \
    >"$dir/$role.xml" 2>/dev/null || fail "openssl does not verify $role's permissions"
  grep -q "<subject_name>CN=$role</subject_name>" "$dir/$role.xml" || fail "$role's grant is not for CN=$role"
done
[ "$(stat -c %a "$dir/sec/ca/ca_key.pem")" = 600 ] || fail "the CA key is not 0600"
openssl smime -verify -in "$dir/sec/governance.p7s" -CAfile "$dir/sec/ca/ca_cert.pem" -text >"$dir/gov.xml" \
  2>/dev/null || fail "openssl does not verify the governance"
grep -q "<allow_unauthenticated_participants>false<" "$dir/gov.xml" || fail "governance allows unauthenticated"
grep -q "<enable_join_access_control>true<" "$dir/gov.xml" || fail "governance: no join access control"
# The rights: perception publishes features only; observer subscribes to status only.
grep -q "<publish><topics><topic>rt/ildvs/features</topic></topics></publish>" "$dir/perception.xml" ||
  fail "perception may not publish features"
grep -q "<subscribe>" "$dir/perception.xml" && fail "perception may subscribe to something"
grep -q "<publish>" "$dir/observer.xml" && fail "the observer may publish"

"$ildvs" security check "$dir/sec" >"$dir/check.log" 2>&1 || fail "check of a fresh set-up: $(cat "$dir/check.log")"
grep -q "set-up OK" "$dir/check.log" || fail "check does not say OK: $(cat "$dir/check.log")"
"$ildvs" security init "$dir/sec" >"$dir/again.log" 2>&1
code=$?
[ "$code" -eq 1 ] || fail "init over an existing set-up exited $code, expected 1"
grep -q "already holds a set-up.*--force" "$dir/again.log" || fail "init over a set-up: $(cat "$dir/again.log")"
"$ildvs" security init "$dir/other" >/dev/null 2>&1 || fail "init of a second CA's set-up"

# expect_problem CASE PATTERN: `check` on $dir/CASE exits 1 and prints a line matching PATTERN.
expect_problem() {
  "$ildvs" security check "$dir/$1" >"$dir/$1.log" 2>&1
  code=$?
  [ "$code" -eq 1 ] || fail "$1: check exited $code, expected 1"
  grep -q "$2" "$dir/$1.log" || fail "$1: no line matching '$2' in: $(cat "$dir/$1.log")"
}
copy() {
  cp -a "$dir/sec" "$dir/$1"
}

copy key_mode
chmod 644 "$dir/key_mode/operator/identity_key.pem"
expect_problem key_mode "operator/identity_key.pem: private key readable by group or others (mode 0644"

copy tampered
sed -i 's|rt/ildvs/features|rt/ildvs/command|' "$dir/tampered/perception/permissions.p7s"
expect_problem tampered "perception/permissions.p7s: tampered"

copy unsigned
cp "$dir/gov.xml" "$dir/unsigned/governance.p7s"
expect_problem unsigned "governance.p7s: not signed"

copy other_ca_cert
cp "$dir/other/observer/identity_cert.pem" "$dir/other/observer/identity_key.pem" "$dir/other_ca_cert/observer/"
expect_problem other_ca_cert "observer/identity_cert.pem: signed by another CA"

copy other_ca_document
cp "$dir/other/governance.p7s" "$dir/other_ca_document/governance.p7s"
expect_problem other_ca_document "governance.p7s: signed by another CA"

copy no_permissions
rm "$dir/no_permissions/controld/permissions.p7s"
expect_problem no_permissions "controld/permissions.p7s: missing"

# A permissions document signed by the right CA, but with the observer's grant in the operator's place.
copy no_grant
openssl smime -sign -text -in "$dir/observer.xml" -signer "$dir/sec/ca/ca_cert.pem" -inkey "$dir/sec/ca/ca_key.pem" \
  -out "$dir/no_grant/operator/permissions.p7s" || fail "openssl smime -sign"
expect_problem no_grant "operator/permissions.p7s: no grant for operator's identity CN=operator"

copy wrong_key
cp "$dir/sec/perception/identity_key.pem" "$dir/wrong_key/controld/identity_key.pem"
expect_problem wrong_key "controld/identity_key.pem: does not match the certificate"

"$ildvs" security init "$dir/expired" --start-days -20 --days 10 >/dev/null 2>&1 || fail "init of an expired set-up"
expect_problem expired "perception/identity_cert.pem: certificate expired on"
"$ildvs" security init "$dir/future" --start-days 5 >/dev/null 2>&1 || fail "init of a future set-up"
expect_problem future "ca/ca_cert.pem: certificate not valid before"

finish "security check test"
