# ildvs-controld inside the user-mode Linux guest (tests/socketcan/socketcan_stage.sh): config/controld.yaml with
# the SocketCAN bus on vcan0 and rt.priority 0, since the guest has one CPU and a SCHED_FIFO loop would starve the
# simulated robot (on a robot PC the arm is another machine).
loop:
  rate_hz: 1000               # control rate; the robot is commanded every period
  max_late_periods: 200       # the starved one-CPU guest: its daemon is never armed, only idle (config/controld.yaml: 3)
  overrun_fault_count: 1000   # this many cycles started more than one period late ...
  overrun_window_s: 1.0       # ... within this long: fault (docs/design.md §5.3)

rt:
  priority: 0                 # SCHED_FIFO priority of the control thread only (1..99; 0: SCHED_OTHER); SCHED_OTHER if not permitted
  cpu: -1                     # pin the control thread to this CPU (-1: no pinning)
  lock_memory: true           # mlockall(MCL_CURRENT | MCL_FUTURE)
  prefault_stack_kib: 256

camera:                       # the calibrated end-effector camera
  fx: 600.0
  fy: 600.0
  cx: 320.0
  cy: 240.0
  width: 640
  height: 480
  depth:
    mode: object_size         # constant: Z = value_m; object_size: Z = fx * value_m / box side; table_plane
    value_m: 0.10
  ee_T_cam:                   # hand-eye extrinsics: the camera frame in the end-effector frame
    position_m: [0.0, 0.0, 0.0]
    quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]

node:
  model_file: ""              # trained NODE (ildvs train); empty: none, only the dvs scheme can run

control:
  scheme: dvs                 # dvs | iil | ildvs (iil and ildvs need node.model_file)
  sigma_split: paper          # paper: only σ's linear part is projected; full: the 6-D σ
  primary_law: switched       # switched (large projection far, classic near) | classic
  lambda: 0.5                 # 1/s
  e0_px: 25.0                 # below: classic law
  e1_px: 50.0                 # above: large-projection law
  converge_eta_px: 2.0        # converged when η stays below this ...
  converge_dwell_s: 0.5       # ... for this long
  desired_from: config        # config: desired_box_px below; model: the model file's s*
  desired_box_px: [220.0, 140.0, 420.0, 340.0]   # s* as a box u_min, v_min, u_max, v_max

features:
  timeout_s: 0.1              # no accepted features for this long while servoing: hold
  max_age_s: 0.2              # samples captured longer ago are rejected on arrival
  max_future_s: 0.005         # samples stamped further ahead are rejected (clock trouble)
  margin_px: 2.0              # corners may lie this far outside the image
  auto_resume: false          # hold -> servoing by itself when features are fresh again

robot:
  feedback_timeout_s: 0.02    # no robot feedback for this long while active: fault
  max_tracking_error_m: 0.05  # commanded vs measured position beyond this: fault

limits:                       # the safety gate (docs/design.md §5); far below the Panda's own limits
  linear:
    velocity_m_s: 0.25
    velocity_axis_m_s: [0.2, 0.2, 0.2]
    acceleration_m_s2: 1.0
    jerk_m_s3: 50.0
  angular:
    velocity_rad_s: 0.6
    velocity_axis_rad_s: [0.5, 0.5, 0.5]
    acceleration_rad_s2: 2.0
    jerk_rad_s3: 100.0
  workspace:                  # box the end-effector target stays in, robot base frame
    min_m: [0.2, -0.5, 0.05]
    max_m: [0.8, 0.5, 0.8]
  wall_brake_fraction: 0.5    # approach walls no faster than braking at this fraction of the acceleration limit
  hold_decel_s: 0.5           # hold and stop reach zero velocity within this (checked against the limits above)

status:
  rate_hz: 100                # status samples on rt/ildvs/status (transitions and acks are sent at once)

bus:                          # the guest's vcan0, as tests/socketcan/uml_bus.yaml (10 s timeouts: a starved guest)
  backend: socketcan
  interface: vcan0
  protocol: pose
  can_fd: false
  feedback_timeout_ms: 10000
  heartbeat_period_ms: 100
  heartbeat_timeout_ms: 10000
  receive_buffer_bytes: 4194304

dds:
  settings: ../../config/dds.yaml          # domain, Cyclone XML and QoS shared by every ildvs process
