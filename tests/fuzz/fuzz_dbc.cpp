// The DBC reader: any text gives a database or a DbcError naming the line.
#include "bus/dbc.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)ildvs::bus::dbc::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.dbc");
  } catch (const ildvs::bus::dbc::DbcError&) {
  }
  return 0;
}
