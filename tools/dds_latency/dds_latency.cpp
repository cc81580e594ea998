// ildvs-dds-latency: one-way latency of rt/ildvs/features between two processes, from the publisher's write
// to the subscriber's data-available listener, with the topic's real type and QoS. Both processes read
// CLOCK_MONOTONIC, which is system-wide, so the difference is the one-way latency. Run by
// tools/scripts/bench-dds-latency, which also runs ddsperf at the same rate for the ratio.
//   ildvs-dds-latency sub --count N [--warmup W] [--timeout S] [--domain D]   prints one JSON line with the
//   stats ildvs-dds-latency pub --rate HZ --count N [--warmup W] [--domain D]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "common/dds_options.hpp"
#include "dds/entity.hpp"
#include "rt/periodic_wakeup.hpp"
#include "stats/summary.hpp"

using namespace ildvs;

namespace {

struct Options {
  std::string mode;
  double rate = 1000.0, timeout = 60.0;
  std::uint64_t count = 1000, warmup = 20;
  tools::DdsOptions dds_options;
  std::string qos = "features";
};

// The topic's profile, or variants that show what its policies cost.
dds::QosProfile qos_of(const Options& o, const dds::Participant& p) {
  dds::QosProfile q = dds::features_qos(p.qos_timings());
  if (o.qos == "plain") {  // same reliability and history, no deadline, no liveliness lease
    q.deadline_ns = dds::kInfinite;
    q.lease_ns = dds::kInfinite;
  } else if (o.qos == "reliable") {
    q.reliability = dds::Reliability::reliable;
  }
  return q;
}

int run_sub(const Options& o) {
  dds::Participant p(tools::load_settings(o.dds_options), "ildvs-dds-latency sub", dds::Role::controld);
  dds::Reader<msg::Features> reader(p, qos_of(o, p));
  const std::uint64_t last = o.warmup + o.count;
  std::vector<double> latency_us;
  latency_us.reserve(o.count);
  std::atomic<bool> done{false};
  reader.on_data_available([&](dds::RawReader& r) {
    msg::Features f{};
    while (r.take_raw(&f)) {
      const std::int64_t now = ildvs::clock::monotonic_ns();
      if (f.seq > o.warmup && latency_us.size() < latency_us.capacity()) {
        latency_us.push_back(static_cast<double>(now - f.capture_mono_ns) * 1e-3);
      }
      if (f.seq >= last) done = true;
    }
  });
  std::printf("ready\n");
  std::fflush(stdout);
  dds::WaitSet ws(p);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout);
  while (!done && std::chrono::steady_clock::now() < end)
    ws.wait(std::chrono::milliseconds(50));
  reader.on_data_available(nullptr);
  std::vector<double> v = latency_us;
  const stats::Summary s = stats::summarize(v);
  std::printf("{\"received\":%zu,\"expected\":%llu,\"p50_us\":%.2f,\"p99_us\":%.2f,\"max_us\":%.2f}\n",
              s.count, static_cast<unsigned long long>(o.count), s.median, s.p99, s.max);
  return done ? 0 : 1;
}

int run_pub(const Options& o) {
  dds::Participant p(tools::load_settings(o.dds_options), "ildvs-dds-latency pub", dds::Role::perception);
  dds::Writer<msg::Features> writer(p, qos_of(o, p));
  if (!writer.wait_for_readers(1, std::chrono::seconds(10))) {
    std::fprintf(stderr, "ildvs-dds-latency pub: no subscriber within 10 s\n");
    return 1;
  }
  msg::Features f{};
  f.valid = true;
  f.image_width = 640;
  f.image_height = 480;
  (void)msg::set_text(f.class_label, "cup");
  const auto period = static_cast<std::int64_t>(1e9 / o.rate);
  std::int64_t next = ildvs::clock::monotonic_ns() + period;
  for (std::uint64_t seq = 1; seq <= o.warmup + o.count; ++seq) {
    rt::sleep_until(next);
    next += period;
    f.seq = seq;
    f.stamp_ns = ildvs::clock::realtime_ns();
    f.capture_mono_ns = ildvs::clock::monotonic_ns();
    writer.write(f);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  cli::ArgParser args("ildvs-dds-latency",
                      "One-way rt/ildvs/features latency between two processes (listener).");
  args.positional("MODE", o.mode, "pub or sub")
      .option("--rate", o.rate, "pub: samples per second")
      .option("--count", o.count, "samples measured (after the warm-up)")
      .option("--warmup", o.warmup, "samples sent first and not measured (discovery settling)")
      .option("--timeout", o.timeout, "sub: give up after this many seconds")
      .choice("--qos", o.qos, {"features", "plain", "reliable"},
              "features: the topic's profile; plain: without deadline and liveliness; reliable: reliable "
              "delivery");
  tools::add_dds_options(args, o.dds_options);
  if (auto rc = args.parse(argc, argv)) return *rc;
  try {
    if (o.mode == "sub") return run_sub(o);
    if (o.mode == "pub") {
      if (!(o.rate > 0 && o.rate <= 100'000)) throw std::invalid_argument("--rate must be in (0, 100000]");
      return run_pub(o);
    }
    std::fprintf(stderr, "ildvs-dds-latency: MODE must be pub or sub, got '%s'\n", o.mode.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-dds-latency: %s\n", e.what());
    return 1;
  }
}
