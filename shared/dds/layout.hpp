// Field-by-field description of the wire structs (name, IDL type, offset, array length, string bound), so
// JSON encoding, `ildvs topic echo` and the ROS 2 mirror test work on one table per type instead of
// hand-written code per field. tests/unit/dds_schema_test.cpp checks each table against the IDL and the ROS 2
// .msg files.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace ildvs::dds {

enum class FieldKind { boolean, uint8, int32, uint32, int64, uint64, float64, string, nested };

struct StructLayout;

struct FieldLayout {
  std::string_view name;
  FieldKind kind;
  std::size_t offset;
  std::size_t count = 1;  // fixed array length; 1 for a scalar
  bool is_array = false;
  std::size_t string_bound = 0;  // string<N>: N characters at most (buffer N + 1)
  const StructLayout* nested = nullptr;
};

struct StructLayout {
  std::string_view name;  // the IDL struct name, e.g. "Features_"
  std::size_t size;
  std::span<const FieldLayout> fields;

  const FieldLayout* find(std::string_view field) const;
};

const StructLayout& features_layout();
const StructLayout& command_layout();
const StructLayout& timing_stats_layout();
const StructLayout& status_layout();

// The IDL spelling of a field's type without the array suffix: "uint64", "double", "string<63>",
// "TimingStats_".
std::string idl_type(const FieldLayout& field);

}  // namespace ildvs::dds
