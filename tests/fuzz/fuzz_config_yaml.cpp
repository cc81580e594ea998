// Every YAML schema: the first byte picks one, the rest is the file. Any text gives a configuration or a
// ConfigError naming file, line and key (a referenced model file that is not one is its own
// ModelFormatError).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bus/bus_config.hpp"
#include "config/yaml_config.hpp"
#include "controld_config.hpp"
#include "dds/settings.hpp"
#include "fuzz_input.hpp"
#include "node/model.hpp"
#include "perception_config.hpp"
#include "sim/scene_file.hpp"

namespace {

// The path-based loaders read a real file: one per process, rewritten for every input.
const std::string& scratch_file() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("ildvs-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return (dir / "config.yaml").string();
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ildvs::fuzz::Input in(data, size);
  const auto schema = in.take<std::uint8_t>() % 5;
  const std::string text = in.rest();
  try {
    switch (schema) {
      case 0:
        (void)ildvs::perception::parse_perception_config(text, "fuzz.yaml", "/nonexistent");
        break;
      case 1: {
        const auto root = ildvs::config::Node::parse(text, "fuzz.yaml");
        (void)ildvs::bus::parse_bus_config(root.child("bus"), 1000.0);
        break;
      }
      default: {
        std::ofstream(scratch_file(), std::ios::trunc) << text;
        if (schema == 2) (void)ildvs::controld::load_config(scratch_file());
        if (schema == 3) (void)ildvs::dds::load_settings(scratch_file());
        if (schema == 4) (void)ildvs::sim::load_sim_world(scratch_file());
      }
    }
  } catch (const ildvs::config::ConfigError&) {
  } catch (const ildvs::node::ModelFormatError&) {
  }
  return 0;
}
