// The names of an enum's values as one table instead of a switch per enum: {value, name} pairs in the enum's
// declaration order, for enums whose values are 0, 1, 2, ... A static_assert on enum_names_complete(table,
// last) keeps the table whole (every value once, in order, up to the last), as -Wswitch did for the switches.
// constexpr, no allocation: usable on the RT thread.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace ildvs::names {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

// True when `table` lists every value from 0 to `last`, once each, in order.
template <class E, std::size_t N>
constexpr bool enum_names_complete(const EnumName<E> (&table)[N], E last) {
  if (static_cast<std::size_t>(last) + 1 != N) return false;
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(table[i].value) != i) return false;
  return true;
}

// The name of `value`, or `unknown` for a value outside the table (a corrupted or newer value).
template <class E, std::size_t N>
constexpr std::string_view enum_name(const EnumName<E> (&table)[N], E value,
                                     std::string_view unknown = "unknown") {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? table[i].name : unknown;
}

// The value named `name`; nullopt when none is.
template <class E, std::size_t N>
constexpr std::optional<E> enum_value(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& e : table)
    if (e.name == name) return e.value;
  return std::nullopt;
}

}  // namespace ildvs::names
