// Where an ildvs binary finds its configuration, and itself: the one answer every process and tool uses (the
// DDS settings' default, the daemon's default config, the tools' templates and their own child processes).
#pragma once

#include <string>

namespace ildvs::config {

// The running executable's absolute path (/proc/self/exe); `fallback` when the system does not say.
std::string self_executable(const std::string& fallback);

// The checkout's config/ when the running executable lies inside a CMake build tree of ildvs (a
// CMakeCache.txt above it names the source tree, read at run time: nothing about the build tree is compiled
// into a library), else the installed configuration directory (ILDVS_CONFIG_DIR, /etc/ildvs). An installed
// binary thus reads the installed files even where the checkout it was built from still exists.
std::string config_dir();

// The installed configuration directory, whatever runs.
std::string installed_config_dir();

// The ildvs source tree whose build tree holds `executable`; empty when it is not in one.
std::string source_tree_of(const std::string& executable);

}  // namespace ildvs::config
