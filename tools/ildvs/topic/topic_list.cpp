// `ildvs topic list`: what DDS discovery sees on the domain: participants (name, host, process), topics with
// their types, and every writer and reader with its QoS, read from the built-in topics DCPSParticipant,
// DCPSPublication and DCPSSubscription (so it shows remote processes exactly as they announced themselves).
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "dds/entity.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools::topic {
namespace {

using Json = nlohmann::ordered_json;

struct ParticipantInfo {
  std::string name, host, process, pid;
};
struct EndpointInfo {
  std::string guid, participant_guid, topic, type;
  dds::QosProfile qos;
  bool writer;
};

std::string prop(const dds_qos_t* qos, const char* key) {
  char* value = nullptr;
  if (!qos || !dds_qget_prop(qos, key, &value) || !value) return "";
  std::string s = value;
  dds_free(value);
  return s;
}

// Takes every sample of a built-in topic through loans (built-in samples own pointers). `each(sample,
// alive)`: alive is false when the participant or endpoint has left (only the key fields are then valid).
template <typename Sample, typename F>
void read_builtin(dds_entity_t reader, F&& each) {
  constexpr int kBatch = 64;
  for (;;) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n =
        dds::check(dds_take(reader, samples, infos, kBatch, kBatch), "dds_take", "built-in topic");
    for (dds_return_t i = 0; i < n; ++i) {
      each(*static_cast<Sample*>(samples[i]),
           infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE);
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n < kBatch) return;
  }
}

Json qos_json(const dds::QosProfile& q) {
  Json j;
  j["reliability"] = dds::to_string(q.reliability);
  j["durability"] = dds::to_string(q.durability);
  j["history"] = dds::to_string(q.history);
  j["depth"] = q.depth;
  j["deadline_ns"] = q.deadline_ns;
  j["liveliness"] = dds::to_string(q.liveliness);
  j["lease_ns"] = q.lease_ns;
  j["xcdr1"] = q.xcdr1;
  return j;
}

}  // namespace

int list_main(int argc, char** argv) {
  cli::ArgParser args("ildvs topic list",
                      "List participants, topics, types and QoS on the domain, from DDS built-in discovery.");
  double duration = 1.0;
  bool json = false;
  DdsOptions dds_options;
  args.option("--duration", duration, "seconds to listen to discovery before printing")
      .flag("--json", json, "print one JSON object");
  add_dds_options(args, dds_options);
  add_identity_option(args, dds_options, dds::Role::observer);
  if (auto rc = args.parse(argc, argv)) return *rc;
  if (!(duration > 0)) throw std::invalid_argument("--duration must be > 0");

  install_stop_handlers();
  dds::Participant participant(load_settings(dds_options), participant_name("list"), identity(dds_options));
  const std::string own = dds::to_string(participant.guid());
  dds::Entity participants(
      dds::check(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                 "dds_create_reader", "DCPSParticipant"));
  dds::Entity publications(
      dds::check(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                 "dds_create_reader", "DCPSPublication"));
  dds::Entity subscriptions(dds::check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "dds_create_reader", "DCPSSubscription"));
  // Discovery is asynchronous: listen for the requested time, collecting what arrives (and what leaves).
  std::map<std::string, ParticipantInfo> parts;
  std::map<std::string, EndpointInfo> endpoints;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
  dds::WaitSet ws(participant);
  dds::Entity c1(dds_create_readcondition(participants.handle(), DDS_ANY_STATE));
  dds::Entity c2(dds_create_readcondition(publications.handle(), DDS_ANY_STATE));
  dds::Entity c3(dds_create_readcondition(subscriptions.handle(), DDS_ANY_STATE));
  ws.attach(c1.handle(), 1);
  ws.attach(c2.handle(), 2);
  ws.attach(c3.handle(), 3);
  while (!stop_requested()) {
    read_builtin<dds_builtintopic_participant_t>(participants.handle(), [&](const auto& p, bool alive) {
      const std::string guid = dds::to_string(p.key);
      if (guid == own) return;
      if (!alive) {
        parts.erase(guid);
        return;
      }
      char* name = nullptr;
      ParticipantInfo info;
      if (dds_qget_entity_name(p.qos, &name) && name) {
        info.name = name;
        dds_free(name);
      }
      info.host = prop(p.qos, "__Hostname");
      info.process = prop(p.qos, "__ProcessName");
      info.pid = prop(p.qos, "__Pid");
      parts[guid] = info;
    });
    for (const auto* reader : {&publications, &subscriptions}) {
      const bool writer = reader == &publications;
      read_builtin<dds_builtintopic_endpoint_t>(reader->handle(), [&](const auto& e, bool alive) {
        if (!alive) {
          endpoints.erase(dds::to_string(e.key));
          return;
        }
        endpoints[dds::to_string(e.key)] = {
            dds::to_string(e.key), dds::to_string(e.participant_key), e.topic_name,
            e.type_name,           dds::profile_from(e.qos),          writer};
      });
    }
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0)) break;
    ws.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(left));
  }

  std::map<std::string, std::vector<const EndpointInfo*>> by_topic;
  for (const auto& [guid, e] : endpoints) {
    if (e.participant_guid != own) by_topic[e.topic].push_back(&e);
  }
  auto participant_label = [&](const std::string& guid) {
    const auto it = parts.find(guid);
    return it == parts.end() ? std::string("?") : it->second.name;
  };
  if (json) {
    Json out;
    out["domain_id"] = participant.domain_id();
    out["participants"] = Json::array();
    for (const auto& [guid, p] : parts) {
      out["participants"].push_back(
          {{"guid", guid}, {"name", p.name}, {"host", p.host}, {"process", p.process}, {"pid", p.pid}});
    }
    out["topics"] = Json::array();
    for (const auto& [topic, list] : by_topic) {
      Json t{{"name", topic},
             {"type", list.front()->type},
             {"writers", Json::array()},
             {"readers", Json::array()}};
      for (const auto* e : list) {
        t[e->writer ? "writers" : "readers"].push_back(
            {{"guid", e->guid},
             {"participant", e->participant_guid},
             {"participant_name", participant_label(e->participant_guid)},
             {"qos", qos_json(e->qos)},
             {"describe", dds::describe(e->qos)}});
      }
      out["topics"].push_back(t);
    }
    print_line(out.dump(-1, ' ', false, Json::error_handler_t::replace));
    return 0;
  }
  std::printf("domain %d: %zu participant(s) besides this one\n", participant.domain_id(), parts.size());
  for (const auto& [guid, p] : parts) {
    std::printf("  %s  \"%s\"  host %s  process %s  pid %s\n", guid.c_str(), p.name.c_str(), p.host.c_str(),
                p.process.c_str(), p.pid.c_str());
  }
  std::printf("%zu topic(s)\n", by_topic.size());
  for (const auto& [topic, list] : by_topic) {
    std::printf("  %s  [%s]\n", topic.c_str(), list.front()->type.c_str());
    for (const auto* e : list) {
      std::printf("    %s  \"%s\"  %s\n", e->writer ? "writer" : "reader",
                  participant_label(e->participant_guid).c_str(), dds::describe(e->qos).c_str());
    }
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace ildvs::tools::topic
