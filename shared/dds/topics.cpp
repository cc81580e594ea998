#include "dds/topics.hpp"

#include <array>

namespace ildvs::dds {

std::span<const TopicSpec> all_topics() {
  static const std::array table{
      TopicSpec{TopicId::features, "features", "rt/ildvs/features", "ildvs_msgs::msg::dds_::Features_",
                &ildvs_msgs_msg_dds__Features__desc, &features_layout()},
      TopicSpec{TopicId::command, "command", "rt/ildvs/command", "ildvs_msgs::msg::dds_::Command_",
                &ildvs_msgs_msg_dds__Command__desc, &command_layout()},
      TopicSpec{TopicId::status, "status", "rt/ildvs/status", "ildvs_msgs::msg::dds_::Status_",
                &ildvs_msgs_msg_dds__Status__desc, &status_layout()},
  };
  return table;
}

const TopicSpec& topic_spec(TopicId id) {
  return all_topics()[static_cast<std::size_t>(id)];
}

const TopicSpec* find_topic(std::string_view name) {
  for (const auto& t : all_topics()) {
    const std::string_view ros_name = t.dds_name.substr(2);  // "/ildvs/features"
    if (name == t.short_name || name == t.dds_name || name == ros_name) return &t;
  }
  return nullptr;
}

std::string topic_names() {
  std::string s;
  for (const auto& t : all_topics())
    s += (s.empty() ? "" : ", ") + std::string(t.short_name);
  return s;
}

QosProfile topic_qos(TopicId id, const QosTimings& timings) {
  switch (id) {
    case TopicId::features:
      return features_qos(timings);
    case TopicId::command:
      return command_qos();
    case TopicId::status:
      return status_qos(timings);
  }
  return {};
}

}  // namespace ildvs::dds
