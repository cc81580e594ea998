// Field-by-field comparison of two configurations read from different files: SAME_FIELDS(a, b, x.y, z, ...)
// checks each named member (numbers, booleans, enumerations as numbers; strings with SAME_TEXT) and names the
// one that differs.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <type_traits>

namespace ildvs::test {

struct NumberField {
  const char* name;
  double a, b;
};
struct TextField {
  const char* name;
  std::string a, b;
};

template <typename T>
double as_number(const T& v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(v));
  } else {
    return static_cast<double>(v);
  }
}

inline void expect_same_numbers(std::initializer_list<NumberField> fields) {
  for (const auto& f : fields)
    EXPECT_DOUBLE_EQ(f.a, f.b) << f.name;
}

inline void expect_same_texts(std::initializer_list<TextField> fields) {
  for (const auto& f : fields)
    EXPECT_EQ(f.a, f.b) << f.name;
}

}  // namespace ildvs::test

#define ILDVS_NUMBER_FIELD(a, b, x)                                      \
  ::ildvs::test::NumberField {                                           \
#x, ::ildvs::test::as_number((a).x), ::ildvs::test::as_number((b).x) \
  }
#define ILDVS_TEXT_FIELD(a, b, x) \
  ::ildvs::test::TextField {      \
#x, (a).x, (b).x              \
  }
