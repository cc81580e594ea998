// ildvs-controld: the 1 kHz real-time control process (docs/design.md §3, §5, §6). This file only wires the
// pieces: config → RT set-up → robot bus → DDS threads → RT thread → supervisor, then waits for
// SIGTERM/SIGINT, lets the RT thread decelerate to rest and exits 0.
#include <pthread.h>
#include <signal.h>
#include <systemd/sd-daemon.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "bus_factory.hpp"
#include "cli/args.hpp"
#include "config/config_location.hpp"
#include "config/yaml_config.hpp"
#include "control/node_sigma.hpp"
#include "control_loop.hpp"
#include "controld_config.hpp"
#include "dds/error.hpp"
#include "dds/security.hpp"
#include "dds_io.hpp"
#include "rt/rt_setup.hpp"
#include "supervisor.hpp"
#include "timing_report.hpp"

namespace {

using namespace ildvs;
using namespace ildvs::controld;
using namespace std::chrono_literals;

void log(const std::string& line) {
  std::fprintf(stderr, "ildvs-controld: %s\n", line.c_str());
}

int run(const ControldConfig& cfg, double run_for_s, const std::string& timing_report) {
  rt::Report rt;
  rt::lock_memory(cfg.rt.lock_memory, rt);

  std::unique_ptr<bus::RobotBus> robot = open_controld_bus(cfg.bus);
  std::unique_ptr<control::NodeSigma> sigma;
  if (cfg.model) sigma = std::make_unique<control::NodeSigma>(*cfg.model, cfg.node);
  // A goal cut by the image border is legitimate (the shipped cup task ends so): say so, it explains a
  // desired box that reaches beyond the image.
  const auto& cam = cfg.control.scheme.camera;
  if (const auto borders =
          control::borders_touched(box_from_corners(cfg.control.desired), cam.width, cam.height, 0.5)) {
    log("desired box touches the image border (" + control::border_names(borders) +
        "): a truncated goal, accepted");
  }

  auto channels = std::make_unique<Channels>();
  const auto status_every =
      static_cast<std::uint32_t>(std::max(1.0, cfg.control.rate_hz / cfg.status_rate_hz));
  auto loop = std::make_unique<ControlLoop>(cfg.control, sigma.get(), *robot, *channels, status_every);

  dds::Participant participant(cfg.dds, "ildvs-controld", dds::Role::controld);
  command::ValidationLimits command_limits;
  command_limits.image_width = cfg.control.scheme.camera.width;
  command_limits.image_height = cfg.control.scheme.camera.height;
  DdsInput input(participant, *channels, cfg.features, command_limits, cfg.command_rate);
  StatusPublisher status(participant, *channels, log);

  // SIGTERM/SIGINT are taken synchronously by this thread only; every thread started below inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  status.start();
  input.start();
  const auto period_ns = static_cast<std::int64_t>(1e9 / cfg.control.rate_hz);
  std::thread rt_thread([&] {
    pthread_setname_np(pthread_self(), "ildvs-rt");
    rt::configure_thread({.priority = cfg.rt.priority,
                          .cpu = cfg.rt.cpu,
                          .prefault_stack_bytes = static_cast<std::size_t>(cfg.rt.prefault_stack_kib) * 1024},
                         rt);
    PeriodicWakeup wakeup(period_ns, clock::monotonic_ns() + period_ns);
    loop->run(wakeup, cfg.control.hold_decel_s + 1.0);
  });

  // READY once the loop runs (a few cycles) and DDS is up.
  const auto ready_deadline = std::chrono::steady_clock::now() + 5s;
  while (channels->heartbeat.load() < 10 && std::chrono::steady_clock::now() < ready_deadline) {
    std::this_thread::sleep_for(1ms);
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", cfg.control.rate_hz);
  log(std::string("running at ") + rate + " Hz, scheme " + std::string(to_string(cfg.control.scheme.scheme)) +
      ", bus " + cfg.bus.backend + ", DDS domain " + std::to_string(cfg.dds.domain_id) + "; " + rt.text);
  Supervisor supervisor([](const std::string& m) { sd_notify(0, m.c_str()); });
  supervisor.ready(status.summary());
  std::uint64_t watchdog_usec = 0;
  const bool watchdog = sd_watchdog_enabled(0, &watchdog_usec) > 0;
  const auto tick =
      watchdog ? std::chrono::microseconds(watchdog_usec / 2) : std::chrono::microseconds(500'000);

  // Wait for a signal (or the --run-for-s time), feeding the watchdog every tick.
  const auto end = run_for_s > 0 ? std::chrono::steady_clock::now() + std::chrono::duration<double>(run_for_s)
                                 : std::chrono::steady_clock::time_point::max();
  bool failed = false;
  for (;;) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::min<std::chrono::microseconds>(tick, 100ms));
    timespec wait{static_cast<time_t>(ns.count() / 1'000'000'000),
                  static_cast<long>(ns.count() % 1'000'000'000)};
    const int sig = sigtimedwait(&signals, nullptr, &wait);
    if (sig == SIGTERM || sig == SIGINT) {
      log(std::string("received ") + (sig == SIGTERM ? "SIGTERM" : "SIGINT") + ": decelerating to rest");
      break;
    }
    if (std::chrono::steady_clock::now() >= end) {
      log("--run-for-s elapsed: decelerating to rest");
      break;
    }
    if (channels->rt_finished.load() || channels->io_failed.load()) {
      log("a thread failed: decelerating to rest");
      failed = true;
      break;
    }
    supervisor.check(channels->heartbeat.load(), status.summary());
  }
  supervisor.stopping();
  channels->shutdown_requested.store(true);
  rt_thread.join();
  input.stop();
  status.stop();
  const bool at_rest = loop->controller().at_rest();
  log("bus " + cfg.bus.backend + ": " + describe_health(robot->health()));  // the RT thread has stopped
  log(at_rest ? "at rest, robot disabled; exiting" : "shutdown timed out before the robot was at rest");
  if (!timing_report.empty()) write_timing_report(timing_report, *loop, rt);
  return (at_rest && !failed && !channels->io_failed.load()) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path = config::config_dir() + "/controld.yaml";
  bool check = false;
  bool print_config = false;
  std::string check_config;  // the deprecated spelling of --config FILE --check --print-config
  double run_for_s = 0.0;
  std::string timing_report;
  cli::ArgParser args("ildvs-controld",
                      "The 1 kHz real-time IL-DVS control process: features and commands in over DDS, "
                      "bounded commands out to the robot bus, status out over DDS.");
  args.option(
      "--config", config_path,
      "configuration file (schema: config/controld.yaml; default: the checkout's for a binary of a build "
      "tree, else the installed one)");
  args.flag("--check", check,
            "validate the configuration, load the model (and, with DDS security on, find this role's key "
            "files), then exit: 0 valid, 2 not");
  args.flag("--print-config", print_config,
            "print the effective configuration (every value, defaults included) as YAML that --config reads "
            "back, then exit");
  args.option("--check-config", check_config, "deprecated: the same as --config FILE --check --print-config");
  args.option("--run-for-s", run_for_s,
              "stop by itself after this many seconds (0: run until SIGTERM/SIGINT)");
  args.option("--timing-report", timing_report, "write loop timing (JSON) to this file at exit");
  args.epilog(
      "--check and --print-config are the same on ildvs-perception. Exit codes: 0 clean shutdown at rest (or "
      "a "
      "valid configuration), 1 runtime failure, 2 bad arguments or configuration.");
  if (auto code = args.parse(argc, argv)) return *code;
  if (!check_config.empty()) {
    log("--check-config FILE is deprecated: use --config FILE --check --print-config");
    config_path = check_config;
    check = print_config = true;
  }

  try {
    const ControldConfig cfg = load_config(config_path);
    if (check && cfg.dds.security.enabled) {
      // With DDS security on, the start check (the unit's ExecStartPre) also finds a missing identity file.
      try {
        dds::require_role_files(dds::SecurityFiles{cfg.dds.security.dir}, dds::Role::controld);
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "ildvs-controld: configuration error: %s\n", e.what());
        return 2;
      }
    }
    if (print_config) std::cout << effective_config_yaml(cfg);
    if (check || print_config) return 0;
    return run(cfg, run_for_s, timing_report);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "ildvs-controld: configuration error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-controld: %s\n", e.what());
    return 1;
  }
}
