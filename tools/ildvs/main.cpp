// ildvs: the operator's command-line tool. Dispatches to the subcommands listed in subcommands.cpp.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string_view>

#include "subcommands.hpp"

namespace {

void print_help(std::FILE* out) {
  std::fprintf(out,
               "usage: ildvs <command> [options]   (ildvs <command> --help for its options)\n\n"
               "Imitation-learning-based direct visual servoing: operator tools.\n\ncommands:\n");
  for (const auto& c : ildvs::tools::subcommands()) {
    std::fprintf(out, "  %-10.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_help(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string_view name = argv[1];
  for (const auto& c : ildvs::tools::subcommands()) {
    if (c.name == name) {
      try {
        return c.run(argc - 1, argv + 1);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ildvs %s: error: %s\n", argv[1], e.what());
        return 1;
      }
    }
  }
  std::fprintf(stderr, "ildvs: unknown command '%s'\n", argv[1]);
  print_help(stderr);
  return 2;
}
