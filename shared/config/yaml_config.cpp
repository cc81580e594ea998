#include "config/yaml_config.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "fileio/read_file.hpp"

namespace ildvs::config {
namespace {

std::string format(const std::string& file, int line, const std::string& key, const std::string& problem) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + problem;
}

template <typename T>
constexpr const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
  if constexpr (std::is_integral_v<T>) return "an integer";
  if constexpr (std::is_floating_point_v<T>) return "a number";
  return "a string";
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& problem)
    : std::runtime_error(format(file, line, key, problem)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

Node::Node(std::shared_ptr<Document> doc, YAML::Node node, std::string path)
    : doc_(std::move(doc)), node_(std::move(node)), path_(std::move(path)) {}

bool is_regular_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

Node Node::load_file(const std::string& path) {
  const std::optional<std::string> text = fileio::read_file(path);
  if (!text) throw ConfigError(path, 0, "", "cannot open file");
  return parse(*text, path);
}

Node Node::parse(const std::string& text, const std::string& source_name, const std::string& base_dir) {
  auto doc = std::make_shared<Document>();
  doc->file = source_name;
  doc->base_dir = base_dir.empty() ? std::filesystem::path(source_name).parent_path().string() : base_dir;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name, e.mark.line + 1, "", "invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(source_name, 1, "", "the top level must be a map of keys");
  return Node(doc, root, "");
}

std::string Node::key_path(std::string_view key) const {
  if (key.empty()) return path_;
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int Node::line_of(const YAML::Node& n) const {
  const auto m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

int Node::line() const {
  return line_of(node_);
}

void Node::fail(std::string_view key, const std::string& problem) const {
  int line = this->line();
  if (!key.empty() && node_.IsMap()) {
    const YAML::Node c = node_[std::string(key)];
    if (c.IsDefined()) line = line_of(c);
  }
  throw ConfigError(doc_->file, line, key_path(key), problem);
}

bool Node::has(std::string_view key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node c = node_[std::string(key)];
  if (c.IsDefined()) doc_->consumed.insert(key_path(key));
  return c.IsDefined() && !c.IsNull();
}

YAML::Node Node::lookup(std::string_view key) const {
  if (!node_.IsMap()) fail("", "expected a map");
  const YAML::Node c = node_[std::string(key)];
  if (!c.IsDefined() || c.IsNull()) fail(key, "missing required key");
  doc_->consumed.insert(key_path(key));
  return c;
}

template <typename T>
T Node::get(std::string_view key) const {
  const YAML::Node c = lookup(key);
  if (!c.IsScalar()) fail(key, std::string("expected ") + type_name<T>());
  try {
    if constexpr (std::is_floating_point_v<T>) {
      const T v = c.as<T>();
      if (!std::isfinite(v)) fail(key, "expected a finite number, got '" + c.Scalar() + "'");
      return v;
    } else {
      return c.as<T>();
    }
  } catch (const YAML::Exception&) {
    fail(key, std::string("expected ") + type_name<T>() + ", got '" + c.Scalar() + "'");
  }
}

template bool Node::get<bool>(std::string_view) const;
template int Node::get<int>(std::string_view) const;
template std::int64_t Node::get<std::int64_t>(std::string_view) const;
template std::uint32_t Node::get<std::uint32_t>(std::string_view) const;
template std::uint64_t Node::get<std::uint64_t>(std::string_view) const;
template double Node::get<double>(std::string_view) const;
template std::string Node::get<std::string>(std::string_view) const;

double Node::number(std::string_view key, double lo, double hi) const {
  const double v = get<double>(key);
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << v << " is out of range [" << lo << ", " << hi << "]";
    fail(key, s.str());
  }
  return v;
}

double Node::number_or(std::string_view key, double fallback, double lo, double hi) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

std::string Node::choice(std::string_view key, const std::vector<std::string>& choices) const {
  const std::string v = get<std::string>(key);
  std::string list;
  for (const auto& c : choices) {
    if (c == v) return v;
    list += (list.empty() ? "" : ", ") + c;
  }
  fail(key, "'" + v + "' is not one of " + list);
}

std::string Node::choice_or(std::string_view key, std::string fallback,
                            const std::vector<std::string>& choices) const {
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> Node::numbers(std::string_view key, std::size_t count) const {
  const YAML::Node c = lookup(key);
  if (!c.IsSequence() || c.size() != count) {
    fail(key, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    try {
      out.push_back(c[i].as<double>());
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(out.back())) fail(key, "element " + std::to_string(i) + " is not finite");
  }
  return out;
}

int Node::integer(std::string_view key, int lo, int hi) const {
  const int v = get<int>(key);
  if (v < lo || v > hi) {
    fail(key,
         std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

int Node::integer_or(std::string_view key, int fallback, int lo, int hi) const {
  return has(key) ? integer(key, lo, hi) : fallback;
}

Eigen::Vector3d Node::vector3(std::string_view key) const {
  const auto v = numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Quaterniond Node::unit_quaternion(std::string_view key) const {
  const auto v = numbers(key, 4);
  const Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  if (std::abs(q.norm() - 1.0) > 1e-6) fail(key, "quaternion (w, x, y, z) must have unit norm");
  return q.normalized();
}

Pose Node::pose(std::string_view key) const {
  const Node p = child(key);
  return {p.vector3("position_m"), p.unit_quaternion("quaternion_wxyz")};
}

std::string Node::resolve(const std::string& p) const {
  if (p.empty()) return p;
  std::filesystem::path full(p);
  if (full.is_relative()) full = std::filesystem::path(doc_->base_dir) / full;
  return std::filesystem::absolute(full).lexically_normal().string();
}

std::string Node::path(std::string_view key) const {
  return resolve(get<std::string>(key));
}

std::string Node::path_or(std::string_view key, const std::string& fallback) const {
  return resolve(get_or<std::string>(key, fallback));
}

Node Node::child(std::string_view key) const {
  const YAML::Node c = lookup(key);
  if (!c.IsMap()) fail(key, "expected a map");
  return Node(doc_, c, key_path(key));
}

std::optional<Node> Node::optional_child(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<Node> Node::items() const {
  if (!node_.IsSequence()) fail("", "expected a list");
  std::vector<Node> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(Node(doc_, node_[i], path_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<Node> Node::list(std::string_view key) const {
  const YAML::Node c = lookup(key);
  if (!c.IsSequence()) fail(key, "expected a list");
  return Node(doc_, c, key_path(key)).items();
}

void Node::collect_unknown(const YAML::Node& n, const std::string& path) const {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      const std::string p = path.empty() ? k : path + "." + k;
      if (!doc_->consumed.count(p)) {
        throw ConfigError(doc_->file, line_of(kv.first), p, "unknown key");
      }
      collect_unknown(kv.second, p);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      collect_unknown(n[i], path + "[" + std::to_string(i) + "]");
  }
}

void Node::reject_unknown_keys() const {
  collect_unknown(node_, path_);
}

}  // namespace ildvs::config
