// The recording format of `ildvs topic record` / `replay`: JSON Lines, one header line and then one line per
// sample in arrival order, so a recording can be read, grepped, diffed and attached to a bug report:
//   {"format":"ildvs-record","version":1,"topics":["rt/ildvs/features"],"started_realtime_ns":...}
//   {"t_ns":0,"topic":"rt/ildvs/features","source_stamp_ns":...,"sample":{...}}
// t_ns is the arrival time (CLOCK_MONOTONIC) relative to the first sample: replay reproduces these intervals.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/topics.hpp"

namespace ildvs::dds {

// "<file>:<line>: <problem>"
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordEntry {
  std::int64_t t_ns = 0;
  const TopicSpec* topic = nullptr;
  std::int64_t source_stamp_ns = 0;
  std::vector<unsigned char> sample;  // topic->layout->size bytes
};

struct Recording {
  std::vector<const TopicSpec*> topics;
  std::int64_t started_realtime_ns = 0;
  std::vector<RecordEntry> entries;
  // A last line cut short without its newline (the recorder was killed mid-write, or the disk filled up):
  // skipped, and its number kept here so that readers can say so. 0: none.
  std::size_t torn_line = 0;
};

std::string record_header_line(const std::vector<const TopicSpec*>& topics, std::int64_t started_realtime_ns);
std::string record_entry_line(std::int64_t t_ns, const TopicSpec& topic, std::int64_t source_stamp_ns,
                              const void* sample);

// Reads and validates a whole recording before anything is published: header, known topics, times that never
// go back, samples that decode. Errors name the file, the line and the field. Only an unterminated last line
// that does not parse is forgiven (Recording::torn_line): everything before it was written whole.
Recording read_recording(const std::string& path);
Recording parse_recording(const std::string& text, const std::string& source_name);

// Moves the timestamps inside recorded features and status samples (stamp_ns, and capture_mono_ns of
// features) so the first sample is stamped `realtime_start_ns` / `monotonic_start_ns` and all intervals stay
// as recorded. A controller rejects old features, so a replay to a live controller needs fresh stamps.
// Commands are never restamped: their original stamps make a controller reject them as stale, so replaying a
// recording cannot drive its state machine (arm, start) by accident.
void restamp(Recording& recording, std::int64_t realtime_start_ns, std::int64_t monotonic_start_ns);

}  // namespace ildvs::dds
