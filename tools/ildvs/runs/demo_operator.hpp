// `ildvs demo`'s seat at the operator console: commands out on rt/ildvs/command, rt/ildvs/status and
// rt/ildvs/features in, every status sample kept and written to a recording in the `ildvs topic record`
// format (dds/record_file.hpp, so `ildvs topic replay` and `echo`-style tools read it). Every wait is on a
// DDS waitset with a timeout.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dds/entity.hpp"
#include "dds/settings.hpp"

namespace ildvs::tools {

struct ReceivedStatus {
  msg::Status status;
  std::int64_t received_mono_ns = 0;
};

class DemoOperator {
 public:
  // Throws std::runtime_error when DDS cannot be set up or the recording cannot be written.
  DemoOperator(const dds::Settings& settings, const std::string& record_path);

  // The first status sample matching `pred` among those received after the last mark(); nullopt on timeout.
  std::optional<msg::Status> wait_status(const std::function<bool(const msg::Status&)>& pred,
                                         std::chrono::milliseconds timeout);
  // A valid features sample (the target in view) received from now on; nullopt on timeout.
  std::optional<msg::Features> wait_valid_features(std::chrono::milliseconds timeout);
  // Sends a command (verb and its whitespace-separated arguments) and returns the status that acknowledges
  // it.
  std::optional<msg::Status> command(const std::string& verb, std::chrono::milliseconds timeout,
                                     const std::string& args = "");
  // Later waits look only at status received after this point.
  void mark();
  // Receives whatever arrived, waiting at most `timeout` for something.
  void pump(std::chrono::milliseconds timeout);

  const std::vector<ReceivedStatus>& history() const { return history_; }

  // Features samples seen since the last reset_feature_counts(), and how many had no measurement.
  struct FeatureCounts {
    std::uint64_t seen = 0;
    std::uint64_t invalid = 0;
  };
  const FeatureCounts& feature_counts() const { return feature_counts_; }
  void reset_feature_counts() {
    take_all();
    feature_counts_ = {};
  }

 private:
  void take_all();

  dds::Participant participant_;
  dds::Writer<msg::Command> commands_;
  dds::Reader<msg::Status> status_;
  dds::Reader<msg::Features> features_;
  dds::WaitSet waitset_;
  std::ofstream record_;
  std::string record_path_;
  std::vector<ReceivedStatus> history_;
  std::size_t checked_ = 0;
  std::optional<msg::Features> last_valid_features_;
  FeatureCounts feature_counts_;
  std::uint64_t seq_ = 0;
};

}  // namespace ildvs::tools
