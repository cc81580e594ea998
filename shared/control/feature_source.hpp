// Which features writer the controller listens to: one at a time (docs/design.md §3.1). The first writer
// heard becomes the source, and sequence numbers are screened against that writer's own last one, so a
// restarted perception (a new writer counting from 1 again) is not locked out by its predecessor's count, and
// a second writer cannot push the source's count out of reach with one sample numbered 2⁶⁴−1. Another writer
// becomes the source only once the current one has been silent for the takeover time (the features liveliness
// lease: a perception publishes every frame, even without a detection, so silence that long is a dead or
// stalled one). Until then the other writer's samples are rejected and counted, never merged. Pure: the
// caller passes the writer's identity and the time.
#pragma once

#include <cstdint>

namespace ildvs::control {

class FeatureSourceArbiter {
 public:
  enum class Admission : std::uint8_t {
    source,         // from the current source: screen it against source_last_sequence()
    new_source,     // the first writer, or one taking over from a silent source; its count starts afresh
    second_writer,  // from another writer while the source is alive: reject
  };

  // takeover_ns: how long the source must have been silent before another writer may take over.
  explicit FeatureSourceArbiter(std::int64_t takeover_ns) : takeover_ns_(takeover_ns) {}

  // writer: the sample's writer identity (the DDS publication handle; nonzero); now_ns: its reception time.
  Admission admit(std::uint64_t writer, std::int64_t now_ns) noexcept;
  // Marks a sample of the source as accepted by the screening.
  void accepted(std::uint64_t sequence) noexcept { last_sequence_ = sequence; }

  std::uint64_t source_last_sequence() const noexcept { return last_sequence_; }
  std::uint64_t source() const noexcept { return source_; }
  std::uint64_t source_changes() const noexcept { return changes_; }  // takeovers after the first source

 private:
  std::int64_t takeover_ns_;
  std::uint64_t source_ = 0;  // 0: none yet
  std::int64_t last_heard_ns_ = 0;
  std::uint64_t last_sequence_ = 0;
  std::uint64_t changes_ = 0;
};

}  // namespace ildvs::control
