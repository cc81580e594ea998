// Everything an integration test of ildvs-controld needs: a temporary directory with a DDS settings file on a
// domain of the test's own and a controller config derived from the shipped config/controld.yaml (with
// per-test overrides), the real processes, and an operator on DDS that sends commands and reads status.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dds/entity.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_domain.hpp"

namespace ildvs::test {

using namespace std::chrono_literals;

class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    std::string pattern = (std::filesystem::temp_directory_path() / ("ildvs-" + name + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    if (!::testing::Test::HasFailure())
      std::filesystem::remove_all(path_);  // kept for post-mortem on failure
  }
  std::string file(const std::string& name) const { return (std::filesystem::path(path_) / name).string(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A controller config: the shipped file with some keys replaced ("features.timeout_s" → "0.1").
class ConfigFiles {
 public:
  ConfigFiles(const TempDir& dir, int domain) : dir_(dir) {
    YAML::Node dds = YAML::LoadFile(std::string(ILDVS_SOURCE_DIR) + "/config/dds.yaml");
    dds["domain_id"] = domain;
    dds["cyclone_config"] = std::string(ILDVS_SOURCE_DIR) + "/config/cyclonedds-loopback.xml";
    write(dir.file("dds.yaml"), dds);
    root_ = YAML::LoadFile(std::string(ILDVS_SOURCE_DIR) + "/config/controld.yaml");
    root_["dds"]["settings"] = dir.file("dds.yaml");
  }

  // Sets a value by dotted path; the value is parsed as YAML ("0.1", "[1, 2, 3]", "true").
  ConfigFiles& set(const std::string& dotted, const std::string& yaml_value) {
    YAML::Node n = node(dotted);
    n = YAML::Load(yaml_value);
    return *this;
  }
  ConfigFiles& erase(const std::string& dotted) {
    const auto dot = dotted.rfind('.');
    YAML::Node parent = dot == std::string::npos ? root_ : node(dotted.substr(0, dot));
    parent.remove(dotted.substr(dot == std::string::npos ? 0 : dot + 1));
    return *this;
  }
  // Writes the config and returns its path.
  std::string write(const std::string& name = "controld.yaml") const {
    const std::string path = dir_.file(name);
    write(path, root_);
    return path;
  }
  dds::Settings dds_settings() const { return dds::load_settings(dir_.file("dds.yaml")); }

 private:
  YAML::Node node(const std::string& dotted) {
    YAML::Node n = root_;
    std::size_t start = 0;
    for (;;) {
      const auto dot = dotted.find('.', start);
      const std::string key =
          dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      n.reset(n[key]);
      if (dot == std::string::npos) return n;
      start = dot + 1;
    }
  }
  static void write(const std::string& path, const YAML::Node& n) {
    std::ofstream out(path);
    out << n << "\n";
  }

  const TempDir& dir_;
  YAML::Node root_;
};

// The operator: commands out, status in, like `ildvs topic pub command` and `ildvs topic echo status`.
class Operator {
 public:
  explicit Operator(const dds::Settings& settings, std::string sender = "integration test")
      : sender_(std::move(sender)),
        participant_(settings, "integration-test-operator", dds::Role::operator_),
        commands_(participant_),
        status_(participant_, dds::with_history_depth(dds::status_qos(participant_.qos_timings()), 256)),
        waitset_(participant_) {
    waitset_.attach(status_.data_condition(), 1);
  }

  bool wait_connected(std::chrono::milliseconds timeout) {
    return commands_.wait_for_readers(1, timeout) && status_.wait_for_writers(1, timeout);
  }

  std::uint64_t send(const std::string& verb, const std::string& args = "") {
    msg::Command c{};
    c.seq = ++seq_;
    c.stamp_ns = ildvs::clock::realtime_ns();
    // Unique across the operators of a test: status carries the last acknowledgement, so two operators' equal
    // ids would each see the other's.
    static std::atomic<std::uint64_t> next_request{1000};
    c.request_id = ++next_request;
    (void)msg::set_text(c.verb, verb);
    (void)msg::set_text(c.args, args);
    (void)msg::set_text(c.sender, sender_);
    commands_.write(c);
    return c.request_id;
  }

  // The first status (received from now on, or already in history) matching `pred`.
  std::optional<msg::Status> wait_for(const std::function<bool(const msg::Status&)>& pred,
                                      std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (std::size_t i = checked_; i < history_.size(); ++i) {
      if (pred(history_[i])) return history_[i];
    }
    for (;;) {
      const std::size_t before = history_.size();
      drain();
      for (std::size_t i = before; i < history_.size(); ++i) {
        if (pred(history_[i])) return history_[i];
      }
      const auto now = std::chrono::steady_clock::now();
      if (now >= end) return std::nullopt;
      waitset_.wait(std::min<std::chrono::nanoseconds>(end - now, 50ms));
    }
  }

  // Sends a command and returns the status that acknowledges it.
  std::optional<msg::Status> command(const std::string& verb, const std::string& args = "",
                                     std::chrono::milliseconds timeout = 5s) {
    mark();  // later waits look at what follows the command
    const std::uint64_t id = send(verb, args);
    return wait_for([id](const msg::Status& s) { return s.ack_request_id == id; }, timeout);
  }

  std::optional<msg::Status> wait_state(std::uint8_t state, std::chrono::milliseconds timeout) {
    return wait_for([state](const msg::Status& s) { return s.state == state; }, timeout);
  }

  // Every status received so far (the tests look back at timing after the fact).
  const std::vector<msg::Status>& history() {
    drain();
    return history_;
  }
  // Later wait_for calls only look at statuses received after this point.
  void mark() {
    drain();
    checked_ = history_.size();
  }

 private:
  void drain() {
    msg::Status s{};
    while (status_.take(s))
      history_.push_back(s);
  }

  std::string sender_;  // Command_.sender: the controller takes commands from one sender at a time
  dds::Participant participant_;
  dds::Writer<msg::Command> commands_;
  dds::Reader<msg::Status> status_;
  dds::WaitSet waitset_;
  std::vector<msg::Status> history_;
  std::size_t checked_ = 0;
  std::uint64_t seq_ = 0;
};

inline std::vector<std::string> controld_argv(const std::string& config) {
  return {ILDVS_CONTROLD, "--config", config};
}
inline std::vector<std::string> perception_argv(const std::string& config,
                                                std::vector<std::string> extra = {}) {
  std::vector<std::string> a{ILDVS_SCRIPTED_PERCEPTION, "--config", config};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

}  // namespace ildvs::test
