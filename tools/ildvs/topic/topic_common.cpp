#include "topic/topic_common.hpp"

#include <pwd.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace ildvs::tools::topic {
namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) {
  g_stop.store(true);
}

}  // namespace

void add_dds_options(cli::ArgParser& args, DdsOptions& options) {
  args.option("--dds-config", options.settings_path, "DDS settings file (domain, Cyclone XML, QoS timings)")
      .option("--domain", options.domain, "DDS domain id, overriding the settings file (-1: keep it)");
}

void add_identity_option(cli::ArgParser& args, DdsOptions& options, dds::Role default_role) {
  options.identity = std::string(dds::role_name(default_role));
  std::vector<std::string> roles;
  for (dds::Role r : dds::kAllRoles)
    roles.emplace_back(dds::role_name(r));
  args.choice("--identity", options.identity, roles,
              "DDS Security identity to speak as (used when the settings enable security)");
}

dds::Role identity(const DdsOptions& options) {
  const auto role = dds::parse_role(options.identity);
  if (!role) throw std::invalid_argument("--identity must be one of " + dds::role_names());
  return *role;
}

dds::Settings load_settings(const DdsOptions& options) {
  dds::Settings s = dds::load_settings(options.settings_path);
  if (options.domain >= 0) {
    if (options.domain > 232) throw std::invalid_argument("--domain must be in [0, 232]");
    s.domain_id = options.domain;
  }
  return s;
}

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
