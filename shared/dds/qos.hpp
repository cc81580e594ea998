// QoS per topic as plain values (docs/design.md §4.1), the conversion to Cyclone's dds_qos_t and back (for
// `ildvs topic list`, which reads the QoS of remote endpoints from the built-in discovery topics).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <string>

namespace ildvs::dds {

inline constexpr std::int64_t kInfinite = DDS_INFINITY;

enum class Reliability : std::uint8_t { best_effort, reliable };
enum class Durability : std::uint8_t { volatile_, transient_local, transient, persistent };
enum class History : std::uint8_t { keep_last, keep_all };
enum class Liveliness : std::uint8_t { automatic, manual_by_participant, manual_by_topic };

struct QosProfile {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_;
  History history = History::keep_last;
  std::int32_t depth = 1;                // keep_last depth
  std::int64_t deadline_ns = kInfinite;  // max time between samples
  Liveliness liveliness = Liveliness::automatic;
  std::int64_t lease_ns = kInfinite;  // liveliness lease duration
  bool xcdr1 = true;                  // XCDR1 only, what ROS 2 uses; otherwise Cyclone's default
  bool operator==(const QosProfile&) const = default;
};

// The timings of the QoS profiles that depend on the system's rates (config/dds.yaml, qos: section).
struct QosTimings {
  std::int64_t features_deadline_ns = 100'000'000;  // 3 frames at 30 Hz
  std::int64_t features_lease_ns = 500'000'000;     // perception process dead after this
  std::int64_t status_deadline_ns = 100'000'000;    // status comes at >= 50 Hz: 5 periods
  bool operator==(const QosTimings&) const = default;
};

// perception -> controller: best effort, keep the latest sample only (a late frame is worth less than the
// next one), with deadline and liveliness so the controller learns from DDS that perception is late or dead.
QosProfile features_qos(const QosTimings& t = {});
// operator -> controller: reliable, transient-local (a command written before the controller matched still
// arrives; the controller rejects stale ones by their timestamp), keep_last 8.
QosProfile command_qos();
// controller -> anyone: reliable keep_last 8 so tools see every acknowledgement; deadline to notice a dead
// controller.
QosProfile status_qos(const QosTimings& t = {});

// The same profile for a tool's reader that must not lose samples while printing or writing them (echo,
// record): a deep history. History is not a request/offered policy, so the match is unaffected.
QosProfile with_history_depth(QosProfile profile, std::int32_t depth);

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(const QosProfile& profile);
// Reads back what Cyclone reports; policies not present keep the DDS defaults of a QosProfile{}.
QosProfile profile_from(const dds_qos_t* qos);

// "reliable transient_local keep_last(8) deadline=100ms liveliness=automatic/500ms xcdr1"
std::string describe(const QosProfile& profile);
std::string format_duration_ns(std::int64_t ns);  // "100ms", "1.5s", "inf"

const char* to_string(Reliability r);
const char* to_string(Durability d);
const char* to_string(History h);
const char* to_string(Liveliness l);

}  // namespace ildvs::dds
