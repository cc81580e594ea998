#!/bin/sh
# `cmake --install` into a staging root (DESTDIR) and what the robot PC then does with it, run with --root on
# that staging root: systemd-sysusers creates one user per service (ildvs-controld, ildvs-perception, both in the
# group ildvs, perception also in video); systemd-tmpfiles creates each service's state, log and DDS-key directory
# owned by its user, and the editable configuration directory (root:ildvs 0750) from the installed defaults, and
# leaves an edited one alone on a second run;
# systemd-analyze verify has nothing to say about the installed units (it exits 0 on most mistakes, so any output
# is a failure); each unit's ExecStartPre check accepts the installed configuration; the installed tools read
# the installed DDS settings, not the checkout's; perception's check, model loading included, works with no page
# both writable and executable (the prctl behind the unit's MemoryDenyWriteExecute=, on kernels that have it).
# Usage: install_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
. "$S/tests/support/shell_test.sh"
root=$dir # the staging root

cache() { sed -n "s/^$1:[A-Z]*=//p" "$B/CMakeCache.txt"; }
prefix=$(cache CMAKE_INSTALL_PREFIX)
confdir=$(cache ILDVS_CONFIG_DIR)
P=$root$prefix
if ! DESTDIR=$root cmake --install "$B" >"$root/install.log" 2>&1; then
  cat "$root/install.log"
  echo "FAIL cmake --install"
  exit 1
fi

for f in bin/ildvs-controld bin/ildvs-perception bin/ildvs bin/ildvs-simrobot \
  lib/systemd/system/ildvs-controld.service lib/systemd/system/ildvs-perception.service \
  lib/sysusers.d/ildvs.conf lib/tmpfiles.d/ildvs.conf \
  share/ildvs/config/controld.yaml share/ildvs/config/perception.yaml share/ildvs/config/dds.yaml \
  share/ildvs/config/cyclonedds-loopback.xml share/ildvs/config/coco.names share/doc/ildvs/README.md \
  share/doc/ildvs/controld.md share/doc/ildvs/perception.md; do
  [ -e "$P/$f" ] || fail "not installed: $prefix/$f"
done
grep -rq "@ILDVS_" "$P/lib" && fail "an installed file still has an @ILDVS_...@ placeholder: $(grep -rl "@ILDVS_" "$P/lib")"

# The first boot's set-up, inside the staging root (a real root has /etc already).
mkdir -p "$root/etc"
systemd-sysusers --root="$root" "$P/lib/sysusers.d/ildvs.conf" >"$root/sysusers.log" 2>&1 ||
  fail "systemd-sysusers: $(cat "$root/sysusers.log")"
# The staging root's passwd and group hold only what sysusers made there; root is 0 on every system.
uid_of() { [ "$1" = root ] && echo 0 || awk -F: -v n="$1" '$1 == n { print $3 }' "$root/etc/passwd"; }
gid_of() { [ "$1" = root ] && echo 0 || awk -F: -v n="$1" '$1 == n { print $3 }' "$root/etc/group"; }
members_of() { awk -F: -v n="$1" '$1 == n { print $4 }' "$root/etc/group"; }
for user in ildvs-controld ildvs-perception; do
  [ -n "$(uid_of $user)" ] || fail "systemd-sysusers did not create the user $user"
  grep -q "^$user:.*:/usr/sbin/nologin$" "$root/etc/passwd" || fail "$user can log in: $(grep "^$user:" "$root/etc/passwd")"
  echo ",$(members_of ildvs)," | grep -q ",$user," || fail "$user is not in the group ildvs: $(grep '^ildvs:' "$root/etc/group")"
done
[ "$(uid_of ildvs-controld)" != "$(uid_of ildvs-perception)" ] || fail "both services have the same UID"
echo ",$(members_of video)," | grep -q ",ildvs-perception," || fail "ildvs-perception is not in the group video"
echo ",$(members_of video)," | grep -q ",ildvs-controld," && fail "ildvs-controld is in the group video"
systemd-tmpfiles --root="$root" --create "$P/lib/tmpfiles.d/ildvs.conf" >"$root/tmpfiles.log" 2>&1 ||
  fail "systemd-tmpfiles: $(cat "$root/tmpfiles.log")"
[ -s "$root/tmpfiles.log" ] && fail "systemd-tmpfiles warned: $(cat "$root/tmpfiles.log")"
# PATH OWNER GROUP MODE, each as tmpfiles must leave it.
expect_dir() {
  want="$(uid_of "$2"):$(gid_of "$3") $4"
  got=$(stat -c '%u:%g %a' "$root$1" 2>/dev/null)
  [ "$got" = "$want" ] || fail "$1: owner:group mode is '$got', expected $2:$3 $4 ($want)"
}
expect_dir "$confdir" root ildvs 750
expect_dir "$confdir/security" root ildvs 750
expect_dir "$confdir/security/controld" ildvs-controld ildvs-controld 700
expect_dir "$confdir/security/perception" ildvs-perception ildvs-perception 700
expect_dir "$confdir/security/operator" root root 700
expect_dir "$confdir/security/observer" root root 700
for service in controld perception; do
  expect_dir "/var/lib/ildvs/$service" "ildvs-$service" "ildvs-$service" 750
  expect_dir "/var/log/ildvs/$service" "ildvs-$service" "ildvs-$service" 750
done
# A key the administrator copied in as root becomes its service user's on the next run (each boot runs tmpfiles).
echo "key" >"$root$confdir/security/perception/key.pem"
systemd-tmpfiles --root="$root" --create "$P/lib/tmpfiles.d/ildvs.conf" >/dev/null 2>&1
[ "$(stat -c %u "$root$confdir/security/perception/key.pem")" = "$(uid_of ildvs-perception)" ] ||
  fail "tmpfiles did not give $confdir/security/perception/key.pem to ildvs-perception"
cmp -s "$P/share/ildvs/config/controld.yaml" "$root$confdir/controld.yaml" ||
  fail "systemd-tmpfiles did not copy the default configuration to $confdir"
echo "# edited by the integrator" >>"$root$confdir/controld.yaml"
systemd-tmpfiles --root="$root" --create "$P/lib/tmpfiles.d/ildvs.conf" >/dev/null 2>&1
grep -q "^# edited by the integrator" "$root$confdir/controld.yaml" ||
  fail "a second systemd-tmpfiles run overwrote the edited $confdir/controld.yaml"

# The installed units name the installed binaries and configuration; verify needs them to exist, so map those
# paths into the staging root.
for unit in "$P"/lib/systemd/system/*.service; do
  name=$(basename "$unit")
  grep -q "^ExecStart=$prefix/bin/" "$unit" || fail "$name: ExecStart does not name $prefix/bin"
  grep -q -- "--config $confdir/" "$unit" || fail "$name: the config is not read from $confdir"
  grep -q "^RestartPreventExitStatus=2" "$unit" || fail "$name: config errors (exit 2) must not be restarted"
  sed -e "s#$prefix/bin/#$P/bin/#g" -e "s#$confdir/#$root$confdir/#g" "$unit" >"$root/$name"
  out=$(systemd-analyze verify "$root/$name" 2>&1)
  rc=$?
  [ "$rc" -eq 0 ] && [ -z "$out" ] || fail "$name: systemd-analyze verify (exit $rc): $out"
done

# Both checks run under MDWE (the units' MemoryDenyWriteExecute=yes) where the kernel has it; first, MDWE must
# really refuse a writable and executable mapping, or running under it proves nothing.
# A sanitizer build is not what a unit runs (the package ships the plain build), and its runtime's memory
# tricks are not the question here: its checks run without MDWE.
mdwe=$S/tests/support/mdwe_exec.py
sanitize=$(cache ILDVS_SANITIZE)
if [ -n "$sanitize" ]; then
  echo "note: a $sanitize build: the start checks run without MDWE"
  under_mdwe() { "$@"; }
elif "$mdwe" /bin/true >"$root/mdwe.log" 2>&1; then
  under_mdwe() { "$mdwe" "$@"; }
  "$mdwe" /usr/bin/python3 -c 'import mmap; mmap.mmap(-1, 4096, prot=7)' >/dev/null 2>&1 &&
    fail "mdwe_exec.py let a process map a writable and executable page"
else
  echo "note: $(cat "$root/mdwe.log"): the start checks run without MDWE"
  under_mdwe() { "$@"; }
fi

# ExecStartPre of ildvs-controld.service on the installed configuration.
under_mdwe "$P/bin/ildvs-controld" --config "$root$confdir/controld.yaml" --check >"$root/check.log" 2>&1 ||
  fail "ildvs-controld --config $confdir/controld.yaml --check: $(tail -3 "$root/check.log")"
# ExecStartPre of ildvs-perception.service: the installed perception.yaml names the installed detector (made by
# tools/fetch-models, which tools/test runs); without it the check must fail with exit 2 and name the model.
model=$prefix/share/ildvs/third_party_models/nanodet/nanodet-416.pb
grep -q "model: $model" "$root$confdir/perception.yaml" ||
  fail "the installed perception.yaml does not name the installed model $model"
sed "s#$model#$root$model#" "$root$confdir/perception.yaml" >"$root$confdir/perception-staged.yaml"
under_mdwe "$P/bin/ildvs-perception" --config "$root$confdir/perception-staged.yaml" --check >"$root/check.log" 2>&1
rc=$?
if [ -f "$root$model" ]; then
  [ "$rc" -eq 0 ] || fail "ildvs-perception --check with the installed model: exit $rc: $(tail -3 "$root/check.log")"
else
  [ "$rc" -eq 2 ] && grep -q "nanodet-416.pb" "$root/check.log" ||
    fail "ildvs-perception --check without the model: exit $rc, expected 2 naming it: $(tail -3 "$root/check.log")"
fi

# An installed tool reads the installed DDS settings even though the checkout it was built from is here.
"$P/bin/ildvs" topic list --help | grep -q "default: '$confdir/dds.yaml'" ||
  fail "installed ildvs topic does not default to $confdir/dds.yaml: $("$P/bin/ildvs" topic list --help | grep -A1 dds-config)"
"$B/tools/ildvs" topic list --help | grep -q "default: '$S/config/dds.yaml'" ||
  fail "ildvs topic in the build tree does not default to the checkout's config/dds.yaml"

finish "installed system"
