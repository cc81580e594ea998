#include "control/feature_source.hpp"

#include "clock/clock.hpp"

namespace ildvs::control {

FeatureSourceArbiter::Admission FeatureSourceArbiter::admit(std::uint64_t writer,
                                                            std::int64_t now_ns) noexcept {
  if (source_ != 0 && writer == source_) {
    last_heard_ns_ = now_ns;
    return Admission::source;
  }
  // Any sample from the source, accepted by the screening or not, is a sign of life: only silence hands over.
  if (source_ != 0 && elapsed_ns(now_ns, last_heard_ns_) < takeover_ns_) return Admission::second_writer;
  if (source_ != 0) ++changes_;
  source_ = writer;
  last_heard_ns_ = now_ns;
  last_sequence_ = 0;
  return Admission::new_source;
}

}  // namespace ildvs::control
