// `ildvs topic hz TOPIC`: arrival rate, period jitter and the gaps in the senders' sequence numbers (lost or
// skipped samples), printed once per --interval.
#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "dds/entity.hpp"
#include "dds/rate_stats.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools::topic {
namespace {

std::string report_json(const dds::RateReport& r) {
  nlohmann::ordered_json j;
  j["rate_hz"] = r.rate_hz;
  j["mean_period_ms"] = r.mean_period_ms;
  j["jitter_ms"] = r.jitter_ms;
  j["min_period_ms"] = r.min_period_ms;
  j["max_period_ms"] = r.max_period_ms;
  j["window_samples"] = r.samples;
  j["samples"] = r.total_samples;
  j["gaps"] = r.gaps;
  j["missing"] = r.missing;
  j["out_of_order"] = r.out_of_order;
  return j.dump();
}

}  // namespace

int hz_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs topic hz",
      "Measure a topic's rate and jitter (over the last --window periods) and count the gaps in its\n"
      "sequence numbers (since start).");
  args.epilog(
      "Periods are taken from the DDS source timestamps (the writers' clocks), so they show the publisher's\n"
      "timing without this tool's own wake-up latency. A final report is printed at the end (--duration,\n"
      "--count or Ctrl-C).");
  std::string topic_name;
  double interval = 1.0;
  std::uint64_t window = 1000;
  bool json = false;
  ReadOptions read;
  args.positional("TOPIC", topic_name, "features, command or status")
      .option("--interval", interval, "seconds between reports")
      .option("--window", window, "periods the rate and jitter are computed over")
      .flag("--json", json, "reports as JSON objects, one per line");
  add_read_options(args, read);
  if (auto rc = args.parse(argc, argv)) return *rc;
  const dds::TopicSpec* spec = lookup_topic("ildvs topic hz", topic_name);
  if (!spec) return 2;
  if (!(interval > 0) || window < 1) throw std::invalid_argument("--interval must be > 0 and --window >= 1");
  const dds::FieldLayout* seq_field = spec->layout->find("seq");

  TopicReaders in(read, "hz", {spec}, 1024);
  const std::uint64_t count = read.count;
  dds::RateMonitor monitor(window);
  std::vector<unsigned char> sample(spec->layout->size);
  auto next_report = std::chrono::steady_clock::now() + std::chrono::duration<double>(interval);
  auto report = [&] {
    const auto r = monitor.report();
    print_line(json ? report_json(r) : std::string(spec->dds_name) + ": " + dds::format_report(r));
  };
  while (in.running()) {
    if (count > 0 && monitor.report().total_samples >= count) break;
    if (std::chrono::steady_clock::now() >= next_report) {
      if (monitor.report().total_samples > 0) report();
      next_report += std::chrono::duration<double>(interval);
    }
    in.wait();
    dds::SampleInfo info;
    while (in.reader(0).take_raw(sample.data(), &info)) {
      std::uint64_t seq = 0;
      std::memcpy(&seq, sample.data() + seq_field->offset, sizeof seq);
      // The DDS source timestamp is the write time, free of this tool's wake-up latency.
      monitor.add(info.source_stamp_ns, seq);
      if (count > 0 && monitor.report().total_samples >= count) break;
    }
  }
  report();
  return 0;
}

}  // namespace ildvs::tools::topic
