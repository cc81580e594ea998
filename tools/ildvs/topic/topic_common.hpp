// What every `ildvs topic` subcommand shares: the DDS options (common/dds_options.hpp), topic-name lookup
// with a helpful error, and SIGINT/SIGTERM handling for the long-running ones (echo, hz, record, replay).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "common/dds_options.hpp"
#include "dds/entity.hpp"
#include "dds/settings.hpp"
#include "dds/topics.hpp"

namespace ildvs::tools::topic {

// nullptr after printing "<program>: unknown topic 'x' (expected features, command, status)" to stderr.
const dds::TopicSpec* lookup_topic(const std::string& program, const std::string& name);

// Installs SIGINT/SIGTERM handlers that only set a flag; the loops poll stop_requested().
void install_stop_handlers();
bool stop_requested();

// stdout is a pipe for tests and tools like jq: write whole lines and flush them.
void print_line(const std::string& line);

// Tells the operator (on stderr) whenever the number of writers matched by a tool's reader changes:
// "ildvs topic echo: rt/ildvs/features: 1 writer(s) matched". Also how tests know a tool is ready to receive.
class MatchReporter {
 public:
  explicit MatchReporter(std::string program) : program_(std::move(program)) {}
  void check(const dds::RawReader& reader);

 private:
  std::string program_;
  std::vector<std::uint32_t> counts_;
  std::vector<const dds::RawReader*> readers_;
};

// What the tools that read topics until Ctrl-C, --duration or --count share (echo, hz, record): their
// options, a participant of their own (settings and identity from the options, named for `verb`), one reader
// a topic with a history of `history_depth`, the wait between takes, and the matched-writer lines on stderr.
//   while (in.running()) { in.wait(); while (in.reader(0).take_raw(buffer)) ...; }
struct ReadOptions {
  DdsOptions dds;
  double duration_s = 0.0;  // 0: until Ctrl-C
  std::uint64_t count = 0;  // samples; 0: no limit (the tool counts them)
};
// --duration, --count, the DDS options and --identity (observer).
void add_read_options(cli::ArgParser& args, ReadOptions& options);

class TopicReaders {
 public:
  // Installs the stop handlers. Throws std::invalid_argument for a negative --duration.
  TopicReaders(const ReadOptions& options, const std::string& verb,
               const std::vector<const dds::TopicSpec*>& topics, std::int32_t history_depth);

  // False once Ctrl-C came or --duration (0: no limit) has passed; reports changed writer matches first.
  bool running();
  // Up to 20 ms for a sample on any of the readers.
  void wait();
  std::size_t size() const { return readers_.size(); }
  dds::RawReader& reader(std::size_t i) { return *readers_[i]; }

 private:
  dds::Participant participant_;
  dds::WaitSet ws_;
  std::vector<std::unique_ptr<dds::RawReader>> readers_;
  MatchReporter matches_;
  double duration_s_;
  std::chrono::steady_clock::time_point end_;
};

// "<user>@<host> ildvs topic <verb>": the participant name shown by `ildvs topic list`.
std::string participant_name(const std::string& verb);
// The default `sender` of commands: user@host, the same for every command an operator sends from one machine
// (the controller takes commands from one sender at a time, docs/design.md §5.5).
std::string operator_name();

int list_main(int argc, char** argv);
int echo_main(int argc, char** argv);
int hz_main(int argc, char** argv);
int record_main(int argc, char** argv);
int replay_main(int argc, char** argv);
int pub_main(int argc, char** argv);

}  // namespace ildvs::tools::topic
