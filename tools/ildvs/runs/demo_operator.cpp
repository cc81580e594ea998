#include "runs/demo_operator.hpp"

#include <unistd.h>

#include <stdexcept>

#include "dds/record_file.hpp"

namespace ildvs::tools {

DemoOperator::DemoOperator(const dds::Settings& settings, const std::string& record_path)
    : participant_(settings, "ildvs demo", dds::Role::operator_),
      commands_(participant_),
      // Deep history: the operator reads every status sample (transitions and acknowledgements included).
      status_(participant_, dds::with_history_depth(dds::status_qos(participant_.qos_timings()), 256)),
      // Deep enough to count every features sample between two takes (30 Hz, taken at least every 100 ms).
      features_(participant_, dds::with_history_depth(dds::features_qos(participant_.qos_timings()), 64)),
      waitset_(participant_),
      record_(record_path),
      record_path_(record_path) {
  if (!record_) throw std::runtime_error(record_path + ": cannot write the status recording");
  record_ << dds::record_header_line({&dds::topic_spec(dds::TopicId::status)}, ildvs::clock::realtime_ns())
          << '\n';
  waitset_.attach(status_.data_condition(), 1);
  waitset_.attach(features_.data_condition(), 2);
}

void DemoOperator::take_all() {
  msg::Status s{};
  dds::SampleInfo info;
  const auto& spec = dds::topic_spec(dds::TopicId::status);
  while (status_.take(s, &info)) {
    const std::int64_t t0 = history_.empty() ? info.received_mono_ns : history_.front().received_mono_ns;
    history_.push_back({s, info.received_mono_ns});
    record_ << dds::record_entry_line(info.received_mono_ns - t0, spec, info.source_stamp_ns, &s) << '\n';
  }
  record_.flush();
  msg::Features f{};
  while (features_.take(f)) {
    if (f.valid) last_valid_features_ = f;
    ++feature_counts_.seen;
    if (!f.valid) ++feature_counts_.invalid;
  }
}

void DemoOperator::pump(std::chrono::milliseconds timeout) {
  take_all();
  waitset_.wait(timeout);
  take_all();
}

void DemoOperator::mark() {
  take_all();
  checked_ = history_.size();
}

std::optional<msg::Status> DemoOperator::wait_status(const std::function<bool(const msg::Status&)>& pred,
                                                     std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    take_all();
    for (; checked_ < history_.size(); ++checked_) {
      if (pred(history_[checked_].status)) return history_[checked_++].status;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) return std::nullopt;
    waitset_.wait(std::min<std::chrono::nanoseconds>(end - now, std::chrono::milliseconds(100)));
  }
}

std::optional<msg::Features> DemoOperator::wait_valid_features(std::chrono::milliseconds timeout) {
  take_all();
  last_valid_features_.reset();
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    take_all();
    if (last_valid_features_) return last_valid_features_;
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) return std::nullopt;
    waitset_.wait(std::min<std::chrono::nanoseconds>(end - now, std::chrono::milliseconds(100)));
  }
}

std::optional<msg::Status> DemoOperator::command(const std::string& verb, std::chrono::milliseconds timeout,
                                                 const std::string& args) {
  mark();
  msg::Command c{};
  c.seq = ++seq_;
  c.stamp_ns = ildvs::clock::realtime_ns();
  c.request_id = (static_cast<std::uint64_t>(getpid()) << 20) + seq_;
  (void)msg::set_text(c.verb, verb);
  (void)msg::set_text(c.args, args);
  (void)msg::set_text(c.sender, "ildvs demo");
  commands_.write(c);
  const std::uint64_t id = c.request_id;
  return wait_status([id](const msg::Status& s) { return s.ack_request_id == id; }, timeout);
}

}  // namespace ildvs::tools
