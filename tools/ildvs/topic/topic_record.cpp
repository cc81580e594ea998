// `ildvs topic record TOPIC... -o FILE` and `ildvs topic replay FILE`: recordings for demonstrations and bug
// reports, in the JSON Lines format of dds/record_file.hpp. Times come from the DDS source timestamps (the
// writers' clocks, free of the recorder's wake-up latency); replay writes each sample at its recorded offset
// on an absolute CLOCK_MONOTONIC schedule, so errors do not accumulate.
#include <fcntl.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/progress.hpp"
#include "dds/entity.hpp"
#include "dds/record_file.hpp"
#include "rt/periodic_wakeup.hpp"
#include "rt/rt_setup.hpp"
#include "stats/summary.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools::topic {
namespace {

// The recording's file: created only once everything else is ready (a bad --dds-config must not cost an
// existing recording), never over an existing file unless --force, and synced to disk every second and at the
// end, so a power cut loses at most a second and a crash at most a torn last line (which replay skips).
class RecordingFile {
 public:
  RecordingFile(const std::string& path, bool force) : path_(path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (force ? O_TRUNC : O_EXCL), 0644);
    if (fd < 0 && errno == EEXIST) {
      throw std::invalid_argument("'" + path + "' exists: not overwritten (--force replaces it)");
    }
    if (fd < 0) throw std::invalid_argument("cannot create '" + path + "': " + std::strerror(errno));
    file_ = ::fdopen(fd, "w");
    if (!file_) {
      ::close(fd);
      throw std::runtime_error("cannot open '" + path + "'");
    }
  }
  ~RecordingFile() {
    if (file_) std::fclose(file_);
  }
  RecordingFile(const RecordingFile&) = delete;
  RecordingFile& operator=(const RecordingFile&) = delete;

  void line(const std::string& text) {
    if (std::fputs(text.c_str(), file_) < 0 || std::fputc('\n', file_) < 0) failed("write");
  }
  // Hands the lines to the kernel; with `to_disk`, waits until they are on the disk.
  void flush(bool to_disk) {
    if (std::fflush(file_) != 0) failed("write");
    if (to_disk && ::fsync(::fileno(file_)) != 0) failed("sync");
  }

 private:
  [[noreturn]] void failed(const char* what) {
    throw std::runtime_error(std::string(what) + " '" + path_ + "' failed: " + std::strerror(errno) +
                             " (the lines before are whole; a torn last one is skipped by replay)");
  }
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace

int record_main(int argc, char** argv) {
  cli::ArgParser args("ildvs topic record",
                      "Record topics to a JSON Lines file until Ctrl-C, --duration or --count.");
  std::vector<std::string> topic_names;
  std::string out_path;
  bool force = false;
  ReadOptions read;
  args.rest("TOPIC", topic_names, "topics to record: features, command, status (or 'all')", 1)
      .option("-o", out_path, "output file (required; an existing file is not overwritten)")
      .flag("--force", force, "replace an existing output file");
  add_read_options(args, read);
  if (auto rc = args.parse(argc, argv)) return *rc;
  if (out_path.empty()) throw std::invalid_argument("-o FILE is required");
  std::vector<const dds::TopicSpec*> topics;
  for (const auto& name : topic_names) {
    if (name == "all") {
      for (const auto& t : dds::all_topics())
        topics.push_back(&t);
      continue;
    }
    const dds::TopicSpec* t = lookup_topic("ildvs topic record", name);
    if (!t) return 2;
    if (std::find(topics.begin(), topics.end(), t) == topics.end()) topics.push_back(t);
  }

  // Everything that can fail on bad input comes before the output file is touched.
  TopicReaders in(read, "record", topics, 4096);
  const std::uint64_t count = read.count;
  RecordingFile out(out_path, force);
  out.line(dds::record_header_line(topics, ildvs::clock::realtime_ns()));
  out.flush(true);
  auto next_sync = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  std::fprintf(stderr, "ildvs topic record: recording %zu topic(s) to %s\n", topics.size(), out_path.c_str());

  struct Taken {
    std::int64_t stamp;
    const dds::TopicSpec* topic;
    std::vector<unsigned char> sample;
  };
  std::vector<Taken> batch;
  std::int64_t first_stamp = 0, last_t = 0;
  std::uint64_t written = 0;
  while ((count == 0 || written < count) && in.running()) {
    in.wait();
    batch.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      dds::RawReader& r = in.reader(i);
      std::vector<unsigned char> sample(r.spec().layout->size);
      dds::SampleInfo info;
      while (r.take_raw(sample.data(), &info))
        batch.push_back({info.source_stamp_ns, &r.spec(), sample});
    }
    // Interleave topics by the writers' timestamps.
    std::stable_sort(batch.begin(), batch.end(),
                     [](const Taken& a, const Taken& b) { return a.stamp < b.stamp; });
    for (const auto& s : batch) {
      if (count > 0 && written >= count) break;
      if (written == 0) first_stamp = s.stamp;
      // A sample from a slower path may carry an earlier stamp than one already written: keep time monotonic.
      last_t = std::max(last_t, s.stamp - first_stamp);
      out.line(dds::record_entry_line(last_t, *s.topic, s.stamp, s.sample.data()));
      ++written;
    }
    const bool sync = std::chrono::steady_clock::now() >= next_sync;
    out.flush(sync);
    if (sync) next_sync += std::chrono::seconds(1);
  }
  out.flush(true);
  std::fprintf(stderr, "ildvs topic record: %llu samples over %.3f s written to %s\n",
               static_cast<unsigned long long>(written), static_cast<double>(last_t) * 1e-9,
               out_path.c_str());
  return 0;
}

int replay_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs topic replay",
      "Publish a recording again, each sample at its recorded time offset (timing-faithful), with\n"
      "the recorded content (sequence numbers included).");
  std::string path;
  double speed = 1.0, wait = 5.0, settle = 0.5;
  int rt_priority = 0;
  bool restamp = false;
  DdsOptions dds_options;
  args.positional("FILE", path, "a recording from `ildvs topic record`")
      .option("--speed", speed, "time scale: 2 plays twice as fast")
      .flag("--restamp", restamp,
            "shift the features' and status stamps to now (a controller rejects features captured long "
            "ago); commands keep theirs")
      .option("--wait", wait, "seconds to wait for a subscriber on every recorded topic before starting")
      .option("--settle", settle,
              "seconds between the subscribers matching and the first sample. Discovery is asymmetric: the "
              "writer can know a reader before that reader knows the writer, and a sample sent then is lost")
      .option(
          "--rt-priority", rt_priority,
          "SCHED_FIFO priority for the replay (1..99; 0: normal scheduling). Keeps other load from delaying "
          "samples; needs CAP_SYS_NICE or an RLIMIT_RTPRIO, else a warning and normal scheduling");
  add_dds_options(args, dds_options);
  add_identity_option(args, dds_options, dds::Role::perception);
  if (auto rc = args.parse(argc, argv)) return *rc;
  if (!(speed > 0) || wait < 0 || !(settle >= 0 && settle <= 60)) {
    throw std::invalid_argument("--speed must be > 0, --wait >= 0 and --settle in [0, 60]");
  }
  if (rt_priority < 0 || rt_priority > 99) throw std::invalid_argument("--rt-priority must be in [0, 99]");
  dds::Recording rec;
  try {
    rec = dds::read_recording(path);  // everything is validated before the first sample goes out
  } catch (const dds::RecordError& e) {
    std::fprintf(stderr, "ildvs topic replay: %s\n", e.what());
    return 2;
  }
  if (rec.torn_line != 0) {
    std::fprintf(stderr,
                 "ildvs topic replay: warning: %s:%zu: the last line is cut short (the recorder stopped "
                 "mid-write): skipped, %zu whole samples replayed\n",
                 path.c_str(), rec.torn_line, rec.entries.size());
  }

  install_stop_handlers();
  dds::Participant participant(load_settings(dds_options), participant_name("replay"), identity(dds_options));
  std::vector<std::unique_ptr<dds::RawWriter>> writers(dds::all_topics().size());
  bool any_matched = false;
  for (const auto* t : rec.topics) {
    auto& w = writers[static_cast<std::size_t>(t->id)];
    w = std::make_unique<dds::RawWriter>(participant, *t);
    if (w->wait_for_readers(
            1, std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(wait)))) {
      any_matched = true;
    } else {
      std::fprintf(stderr,
                   "ildvs topic replay: warning: nobody subscribes to %s (waited %g s); replaying anyway\n",
                   std::string(t->dds_name).c_str(), wait);
    }
  }
  // The readers' side of the match (their discovery of these writers) finishes shortly after ours; DDS has no
  // status that shows it to the writer, so the replay gives it this much time.
  if (any_matched) std::this_thread::sleep_for(std::chrono::duration<double>(settle));
  for (const auto& e : rec.entries) {
    if (!writers[static_cast<std::size_t>(e.topic->id)]) {
      writers[static_cast<std::size_t>(e.topic->id)] =
          std::make_unique<dds::RawWriter>(participant, *e.topic);
    }
  }

  // Wake-ups as exact as the kernel allows: no timer slack (50 us by default), optionally real-time priority.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (rt_priority > 0) {
    rt::Report report;
    rt::configure_thread({.priority = rt_priority}, report);
    if (!report.fifo) std::fprintf(stderr, "ildvs topic replay: warning: %s\n", report.text.c_str());
  }
  cli::ProgressBar progress("replay", rec.entries.size());
  std::vector<double> lateness_us;
  lateness_us.reserve(rec.entries.size());
  // Start a little ahead so that the first sample waits like every other one (no bias from a first write that
  // did not sleep).
  const std::int64_t t0 = ildvs::clock::monotonic_ns() + 5'000'000;
  if (restamp) dds::restamp(rec, ildvs::clock::realtime_ns() + 5'000'000, t0);
  std::size_t done = 0;
  for (const auto& e : rec.entries) {
    if (stop_requested()) break;
    const std::int64_t target = t0 + static_cast<std::int64_t>(static_cast<double>(e.t_ns) / speed);
    while (rt::sleep_until_or_signal(target) == rt::Woke::by_signal && !stop_requested()) {
    }
    if (stop_requested()) break;
    writers[static_cast<std::size_t>(e.topic->id)]->write_raw(e.sample.data());
    lateness_us.push_back(static_cast<double>(ildvs::clock::monotonic_ns() - target) * 1e-3);
    progress.update(++done);
  }
  progress.finish();
  if (const stats::Summary late = stats::summarize(lateness_us); late.count > 0) {
    std::fprintf(stderr, "ildvs topic replay: %zu of %zu samples; write lateness p50 %.0f us, max %.0f us\n",
                 done, rec.entries.size(), late.median, late.max);
  }
  // Give reliable readers the chance to acknowledge the last samples before the writers go away.
  for (const auto& w : writers) {
    if (w) dds_wait_for_acks(w->handle(), DDS_SECS(2));
  }
  return stop_requested() ? 130 : 0;
}

}  // namespace ildvs::tools::topic
