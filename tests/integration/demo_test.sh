#!/bin/sh
# `ildvs demo` end to end: the rendered sim camera -> ildvs-perception -> DDS -> ildvs-controld (IL-DVS with a NODE
# trained here on the shipped mouse demonstrations) -> loopback robot -> camera pose, as real processes. Then the
# operator's bad-input paths. Usage: demo_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
. "$S/tests/support/shell_test.sh"
# A DDS domain of the test's own, held until it exits.
use_test_domain

# A reduced training schedule: the primary task converges on its own; the NODE shapes the path.
if ! "$B/tools/ildvs" train "$S/data/demos/mouse_train.csv" --iterations 3000 --out "$dir/mouse.node" --quiet \
  >"$dir/train.log" 2>&1; then
  fail "training: $(tail -5 "$dir/train.log")"
fi

# --timeout ends a run that never converges (it converges after about 20 s of servoing); it is not a timing
# under test.
"$B/tools/ildvs" demo --task mouse --demo 1 --timeout 90 --settle 0.5 --model "$dir/mouse.node" \
  --out "$dir/run" --domain "$domain" --source-dir "$S" >"$dir/demo.log" 2>&1
code=$?
cat "$dir/demo.log"
[ "$code" -eq 0 ] || fail "ildvs demo exited $code (0 means converged, no fault, both processes exited cleanly)"
grep -q "converged  *yes" "$dir/demo.log" || fail "the summary does not say converged"
# Converged means η stayed under the 2 px threshold for the dwell: the transition says by how much. After it the
# robot stays put, and the image error of the last status moves only with the detector's noise through the
# filter (2.05 px seen at load 10), so the final one is held to 2.5 px.
at=$(sed -n 's/.*converged: converged (eta \([0-9.]*\) px < 2.000 px).*/\1/p' "$dir/demo.log" | tail -1)
awk -v e="$at" 'BEGIN { exit !(e != "" && e < 2.0) }' || fail "no converged transition under 2 px (got '$at')"
eta=$(sed -n 's/^ *final eta  *\([0-9.]*\) px.*/\1/p' "$dir/demo.log")
awk -v e="$eta" 'BEGIN { exit !(e != "" && e < 2.5) }' || fail "final eta '$eta' px is not below 2.5 px"
[ "$(wc -l <"$dir/run/status.jsonl")" -gt 100 ] || fail "status.jsonl has fewer than 100 status samples"
grep -q "0 fault" "$dir/demo.log" || fail "the run had a fault"
for f in demo.png frames.png controld.yaml perception.yaml; do
  [ -s "$dir/run/$f" ] || fail "missing output $f"
done

# Bad input, each exit 2 with a message naming what is wrong: an unknown task, a checkout without the task's
# demonstrations, a demonstration index out of range.
"$B/tools/ildvs" demo --task teapot --source-dir "$S" --out "$dir/bad" >"$dir/bad.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "unknown task exited $code, expected 2"
grep -q "\-\-task.*teapot" "$dir/bad.log" || fail "unknown task: the error does not name it: $(cat "$dir/bad.log")"
mkdir -p "$dir/empty"
"$B/tools/ildvs" demo --task mouse --source-dir "$dir/empty" --out "$dir/bad" >"$dir/bad.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "missing demonstrations exited $code, expected 2"
grep -q "mouse_train.csv" "$dir/bad.log" || fail "missing demonstrations: the error does not name the file: $(cat "$dir/bad.log")"
"$B/tools/ildvs" demo --task mouse --demo 9 --model "$dir/mouse.node" --source-dir "$S" --out "$dir/bad" \
  >"$dir/bad.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "--demo 9 exited $code, expected 2"
grep -q "\-\-demo" "$dir/bad.log" || fail "--demo 9: the error does not name the option: $(cat "$dir/bad.log")"

# The cup task, the paper's main one, end to end: its goal is cut by the image border (a truncated goal, said so),
# IL-DVS converges with the paper's split, and the summary says where a dropped object would land.
if ! "$B/tools/ildvs" train "$S/data/demos/cup_train.csv" --iterations 3000 --out "$dir/cup.node" --quiet \
  >"$dir/train_cup.log" 2>&1; then
  fail "cup training: $(tail -5 "$dir/train_cup.log")"
fi
"$B/tools/ildvs" demo --task cup --timeout 60 --settle 0.5 --model "$dir/cup.node" --out "$dir/cup" \
  --domain "$domain" --source-dir "$S" >"$dir/cup.log" 2>&1
code=$?
cat "$dir/cup.log"
[ "$code" -eq 0 ] || fail "ildvs demo --task cup exited $code"
grep -q "converged  *yes" "$dir/cup.log" || fail "the cup summary does not say converged"
grep -q "a truncated goal" "$dir/cup.log" || fail "the cup's truncated goal is not reported"
grep -q "a dropped object would land .* cm from the cup's axis" "$dir/cup.log" || fail "no drop landing in the cup summary"

finish "demo test"
