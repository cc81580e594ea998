// Which features writer the controller listens to: one at a time (docs/design.md §3.1). The first writer
// heard becomes the source, and sequence numbers are screened against that writer's own last one, so a
// restarted perception (a new writer counting from 1 again) is not locked out by its predecessor's count, and
// a second writer cannot push the source's count out of reach with one sample numbered 2⁶⁴−1. Another writer
// becomes the source only once the current one has been silent for the takeover time (the features liveliness
// lease: a perception publishes every frame, even without a detection, so silence that long is a dead or
// stalled one). Until then the other writer's samples are rejected and counted, never merged.
//
// The source's own count can jump too: one sample numbered far ahead (a corrupted sequence number, a writer
// wrapping its count) is accepted like any fresh sample, and every later one would be "regressed" for as
// long as the writer lives. So when the source's samples have been refused as regressed for the takeover
// time, with nothing accepted in between, its count is re-based: the next sample starts it afresh (its age
// is still screened, so an old sample replayed is not let in by this). The robot holds meanwhile (the
// features timeout is far shorter). Pure: the caller passes the writer's identity and the time.
#pragma once

#include <cstdint>

#include "control/feature_screen.hpp"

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
  void accepted(std::uint64_t sequence, std::int64_t now_ns) noexcept {
    last_sequence_ = sequence;
    last_accepted_ns_ = now_ns;
  }
  // Called for a source sample screened as regressed: true (and the count re-based to 0, so the caller
  // screens the sample again) once nothing of the source has been accepted for the takeover time.
  bool rebase_if_stuck(std::int64_t now_ns) noexcept;

  std::uint64_t source_last_sequence() const noexcept { return last_sequence_; }
  std::uint64_t source() const noexcept { return source_; }
  std::uint64_t source_changes() const noexcept { return changes_; }  // takeovers after the first source
  std::uint64_t rebases() const noexcept { return rebases_; }

 private:
  std::int64_t takeover_ns_;
  std::uint64_t source_ = 0;  // 0: none yet
  std::int64_t last_heard_ns_ = 0;
  std::uint64_t last_sequence_ = 0;
  std::int64_t last_accepted_ns_ = 0;  // of the source (its takeover time when nothing yet)
  std::uint64_t changes_ = 0;
  std::uint64_t rebases_ = 0;
};

// One sample through the arbiter and the screening, as the controller takes it: admission, the checks
// against the source's count (re-based once when stuck), and the bookkeeping of an accepted sample.
struct SourcedVerdict {
  Verdict verdict = Verdict::accepted;
  bool new_source = false;  // this sample's writer became the source
  bool rebased = false;     // the source's count was re-based on this sample
};
SourcedVerdict screen_from_source(FeatureSourceArbiter& arbiter, const FeatureSample& sample,
                                  std::uint64_t writer, std::int64_t now_ns,
                                  const FeatureLimits& limits) noexcept;

}  // namespace ildvs::control
