// The demonstration CSV reader: any text gives demonstrations or a DemoFormatError naming line and column.
#include <sstream>

#include "fuzz_input.hpp"
#include "node_train/demo_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)ildvs::node_train::parse_demo_csv(in, "fuzz.csv");
  } catch (const ildvs::node_train::DemoFormatError&) {
  }
  return 0;
}
