// Strict reading of YAML configuration: every value is asked for by key with its type (and range), every
// error names the file, the line and the key path, and keys nobody asked for are errors rather than silently
// ignored. Each process has one schema over this reader (daemon/controld_config.cpp,
// perception_proc/perception_config.cpp), and every schema takes its typed values (integers in a range,
// vectors, unit quaternions, poses, file-relative paths, enumerations) from the getters here, so one check
// has one implementation and one error text.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "names/enum_names.hpp"

namespace ildvs::config {

// The names an enumeration has in a config file are an `EnumName` table (names/enum_names.hpp), in the order
// --help and errors list them: the core's own for its enums (scheme_names, depth_kind_names, ...), a schema's
// for its own. The reader (Node::enumeration) and the printer (name_of) take the same table, so a value is
// spelled once. Tables here may be in any order and of any type (a bool: letterbox / stretch).
template <typename E, std::size_t N>
std::string name_of(E value, const names::EnumName<E> (&names)[N]) {
  for (const auto& e : names)
    if (e.value == value) return std::string(e.name);
  return std::string(names[0].name);  // unreachable for a complete table
}

// The value named `name`; nullopt when no value has that name (a tool's command-line argument).
template <typename E, std::size_t N>
std::optional<E> value_of(std::string_view name, const names::EnumName<E> (&names)[N]) {
  for (const auto& e : names)
    if (e.name == name) return e.value;
  return std::nullopt;
}

// "a, b, c": the names, for an error message.
template <typename E, std::size_t N>
std::string names_list(const names::EnumName<E> (&names)[N]) {
  std::string list;
  for (const auto& e : names)
    list += (list.empty() ? "" : ", ") + std::string(e.name);
  return list;
}

// "<file>:<line>: <key>: <problem>". file, line (1-based, 0 when unknown) and key are kept for tests and
// tools.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// Whether `path` names a regular file, for schemas whose keys name files. Never throws: a path the system
// refuses (longer than PATH_MAX, no permission) is simply not a file, and the schema names the key (the
// throwing std::filesystem overload escaped as filesystem_error: found by tests/fuzz/fuzz_config_yaml).
bool is_regular_file(const std::string& path);

class Node {
 public:
  // Throws ConfigError when the file cannot be read or is not valid YAML (with the parser's line).
  static Node load_file(const std::string& path);
  // base_dir: what relative paths are relative to; empty: the folder of source_name.
  static Node parse(const std::string& text, const std::string& source_name = "<string>",
                    const std::string& base_dir = "");

  bool has(std::string_view key) const;

  // Required values: a missing key or a wrong type is a ConfigError.
  template <typename T>
  T get(std::string_view key) const;
  // Values with a schema default (the schema prints the effective config, so no default is silent).
  template <typename T>
  T get_or(std::string_view key, T fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  // A number in [lo, hi]; inclusive bounds.
  double number(std::string_view key, double lo, double hi) const;
  double number_or(std::string_view key, double fallback, double lo, double hi) const;
  // One of `choices`.
  std::string choice(std::string_view key, const std::vector<std::string>& choices) const;
  std::string choice_or(std::string_view key, std::string fallback,
                        const std::vector<std::string>& choices) const;
  // An integer in [lo, hi]; inclusive bounds.
  int integer(std::string_view key, int lo, int hi) const;
  int integer_or(std::string_view key, int fallback, int lo, int hi) const;
  // One of `choices`.
  template <typename E, std::size_t N>
  E enumeration(std::string_view key, const names::EnumName<E> (&names)[N]) const {
    std::vector<std::string> choices;
    for (const auto& e : names)
      choices.emplace_back(e.name);
    const std::string picked = choice(key, choices);
    return *value_of(picked, names);  // choice() accepted one of the names
  }
  template <typename E, std::size_t N>
  E enumeration_or(std::string_view key, E fallback, const names::EnumName<E> (&names)[N]) const {
    return has(key) ? enumeration(key, names) : fallback;
  }
  // A fixed-length list of numbers.
  std::vector<double> numbers(std::string_view key, std::size_t count) const;
  // [x, y, z].
  Eigen::Vector3d vector3(std::string_view key) const;
  // [w, x, y, z] of unit norm (to 1e-6; returned normalised).
  Eigen::Quaterniond unit_quaternion(std::string_view key) const;
  // A map {position_m: [x, y, z], quaternion_wxyz: [w, x, y, z]}.
  Pose pose(std::string_view key) const;
  // A path; a relative one is taken relative to the folder of the file (the base folder given to parse).
  // The result is absolute and normal; an empty value stays empty (it means "none").
  std::string path(std::string_view key) const;
  std::string path_or(std::string_view key, const std::string& fallback) const;
  // The same resolution for a path that is not a value of this file (a schema's default file name).
  std::string resolve(const std::string& path) const;

  // A required map child; optional_child for an optional one.
  Node child(std::string_view key) const;
  std::optional<Node> optional_child(std::string_view key) const;
  // The elements of a sequence node.
  std::vector<Node> items() const;
  // The elements of a required sequence child (e.g. a list of maps).
  std::vector<Node> list(std::string_view key) const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }

  // Throws for every map key under this node that no get/child call asked for (call on the root after the
  // schema has read everything).
  void reject_unknown_keys() const;

  // A ConfigError about `key` under this node (or this node itself when key is empty), for cross-field
  // checks.
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return doc_->file; }
  int line() const;

 private:
  struct Document {
    std::string file;
    std::string base_dir;
    std::set<std::string> consumed;
  };
  Node(std::shared_ptr<Document> doc, YAML::Node node, std::string path);
  YAML::Node lookup(std::string_view key) const;  // marks consumed; throws when missing
  std::string key_path(std::string_view key) const;
  int line_of(const YAML::Node& n) const;
  void collect_unknown(const YAML::Node& n, const std::string& path) const;

  std::shared_ptr<Document> doc_;
  YAML::Node node_;
  std::string path_;
};

}  // namespace ildvs::config
