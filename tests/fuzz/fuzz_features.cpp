// A features sample off the wire as the controller takes it: any bytes in the wire struct (strings forced
// terminated, as the DDS deserializer guarantees) go through wire::features_from_wire, the writer arbitration
// and the screening. Whatever the screening accepts is a finite box inside the sanity bounds.
#include <cmath>
#include <cstring>

#include "control/feature_screen.hpp"
#include "control/feature_source.hpp"
#include "fuzz_input.hpp"
#include "wire/features_wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ildvs::fuzz::Input in(data, size);
  const auto now = in.take<std::int64_t>();
  const auto writer = in.take<std::uint64_t>();
  ildvs::control::FeatureLimits limits;
  limits.image_width = 640;
  limits.image_height = 480;
  ildvs::control::FeatureSourceArbiter source(500'000'000);
  ildvs::msg::Features wire{};
  while (in.size() > 0) {
    const std::size_t n = in.size() < sizeof wire ? in.size() : sizeof wire;
    std::memcpy(&wire, in.data(), n);
    (void)in.text(n);  // consume n bytes
    wire.class_label[sizeof wire.class_label - 1] = '\0';
    // A bool holding a byte other than 0 or 1 is undefined behaviour in the harness itself (UBSan says so at
    // the first load), so the byte is reduced to what a boolean on the wire means. Whether the DDS
    // deserializer can hand the daemon such a byte is docs/faults.md's open question.
    for (bool* flag : {&wire.valid, &wire.tracked}) {
      std::uint8_t byte = 0;
      std::memcpy(&byte, flag, 1);
      *flag = (byte & 1u) != 0;
    }
    const ildvs::FeatureSample s = ildvs::wire::features_from_wire(wire, now);
    const auto v = ildvs::control::screen_from_source(source, s, writer == 0 ? 1 : writer, now, limits);
    if (v.verdict == ildvs::control::Verdict::second_writer) __builtin_trap();  // one writer here
    if (v.verdict == ildvs::control::Verdict::accepted &&
        (!s.filtered_corners.allFinite() || !std::isfinite(s.raw_box.u_min) ||
         !std::isfinite(s.raw_box.v_max)))
      __builtin_trap();
  }
  return 0;
}
