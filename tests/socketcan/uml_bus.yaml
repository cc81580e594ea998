# The bus inside the user-mode Linux guest (tests/socketcan). Timeouts are generous on purpose: the guest is one
# virtual CPU on a shared 2-core VM, and its scheduling stalls reach a few hundred ms under load (measured:
# p99 wake-up latency 2-180 ms with two 1 kHz processes). The tests count lost frames, they do not time them.
bus:
  backend: socketcan
  interface: vcan0
  protocol: pose
  can_fd: false
  feedback_timeout_ms: 2000
  heartbeat_period_ms: 100
  heartbeat_timeout_ms: 3000
  receive_buffer_bytes: 4194304
