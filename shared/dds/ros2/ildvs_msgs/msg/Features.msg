# Perception -> controller, one per processed camera frame (/ildvs/features). valid = false: target lost.
uint64 seq                  # per-writer sequence number, from 1
int64 stamp_ns              # source timestamp, CLOCK_REALTIME [ns]
int64 capture_mono_ns       # frame capture time, CLOCK_MONOTONIC [ns]
uint32 camera_id
uint32 image_width          # [px]
uint32 image_height         # [px]
bool valid
string<=63 class_label
int32 class_id
float64 confidence
float64[4] raw_box          # u_min, v_min, u_max, v_max [px]
float64[8] squared_corners  # C1..C4 (u, v) of the squared box [px]
float64[8] filtered_corners # after the moving average: the VS features [px]
uint32 frames_in_filter
int64 filtered_capture_mono_ns  # mean capture time of the filtered detections, CLOCK_MONOTONIC [ns]; 0 when none
bool tracked                # box carried from an earlier detection by the frame-to-frame tracker
