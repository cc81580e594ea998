// Samples as JSON objects, one key per IDL field in IDL order, for `ildvs topic echo --json`, record and
// replay. The encoding round-trips exactly: doubles are written in their shortest exact form, NaN and
// infinities (which JSON lacks, and which a faulty publisher may send) as the strings "nan", "inf" and
// "-inf", 64-bit integers as integers. Decoding is strict: a missing or unknown key, a wrong type, an integer
// out of range or a string longer than its bound is a SampleError naming the field path
// ("status.period.p99_us: expects a number, got string").
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "dds/layout.hpp"

namespace ildvs::dds {

class SampleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::ordered_json sample_to_json(const StructLayout& layout, const void* sample);
// Fills all of `sample` (layout.size bytes); on error `sample` is left partially written.
void sample_from_json(const StructLayout& layout, const nlohmann::ordered_json& json, void* sample,
                      const std::string& path);

// One line, no trailing newline.
std::string sample_to_json_line(const StructLayout& layout, const void* sample);

}  // namespace ildvs::dds
