// JSON Lines recordings (`ildvs topic record` / `replay`), and through them every wire sample's JSON decoder.
#include "dds/record_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)ildvs::dds::parse_recording(std::string(reinterpret_cast<const char*>(data), size), "fuzz.jsonl");
  } catch (const ildvs::dds::RecordError&) {
  }
  return 0;
}
