#include "bus/dbc.hpp"

// GCC 12 reports -Wmaybe-uninitialized inside <regex>'s std::function members when building with
// -fsanitize=address,undefined (a false positive in the library's inlined code, not in this file).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <regex>
#include <sstream>

#include "bus/bit_packing.hpp"
#include "fileio/read_file.hpp"

namespace ildvs::bus::dbc {
namespace {

constexpr std::uint32_t kExtendedFlag = 0x80000000u;

[[noreturn]] void fail(const std::string& source, int line, const std::string& problem) {
  throw DbcError(source + ":" + std::to_string(line) + ": " + problem);
}

// A decimal field that must fit `max`: the unchecked std::stoul cast to unsigned wrapped (a signal starting
// at bit 2³²−1 then "fitted" any frame), and std::stoul/stod throw without the line on numbers out of range.
unsigned bounded(const std::string& digits, unsigned max, const std::string& what, const std::string& source,
                 int line) {
  unsigned long v = 0;
  try {
    v = std::stoul(digits);
  } catch (const std::logic_error&) {
    v = static_cast<unsigned long>(max) + 1;
  }
  if (v > max)
    fail(source, line, what + " " + digits + " out of range (at most " + std::to_string(max) + ")");
  return static_cast<unsigned>(v);
}

double real(const std::string& text, const std::string& what, const std::string& source, int line) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::logic_error&) {
  }
  fail(source, line, what + " '" + text + "' is not a finite number");
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

const Signal* Message::signal(const std::string& signal_name) const {
  for (const auto& s : signals) {
    if (s.name == signal_name) return &s;
  }
  return nullptr;
}

const Message* Database::message(std::uint32_t id) const {
  for (const auto& m : messages) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

const Message* Database::message(const std::string& name) const {
  for (const auto& m : messages) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

Database parse(const std::string& text, const std::string& source) {
  static const std::regex bo(R"(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)");
  static const std::regex sg(
      R"re(^SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*\)\s*)re"
      R"re(\[\s*([-+0-9.eE]+)\s*\|\s*([-+0-9.eE]+)\s*\]\s*"([^"]*)"\s*(.*)$)re");
  static const std::regex fd_attr(R"re(^BA_\s+"VFrameFormat"\s+BO_\s+(\d+)\s+(\d+)\s*;\s*$)re");
  Database db;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  Message* current = nullptr;
  std::vector<std::pair<std::uint32_t, int>> fd_ids;
  while (std::getline(in, raw)) {
    ++line;
    const std::string l = trim(raw);
    std::smatch m;
    if (l.rfind("BO_ ", 0) == 0) {
      if (!std::regex_match(l, m, bo)) fail(source, line, "malformed message (BO_) line");
      Message msg;
      const std::uint32_t id = bounded(m[1], 0xFFFFFFFFu, "message id", source, line);
      msg.extended = (id & kExtendedFlag) != 0;
      msg.id = id & ~kExtendedFlag;
      msg.name = m[2];
      msg.length = bounded(m[3], kFdMaxLen + 1, "message length", source, line);
      msg.sender = m[4];
      msg.line = line;
      if (msg.length > kFdMaxLen || !valid_fd_length(msg.length)) {
        fail(source, line, "message " + msg.name + ": invalid length " + std::to_string(msg.length));
      }
      if (db.message(msg.id)) fail(source, line, "message id " + std::to_string(msg.id) + " defined twice");
      db.messages.push_back(msg);
      current = &db.messages.back();
    } else if (l.rfind("SG_ ", 0) == 0) {
      if (!current) fail(source, line, "signal outside a message");
      if (!std::regex_match(l, m, sg)) fail(source, line, "malformed signal (SG_) line");
      Signal s;
      s.name = m[1];
      s.start = bounded(m[2], 8 * kFdMaxLen, "start bit", source, line);
      s.length = bounded(m[3], 64, "length", source, line);
      s.little_endian = m[4] == "1";
      s.is_signed = m[5] == "-";
      s.factor = real(m[6], "factor", source, line);
      s.offset = real(m[7], "offset", source, line);
      s.min = real(m[8], "minimum", source, line);
      s.max = real(m[9], "maximum", source, line);
      s.unit = m[10];
      s.line = line;
      if (!s.little_endian) fail(source, line, "signal " + s.name + ": Motorola byte order is not supported");
      if (s.length == 0 || s.start + s.length > 8 * current->length) {  // both bounded: no wrap
        fail(source, line,
             "signal " + s.name + " does not fit in " + std::to_string(current->length) + " bytes");
      }
      if (current->signal(s.name))
        fail(source, line, "signal " + s.name + " defined twice in " + current->name);
      current->signals.push_back(s);
    } else if (l.rfind("BA_ \"VFrameFormat\"", 0) == 0) {
      if (!std::regex_match(l, m, fd_attr)) fail(source, line, "malformed VFrameFormat attribute");
      const unsigned format = bounded(m[2], 0xFFFFFFFFu, "frame format", source, line);
      if (format == 14 || format == 15)
        fd_ids.emplace_back(bounded(m[1], 0xFFFFFFFFu, "message id", source, line), line);
    } else {
      current = l.empty() ? nullptr : current;
    }
  }
  for (const auto& [id, at] : fd_ids) {
    bool found = false;
    for (auto& msg : db.messages) {
      if (msg.id == (id & ~kExtendedFlag)) {
        msg.fd = true;
        found = true;
      }
    }
    if (!found) fail(source, at, "VFrameFormat for unknown message " + std::to_string(id));
  }
  return db;
}

Database load_file(const std::string& path) {
  const std::optional<std::string> text = fileio::read_file(path);
  if (!text) throw DbcError(path + ": cannot open file");
  return parse(*text, path);
}

std::int64_t raw_value(const Signal& s, const CanFrame& f) {
  if (s.is_signed) return get_signed_bits(f.data, s.start, s.length);
  return static_cast<std::int64_t>(get_bits(f.data, s.start, s.length));
}

double physical_value(const Signal& s, const CanFrame& f) {
  return static_cast<double>(raw_value(s, f)) * s.factor + s.offset;
}

}  // namespace ildvs::bus::dbc
