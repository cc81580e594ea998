// The file faults: bad config, corrupt and torn models at start-up; a torn recording; a full disk under the
// recorder.
#include <sys/mount.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include "clock/clock.hpp"
#include "fault_groups.hpp"
#include "fault_steps.hpp"

namespace ildvs::tools::fault {
namespace {

using namespace std::chrono_literals;

FaultResult startup_bad_config(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  r.motion_judged = false;
  try {
    const DemoConfigFiles files = configs_only(env, dir, "dvs", "");
    std::ifstream in(files.controld);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("rate_hz: 1000");
    if (at == std::string::npos) throw std::runtime_error(files.controld + ": no loop.rate_hz to spoil");
    std::string bad_rate = text;
    bad_rate.replace(at, 13, "rate_hz: -1000");
    const std::string bad_key = text + "\nloop_rate_hz: 1000\n";
    int ok = 0;
    std::string seen;
    // The exact problem the schema must name, after "FILE:LINE: ".
    for (const auto& [name, body, needle] : std::array<std::tuple<const char*, std::string, const char*>, 2>{
             {{"negative rate", bad_rate, ": loop.rate_hz: -1000 is out of range [1, 10000]"},
              {"unknown key", bad_key, ": loop_rate_hz: unknown key"}}}) {
      const std::string path =
          dir + "/bad-" + std::string(name == std::string("unknown key") ? "key" : "rate") + ".yaml";
      std::ofstream(path) << body;
      const Exit e = run_to_exit("ildvs-controld", {env.controld, "--config", path}, path + ".log");
      const std::string line = first_line_with(e.log, needle);
      if (e.code == 2 && !line.empty()) ++ok;
      seen += (seen.empty() ? "" : "; ") + std::string(name) + ": exit " + std::to_string(e.code) + ", \"" +
              (line.empty() ? last_line(e.log) : line) + "\"";
    }
    r.measured = seen;
    r.pass = ok == 2;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

FaultResult startup_model(const FaultEnv& env, const std::string& dir, bool torn) {
  FaultResult r;
  try {
    fs::create_directories(dir);
    const std::string model = dir + "/model.node";
    if (torn) {  // a real model, cut in the middle: what a crash during an old, in-place write left
      const Exit t = run_to_exit("ildvs train",
                                 {env.ildvs, "train", env.source_dir + "/data/demos/mouse_train.csv",
                                  "--iterations", "20", "--out", model, "--quiet"},
                                 dir + "/train.log");
      if (t.code != 0)
        throw std::runtime_error("ildvs train exited " + std::to_string(t.code) + ": " + t.log);
      fs::resize_file(model, fs::file_size(model) / 2);
    } else {
      std::ofstream(model, std::ios::binary) << "not a model: " << std::string(4000, '\x7f');
    }
    const DemoConfigFiles files = configs_only(env, dir, "ildvs", model);
    const Exit e =
        run_to_exit("ildvs-controld", {env.controld, "--config", files.controld}, dir + "/controld.log");
    // The model file's own check, exactly: its path, then the failed check with its numbers.
    const std::string expected =
        model + (torn ? ": truncated: " : ": bad magic: not an ildvs NODE model file");
    const std::string line = first_line_with(e.log, expected);
    r.measured = "exit " + std::to_string(e.code) + ", \"" + (line.empty() ? last_line(e.log) : line) + "\"";
    r.pass =
        e.code == 2 && !line.empty() && line.find("node.model_file: ") != std::string::npos &&
        (!torn ||
         line.find(" of " + std::to_string(2 * fs::file_size(model)) + " bytes") != std::string::npos ||
         line.find(" of " + std::to_string(2 * fs::file_size(model) + 1) + " bytes") != std::string::npos);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

FaultResult startup_corrupt_model(const FaultEnv& env, const std::string& dir) {
  return startup_model(env, dir, false);
}
FaultResult startup_torn_model(const FaultEnv& env, const std::string& dir) {
  return startup_model(env, dir, true);
}

FaultResult recording_torn(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  try {
    // A rig's status recording (written by the operator seat in the `ildvs topic record` format), cut in its
    // last line as a recorder killed mid-write leaves it.
    const std::string source = dir + "/../features_nan/status.jsonl";
    fs::create_directories(dir);
    const std::string path = dir + "/torn.jsonl";
    std::string text;
    if (fs::exists(source)) {
      std::ifstream in(source);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if (text.size() < 200) {  // no earlier rig: record some status from one
      FaultRig rig(env, rig_in(dir + "/rig"));
      watch(rig.op(), 500ms);
      rig.stop_controller();
      std::ifstream in(dir + "/rig/status.jsonl");
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::size_t lines = 0;
    for (char ch : text)
      lines += ch == '\n';
    text.resize(text.size() - 40);  // into the last line
    std::ofstream(path) << text;
    const Exit e = run_to_exit("ildvs topic replay",
                               {env.ildvs, "topic", "replay", path, "--wait", "0", "--speed", "100"},
                               dir + "/replay.log");
    const std::string line = first_line_with(e.log, "cut short");
    r.measured = "exit " + std::to_string(e.code) + ", \"" + (line.empty() ? last_line(e.log) : line) + "\"";
    r.pass = e.code == 0 && line.find(":" + std::to_string(lines) + ":") != std::string::npos;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// `ildvs topic record` onto a full disk: a 64 KiB tmpfs that the controller's 100 Hz status fills in a
// second.
FaultResult recording_disk_full(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  const std::string mount_point = dir + "/tiny";
  bool mounted = false;
  try {
    FaultRig rig(env, rig_in(dir));
    fs::create_directories(mount_point);
    if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0) {
      r.skipped =
          std::string("mounting a 64 KiB tmpfs failed: ") + std::strerror(errno) + " (needs CAP_SYS_ADMIN)";
      return r;
    }
    mounted = true;
    const std::string path = mount_point + "/status.jsonl";
    const Exit e = run_to_exit("ildvs topic record",
                               {env.ildvs, "topic", "record", "status", "-o", path, "--duration", "20",
                                "--dds-config", rig.files().dds},
                               dir + "/record.log");
    const std::string line = first_line_with(e.log, "failed");
    const Exit replay = run_to_exit("ildvs topic replay",
                                    {env.ildvs, "topic", "replay", path, "--wait", "0", "--speed", "100",
                                     "--dds-config", rig.files().dds},
                                    dir + "/replay.log");
    const std::string replayed = first_line_with(replay.log, "replayed");
    r.measured = format("record: exit %d, \"%s\"; %lld bytes kept; replay: exit %d, \"%s\"", e.code,
                        (line.empty() ? last_line(e.log) : line).c_str(),
                        static_cast<long long>(fs::exists(path) ? fs::file_size(path) : 0), replay.code,
                        (replayed.empty() ? last_line(replay.log) : replayed).c_str());
    r.pass = e.code == 1 && line.find("No space left") != std::string::npos && replay.code == 0;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  if (mounted) ::umount2(mount_point.c_str(), MNT_DETACH);
  return r;
}

}  // namespace

std::span<const Fault> file_faults() {
  static constexpr std::array<Fault, 5> faults{{
      {"startup_bad_config", "files",
       "ildvs-controld started on a negative loop.rate_hz, and on an unknown key",
       "exit 2, the message names the key", true, startup_bad_config},
      {"startup_corrupt_model", "files", "ildvs-controld started on a model file of garbage",
       "exit 2, the message names the model file's problem", true, startup_corrupt_model},
      {"startup_torn_model", "files", "ildvs-controld started on a real model cut in half",
       "exit 2, the message names the model file's problem", false, startup_torn_model},
      {"recording_torn", "files", "ildvs topic replay of a recording whose last line is cut",
       "exit 0; the torn line named and skipped, every whole line replayed", true, recording_torn},

      {"recording_disk_full", "files", "ildvs topic record of status onto a full 64 KiB tmpfs",
       "exit 1 naming ENOSPC; what was written is readable (replay exit 0, a torn last line skipped)", true,
       recording_disk_full},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
