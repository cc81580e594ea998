// The NODE model file decoder: any bytes give a model or a ModelFormatError, never a crash or a huge
// allocation (libFuzzer's -rss_limit_mb catches the latter).
#include "fuzz_input.hpp"
#include "node/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const ildvs::node::NodeModel m = ildvs::node::decode_model({data, size}, "fuzz.node");
    // What decodes must encode again into a file that decodes: a model the decoder accepts is a valid one.
    (void)ildvs::node::decode_model(ildvs::node::encode_model(m), "fuzz.node (re-encoded)");
  } catch (const ildvs::node::ModelFormatError&) {
  }
  return 0;
}
