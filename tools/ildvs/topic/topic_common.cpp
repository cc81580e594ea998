#include "topic/topic_common.hpp"

#include <pwd.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <stdexcept>

namespace ildvs::tools::topic {
namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) {
  g_stop.store(true);
}

}  // namespace

const dds::TopicSpec* lookup_topic(const std::string& program, const std::string& name) {
  const dds::TopicSpec* t = dds::find_topic(name);
  if (!t) {
    std::fprintf(stderr, "%s: unknown topic '%s' (expected %s, or their rt/ildvs/... names)\n",
                 program.c_str(), name.c_str(), dds::topic_names().c_str());
  }
  return t;
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() {
  return g_stop.load();
}

void print_line(const std::string& line) {
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

void MatchReporter::check(const dds::RawReader& reader) {
  std::size_t i = 0;
  while (i < readers_.size() && readers_[i] != &reader)
    ++i;
  if (i == readers_.size()) {
    readers_.push_back(&reader);
    counts_.push_back(0);
  }
  const std::uint32_t n = reader.matched_writers();
  if (n == counts_[i]) return;
  counts_[i] = n;
  std::fprintf(stderr, "%s: %s: %u writer(s) matched\n", program_.c_str(),
               std::string(reader.spec().dds_name).c_str(), n);
  std::fflush(stderr);
}

namespace {

dds::Participant reading_participant(const ReadOptions& options, const std::string& verb) {
  if (options.duration_s < 0) throw std::invalid_argument("--duration must be >= 0");
  install_stop_handlers();
  return dds::Participant(load_settings(options.dds), participant_name(verb), identity(options.dds));
}

}  // namespace

void add_read_options(cli::ArgParser& args, ReadOptions& options) {
  args.option("--duration", options.duration_s, "stop after this many seconds (0: until Ctrl-C)")
      .option("--count", options.count, "stop after this many samples (0: no limit)");
  add_dds_options(args, options.dds);
  add_identity_option(args, options.dds, dds::Role::observer);
}

TopicReaders::TopicReaders(const ReadOptions& options, const std::string& verb,
                           const std::vector<const dds::TopicSpec*>& topics, std::int32_t history_depth)
    : participant_(reading_participant(options, verb)),
      ws_(participant_),
      matches_("ildvs topic " + verb),
      duration_s_(options.duration_s) {
  for (const auto* t : topics) {
    readers_.push_back(std::make_unique<dds::RawReader>(
        participant_, *t,
        dds::with_history_depth(dds::topic_qos(t->id, participant_.qos_timings()), history_depth)));
    ws_.attach(readers_.back()->data_condition(), static_cast<dds_attach_t>(readers_.size()));
  }
  end_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(duration_s_));
}

bool TopicReaders::running() {
  if (stop_requested()) return false;
  for (const auto& r : readers_)
    matches_.check(*r);
  return !(duration_s_ > 0 && std::chrono::steady_clock::now() >= end_);
}

void TopicReaders::wait() {
  ws_.wait(std::chrono::milliseconds(20));
}

std::string participant_name(const std::string& verb) {
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  return std::string("ildvs topic ") + verb + " (" + host + ", pid " + std::to_string(getpid()) + ")";
}

std::string operator_name() {
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  const passwd* pw = getpwuid(geteuid());
  const std::string name = std::string(pw ? pw->pw_name : std::to_string(geteuid())) + "@" + host;
  return name.substr(0, 63);  // Command_.sender's bound
}

}  // namespace ildvs::tools::topic
