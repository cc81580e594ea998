#include "dds/record_file.hpp"

#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dds/sample_json.hpp"
#include "fileio/read_file.hpp"

namespace ildvs::dds {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kVersion = 1;

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& problem) {
  throw RecordError(source + ":" + std::to_string(line) + ": " + problem);
}

std::int64_t integer(const Json& j, const char* key, const std::string& source, std::size_t line) {
  const auto it = j.find(key);
  if (it == j.end()) fail(source, line, std::string(key) + ": missing");
  if (!it->is_number_integer()) fail(source, line, std::string(key) + ": expects an integer");
  if (it->is_number_unsigned() && it->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
    fail(source, line, std::string(key) + ": out of range");
  }
  return it->get<std::int64_t>();
}

}  // namespace

std::string record_header_line(const std::vector<const TopicSpec*>& topics,
                               std::int64_t started_realtime_ns) {
  Json h;
  h["format"] = "ildvs-record";
  h["version"] = kVersion;
  Json names = Json::array();
  for (const auto* t : topics)
    names.push_back(std::string(t->dds_name));
  h["topics"] = names;
  h["started_realtime_ns"] = started_realtime_ns;
  return h.dump();
}

std::string record_entry_line(std::int64_t t_ns, const TopicSpec& topic, std::int64_t source_stamp_ns,
                              const void* sample) {
  Json e;
  e["t_ns"] = t_ns;
  e["topic"] = std::string(topic.dds_name);
  e["source_stamp_ns"] = source_stamp_ns;
  e["sample"] = sample_to_json(*topic.layout, sample);
  return e.dump(-1, ' ', false, Json::error_handler_t::replace);
}

Recording parse_recording(const std::string& text, const std::string& source) {
  Recording rec;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  bool have_header = false;
  std::int64_t last_t = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const bool unterminated = in.eof();  // getline reached the end without a newline
    Json j;
    // Any nlohmann exception: parse_error, and out_of_range for a number past a double's range (1e99999,
    // found by tests/fuzz/fuzz_recording), which used to escape replay as std::terminate.
    try {
      j = Json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      if (unterminated && have_header) {
        rec.torn_line = number;
        break;
      }
      fail(source, number, std::string("not JSON: ") + e.what());
    }
    if (!j.is_object()) fail(source, number, "expects a JSON object");
    if (!have_header) {
      // (not j.value(): a "format" that is not a string threw nlohmann's type_error out of replay; found by
      // tests/fuzz/fuzz_recording)
      const auto format = j.find("format");
      if (format == j.end() || !format->is_string() || *format != "ildvs-record")
        fail(source, number, "not an ildvs recording (no header line)");
      if (integer(j, "version", source, number) != kVersion) {
        fail(source, number,
             "version " + j["version"].dump() + " is not supported (expected " + std::to_string(kVersion) +
                 ")");
      }
      if (!j.contains("topics") || !j["topics"].is_array()) fail(source, number, "topics: expects an array");
      for (const auto& t : j["topics"]) {
        const TopicSpec* spec = t.is_string() ? find_topic(t.get<std::string>()) : nullptr;
        if (!spec) fail(source, number, "topics: unknown topic " + t.dump());
        rec.topics.push_back(spec);
      }
      rec.started_realtime_ns = integer(j, "started_realtime_ns", source, number);
      have_header = true;
      continue;
    }
    RecordEntry e;
    e.t_ns = integer(j, "t_ns", source, number);
    if (e.t_ns < last_t) {
      fail(source, number,
           "t_ns " + std::to_string(e.t_ns) + " goes back in time (previous " + std::to_string(last_t) + ")");
    }
    last_t = e.t_ns;
    const auto topic = j.find("topic");
    if (topic == j.end() || !topic->is_string()) fail(source, number, "topic: expects a topic name");
    e.topic = find_topic(topic->get<std::string>());
    if (!e.topic) fail(source, number, "topic: unknown topic '" + topic->get<std::string>() + "'");
    e.source_stamp_ns = integer(j, "source_stamp_ns", source, number);
    const auto sample = j.find("sample");
    if (sample == j.end()) fail(source, number, "sample: missing");
    e.sample.resize(e.topic->layout->size);
    try {
      sample_from_json(*e.topic->layout, *sample, e.sample.data(), "sample");
    } catch (const SampleError& err) {
      fail(source, number, err.what());
    }
    rec.entries.push_back(std::move(e));
  }
  if (!have_header) fail(source, number, "empty file: not an ildvs recording");
  return rec;
}

void restamp(Recording& rec, std::int64_t realtime_start_ns, std::int64_t monotonic_start_ns) {
  auto field = [](const RecordEntry& e, const char* name) -> const FieldLayout* {
    return e.topic->layout->find(name);
  };
  auto load = [](const RecordEntry& e, const FieldLayout* f) {
    std::int64_t v = 0;
    std::memcpy(&v, e.sample.data() + f->offset, sizeof v);
    return v;
  };
  bool have_stamp = false, have_capture = false;
  std::int64_t stamp_shift = 0, capture_shift = 0;
  for (auto& e : rec.entries) {
    if (e.topic->id == TopicId::command) continue;
    if (const FieldLayout* f = field(e, "stamp_ns")) {
      if (!have_stamp) stamp_shift = realtime_start_ns - load(e, f);
      have_stamp = true;
      const std::int64_t v = load(e, f) + stamp_shift;
      std::memcpy(e.sample.data() + f->offset, &v, sizeof v);
    }
    if (const FieldLayout* f = field(e, "capture_mono_ns")) {
      if (!have_capture) capture_shift = monotonic_start_ns - load(e, f);
      have_capture = true;
      const std::int64_t v = load(e, f) + capture_shift;
      std::memcpy(e.sample.data() + f->offset, &v, sizeof v);
    }
  }
}

Recording read_recording(const std::string& path) {
  const std::optional<std::string> text = fileio::read_file(path);
  if (!text) throw RecordError(path + ": cannot open file");
  return parse_recording(*text, path);
}

}  // namespace ildvs::dds
