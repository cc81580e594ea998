#include "dds/entity.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <map>
#include <mutex>
#include <stdexcept>

#include "dds/security_mode.hpp"

namespace ildvs::dds {
namespace {

constexpr uint32_t kReaderStatuses =
    DDS_SUBSCRIPTION_MATCHED_STATUS | DDS_LIVELINESS_CHANGED_STATUS | DDS_REQUESTED_DEADLINE_MISSED_STATUS;
constexpr uint32_t kWriterStatuses = DDS_PUBLICATION_MATCHED_STATUS;

// A domain may be created once per process; participants of the same domain share it and the last one deletes
// it.
std::shared_ptr<const Entity> acquire_domain(const Settings& settings) {
  static std::mutex mutex;
  static std::map<int, std::weak_ptr<const Entity>> domains;
  std::lock_guard lock(mutex);
  if (auto existing = domains[settings.domain_id].lock()) return existing;
  std::string config;
  if (!settings.cyclone_config.empty()) config = "file://" + settings.cyclone_config;
  const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(settings.domain_id),
                                           config.empty() ? nullptr : config.c_str());
  if (d == DDS_RETCODE_PRECONDITION_NOT_MET) {
    // Created by someone else in this process (outside this layer): use it as it is.
    auto shared = std::make_shared<const Entity>();
    domains[settings.domain_id] = shared;
    return shared;
  }
  check(d, "dds_create_domain",
        "domain " + std::to_string(settings.domain_id) + ", config '" + settings.cyclone_config + "'");
  auto shared = std::make_shared<const Entity>(d);
  domains[settings.domain_id] = shared;
  return shared;
}

// One of an entity's communication statuses, read with Cyclone's getter `get` (`call` names it in errors).
template <typename Status>
Status read_status(dds_return_t (*get)(dds_entity_t, Status*), dds_entity_t entity, std::string_view call,
                   std::string_view topic) {
  Status st{};
  check(get(entity, &st), call, topic);
  return st;
}

template <typename Predicate>
bool wait_for_status(const Participant& participant, dds_entity_t entity, uint32_t status_mask,
                     std::chrono::nanoseconds timeout, Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (done()) return true;
  Entity ws(check(dds_create_waitset(participant.handle()), "dds_create_waitset"));
  check(dds_waitset_attach(ws.handle(), entity, 0), "dds_waitset_attach");
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0)) return done();
    check(dds_waitset_wait(ws.handle(), nullptr, 0,
                           std::chrono::duration_cast<std::chrono::nanoseconds>(left).count()),
          "dds_waitset_wait");
    // Clear the entity's status flags so the waitset blocks again until the next change (counts stay
    // readable).
    uint32_t ignored = 0;
    check(dds_take_status(entity, &ignored, status_mask), "dds_take_status");
    if (done()) return true;
  }
}

}  // namespace

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = other.release();
  }
  return *this;
}

void Entity::reset() {
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

dds_entity_t Entity::release() {
  const dds_entity_t h = handle_;
  handle_ = 0;
  return h;
}

Participant::Participant(const Settings& settings, std::string_view name, Role role)
    : domain_(acquire_domain(settings)), domain_id_(settings.domain_id), timings_(settings.qos) {
  // After the domain (whose error names a missing XML), before the participant: a domain sends nothing.
  announce_security_mode(settings, role);
  QosPtr qos(dds_create_qos());
  dds_qset_entity_name(qos.get(), std::string(name).c_str());
  if (settings.security.enabled) {
    const SecurityFiles files{settings.security.dir};
    require_role_files(files, role);
    for (const auto& [key, value] : security_properties(installed_security_plugins(), files, role))
      dds_qset_prop(qos.get(), key.c_str(), value.c_str());
  }
  entity_ = Entity(check(dds_create_participant(static_cast<dds_domainid_t>(domain_id_), qos.get(), nullptr),
                         "dds_create_participant", std::string(name)));
}

dds_guid_t Participant::guid() const {
  dds_guid_t g{};
  check(dds_get_guid(entity_.handle(), &g), "dds_get_guid");
  return g;
}

namespace {

// Topics carry the topic's own profile whatever the endpoint asks for: a participant may create a topic more
// than once, and Cyclone refuses a second creation with different QoS.
Entity create_topic(const Participant& p, const TopicSpec& spec) {
  QosPtr q = make_qos(topic_qos(spec.id, p.qos_timings()));
  return Entity(check(
      dds_create_topic(p.handle(), spec.descriptor, std::string(spec.dds_name).c_str(), q.get(), nullptr),
      "dds_create_topic", spec.dds_name));
}

// A reader or a writer (Cyclone's `create`, named `call` in errors) on `topic` with `qos`, its status mask
// set to `statuses`.
using CreateEndpoint = dds_entity_t (*)(dds_entity_t, dds_entity_t, const dds_qos_t*, const dds_listener_t*);
Entity create_endpoint(CreateEndpoint create, std::string_view call, const Participant& p,
                       const Entity& topic, const TopicSpec& spec, const QosProfile& qos, uint32_t statuses) {
  QosPtr q = make_qos(qos);
  Entity e(check(create(p.handle(), topic.handle(), q.get(), nullptr), call, spec.dds_name));
  check(dds_set_status_mask(e.handle(), statuses), "dds_set_status_mask", spec.dds_name);
  return e;
}

}  // namespace

RawReader::RawReader(const Participant& participant, const TopicSpec& spec)
    : RawReader(participant, spec, topic_qos(spec.id, participant.qos_timings())) {}

RawReader::RawReader(const Participant& participant, const TopicSpec& spec, const QosProfile& qos)
    : spec_(&spec), participant_(&participant), topic_(create_topic(participant, spec)) {
  reader_ = create_endpoint(dds_create_reader, "dds_create_reader", participant, topic_, spec, qos,
                            kReaderStatuses);
  data_condition_ = Entity(check(dds_create_readcondition(reader_.handle(), DDS_ANY_STATE),
                                 "dds_create_readcondition", spec.dds_name));
}

RawReader::~RawReader() {
  // Delete the reader before the callback it may be running: dds_delete waits for listeners to return.
  data_condition_.reset();
  reader_.reset();
}

bool RawReader::take_raw(void* sample, SampleInfo* info) {
  for (;;) {
    void* buffers[1] = {sample};
    dds_sample_info_t si;
    const dds_return_t n = check(dds_take(reader_.handle(), buffers, &si, 1, 1), "dds_take", spec_->dds_name);
    if (n == 0) return false;
    if (!si.valid_data) continue;
    if (info) {
      info->source_stamp_ns = si.source_timestamp;
      info->received_mono_ns = clock::monotonic_ns();
      info->writer = si.publication_handle;
    }
    return true;
  }
}

std::uint32_t RawReader::matched_writers() const {
  return read_status(dds_get_subscription_matched_status, reader_.handle(),
                     "dds_get_subscription_matched_status", spec_->dds_name)
      .current_count;
}

bool RawReader::wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
  return wait_for_status(*participant_, reader_.handle(), kReaderStatuses, timeout,
                         [&] { return matched_writers() >= count; });
}

LivelinessState RawReader::liveliness() const {
  const auto st = read_status(dds_get_liveliness_changed_status, reader_.handle(),
                              "dds_get_liveliness_changed_status", spec_->dds_name);
  return {static_cast<std::int32_t>(st.alive_count), static_cast<std::int32_t>(st.not_alive_count)};
}

bool RawReader::matches_writer(std::uint64_t publication_handle) const {
  std::array<dds_instance_handle_t, 32> handles{};
  const dds_return_t n = check(dds_get_matched_publications(reader_.handle(), handles.data(), handles.size()),
                               "dds_get_matched_publications", spec_->dds_name);
  const auto seen = std::min(static_cast<std::size_t>(n), handles.size());
  // More writers than the array holds: the unseen ones may include it, so it counts as matched.
  return static_cast<std::size_t>(n) > handles.size() ||
         std::find(handles.begin(), handles.begin() + static_cast<std::ptrdiff_t>(seen),
                   publication_handle) != handles.begin() + static_cast<std::ptrdiff_t>(seen);
}

std::uint64_t RawReader::deadline_misses() const {
  return read_status(dds_get_requested_deadline_missed_status, reader_.handle(),
                     "dds_get_requested_deadline_missed_status", spec_->dds_name)
      .total_count;
}

void RawReader::clear_status_changes() {
  uint32_t ignored = 0;
  check(dds_take_status(reader_.handle(), &ignored, kReaderStatuses), "dds_take_status", spec_->dds_name);
}

void RawReader::on_data_available(std::function<void(RawReader&)> callback) {
  // Detach the old listener first: dds_set_listener waits for a running callback to return, so the function
  // object is never replaced under a running callback.
  check(dds_set_listener(reader_.handle(), nullptr), "dds_set_listener", spec_->dds_name);
  callback_.reset();
  if (!callback) return;
  callback_ = std::make_unique<std::function<void(RawReader&)>>(std::move(callback));
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, [](dds_entity_t, void* arg) {
    auto* self = static_cast<RawReader*>(arg);
    (*self->callback_)(*self);
  });
  const dds_return_t rc = dds_set_listener(reader_.handle(), listener);
  dds_delete_listener(listener);
  check(rc, "dds_set_listener", spec_->dds_name);
}

RawWriter::RawWriter(const Participant& participant, const TopicSpec& spec)
    : RawWriter(participant, spec, topic_qos(spec.id, participant.qos_timings())) {}

RawWriter::RawWriter(const Participant& participant, const TopicSpec& spec, const QosProfile& qos)
    : spec_(&spec), participant_(&participant), topic_(create_topic(participant, spec)) {
  writer_ = create_endpoint(dds_create_writer, "dds_create_writer", participant, topic_, spec, qos,
                            kWriterStatuses);
}

void RawWriter::write_raw(const void* sample) {
  check(dds_write(writer_.handle(), sample), "dds_write", spec_->dds_name);
}

std::uint32_t RawWriter::matched_readers() const {
  return read_status(dds_get_publication_matched_status, writer_.handle(),
                     "dds_get_publication_matched_status", spec_->dds_name)
      .current_count;
}

bool RawWriter::wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
  return wait_for_status(*participant_, writer_.handle(), kWriterStatuses, timeout,
                         [&] { return matched_readers() >= count; });
}

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check(dds_create_waitset(participant.handle()), "dds_create_waitset")),
      guard_(check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {
  check(dds_waitset_attach(waitset_.handle(), guard_.handle(), 0), "dds_waitset_attach", "guard condition");
}

void WaitSet::attach(dds_entity_t entity, dds_attach_t token) {
  if (token == 0) throw std::invalid_argument("WaitSet::attach: token 0 is reserved for wake()");
  check(dds_waitset_attach(waitset_.handle(), entity, token), "dds_waitset_attach");
}

void WaitSet::detach(dds_entity_t entity) {
  check(dds_waitset_detach(waitset_.handle(), entity), "dds_waitset_detach");
}

std::size_t WaitSet::wait(std::chrono::nanoseconds timeout, std::span<dds_attach_t> triggered) {
  dds_attach_t tokens[16];
  const dds_return_t n =
      check(dds_waitset_wait(waitset_.handle(), tokens, 16, timeout.count()), "dds_waitset_wait");
  std::size_t count = 0;
  for (dds_return_t i = 0; i < n && i < 16; ++i) {
    if (tokens[i] == 0) {  // the guard condition
      bool was_set = false;
      dds_take_guardcondition(guard_.handle(), &was_set);
      continue;
    }
    if (count < triggered.size()) triggered[count] = tokens[i];
    ++count;
  }
  return count;
}

void WaitSet::wake() {
  check(dds_set_guardcondition(guard_.handle(), true), "dds_set_guardcondition");
}

std::string to_string(const dds_guid_t& guid) {
  char buf[40];
  const auto* v = guid.v;
  std::snprintf(buf, sizeof buf, "%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x", v[0],
                v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14],
                v[15]);
  return buf;
}

}  // namespace ildvs::dds
