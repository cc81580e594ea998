#!/bin/sh
# The Debian package on the local host: tools/package builds it from BUILD; dpkg -i installs it; the service users,
# directories, conffiles and units are what docs/deploy.md says; each unit's ExecStartPre check passes as its own
# service user on the installed configuration (the detector set-up step included, when the checkout has the
# model); the perception user can neither signal nor read the daemon, nor read its key; dpkg -r keeps the
# conffiles and the state and removes the rest; dpkg -P removes everything the package and its scripts made (the
# system users stay, as Debian leaves them); lintian finds no error. The package is purged on every exit.
# Root only; skipped (77) elsewhere, or when an ildvs package or an ildvs of `cmake --install` is here.
# Usage: package_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
skip() {
  echo "SKIP: $1"
  exit 77
}
cache() { sed -n "s/^$1:[A-Z]*=//p" "$B/CMakeCache.txt"; }
confdir=$(cache ILDVS_CONFIG_DIR)
model_dir=/usr/local/share/ildvs/third_party_models
[ "$(id -u)" -eq 0 ] || skip "the package test installs a package: it needs root"
dpkg-query -W -f='${Status}' ildvs 2>/dev/null | grep -q "installed" && skip "an ildvs package is already installed"
for path in "$confdir" /var/lib/ildvs /var/log/ildvs /usr/local/share/ildvs /usr/bin/ildvs-controld; do
  [ -e "$path" ] && skip "$path exists (an ildvs not from this test): installing and purging the package would replace it"
done

work=$(mktemp -d)
installed=0
controld_pid=""
cleanup() {
  [ -n "$controld_pid" ] && kill "$controld_pid" 2>/dev/null
  [ "$installed" -eq 1 ] && dpkg -P ildvs >/dev/null 2>&1
  rm -rf "$work" /usr/local/share/ildvs
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
failures=0
fail() {
  echo "FAIL $1"
  failures=$((failures + 1))
}

# Every path with ildvs in its name where the package or its scripts may leave one: the same before and after
# (other packages' files may come and go meanwhile; ildvs's cannot).
snapshot() {
  find /etc /var/lib /var/log /usr/bin /usr/lib/systemd/system /usr/lib/sysusers.d /usr/lib/tmpfiles.d \
    /usr/share/doc /usr/local/share -xdev \( -path /var/lib/dpkg -o -path /var/log/journal -o -path /var/lib/apt \) \
    -prune -o -print 2>/dev/null | grep ildvs | sort
}
snapshot >"$work/before"

if ! deb=$("$S/tools/package" "$B" 2>"$work/package.log"); then
  cat "$work/package.log"
  echo "FAIL tools/package $B"
  exit 1
fi
echo "package: $deb ($(du -k "$deb" | cut -f1) KiB)"
case "$deb" in
  */ildvs_*_amd64.deb) ;;
  *) fail "the package is $deb, expected ildvs_<version>_amd64.deb" ;;
esac
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libopencv libyaml-cpp libddsc libsystemd; do
  echo "$depends" | grep -q "$lib" || fail "Depends has no $lib (dpkg-shlibdeps): $depends"
done
echo ", $depends," | grep -q -E ', (g\+\+|gcc|cpp|clang|cmake|make|build-essential)[ ,(]|-dev[ ,(]' &&
  fail "Depends names a build tool: $depends"
dpkg-deb -c "$deb" | grep -q 'third_party_models' && fail "the package holds the detector model"
# lintian: no errors (the warnings left are listed in docs/deploy.md).
if command -v lintian >/dev/null; then
  lintian "$deb" >"$work/lintian.log" 2>/dev/null
  grep '^W:' "$work/lintian.log"
  grep -q '^E:' "$work/lintian.log" && fail "lintian errors: $(grep '^E:' "$work/lintian.log")"
else
  fail "lintian is missing (tools/install-deps)"
fi

if ! dpkg -i "$deb" >"$work/dpkg.log" 2>&1; then
  cat "$work/dpkg.log"
  installed=1
  echo "FAIL dpkg -i $deb"
  exit 1
fi
installed=1
dpkg -L ildvs | sort >"$work/files"

for user in ildvs-controld ildvs-perception; do
  getent passwd "$user" | grep -q ":/usr/sbin/nologin$" || fail "no system user $user without a login: $(getent passwd "$user")"
  id -nG "$user" | tr ' ' '\n' | grep -qx ildvs || fail "$user is not in the group ildvs: $(id -nG "$user")"
done
id -nG ildvs-perception | tr ' ' '\n' | grep -qx video || fail "ildvs-perception is not in video"
[ "$(id -u ildvs-controld)" != "$(id -u ildvs-perception)" ] || fail "both services have one UID"
expect() {
  got=$(stat -c '%U:%G %a' "$1" 2>/dev/null)
  [ "$got" = "$2" ] || fail "$1 is '$got', expected '$2'"
}
expect "$confdir" "root:ildvs 750"
expect "$confdir/security/controld" "ildvs-controld:ildvs-controld 700"
expect "$confdir/security/perception" "ildvs-perception:ildvs-perception 700"
expect "$confdir/security/operator" "root:root 700"
expect /var/lib/ildvs/controld "ildvs-controld:ildvs-controld 750"
expect /var/lib/ildvs/perception "ildvs-perception:ildvs-perception 750"
expect /var/log/ildvs/controld "ildvs-controld:ildvs-controld 750"

# Conffiles: every file the package puts in the configuration directory, and nothing copied there besides.
dpkg-query -W -f='${Conffiles}\n' ildvs | awk 'NF { print $1 }' | sort >"$work/conffiles"
grep "^$confdir/." "$work/files" | sort >"$work/etc_files"
cmp -s "$work/conffiles" "$work/etc_files" || fail "conffiles differ from the files in $confdir: $(diff "$work/conffiles" "$work/etc_files")"
[ "$(wc -l <"$work/conffiles")" -ge 8 ] || fail "only $(wc -l <"$work/conffiles") conffiles: $(cat "$work/conffiles")"
grep -q "model: $model_dir/nanodet/nanodet-416.pb" "$confdir/perception.yaml" ||
  fail "$confdir/perception.yaml does not name the model under $model_dir"
for f in /usr/share/doc/ildvs/copyright /usr/share/doc/ildvs/changelog.gz /usr/share/doc/ildvs/deploy.md \
  /usr/lib/sysusers.d/ildvs.conf /usr/lib/tmpfiles.d/ildvs.conf; do
  grep -qx "$f" "$work/files" || fail "the package does not hold $f"
done

# The installed units, verified where their binaries really are; then each ExecStartPre as the unit's user.
for unit in ildvs-controld ildvs-perception; do
  file=/usr/lib/systemd/system/$unit.service
  [ -f "$file" ] || { fail "$file not installed"; continue; }
  out=$(systemd-analyze verify "$file" 2>&1) && [ -z "$out" ] || fail "systemd-analyze verify $file: $out"
  user=$(sed -n 's/^User=//p' "$file")
  [ "$user" = "$unit" ] || fail "$file runs as '$user', expected $unit"
  sed -n 's/^ExecStartPre=//p' "$file" >"$work/$unit.pre"
  [ -s "$work/$unit.pre" ] || fail "$file has no ExecStartPre"
done
# shellcheck disable=SC2046 # the command line as systemd splits it (no quotes in these lines)
if ! runuser -u ildvs-controld -- $(cat "$work/ildvs-controld.pre") >"$work/check.log" 2>&1; then
  fail "ildvs-controld's ExecStartPre as ildvs-controld: $(tail -3 "$work/check.log")"
fi
# Perception's: without the detector it must refuse (2) naming it; after the documented set-up step it passes.
runuser -u ildvs-perception -- $(cat "$work/ildvs-perception.pre") >"$work/check.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q nanodet-416.pb "$work/check.log" ||
  fail "perception's ExecStartPre without the model: exit $rc, expected 2 naming it: $(tail -2 "$work/check.log")"
if [ -f "$S/third_party_models/nanodet/nanodet-416.pb" ]; then
  mkdir -p "$model_dir" && cp -r "$S/third_party_models/nanodet" "$model_dir/"
  runuser -u ildvs-perception -- $(cat "$work/ildvs-perception.pre") >"$work/check.log" 2>&1 ||
    fail "perception's ExecStartPre as ildvs-perception with the model in $model_dir: $(tail -3 "$work/check.log")"
else
  echo "note: no $S/third_party_models/nanodet (tools/fetch-models): perception's check with the model not run"
fi

# Separate users: perception can neither signal a process of the daemon's user nor read its /proc files (the
# ptrace access check), nor read the daemon's key. setpriv execs (no PAM session in between), so $! is the process.
as_user() {
  u=$1
  shift
  setpriv --reuid="$u" --regid="$u" --init-groups -- "$@"
}
# Not through as_user: a function run in the background is a subshell, and $! would be that shell's.
setpriv --reuid=ildvs-controld --regid=ildvs-controld --init-groups -- sleep 300 </dev/null >/dev/null 2>&1 &
controld_pid=$!
uid=$(id -u ildvs-controld)
deadline=$(($(date +%s) + 10))
until awk -v u="$uid" '$1 == "Uid:" && $2 == u { found = 1 } END { exit !found }' "/proc/$controld_pid/status" 2>/dev/null; do
  [ "$(date +%s)" -lt "$deadline" ] || break
  sleep 0.05
done
as_user ildvs-perception kill -0 "$controld_pid" 2>/dev/null && fail "ildvs-perception may signal a process of ildvs-controld"
as_user ildvs-controld kill -0 "$controld_pid" 2>/dev/null || fail "ildvs-controld cannot signal its own process (the check above proves nothing)"
as_user ildvs-perception cat "/proc/$controld_pid/environ" >/dev/null 2>&1 &&
  fail "ildvs-perception may read /proc/$controld_pid/environ of ildvs-controld's process"
kill "$controld_pid" 2>/dev/null
wait "$controld_pid" 2>/dev/null
controld_pid=""
echo "key" >"$confdir/security/controld/key.pem"
systemd-tmpfiles --create ildvs.conf
as_user ildvs-controld cat "$confdir/security/controld/key.pem" >/dev/null 2>&1 ||
  fail "ildvs-controld cannot read its own key"
as_user ildvs-perception cat "$confdir/security/controld/key.pem" >/dev/null 2>&1 &&
  fail "ildvs-perception can read ildvs-controld's key"
echo "# edited" >>"$confdir/controld.yaml"
echo "timing" >/var/lib/ildvs/controld/report.csv

# Remove: conffiles (with the edit) and state stay; the binaries, units and docs go.
dpkg -r ildvs >"$work/dpkg.log" 2>&1 || fail "dpkg -r: $(cat "$work/dpkg.log")"
dpkg-query -W -f='${Status}' ildvs | grep -q "config-files" || fail "after dpkg -r: $(dpkg-query -W -f='${Status}' ildvs)"
while read -r f; do
  [ -e "$f" ] || fail "dpkg -r removed the conffile $f"
done <"$work/conffiles"
grep -q "^# edited" "$confdir/controld.yaml" || fail "dpkg -r lost the edit of $confdir/controld.yaml"
[ -f /var/lib/ildvs/controld/report.csv ] || fail "dpkg -r removed the state in /var/lib/ildvs"
for f in /usr/bin/ildvs-controld /usr/bin/ildvs-perception /usr/bin/ildvs /usr/bin/ildvs-simrobot \
  /usr/lib/systemd/system/ildvs-controld.service /usr/share/doc/ildvs/copyright; do
  [ -e "$f" ] && fail "dpkg -r left $f"
done

# Purge: nothing of the package remains; the listing is the one from before the install.
rm -rf /usr/local/share/ildvs
dpkg -P ildvs >"$work/dpkg.log" 2>&1 || fail "dpkg -P: $(cat "$work/dpkg.log")"
installed=0
dpkg-query -W -f='${Status}' ildvs 2>/dev/null | grep -q "installed\|config-files" && fail "ildvs still known to dpkg after dpkg -P"
snapshot >"$work/after"
if ! cmp -s "$work/before" "$work/after"; then
  fail "dpkg -P left or removed files: $(diff "$work/before" "$work/after" | grep '^[<>]' | head -20)"
fi
# Of what dpkg -L listed, the paths that are ildvs's own (not /usr, /etc, ... which it only shares) are all gone.
grep ildvs "$work/files" | while read -r f; do
  [ -e "$f" ] && echo "FAIL dpkg -P left $f"
done >"$work/left"
[ -s "$work/left" ] && cat "$work/left" && failures=$((failures + $(wc -l <"$work/left")))

[ "$failures" -eq 0 ] && echo "package: install, checks, remove and purge all passed"
exit "$failures"
