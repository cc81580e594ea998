#include "dds/qos.hpp"

#include <cstdio>
#include <iterator>

#include "names/enum_names.hpp"

namespace ildvs::dds {
namespace {

// Cyclone's kinds, indexed by the enum's value: make_qos looks up, profile_from looks back.
constexpr dds_durability_kind_t kDurabilityKinds[] = {DDS_DURABILITY_VOLATILE, DDS_DURABILITY_TRANSIENT_LOCAL,
                                                      DDS_DURABILITY_TRANSIENT, DDS_DURABILITY_PERSISTENT};
constexpr dds_liveliness_kind_t kLivelinessKinds[] = {
    DDS_LIVELINESS_AUTOMATIC, DDS_LIVELINESS_MANUAL_BY_PARTICIPANT, DDS_LIVELINESS_MANUAL_BY_TOPIC};
static_assert(std::size(kDurabilityKinds) == static_cast<std::size_t>(Durability::persistent) + 1);
static_assert(std::size(kLivelinessKinds) == static_cast<std::size_t>(Liveliness::manual_by_topic) + 1);

// The enum value whose kind is `kind`; `current` (unchanged) for a kind the table does not have.
template <typename E, typename Kind, std::size_t N>
E value_of_kind(const Kind (&kinds)[N], Kind kind, E current) {
  for (std::size_t i = 0; i < N; ++i)
    if (kinds[i] == kind) return static_cast<E>(i);
  return current;
}

}  // namespace

QosProfile features_qos(const QosTimings& t) {
  QosProfile p;
  p.reliability = Reliability::best_effort;
  p.durability = Durability::volatile_;
  p.depth = 1;
  p.deadline_ns = t.features_deadline_ns;
  p.liveliness = Liveliness::automatic;
  p.lease_ns = t.features_lease_ns;
  return p;
}

QosProfile command_qos() {
  QosProfile p;
  p.reliability = Reliability::reliable;
  p.durability = Durability::transient_local;
  p.depth = 8;
  return p;
}

QosProfile status_qos(const QosTimings& t) {
  QosProfile p;
  p.reliability = Reliability::reliable;
  p.durability = Durability::volatile_;
  p.depth = 8;
  p.deadline_ns = t.status_deadline_ns;
  return p;
}

QosProfile with_history_depth(QosProfile profile, std::int32_t depth) {
  profile.history = History::keep_last;
  profile.depth = depth;
  return profile;
}

QosPtr make_qos(const QosProfile& p) {
  QosPtr q(dds_create_qos());
  // max_blocking_time only matters to reliable writers whose history is full: keep_last never blocks.
  dds_qset_reliability(
      q.get(),
      p.reliability == Reliability::reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
      DDS_MSECS(100));
  dds_qset_durability(q.get(), kDurabilityKinds[static_cast<int>(p.durability)]);
  dds_qset_history(q.get(), p.history == History::keep_last ? DDS_HISTORY_KEEP_LAST : DDS_HISTORY_KEEP_ALL,
                   p.depth);
  dds_qset_deadline(q.get(), p.deadline_ns);
  dds_qset_liveliness(q.get(), kLivelinessKinds[static_cast<int>(p.liveliness)], p.lease_ns);
  if (p.xcdr1) {
    const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
    dds_qset_data_representation(q.get(), 1, xcdr1);
  }
  return q;
}

QosProfile profile_from(const dds_qos_t* q) {
  QosProfile p;
  p.xcdr1 = false;
  if (!q) return p;
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  if (dds_qget_reliability(q, &rel, &blocking)) {
    p.reliability = rel == DDS_RELIABILITY_RELIABLE ? Reliability::reliable : Reliability::best_effort;
  }
  dds_durability_kind_t dur;
  if (dds_qget_durability(q, &dur)) p.durability = value_of_kind(kDurabilityKinds, dur, p.durability);
  dds_history_kind_t hist;
  int32_t depth;
  if (dds_qget_history(q, &hist, &depth)) {
    p.history = hist == DDS_HISTORY_KEEP_LAST ? History::keep_last : History::keep_all;
    p.depth = depth;
  }
  dds_duration_t deadline;
  if (dds_qget_deadline(q, &deadline)) p.deadline_ns = deadline;
  dds_liveliness_kind_t live;
  dds_duration_t lease;
  if (dds_qget_liveliness(q, &live, &lease)) {
    p.liveliness = value_of_kind(kLivelinessKinds, live, p.liveliness);
    p.lease_ns = lease;
  }
  uint32_t n = 0;
  dds_data_representation_id_t* reps = nullptr;
  if (dds_qget_data_representation(q, &n, &reps)) {
    p.xcdr1 = n == 1 && reps[0] == DDS_DATA_REPRESENTATION_XCDR1;
    dds_free(reps);
  }
  return p;
}

std::string format_duration_ns(std::int64_t ns) {
  if (ns == kInfinite) return "inf";
  char buf[32];
  if (ns % 1'000'000'000 == 0) {
    std::snprintf(buf, sizeof buf, "%llds", static_cast<long long>(ns / 1'000'000'000));
  } else if (ns % 1'000'000 == 0) {
    std::snprintf(buf, sizeof buf, "%lldms", static_cast<long long>(ns / 1'000'000));
  } else {
    std::snprintf(buf, sizeof buf, "%.3fms", static_cast<double>(ns) / 1e6);
  }
  return buf;
}

const char* to_string(Reliability r) {
  return r == Reliability::reliable ? "reliable" : "best_effort";
}
constexpr names::EnumName<Durability> durability_names[] = {{Durability::volatile_, "volatile"},
                                                            {Durability::transient_local, "transient_local"},
                                                            {Durability::transient, "transient"},
                                                            {Durability::persistent, "persistent"}};
static_assert(names::enum_names_complete(durability_names, Durability::persistent));

const char* to_string(Durability d) {
  return names::enum_name(durability_names, d, "?").data();
}
const char* to_string(History h) {
  return h == History::keep_last ? "keep_last" : "keep_all";
}
constexpr names::EnumName<Liveliness> liveliness_names[] = {
    {Liveliness::automatic, "automatic"},
    {Liveliness::manual_by_participant, "manual_by_participant"},
    {Liveliness::manual_by_topic, "manual_by_topic"}};
static_assert(names::enum_names_complete(liveliness_names, Liveliness::manual_by_topic));

const char* to_string(Liveliness l) {
  return names::enum_name(liveliness_names, l, "?").data();
}

std::string describe(const QosProfile& p) {
  std::string s =
      std::string(to_string(p.reliability)) + " " + to_string(p.durability) + " " + to_string(p.history);
  if (p.history == History::keep_last) s += "(" + std::to_string(p.depth) + ")";
  s += " deadline=" + format_duration_ns(p.deadline_ns);
  s += " liveliness=" + std::string(to_string(p.liveliness)) + "/" + format_duration_ns(p.lease_ns);
  s += p.xcdr1 ? " xcdr1" : " xcdr-default";
  return s;
}

}  // namespace ildvs::dds
