// ildvs-perception: camera frames in, robust box features out (docs/design.md §1, §3.1). Thin shell: reads
// the config, builds source, detector and sinks, and runs PerceptionLoop until the source ends, a frame limit
// is reached or SIGINT/SIGTERM arrives.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>

#include "annotator.hpp"
#include "cli/args.hpp"
#include "detector.hpp"
#include "frame_source.hpp"
#include "perception_config.hpp"
#include "perception_loop.hpp"
#include "publisher.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) {
  stop_requested.store(true);
}

void log_stats(const ildvs::perception::FrameLoop& loop, double seconds) {
  const auto& c = loop.counters();
  const auto rate = [seconds](std::uint64_t n) {
    return seconds > 0 ? static_cast<double>(n) / seconds : 0.0;
  };
  std::fprintf(stderr,
               "ildvs-perception: %llu frames in %.1f s (%.1f fps), %llu published (%.1f/s), %llu detections "
               "(%.1f/s), %llu valid, %llu tracked, %llu lost, %llu read errors, %llu detector errors, %llu "
               "publish errors\n  handoff: %llu tracked boxes dropped, drift %.2f px median over %llu "
               "detections\n  latency %s\n",
               static_cast<unsigned long long>(c.frames), seconds, rate(c.frames),
               static_cast<unsigned long long>(c.published), rate(c.published),
               static_cast<unsigned long long>(c.detections), rate(c.detections),
               static_cast<unsigned long long>(c.valid), static_cast<unsigned long long>(c.tracked),
               static_cast<unsigned long long>(c.lost), static_cast<unsigned long long>(c.read_errors),
               static_cast<unsigned long long>(c.detect_errors),
               static_cast<unsigned long long>(c.publish_errors),
               static_cast<unsigned long long>(c.handoff_drops), c.drift_median_px,
               static_cast<unsigned long long>(c.drift_samples), loop.latency().report().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ildvs::perception;
  std::string config_path;
  std::uint64_t max_frames = 0;
  bool check_only = false;
  bool print_config = false;
  ildvs::cli::ArgParser args("ildvs-perception",
                             "Capture, detect, track and publish the target's box features over DDS.");
  args.option("--config", config_path, "perception YAML config (required)")
      .option("--frames", max_frames,
              "stop after this many frames (0: run until the source ends or a signal)")
      .flag("--check", check_only,
            "validate the configuration, load the model and open the source, then exit: 0 valid, 2 not")
      .flag("--print-config", print_config,
            "print the effective configuration (every value, defaults included) as YAML that --config reads "
            "back, then exit")
      .epilog(
          "--check and --print-config are the same on ildvs-controld. Exit codes: 0 done (or a valid "
          "configuration), 1 runtime failure, 2 bad arguments, config or model.");
  if (auto code = args.parse(argc, argv)) return *code;
  if (config_path.empty()) {
    std::fprintf(stderr, "ildvs-perception: --config is required\n%s", args.usage().c_str());
    return 2;
  }

  PerceptionConfig config;
  std::unique_ptr<Detector> detector;
  std::unique_ptr<FrameSource> source;
  try {
    config = load_perception_config(config_path);
    if (print_config && !check_only) {
      std::fputs(effective_config_yaml(config).c_str(), stdout);
      return 0;
    }
    detector = make_detector(config.detector);
    source = make_frame_source(config.source, config.publish.dds_settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-perception: error: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "ildvs-perception: config %s\n%s", config_path.c_str(),
               effective_config_yaml(config).c_str());
  std::fprintf(stderr, "ildvs-perception: detector %s\nildvs-perception: source %s\n",
               detector->describe().c_str(), source->describe().c_str());
  if (print_config) std::fputs(effective_config_yaml(config).c_str(), stdout);
  if (check_only) return 0;

  std::unique_ptr<FeatureSink> sink;
  std::unique_ptr<AnnotationWriter> annotation;
  try {
    std::vector<std::unique_ptr<FeatureSink>> sinks;
    if (auto publisher = make_publisher(config.publish)) sinks.push_back(std::move(publisher));
    if (!config.output.features_log.empty())
      sinks.push_back(make_json_lines_sink(
          config.output.features_log, static_cast<std::uint64_t>(config.output.features_log_max_mb * 1e6)));
    sink = make_fan_out_sink(std::move(sinks));
    const double fps = config.source.kind == SourceConfig::Kind::camera ? config.source.fps
                       : config.source.pace_fps > 0                     ? config.source.pace_fps
                                                                        : 30.0;
    annotation = make_annotation_writer(config.output, fps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-perception: error: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "ildvs-perception: publishing to %s\n", sink->describe().c_str());

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::unique_ptr<FrameLoop> loop_owner;
  try {
    loop_owner = make_frame_loop(config, *source, *detector, *sink, annotation.get());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-perception: error: %s\n", e.what());
    return 2;
  }
  FrameLoop& loop = *loop_owner;
  const std::int64_t start = ildvs::clock::monotonic_ns();
  std::int64_t last_stats = start;
  std::string last_logged_error;
  while (!stop_requested.load() &&
         (max_frames == 0 || loop.counters().frames + loop.counters().read_errors < max_frames)) {
    if (loop.step() == FrameLoop::Step::end) break;
    // Log each new kind of error once rather than once a frame (a dead camera would flood the journal).
    if (!loop.last_error().empty() && loop.last_error() != last_logged_error) {
      std::fprintf(stderr, "ildvs-perception: %s\n", loop.last_error().c_str());
    }
    if (!loop.last_error().empty()) last_logged_error = loop.last_error();
    if (loop.last_report().state == ildvs::vision::TrackState::lost) {
      std::fprintf(stderr, "ildvs-perception: target lost (seq %llu)\n",
                   static_cast<unsigned long long>(loop.last_report().features.seq));
    }
    const std::int64_t now = ildvs::clock::monotonic_ns();
    if (config.stats_period_s > 0 &&
        now - last_stats > static_cast<std::int64_t>(config.stats_period_s * 1e9)) {
      log_stats(loop, static_cast<double>(now - start) * 1e-9);
      last_stats = now;
    }
  }
  log_stats(loop, static_cast<double>(ildvs::clock::monotonic_ns() - start) * 1e-9);
  return 0;
}
