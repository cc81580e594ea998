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
  if (source_ != 0 && clock::elapsed_ns(now_ns, last_heard_ns_) < takeover_ns_)
    return Admission::second_writer;
  if (source_ != 0) ++changes_;
  source_ = writer;
  last_heard_ns_ = now_ns;
  last_accepted_ns_ = now_ns;
  last_sequence_ = 0;
  return Admission::new_source;
}

bool FeatureSourceArbiter::rebase_if_stuck(std::int64_t now_ns) noexcept {
  if (source_ == 0 || last_sequence_ == 0 || clock::elapsed_ns(now_ns, last_accepted_ns_) < takeover_ns_)
    return false;
  last_sequence_ = 0;
  ++rebases_;
  return true;
}

SourcedVerdict screen_from_source(FeatureSourceArbiter& arbiter, const FeatureSample& sample,
                                  std::uint64_t writer, std::int64_t now_ns,
                                  const FeatureLimits& limits) noexcept {
  SourcedVerdict r;
  const auto admission = arbiter.admit(writer, now_ns);
  if (admission == FeatureSourceArbiter::Admission::second_writer) {
    r.verdict = Verdict::second_writer;
    return r;
  }
  r.new_source = admission == FeatureSourceArbiter::Admission::new_source;
  r.verdict = screen_features(sample, now_ns, arbiter.source_last_sequence(), limits);
  if (r.verdict == Verdict::sequence_regressed && arbiter.rebase_if_stuck(now_ns)) {
    r.rebased = true;
    r.verdict = screen_features(sample, now_ns, 0, limits);
  }
  if (hands_over(r.verdict)) arbiter.accepted(sample.seq, now_ns);
  return r;
}

}  // namespace ildvs::control
