#include "node_train/demo_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

namespace ildvs::node_train {
namespace {

enum Column : std::size_t {
  kDemo,
  kStep,
  kXmin,
  kYmin,
  kXmax,
  kYmax,
  kPx,
  kPy,
  kPz,
  kQw,
  kQx,
  kQy,
  kQz,
  kCount
};
constexpr std::array<std::string_view, kCount> kColumnNames{
    "demo",  "step",  "bbox_xmin", "bbox_ymin", "bbox_xmax", "bbox_ymax", "px_cm",
    "py_cm", "pz_cm", "qw",        "qx",        "qy",        "qz"};

struct Cell {
  std::string_view text;
  std::size_t column;  // 1-based character column of the cell's first character
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<Cell> split(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw =
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    const std::string_view t = trim(raw);
    const std::size_t lead = t.empty() ? 0 : static_cast<std::size_t>(t.data() - raw.data());
    cells.push_back({t, start + lead + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

class Parser {
 public:
  explicit Parser(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw DemoFormatError(source_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& what) const {
    throw DemoFormatError(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
  }

  std::array<std::size_t, kCount> header(std::string_view line) const {
    std::array<std::optional<std::size_t>, kCount> found;
    const auto cells = split(line);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      for (std::size_t c = 0; c < kCount; ++c) {
        if (cells[i].text != kColumnNames[c]) continue;
        if (found[c]) fail(1, cells[i].column, "column '" + std::string(kColumnNames[c]) + "' appears twice");
        found[c] = i;
      }
    }
    std::string missing;
    for (std::size_t c = 0; c < kCount; ++c) {
      if (!found[c]) missing += (missing.empty() ? "" : ", ") + std::string(kColumnNames[c]);
    }
    if (!missing.empty()) fail(1, "header lacks column(s) " + missing);
    std::array<std::size_t, kCount> index{};
    for (std::size_t c = 0; c < kCount; ++c)
      index[c] = *found[c];
    return index;
  }

  double number(const Cell& cell, std::size_t line, std::size_t c) const {
    const std::string name(kColumnNames[c]);
    if (cell.text.empty()) fail(line, cell.column, "column '" + name + "' is empty");
    double v = 0.0;
    const char* end = cell.text.data() + cell.text.size();
    const auto [ptr, ec] = std::from_chars(cell.text.data(), end, v);
    if (ec != std::errc() || ptr != end) {
      fail(line, cell.column, "column '" + name + "': '" + std::string(cell.text) + "' is not a number");
    }
    if (!std::isfinite(v)) {
      fail(line, cell.column, "column '" + name + "': '" + std::string(cell.text) + "' is not finite");
    }
    return v;
  }

  long integer(const Cell& cell, std::size_t line, std::size_t c) const {
    const double v = number(cell, line, c);
    if (v != std::floor(v) || std::abs(v) > 1e15) {
      fail(line, cell.column,
           "column '" + std::string(kColumnNames[c]) + "': '" + std::string(cell.text) +
               "' is not an integer");
    }
    return static_cast<long>(v);
  }

 private:
  const std::string& source_;
};

}  // namespace

DemoSet parse_demo_csv(std::istream& in, const std::string& source) {
  Parser p(source);
  DemoSet set;
  set.source = source;
  std::string line;
  if (!std::getline(in, line)) p.fail(1, "empty file: expected a header line");
  const auto col = p.header(line);
  std::size_t line_no = 1;
  const std::size_t header_cells = split(line).size();
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header_cells) {
      p.fail(line_no,
             std::to_string(cells.size()) + " cells, the header has " + std::to_string(header_cells));
    }
    auto cell = [&](std::size_t c) -> const Cell& { return cells[col[c]]; };
    const long demo = p.integer(cell(kDemo), line_no, kDemo);
    const long step = p.integer(cell(kStep), line_no, kStep);
    if (set.demos.empty() || set.demos.back().id != demo) {
      for (const auto& d : set.demos) {
        if (d.id == demo) {
          p.fail(line_no, cell(kDemo).column,
                 "demo " + std::to_string(demo) +
                     " continues here after other demos (its rows must be contiguous)");
        }
      }
      set.demos.push_back({demo, line_no, {}});
    }
    Demonstration& d = set.demos.back();
    if (step != static_cast<long>(d.samples.size())) {
      p.fail(line_no, cell(kStep).column,
             "demo " + std::to_string(demo) + ": step " + std::to_string(step) + ", expected " +
                 std::to_string(d.samples.size()));
    }
    DemoSample s;
    for (int i = 0; i < 4; ++i)
      s.bbox_normalised[i] = p.number(cell(kXmin + i), line_no, kXmin + i);
    if (!(s.bbox_normalised[2] > s.bbox_normalised[0]) || !(s.bbox_normalised[3] > s.bbox_normalised[1])) {
      p.fail(line_no, cell(kXmin).column,
             "empty or inverted bounding box (bbox_xmax must exceed bbox_xmin, " +
                 std::string("bbox_ymax bbox_ymin)"));
    }
    for (int i = 0; i < 3; ++i)
      s.position_m[i] = p.number(cell(kPx + i), line_no, kPx + i) / 100.0;
    const Eigen::Quaterniond q(p.number(cell(kQw), line_no, kQw), p.number(cell(kQx), line_no, kQx),
                               p.number(cell(kQy), line_no, kQy), p.number(cell(kQz), line_no, kQz));
    if (std::abs(q.norm() - 1.0) > kUnitQuaternionTolerance) {
      p.fail(line_no, cell(kQw).column,
             "quaternion (qw, qx, qy, qz) has norm " + std::to_string(q.norm()) + ", not 1");
    }
    s.orientation = q.normalized();
    d.samples.push_back(s);
  }
  if (set.demos.empty()) p.fail(line_no, "no samples after the header");
  for (const auto& d : set.demos) {
    if (d.samples.size() != set.demos.front().samples.size()) {
      p.fail(d.first_line, "demo " + std::to_string(d.id) + " has " + std::to_string(d.samples.size()) +
                               " samples, demo " + std::to_string(set.demos.front().id) + " has " +
                               std::to_string(set.demos.front().samples.size()) +
                               " (all must be equally long)");
    }
  }
  return set;
}

DemoSet load_demo_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DemoFormatError(path + ": cannot open demonstration file");
  return parse_demo_csv(in, path);
}

}  // namespace ildvs::node_train
