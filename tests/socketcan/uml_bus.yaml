# The bus inside the user-mode Linux guest (tests/socketcan). Timeouts are 10 s on purpose: the guest is one
# virtual CPU on a shared host, every syscall costs ptrace round trips, and under load its processes stall
# for seconds (the stage's wall times under load are in docs/can.md). These tests count lost
# frames, they do not time anything; the timeouts themselves are tested on the FakeBus (tests/unit).
bus:
  backend: socketcan
  interface: vcan0
  protocol: pose
  can_fd: false
  feedback_timeout_ms: 10000
  heartbeat_period_ms: 100
  heartbeat_timeout_ms: 10000
  receive_buffer_bytes: 4194304
