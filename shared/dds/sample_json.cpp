#include "dds/sample_json.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace ildvs::dds {
namespace {

using Json = nlohmann::ordered_json;

template <typename T>
T load(const void* base, std::size_t offset) {
  T v;
  std::memcpy(&v, static_cast<const char*>(base) + offset, sizeof v);
  return v;
}

template <typename T>
void store(void* base, std::size_t offset, T v) {
  std::memcpy(static_cast<char*>(base) + offset, &v, sizeof v);
}

std::size_t element_size(const FieldLayout& f) {
  switch (f.kind) {
    case FieldKind::boolean:
    case FieldKind::uint8:
      return 1;
    case FieldKind::int32:
    case FieldKind::uint32:
      return 4;
    case FieldKind::int64:
    case FieldKind::uint64:
    case FieldKind::float64:
      return 8;
    case FieldKind::string:
      return f.string_bound + 1;
    case FieldKind::nested:
      return f.nested->size;
  }
  return 0;
}

Json double_to_json(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

Json element_to_json(const FieldLayout& f, const void* base, std::size_t offset) {
  switch (f.kind) {
    case FieldKind::boolean:
      return load<bool>(base, offset);
    case FieldKind::uint8:
      return load<std::uint8_t>(base, offset);
    case FieldKind::int32:
      return load<std::int32_t>(base, offset);
    case FieldKind::uint32:
      return load<std::uint32_t>(base, offset);
    case FieldKind::int64:
      return load<std::int64_t>(base, offset);
    case FieldKind::uint64:
      return load<std::uint64_t>(base, offset);
    case FieldKind::float64:
      return double_to_json(load<double>(base, offset));
    case FieldKind::string: {
      const char* s = static_cast<const char*>(base) + offset;
      return std::string(s, strnlen(s, f.string_bound + 1));
    }
    case FieldKind::nested:
      return sample_to_json(*f.nested, static_cast<const char*>(base) + offset);
  }
  return nullptr;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw SampleError(path + ": " + problem);
}

template <typename T>
void integer_from_json(const Json& j, void* base, std::size_t offset, const std::string& path) {
  if (j.is_boolean() || !j.is_number_integer())
    fail(path, std::string("expects an integer, got ") + j.type_name());
  constexpr auto lo = std::numeric_limits<T>::min();
  constexpr auto hi = std::numeric_limits<T>::max();
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(hi)) fail(path, std::to_string(v) + " is above " + std::to_string(hi));
    store<T>(base, offset, static_cast<T>(v));
  } else {
    const auto v = j.get<std::int64_t>();
    if constexpr (std::is_unsigned_v<T>) {
      if (v < 0) fail(path, std::to_string(v) + " is negative for an unsigned field");
      if (static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(hi)) {
        fail(path, std::to_string(v) + " is above " + std::to_string(hi));
      }
    } else {
      if (v < static_cast<std::int64_t>(lo) || v > static_cast<std::int64_t>(hi)) {
        fail(path,
             std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      }
    }
    store<T>(base, offset, static_cast<T>(v));
  }
}

void element_from_json(const FieldLayout& f, const Json& j, void* base, std::size_t offset,
                       const std::string& path) {
  switch (f.kind) {
    case FieldKind::boolean:
      if (!j.is_boolean()) fail(path, std::string("expects true or false, got ") + j.type_name());
      store<bool>(base, offset, j.get<bool>());
      return;
    case FieldKind::uint8:
      return integer_from_json<std::uint8_t>(j, base, offset, path);
    case FieldKind::int32:
      return integer_from_json<std::int32_t>(j, base, offset, path);
    case FieldKind::uint32:
      return integer_from_json<std::uint32_t>(j, base, offset, path);
    case FieldKind::int64:
      return integer_from_json<std::int64_t>(j, base, offset, path);
    case FieldKind::uint64:
      return integer_from_json<std::uint64_t>(j, base, offset, path);
    case FieldKind::float64: {
      double v = 0.0;
      if (j.is_number()) {
        v = j.get<double>();
      } else if (j.is_string() && j.get<std::string>() == "nan") {
        v = std::numeric_limits<double>::quiet_NaN();
      } else if (j.is_string() && j.get<std::string>() == "inf") {
        v = std::numeric_limits<double>::infinity();
      } else if (j.is_string() && j.get<std::string>() == "-inf") {
        v = -std::numeric_limits<double>::infinity();
      } else {
        fail(path, std::string("expects a number (or \"nan\", \"inf\", \"-inf\"), got ") +
                       (j.is_string() ? "'" + j.get<std::string>() + "'" : j.type_name()));
      }
      store<double>(base, offset, v);
      return;
    }
    case FieldKind::string: {
      if (!j.is_string()) fail(path, std::string("expects a string, got ") + j.type_name());
      const auto& s = j.get_ref<const std::string&>();
      if (s.size() > f.string_bound) {
        fail(path, "string of " + std::to_string(s.size()) + " bytes exceeds its bound of " +
                       std::to_string(f.string_bound));
      }
      if (s.find('\0') != std::string::npos) fail(path, "string contains a NUL character");
      char* dst = static_cast<char*>(base) + offset;
      std::memset(dst, 0, f.string_bound + 1);
      std::memcpy(dst, s.data(), s.size());
      return;
    }
    case FieldKind::nested:
      sample_from_json(*f.nested, j, static_cast<char*>(base) + offset, path);
      return;
  }
}

}  // namespace

Json sample_to_json(const StructLayout& layout, const void* sample) {
  Json out = Json::object();
  for (const auto& f : layout.fields) {
    if (f.is_array) {
      Json a = Json::array();
      for (std::size_t i = 0; i < f.count; ++i)
        a.push_back(element_to_json(f, sample, f.offset + i * element_size(f)));
      out[std::string(f.name)] = std::move(a);
    } else {
      out[std::string(f.name)] = element_to_json(f, sample, f.offset);
    }
  }
  return out;
}

void sample_from_json(const StructLayout& layout, const Json& json, void* sample, const std::string& path) {
  if (!json.is_object()) fail(path, std::string("expects an object, got ") + json.type_name());
  for (const auto& [key, value] : json.items()) {
    if (!layout.find(key)) fail(path + "." + key, "unknown field of " + std::string(layout.name));
  }
  std::memset(sample, 0, layout.size);
  for (const auto& f : layout.fields) {
    const std::string field_path = path + "." + std::string(f.name);
    const auto it = json.find(std::string(f.name));
    if (it == json.end()) fail(field_path, "missing");
    if (f.is_array) {
      if (!it->is_array() || it->size() != f.count) {
        fail(field_path, "expects an array of " + std::to_string(f.count) + ", got " +
                             (it->is_array() ? std::to_string(it->size()) + " elements" : it->type_name()));
      }
      for (std::size_t i = 0; i < f.count; ++i) {
        element_from_json(f, (*it)[i], sample, f.offset + i * element_size(f),
                          field_path + "[" + std::to_string(i) + "]");
      }
    } else {
      element_from_json(f, *it, sample, f.offset, field_path);
    }
  }
}

std::string sample_to_json_line(const StructLayout& layout, const void* sample) {
  // Strings are bytes on the wire; invalid UTF-8 (a faulty publisher) is shown with U+FFFD rather than
  // aborting.
  return sample_to_json(layout, sample).dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace ildvs::dds
