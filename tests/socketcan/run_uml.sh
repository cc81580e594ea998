#!/bin/sh
# Boots user-mode Linux once and runs a stage script inside it with vcan0 (CAN FD) and vcan1 (classic) up
# (docs/design.md §4.2). Usage: run_uml.sh STAGE_SCRIPT OUT_DIR [ARGS...]. The stage's output goes to this script's
# stdout; the exit code is the stage's, read from the marker line the guest prints.
set -eu
if [ $# -lt 2 ]; then
  echo "usage: run_uml.sh STAGE_SCRIPT OUT_DIR" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
stage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=$2
mkdir -p "$out"
out=$(cd "$out" && pwd)
if ! command -v linux.uml >/dev/null 2>&1; then
  echo "run_uml.sh: linux.uml not found: install Debian's user-mode-linux package (tools/install-deps)" >&2
  exit 1
fi
# The guest does not inherit this environment: what the stage needs goes on the kernel command line, whose
# unknown key=value parameters become init's environment.
build=${ILDVS_BUILD:?set ILDVS_BUILD to the build tree}
source=${ILDVS_SOURCE:?set ILDVS_SOURCE to the source tree}
case "$stage$out$here$build$source" in
  *" "*) echo "run_uml.sh: paths must not contain spaces (kernel command line)" >&2; exit 1 ;;
esac
log="$out/uml-console.log"
# UML keeps its memory image in TMPDIR; /dev/shm is a tmpfs here (docs/design.md §4.2). A unique umid per run so two
# stages never share the guest's control directory.
umid="ildvs-$$"
TMPDIR=/dev/shm timeout 300 linux.uml umid="$umid" mem=512M root=/dev/root rootfstype=hostfs rootflags=/ ro \
  con=null con0=null,fd:1 init="$here/uml_init.sh" ILDVS_UML_STAGE="$stage" ILDVS_UML_OUT="$out" \
  ILDVS_BUILD="$build" ILDVS_SOURCE="$source" \
  >"$log" 2>&1 </dev/null || true
rm -rf "$HOME/.uml/$umid" 2>/dev/null || true
# The guest's console carries the kernel's boot messages too: show the stage's lines only.
sed -n '/^ILDVS-STAGE-BEGIN/,/^ILDVS-UML-RESULT/p' "$log"
rc=$(sed -n 's/^ILDVS-UML-RESULT rc=\([0-9][0-9]*\).*/\1/p' "$log" | tail -n 1)
if [ -z "$rc" ]; then
  echo "run_uml.sh: the guest printed no result marker; console log: $log" >&2
  tail -n 30 "$log" >&2
  exit 1
fi
exit "$rc"
