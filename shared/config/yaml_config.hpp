// Strict reading of YAML configuration: every value is asked for by key with its type (and range), every
// error names the file, the line and the key path, and keys nobody asked for are errors rather than silently
// ignored. Each process has one schema function over this reader (e.g. daemon/controld_config.cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ildvs::config {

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
  static Node parse(const std::string& text, const std::string& source_name = "<string>");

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
  // A fixed-length list of numbers.
  std::vector<double> numbers(std::string_view key, std::size_t count) const;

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
