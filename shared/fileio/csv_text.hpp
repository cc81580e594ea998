// A CSV field as the reports write it (evaluate's runs.csv, the fault suite's faults.csv): quoted only when
// it holds a comma, a quote or a line break; quotes doubled, line breaks written as spaces (one record per
// line).
#pragma once

#include <string>

namespace ildvs::fileio {

inline std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

}  // namespace ildvs::fileio
