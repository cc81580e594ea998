#!/bin/sh
# The robot bus over the user-space UDP transport, between real processes on one host (no CAN needed):
# ildvs bus-check (bus::make_robot_bus, which the daemon opens its hardware bus with) against ildvs-simrobot on
# both protocols, then the fault injections of ildvs-simrobot each becoming the fault bit the issue names. Usage: bus_udp_test.sh BUILD SOURCE.
set -u
B=$1
S=$2
. "$S/tests/support/shell_test.sh"
# Ports of their own (not the defaults), so a developer's running demo cannot collide with the test, and above
# Linux's ephemeral range (32768-60999), so no socket bound to port 0 (DDS binds many) can hold one.
cat >"$dir/bus.yaml" <<YAML
bus:
  backend: udp
  udp: {local_port: 61210, peer_port: 61211}
  protocol: pose
  can_fd: true
  data_bitrate: 5000000
  feedback_timeout_ms: 200
  heartbeat_timeout_ms: 500
YAML

# run NAME "SIMROBOT ARGS" "BUS-CHECK ARGS" CHECK: CHECK is "clean" (every command answered, no fault),
# "nolost" (every command answered; faults allowed) or the name of the fault bus-check must see.
run() {
  name=$1 sim_args=$2 check_args=$3 expect=$4
  # shellcheck disable=SC2086
  "$B/tools/ildvs-simrobot" --config "$dir/bus.yaml" $sim_args >"$dir/sim.log" 2>&1 &
  sim=$!
  if ! wait_for "$dir/sim.log" "simrobot: ready" 10; then
    echo "FAIL $name: simrobot did not start: $(cat "$dir/sim.log")"
    kill "$sim" 2>/dev/null
    failures=$((failures + 1))
    return
  fi
  if [ "$expect" = clean ] || [ "$expect" = nolost ]; then
    # shellcheck disable=SC2086
    "$B/tools/ildvs" bus-check --config "$dir/bus.yaml" --priority 0 $check_args >"$dir/check.log" 2>"$dir/check.err"
  else
    # shellcheck disable=SC2086
    "$B/tools/ildvs" bus-check --config "$dir/bus.yaml" --priority 0 --cycles 5000 --expect-fault "$expect" \
      $check_args >"$dir/check.log" 2>"$dir/check.err"
  fi
  rc=$?
  kill -INT "$sim"
  wait "$sim"
  line=$(grep "^bus-check: cycles" "$dir/check.log")
  stats=$(grep "^simrobot: stats" "$dir/sim.log")
  gaps=$(echo "$stats" | sed -n 's/.*command_gaps=\([0-9]*\).*/\1/p')
  lost=$(echo "$line" | sed -n 's/.* lost=\([0-9]*\).*/\1/p')
  if [ "$expect" = nolost ] && [ "$lost" = 0 ] && [ "$gaps" = 0 ]; then
    echo "PASS $name: $line"
  elif [ "$expect" != nolost ] && [ "$rc" -eq 0 ] && { [ "$expect" != clean ] || [ "$gaps" = 0 ]; }; then
    echo "PASS $name: $line"
  else
    echo "FAIL $name (exit $rc): $line"
    echo "  $stats"
    cat "$dir/check.err"
    failures=$((failures + 1))
  fi
}

run pose-fd "" "--cycles 2000" clean
run pose-classic "--can-fd false" "--can-fd false --cycles 2000" clean
run joint-fd-ik "--protocol joint" "--protocol joint --cycles 2000" clean
run drop-feedback "--drop-feedback-every 500" "" counter_error
run corrupt-counter "--corrupt-counter-every 500" "" counter_error
run corrupt-checksum "--corrupt-checksum-every 500" "" checksum_error
run silent-robot "--silent-after 0.5" "" feedback_timeout
run heartbeat-lost "--silent-after 0.5" "" heartbeat_lost
# A flooded bus (over 100 000 frames/s of id 0x001): nothing the robot sent may be lost. Whether the robot's
# frames queued behind the flood long enough to time out depends on scheduling (user-space filtering here; on
# SocketCAN the kernel filters drop the flood before it queues), so faults are allowed but not required.
run flood "--flood-after 0.5" "--cycles 3000" nolost
run drive-emcy "--protocol joint --emcy-after 0.5 --emcy-joint 3 --emcy-code 0x2310" "--protocol joint" robot_emergency
grep -q "emcy_node=3 emcy_code=0x2310" "$dir/check.log" || {
  echo "FAIL drive-emcy: the EMCY node and code are not reported: $(cat "$dir/check.log")"
  failures=$((failures + 1))
}
echo "bus_udp_test: $failures failure(s)"
[ "$failures" -eq 0 ]
