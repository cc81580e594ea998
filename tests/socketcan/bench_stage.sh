#!/bin/sh
# Robot-bus benchmarks on vcan, run inside user-mode Linux by run_uml.sh (docs/benchmarks.md, "Robot bus"):
# per-cycle send cost (bench_bus, with the bare CAN_RAW write as baseline) and the command -> feedback round trip
# measured by ildvs bus-check against ildvs-simrobot on both protocols.
set -u
B=$ILDVS_BUILD
S=$ILDVS_SOURCE
CFG=$S/tests/socketcan/uml_bus.yaml
echo "ILDVS-STAGE-BEGIN"
"$B/tests/bench/bench_bus" --benchmark_filter='SocketCan|CanRaw|NoIo' --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true 2>&1 | grep -E "median|Benchmark|ERROR"
for run in "pose false" "joint true"; do
  set -- $run
  "$B/tools/ildvs-simrobot" --config "$CFG" --protocol "$1" --can-fd "$2" >"$TMPDIR/sim.log" 2>&1 &
  sim=$!
  n=0
  while ! grep -q "simrobot: ready" "$TMPDIR/sim.log" && [ "$n" -lt 400 ]; do n=$((n + 1)); sleep 0.05; done
  echo "rtt $1 (can_fd $2):"
  "$B/tools/ildvs" bus-check --config "$CFG" --protocol "$1" --can-fd "$2" --cycles 3000 --priority 0 \
    --drain 30 2>/dev/null | grep "^bus-check: cycles"
  kill -INT "$sim"
  wait "$sim"
done
