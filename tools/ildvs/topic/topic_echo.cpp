// `ildvs topic echo TOPIC`: prints every sample, as YAML-like blocks separated by "---" (like `ros2 topic
// echo`) or, with --json, as one JSON object per line that decodes back to the exact sample
// (sample_json.hpp).
#include <cstdio>
#include <vector>

#include "dds/entity.hpp"
#include "dds/sample_json.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools::topic {
namespace {

using Json = nlohmann::ordered_json;

std::string scalar_text(const Json& v) {
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void append_yaml(const Json& object, const std::string& indent, std::string& out) {
  for (const auto& [key, value] : object.items()) {
    if (value.is_object()) {
      out += indent + key + ":\n";
      append_yaml(value, indent + "  ", out);
    } else if (value.is_array()) {
      out += indent + key + ": [";
      for (std::size_t i = 0; i < value.size(); ++i)
        out += (i ? ", " : "") + scalar_text(value[i]);
      out += "]\n";
    } else {
      out += indent + key + ": " + scalar_text(value) + "\n";
    }
  }
}

}  // namespace

int echo_main(int argc, char** argv) {
  cli::ArgParser args("ildvs topic echo", "Print the samples of a topic as they arrive.");
  std::string topic_name;
  bool json = false;
  ReadOptions read;
  args.positional("TOPIC", topic_name, "features, command or status (or rt/ildvs/<name>)")
      .flag("--json", json, "one JSON object per line (exact: decodes back to the same sample)");
  add_read_options(args, read);
  if (auto rc = args.parse(argc, argv)) return *rc;
  const dds::TopicSpec* spec = lookup_topic("ildvs topic echo", topic_name);
  if (!spec) return 2;

  TopicReaders in(read, "echo", {spec}, 256);
  const std::uint64_t count = read.count;
  std::vector<unsigned char> sample(spec->layout->size);
  std::uint64_t printed = 0;
  while ((count == 0 || printed < count) && in.running()) {
    in.wait();
    while ((count == 0 || printed < count) && in.reader(0).take_raw(sample.data())) {
      if (json) {
        print_line(dds::sample_to_json_line(*spec->layout, sample.data()));
      } else {
        std::string block;
        append_yaml(dds::sample_to_json(*spec->layout, sample.data()), "", block);
        print_line(block + "---");
      }
      ++printed;
    }
  }
  return 0;
}

}  // namespace ildvs::tools::topic
