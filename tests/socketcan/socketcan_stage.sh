#!/bin/sh
# The SocketCAN stage, run inside the user-mode Linux guest by run_uml.sh (vcan0: CAN FD MTU, vcan1: classic).
# 1. the SocketCAN gtest binary (transport, filters, FD, error frames, candump comparison);
# 2. ildvs-controld itself against ildvs-simrobot at 1 kHz: 10 s in pose mode on classic CAN and 6 s in joint mode
#    (CiA 402, IK) on CAN FD; then ildvs bus-check (the daemon's RobotBus, through make_robot_bus) in joint mode for
#    2 s; no lost frame on either side;
# 3. error frames written by a raw socket (cansend) put the running bus-check in fault: bus-off, error-passive;
# 4. `ildvs fault run` of the CAN faults against ildvs-controld (below).
# bus-check runs with --priority 0 and the daemon with rt.priority 0: the guest has one CPU, and a SCHED_FIFO loop
# would starve the simulated robot (on a robot PC the arm is another machine).
# Environment from run_uml.sh: ILDVS_BUILD (build tree), ILDVS_SOURCE (source tree); $1 is a writable directory.
set -u
B=$ILDVS_BUILD
S=$ILDVS_SOURCE
CFG=$S/tests/socketcan/uml_bus.yaml
LOG=$TMPDIR  # the guest's writable scratch directory (uml_init.sh)
echo "ILDVS-STAGE-BEGIN"
failures=0

# Seconds since the guest booted, and the time each step took (the guest is slow when the host is loaded).
uptime_s() { cut -d' ' -f1 /proc/uptime; }
step_start=$(uptime_s)
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f s", b - a }'; }
pass() {
  now=$(uptime_s)
  echo "PASS $1 ($(elapsed "$step_start" "$now"))"
  step_start=$now
}
fail() {
  now=$(uptime_s)
  echo "FAIL $1: $2 ($(elapsed "$step_start" "$now"))"
  step_start=$now
  failures=$((failures + 1))
}

# Waits (polling, with a deadline) until FILE contains PATTERN.
wait_for() {
  file=$1 pattern=$2 seconds=$3
  n=0
  while ! grep -q "$pattern" "$file" 2>/dev/null; do
    n=$((n + 1))
    [ "$n" -gt $((seconds * 20)) ] && return 1
    sleep 0.05
  done
  return 0
}

# The value of key=value in the last line of FILE that has it.
value_of() { sed -n "s/.*[ :]$2=\([^ ]*\).*/\1/p" "$1" | tail -n 1; }

if "$B/tests/socketcan/ildvs_socketcan_tests" --gtest_brief=1 >"$LOG/gtest.log" 2>&1; then
  pass "socketcan gtest: $(grep 'PASSED' "$LOG/gtest.log")"
else
  cat "$LOG/gtest.log"
  fail "socketcan gtest" "see above"
fi

# start_robot NAME PROTOCOL CAN_FD: ildvs-simrobot on the bus in the background ($sim), waited for until ready;
# when it does not start, it is killed, the step NAME fails and start_robot returns 1.
start_robot() {
  "$B/tools/ildvs-simrobot" --config "$CFG" --protocol "$2" --can-fd "$3" >"$LOG/sim-$1.log" 2>&1 &
  sim=$!
  wait_for "$LOG/sim-$1.log" "simrobot: ready" 20 && return 0
  kill "$sim" 2>/dev/null
  fail "$1" "ildvs-simrobot did not start: $(cat "$LOG/sim-$1.log")"
  return 1
}

# robot_counts NAME: what ildvs-simrobot of step NAME counted ($syncs $commands $gaps $missing $rejected).
robot_counts() {
  syncs=$(value_of "$LOG/sim-$1.log" syncs)
  commands=$(value_of "$LOG/sim-$1.log" commands)
  gaps=$(value_of "$LOG/sim-$1.log" command_gaps)
  missing=$(value_of "$LOG/sim-$1.log" missing_commands)
  rejected=$(value_of "$LOG/sim-$1.log" rejected)
}

# exchange NAME PROTOCOL CAN_FD CYCLES: bus-check against simrobot, every command answered, nothing lost.
exchange() {
  name=$1 protocol=$2 fd=$3 cycles=$4
  start_robot "$name" "$protocol" "$fd" || return
  "$B/tools/ildvs" bus-check --config "$CFG" --protocol "$protocol" --can-fd "$fd" --cycles "$cycles" --priority 0 --drain 30 \
    >"$LOG/check-$name.log" 2>"$LOG/check-$name.err"
  rc=$?
  kill -INT "$sim"
  wait "$sim"
  grep "^bus-check: cycles" "$LOG/check-$name.log"
  grep "^simrobot: stats" "$LOG/sim-$name.log"
  sent=$(value_of "$LOG/check-$name.log" sent)
  answered=$(value_of "$LOG/check-$name.log" answered)
  robot_counts "$name"
  if [ "$rc" -ne 0 ]; then
    cat "$LOG/check-$name.err"
    fail "$name" "bus-check exit $rc"
  elif [ "$sent" != "$answered" ] || [ "$syncs" != "$sent" ] || [ "$commands" != "$sent" ] ||
       [ "$gaps" != 0 ] || [ "$missing" != 0 ] || [ "$rejected" != 0 ]; then
    fail "$name" "sent=$sent answered=$answered robot syncs=$syncs commands=$commands gaps=$gaps missing=$missing"
  else
    pass "$name: $sent commands, $answered feedback sets, none lost"
  fi
}

# daemon_exchange NAME SECONDS PROTOCOL CAN_FD: ildvs-controld (tests/socketcan/uml_controld.yaml with the bus
# protocol and FD flag set) against simrobot on vcan0 for SECONDS at 1 kHz. The robot sees every command in sequence (no counter gap, none missing, none rejected) and the
# daemon ends without a bus fault or error (a lost or corrupt feedback frame is a counter or checksum fault there).
# The daemon skips the periods it wakes up too late for (overrun accounting), and in the starved guest it does
# (3 200 to 6 300 of the 10 000 periods ran here, depending on the host's load): what is asserted is that nothing
# sent was lost, over at least 1000 commands. (wait_for owns $seconds.)
daemon_exchange() {
  name=$1 duration=$2 protocol=$3 fd=$4
  # The copy lives in the scratch directory, so its relative DDS settings path becomes absolute; CAN FD needs
  # its data-phase bitrate.
  bitrate=""
  [ "$fd" = true ] && bitrate="\n  data_bitrate: 5000000"
  sed -e "s/^  protocol: pose/  protocol: $protocol/" -e "s/^  can_fd: false/  can_fd: $fd$bitrate/" \
    -e "s#^  settings: \.\./\.\./config/#  settings: $S/config/#" \
    "$S/tests/socketcan/uml_controld.yaml" >"$LOG/controld-$name.yaml"
  start_robot "$name" "$protocol" "$fd" || return
  "$B/daemon/ildvs-controld" --config "$LOG/controld-$name.yaml" --run-for-s "$duration" \
    >"$LOG/controld-$name.log" 2>&1
  rc=$?
  kill -INT "$sim"
  wait "$sim"
  bus=$(grep "bus socketcan:" "$LOG/controld-$name.log")
  grep "^simrobot: stats" "$LOG/sim-$name.log"
  echo "$bus"
  robot_counts "$name"
  if [ "$rc" -ne 0 ]; then
    cat "$LOG/controld-$name.log"
    fail "$name" "ildvs-controld exit $rc"
  elif ! echo "$bus" | grep -q " 0 errors, no faults"; then
    cat "$LOG/controld-$name.log"
    fail "$name" "the daemon saw bus errors or faults: $bus"
  elif [ -z "$commands" ] || [ "$commands" -lt 1000 ] || [ "$syncs" != "$commands" ] ||
       [ "$gaps" != 0 ] || [ "$missing" != 0 ] || [ "$rejected" != 0 ]; then
    fail "$name" "robot syncs=$syncs commands=$commands gaps=$gaps missing=$missing rejected=$rejected"
  else
    pass "$name: $commands commands in sequence, daemon: $bus"
  fi
}

# expect_error_frame NAME FAULT CANSEND_FRAME: bus-check runs until FAULT; cansend writes the error frame.
expect_error_frame() {
  name=$1 fault=$2 frame=$3
  "$B/tools/ildvs-simrobot" --config "$CFG" >"$LOG/sim-$name.log" 2>&1 &
  sim=$!
  wait_for "$LOG/sim-$name.log" "simrobot: ready" 20
  "$B/tools/ildvs" bus-check --config "$CFG" --cycles 20000 --priority 0 --expect-fault "$fault" \
    >"$LOG/check-$name.log" 2>"$LOG/check-$name.err" &
  check=$!
  if wait_for "$LOG/check-$name.log" "bus-check: running" 20; then
    cansend vcan0 "$frame"
  fi
  wait "$check"
  rc=$?
  kill -INT "$sim"
  wait "$sim"
  grep "^bus-check: cycles" "$LOG/check-$name.log"
  if [ "$rc" -eq 0 ] && grep -q "faults=[a-z_|]*$fault" "$LOG/check-$name.log"; then
    pass "$name: error frame $frame -> $fault"
  else
    cat "$LOG/check-$name.err"
    fail "$name" "bus-check exit $rc, expected fault $fault"
  fi
}

daemon_exchange controld-pose-classic-1kHz-10s 10 pose false
daemon_exchange controld-joint-fd-1kHz-6s 6 joint true
exchange joint-fd-1kHz-2s joint true 2000
# CAN_ERR_FLAG|CAN_ERR_BUSOFF; CAN_ERR_FLAG|CAN_ERR_CRTL with data[1] = CAN_ERR_CRTL_TX_PASSIVE.
expect_error_frame error-frame-bus-off bus_off 20000040#0000000000000000
expect_error_frame error-frame-error-passive error_passive 20000004#0020000000000000

# 4. The fault suite's CAN faults against ildvs-controld itself (each a fresh rig: controld on vcan0 or vcan2,
#    ildvs-simrobot, the scripted features writer): bus-off, error-passive, a full transmit queue (ENOBUFS).
"$B/tools/ildvs" fault run --only can_bus_off,can_error_passive,can_tx_queue_full --out "$LOG/faults" \
  --source-dir "$S" >"$LOG/faults.log" 2>&1
rc=$?
grep -v "^faults:" "$LOG/faults.log"
if [ "$rc" -eq 0 ] && grep -q "^3 of 3 faults met their expectation" "$LOG/faults/faults.md"; then
  pass "ildvs fault run: can_bus_off, can_error_passive, can_tx_queue_full"
  grep "^| can_" "$LOG/faults/faults.md"
else
  fail "ildvs fault run (CAN faults)" "exit $rc"
  for f in can_bus_off can_error_passive can_tx_queue_full; do tail -5 "$LOG/faults/$f/controld.log" 2>/dev/null; done
fi

echo "stage: $failures failure(s)"
[ "$failures" -eq 0 ]
