// A thin RAII layer over the Cyclone DDS C API. Each class owns its dds_entity_t and deletes it (and so its
// children) on destruction; every failing dds_* call throws dds::Error with the call, the topic and Cyclone's
// text.
//
//   dds::Participant participant(dds::load_settings(path), "ildvs-perception", dds::Role::perception);
//   dds::Writer<msg::Features> writer(participant);      // topic and QoS from the topic table
//   writer.wait_for_readers(1, 2s);                      // optional: block until someone listens
//   writer.write(features);
//
//   dds::Reader<msg::Command> reader(participant);
//   dds::WaitSet ws(participant);
//   ws.attach(reader.data_condition(), 1);
//   while (ws.wait(1s)) { msg::Command c; while (reader.take(c)) handle(c); }
//
// Samples are fixed-size structs (msgs.hpp): take() copies into the caller's struct, write() copies out of
// it, so neither allocates per sample. Readers enable the statuses matched, liveliness-changed and
// deadline-missed; attach reader.handle() to a WaitSet to wake on those.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "clock/clock.hpp"
#include "dds/error.hpp"
#include "dds/qos.hpp"
#include "dds/security.hpp"
#include "dds/settings.hpp"
#include "dds/topics.hpp"

namespace ildvs::dds {

// Owns one entity handle. Move-only.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(other.release()) {}
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t handle() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset();
  dds_entity_t release();

 private:
  dds_entity_t handle_ = 0;
};

class Participant {
 public:
  // Creates (or joins, when this process already has it) the domain `settings.domain_id` with the settings'
  // Cyclone XML, and a participant named `name` (shown by `ildvs topic list`). With settings.security
  // enabled it authenticates as `role` with that role's files (security.hpp) and gets only its rights;
  // without, the role is unused. Says the security mode once per process (security_mode.hpp) and refuses an
  // unsecured networked configuration.
  Participant(const Settings& settings, std::string_view name, Role role);

  dds_entity_t handle() const { return entity_.handle(); }
  int domain_id() const { return domain_id_; }
  const QosTimings& qos_timings() const { return timings_; }
  dds_guid_t guid() const;

 private:
  std::shared_ptr<const Entity> domain_;  // shared by the participants of one domain in this process
  Entity entity_;
  int domain_id_;
  QosTimings timings_;
};

struct SampleInfo {
  std::int64_t source_stamp_ns = 0;   // the writer's source timestamp (CLOCK_REALTIME)
  std::int64_t received_mono_ns = 0;  // CLOCK_MONOTONIC when take() returned it
  std::uint64_t writer = 0;           // the writer's publication handle (nonzero, unique per writer)
};

struct LivelinessState {
  std::int32_t alive_writers = 0;
  std::int32_t not_alive_writers = 0;
};

// A reader on one topic of the table, untyped: samples are `spec.layout->size` bytes. Tools use this
// directly.
class RawReader {
 public:
  // qos: the topic's profile by default (topic_qos(spec.id, participant.qos_timings())).
  RawReader(const Participant& participant, const TopicSpec& spec);
  RawReader(const Participant& participant, const TopicSpec& spec, const QosProfile& qos);
  ~RawReader();
  // Not movable: the data-available listener holds this object's address.
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  const TopicSpec& spec() const { return *spec_; }
  dds_entity_t handle() const { return reader_.handle(); }
  // A condition that is triggered while the reader holds unread samples: attach it to a WaitSet.
  dds_entity_t data_condition() const { return data_condition_.handle(); }

  // Copies the oldest unread sample into `sample` and removes it from the reader. Returns false when none is
  // left. Dispose/unregister notifications (no data) are skipped.
  bool take_raw(void* sample, SampleInfo* info = nullptr);

  std::uint32_t matched_writers() const;
  // Blocks until at least `count` writers matched, or the timeout passed (returns false).
  bool wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const;
  LivelinessState liveliness() const;
  // Whether the writer with this publication handle (SampleInfo::writer) is still matched: a writer whose
  // process died is unmatched once its participant's lease expires, whatever other writers live on.
  bool matches_writer(std::uint64_t publication_handle) const;
  std::uint64_t deadline_misses() const;  // total requested-deadline-missed count
  // Resets the reader's status flags (matched, liveliness, deadline; the counts stay readable). A WaitSet
  // that has the reader itself attached returns at once for as long as a flag is set: call this after each
  // wake-up.
  void clear_status_changes();

  // Runs `callback` on Cyclone's receive thread whenever data arrives (the lowest-latency path; keep it
  // short).
  void on_data_available(std::function<void(RawReader&)> callback);

 private:
  const TopicSpec* spec_;
  const Participant* participant_;
  Entity topic_;
  Entity reader_;
  Entity data_condition_;
  std::unique_ptr<std::function<void(RawReader&)>> callback_;
};

class RawWriter {
 public:
  RawWriter(const Participant& participant, const TopicSpec& spec);
  RawWriter(const Participant& participant, const TopicSpec& spec, const QosProfile& qos);

  const TopicSpec& spec() const { return *spec_; }
  dds_entity_t handle() const { return writer_.handle(); }

  void write_raw(const void* sample);
  std::uint32_t matched_readers() const;
  bool wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const;

 private:
  const TopicSpec* spec_;
  const Participant* participant_;
  Entity topic_;
  Entity writer_;
};

template <typename T>
class Reader : public RawReader {
 public:
  explicit Reader(const Participant& p) : RawReader(p, topic_spec(TopicOf<T>::id)) {}
  Reader(const Participant& p, const QosProfile& qos) : RawReader(p, topic_spec(TopicOf<T>::id), qos) {}
  bool take(T& sample, SampleInfo* info = nullptr) { return take_raw(&sample, info); }
};

template <typename T>
class Writer : public RawWriter {
 public:
  explicit Writer(const Participant& p) : RawWriter(p, topic_spec(TopicOf<T>::id)) {}
  Writer(const Participant& p, const QosProfile& qos) : RawWriter(p, topic_spec(TopicOf<T>::id), qos) {}
  void write(const T& sample) { write_raw(&sample); }
};

// Blocks a thread on several conditions at once. wake() (from any thread, not from a signal handler) ends a
// wait.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  // token: any non-zero value, handed back by wait() when `entity` triggers (0 is the wake-up guard's).
  void attach(dds_entity_t entity, dds_attach_t token);
  void detach(dds_entity_t entity);
  // Waits until an attached entity triggers, wake() is called, or the timeout passes. Returns the number of
  // triggered entities (0 on timeout or wake) and writes their tokens into `triggered` (as many as fit).
  std::size_t wait(std::chrono::nanoseconds timeout, std::span<dds_attach_t> triggered = {});
  void wake();

 private:
  Entity waitset_;
  Entity guard_;
};

// "0110f2a3:4e5b6c7d:..." for logs and `ildvs topic list`.
std::string to_string(const dds_guid_t& guid);

}  // namespace ildvs::dds
