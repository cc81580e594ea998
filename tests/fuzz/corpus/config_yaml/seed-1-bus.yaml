# The robot bus (docs/can.md). ildvs-controld reads this section from its own config; ildvs-simrobot and
# `ildvs bus-check` read it from any file with a top-level `bus:` map (this one, or the daemon's).
bus:
  backend: socketcan          # socketcan (CAN_RAW) | udp (the same frames over UDP on 127.0.0.1, no CAN needed)
  interface: vcan0            # socketcan: the CAN interface
  udp:                        # udp: the controller's port and the robot's port, above the ephemeral range 32768-60999
    local_port: 61100
    peer_port: 61101
  receive_buffer_bytes: 1048576   # socket receive buffer: frames that arrive while the process is descheduled
  protocol: pose              # pose: Cartesian target per cycle | joint: CiA 402 cyclic synchronous position
  can_fd: false               # CAN FD frames (the interface must have MTU 72)
  bitrate: 1000000            # nominal bitrate, bit/s (the bus-load check uses it; the interface's own setting wins on the wire)
  # data_bitrate: 5000000     # CAN FD data phase, bit/s (required with can_fd: true)
  max_load: 0.9               # the cycle's frames may occupy at most this share of the cycle
  feedback_timeout_ms: 20     # no complete feedback for this long: fault
  heartbeat_period_ms: 100    # the robot's heartbeat producer time
  heartbeat_timeout_ms: 300   # no heartbeat for this long: fault
  pose:
    robot_node: 16            # the robot's CANopen node id (heartbeat 0x710)
  joint:
    node_ids: [1, 2, 3, 4, 5, 6, 7]   # one CiA 402 drive per joint
    counts_per_revolution: 524288
    max_tracking_error_m: 0.005       # IK residual beyond this: the target is unreachable, fault
    max_tracking_error_deg: 3.0
    ik:
      damping: 0.02
      iterations: 8                   # per cycle, from the previous joint target
    # kinematics: the Franka Panda when absent. A custom arm (modified DH, Craig):
    # kinematics:
    #   name: my_arm
    #   convention: modified            # modified | standard
    #   joints:
    #     - {a: 0.0, d: 0.333, alpha_deg: 0, min_deg: -166, max_deg: 166, max_velocity_deg_s: 124.6}
    #     - ...
    #   tool: {position: [0, 0, 0.107], rpy_deg: [0, 0, 0]}
