# Controller -> anyone at >= 50 Hz (/ildvs/status).
uint8 STATE_IDLE=0
uint8 STATE_ARMED=1
uint8 STATE_SERVOING=2
uint8 STATE_CONVERGED=3
uint8 STATE_HOLD=4
uint8 STATE_FAULT=5
uint8 SCHEME_DVS=0
uint8 SCHEME_IIL=1
uint8 SCHEME_ILDVS=2
uint8 SPLIT_PAPER=0
uint8 SPLIT_FULL=1
uint32 FAULT_NON_FINITE=1
uint32 FAULT_ROBOT_FEEDBACK_TIMEOUT=2
uint32 FAULT_LOOP_TIMING=4
uint32 FAULT_BUS_ERROR=8
uint32 FAULT_PERCEPTION_LIVELINESS_LOST=16
uint32 FAULT_WORKSPACE=32
uint32 FAULT_MEASURED_MOTION=64
uint32 FAULT_INTERNAL=2147483648
uint8 ACK_NONE=0
uint8 ACK_ACCEPTED=1
uint8 ACK_REJECTED=2

uint64 seq
int64 stamp_ns
uint8 state                     # STATE_*
string<=255 state_reason
uint8 scheme                    # SCHEME_*
uint8 sigma_split               # SPLIT_*
uint32 fault_bits               # FAULT_*, latched until reset
string<=255 fault_reason
float64 eta_px
float64 alpha
float64[8] error_px
float64[6] twist_cmd            # commanded end-effector base twist (v [m/s], w [rad/s])
float64[6] accel_cmd            # the gate's commanded acceleration of that twist
float64[6] sigma                # NODE secondary task, end-effector base twist
float64[7] pose_measured        # x y z [m] qw qx qy qz
float64[7] pose_commanded
float64[10] node_belief
float64 node_tau
float64 node_weight             # share of the NODE's sigma let through (end of imitation, envelope)
bool node_outside_envelope
bool node_finished
string<=127 node_envelope_detail
bool features_predicted         # features moved to the present with the measured camera motion
float64 prediction_s
uint64 prediction_misses
uint32 gate_flags
uint64 gate_interventions
TimingStats period
TimingStats compute
uint64 overruns
uint32 overruns_in_window       # within loop.overrun_window_s
float64 feature_age_s
bool features_valid
float64 robot_feedback_age_s
float64[2] measured_speed       # the robot's measured mean speed [m/s], [rad/s]
bool perception_alive
uint64 feature_deadline_misses
uint64 features_received
uint64 features_rejected
uint64 features_second_writer
uint64 features_source_changes
uint64 commands_received
uint64 commands_rejected
uint64 command_ring_drops
uint64 commands_rate_limited
string<=63 command_holder
uint64 robot_commands_sent
uint64 bus_errors
uint64 last_feature_seq
uint64 last_command_seq
uint64 ack_request_id
uint8 ack_result                # ACK_*
string<=31 ack_verb
string<=255 ack_reason
