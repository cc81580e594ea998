#include "verb_table.hpp"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "config/yaml_config.hpp"
#include "dds/error.hpp"

namespace ildvs::tools {
namespace {

void print_help(std::FILE* out, const char* usage, std::span<const Verb> verbs) {
  std::fprintf(out, "%s\nverbs:\n", usage);
  for (const auto& v : verbs)
    std::fprintf(out, "  %-8s %s\n", v.name, v.summary);
}

}  // namespace

int run_verb(const char* family, const char* usage, std::span<const Verb> verbs, int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_help(argc < 2 ? stderr : stdout, usage, verbs);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& v : verbs) {
    if (std::strcmp(argv[1], v.name) != 0) continue;
    try {
      return v.run(argc - 1, argv + 1);
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "ildvs %s %s: %s\n", family, v.name, e.what());
      return 2;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "ildvs %s %s: %s\n", family, v.name, e.what());
      return 2;
    } catch (const dds::Error& e) {
      std::fprintf(stderr, "ildvs %s %s: DDS error: %s\n", family, v.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "ildvs %s: unknown verb '%s'\n", family, argv[1]);
  print_help(stderr, usage, verbs);
  return 2;
}

}  // namespace ildvs::tools
