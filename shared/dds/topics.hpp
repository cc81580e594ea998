// The three ildvs topics: ROS 2 names, wire types and QoS, in one table (docs/design.md §4.1).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "dds/layout.hpp"
#include "dds/msgs.hpp"
#include "dds/qos.hpp"

namespace ildvs::dds {

enum class TopicId : std::uint8_t { features, command, status };

struct TopicSpec {
  TopicId id;
  std::string_view short_name;  // "features": what operators type
  std::string_view dds_name;    // "rt/ildvs/features": ROS 2 topic /ildvs/features
  std::string_view type_name;   // "ildvs_msgs::msg::dds_::Features_"
  const dds_topic_descriptor_t* descriptor;
  const StructLayout* layout;
};

std::span<const TopicSpec> all_topics();
const TopicSpec& topic_spec(TopicId id);
// Accepts the short name ("features"), the ROS 2 name ("/ildvs/features") or the DDS name
// ("rt/ildvs/features").
const TopicSpec* find_topic(std::string_view name);
// "features, command, status", for error messages.
std::string topic_names();

QosProfile topic_qos(TopicId id, const QosTimings& timings);

template <typename T>
struct TopicOf;
template <>
struct TopicOf<msg::Features> {
  static constexpr TopicId id = TopicId::features;
};
template <>
struct TopicOf<msg::Command> {
  static constexpr TopicId id = TopicId::command;
};
template <>
struct TopicOf<msg::Status> {
  static constexpr TopicId id = TopicId::status;
};

}  // namespace ildvs::dds
