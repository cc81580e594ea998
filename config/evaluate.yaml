# ildvs evaluate: the paper's comparison protocol (docs/paper.md) and its models. Read strictly (unknown keys,
# wrong types and out-of-range values are errors naming the line and key); `ildvs evaluate --print-config`
# prints the effective values. Command-line options (--trials, --horizon-s, --positions ...) override the
# defaults here.

goal_demo: 2                  # the demonstration whose final view is the goal (the authors used 0; see below)
goal_box: rendered            # rendered: the box the sim camera sees from that demonstration's final pose (the goal
                              # consistent with the simulated world); recorded: its last recorded detector box, as
                              # the authors (differs from the world by the fit: cup 31 px, mouse 2 px)
trials: 3                     # per object position (the paper: 3 trials at each of 5 positions)
horizon_s: 17.5               # the paper's 700 steps at 40 Hz, run at the controller's 1 kHz, no early stop
positions: "trained;paper"    # trained | paper (the four novel ones, 15 cm along x and y) | dx,dy[,dyaw_deg]; ...

start:                        # trial k starts at demonstration (k mod 4)'s start, aimed at the object, perturbed
  rule: aim                   # aim: turned about the camera centre so the moved object appears where the
                              # demonstration's first frame showed it | carry: moved rigidly with the object
  position_m: 0.02            # radius of the uniform ball the start position is drawn from
  angle_deg: 3.0              # largest start rotation (uniform angle about a uniform axis)

detector_faults:              # injected by ildvs-perception each frame (perception `faults:` section)
  corner_jitter_px: 1.0       # σ of the Gaussian noise on each box edge
  aspect_jitter: 0.02         # σ of the relative aspect change (width·(1+a), height/(1+a))
  dropout_probability: 0.03   # a frame without the detection
  false_positive_probability: 0.01   # a frame with an extra detection of the class elsewhere

inprocess:
  perception_latency_s: 0.025  # capture → controller (the real processes: 20–30 ms with the sim camera)
  workers: 2                   # runs in parallel (one per core)

hil:                          # --mode hil: the real processes, in real time, on the local host
  feedback_timeout_s: 0.25    # the controller's and the bus's robot-feedback watchdogs over the UDP bus
                              # (config/controld.yaml: 0.02 for the robot PC). A loaded VM without an RT kernel
                              # misses 20 ms, and these VMs freeze for up to 100 ms as a whole (docs/faults.md):
                              # at 0.05 the robot's start-up feedback timed out before arm (0: keep controld.yaml's)

drop:                         # the cup task's success (Table 1): the object falls from the release point onto the
                              # cup's opening (its centre, radius and rim: config/sim/cup.yaml, object.opening)
  object_radius_m: 0.012      # the dropped object's footprint (a 2.4 cm cube or ball)
  tool_offset_m: [0.0, 0.0, 0.0]   # the release point in the end-effector frame (panda EE: between the fingers)
