# ildvs-controld configuration (schema: daemon/controld_config.cpp; `ildvs-controld --config FILE --print-config`
# prints the effective values, `--check` validates). Units are in the key names. Unknown keys, wrong types,
# out-of-range or inconsistent values are errors that name the key and line; nothing is silently defaulted that is
# not printed by --print-config.

loop:
  rate_hz: 1000               # control rate; the robot is commanded every period
  max_late_periods: 3         # a cycle that starts more than this many periods after its deadline: fault
  overrun_fault_count: 20     # this many cycles started more than one period late ...
  overrun_window_s: 1.0       # ... within this long: fault (docs/design.md §5.3)

rt:
  priority: 80                # SCHED_FIFO priority of the control thread only (1..99; 0: SCHED_OTHER); SCHED_OTHER if not permitted
  cpu: -1                     # pin the control thread to this CPU (-1: no pinning)
  lock_memory: true           # mlockall(MCL_CURRENT | MCL_FUTURE)
  prefault_stack_kib: 256

camera:                       # the calibrated end-effector camera (the authors' intrinsics for their 640x480 images)
  fx: 609.18
  fy: 611.49
  cx: 315.01
  cy: 246.18
  width: 640
  height: 480
  depth:                      # the corners' depth Z in the interaction matrix (docs/design.md §3.2)
    mode: table_plane         # table_plane: Z where the ray through the box centre meets the plane z = value_m of
                              # the base (the object's mid-height: calibrate it on the robot); unaffected by a box
                              # the image border clips, which makes object_size overestimate Z about 2x at the cup's
                              # goal (docs/paper.md) | object_size: Z = fx * value_m / box side | constant: Z = value_m
    value_m: 0.031            # the cup task's: table at -0.015 m, cup 0.091 m tall (config/sim/cup.yaml)
  ee_T_cam:                   # hand-eye extrinsics: the camera frame in the end-effector frame; fitted to both tasks'
                              # demonstrations by `ildvs fit-scene` (the same as in config/sim/*.yaml)
    position_m: [0.07343300082, -0.0283112201, -0.08447394813]
    quaternion_wxyz: [0.7074357223, 0.01556599753, -0.01733523247, 0.7063935789]

node:
  model_file: ""              # trained NODE (ildvs train); empty: none, only the dvs scheme can run
  end_fade_s: 1.0             # once tau passes 1 (the demonstrated duration), sigma fades out over this long

control:
  scheme: dvs                 # dvs | iil | ildvs (iil and ildvs need node.model_file)
  sigma_split: paper          # paper: the orientation is the NODE's (tracked from its belief), the primary task moves
                              # the translation and compensates the rotation, σ's linear part is projected;
                              # full: the 6-D σ is projected into the 6-D law (lost near the goal) (docs/design.md §3.4)
  primary_law: switched       # switched (large projection far, classic near) | classic
  interaction: squared_box    # corner_points: the squared box's corners as points (the paper) | squared_box: the
                              # detector box's edges through the squaring, a border-clipped edge pinned (§3.2)
  lambda: 0.5                 # 1/s
  e0_px: 25.0                 # below: classic law
  e1_px: 50.0                 # above: large-projection law
  belief_gain_per_s: 5.0      # paper split and IIL: how fast the commanded orientation (IIL: pose) is pulled onto the
                              # NODE's belief, on top of σ, which already carries it along
  belief_position_gain_per_s: 2.0   # paper split: near the goal, what the image cannot see (a border-clipped box
                              # leaves a line of positions free) is pulled onto the belief's height; 0: off
  converge_eta_px: 2.0        # converged when η stays below this ...
  converge_dwell_s: 0.5       # ... for this long
  desired_from: config        # config: desired_box_px below; model: the model file's s*
  desired_box_px: [220.0, 140.0, 420.0, 340.0]   # s* as a box u_min, v_min, u_max, v_max

features:
  timeout_s: 0.1              # no accepted features for this long while servoing: hold
  max_age_s: 0.2              # samples captured longer ago are rejected on arrival
  max_future_s: 0.005         # samples stamped further ahead are rejected (clock trouble)
  margin_px: 2.0              # the detector's raw box may lie this far outside the image (its squared and filtered
                              # corners may reach one image size beyond: a box the border clips squares outside)
  min_box_px: 4.0             # a raw box thinner than this is degenerate
  predict: true               # move the filtered corners with the measured camera motion since the time they
                              # describe (the moving average's lag; docs/design.md §3.1)
  auto_resume: false          # hold -> servoing by itself when features are fresh again

robot:
  feedback_timeout_s: 0.02    # no robot feedback for this long while active: fault
  max_tracking_error_m: 0.05  # commanded vs measured position beyond this: fault
  measured_speed_window_s: 0.05  # the measured motion's mean speed over this window ...
  measured_speed_margin: 0.2  # ... above (1 + this) x the limits' velocity: fault (the robot, not the command)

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
    fault_margin_m: 0.01      # the measured position further than this outside the box: fault
  wall_brake_fraction: 0.5    # approach walls no faster than braking at this fraction of the acceleration limit
  hold_decel_s: 0.5           # hold and stop reach zero velocity within this (checked against the limits above)

status:
  rate_hz: 100                # status samples on rt/ildvs/status (transitions and acks are sent at once)

commands:                     # operator commands on rt/ildvs/command (docs/design.md §5.5); a stop is never limited
  rate_limit_per_s: 20        # sustained; more are dropped before they reach the control thread, and counted
  burst: 10                   # taken at once after a quiet spell

bus:
  backend: loopback           # loopback: an in-process robot that follows the commands with a first-order lag
  loopback:
    initial_position_m: [0.5, 0.0, 0.4]
    initial_quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]   # camera looking down
    time_constant_s: 0.01

dds:
  settings: dds.yaml          # domain, Cyclone XML and QoS shared by every ildvs process
