// Errors from the Cyclone DDS C API as exceptions that carry the call, what it was for and Cyclone's own
// text, so every failure reads like "dds_create_reader(rt/ildvs/features): Inconsistent policy
// (DDS_RETCODE_...)" instead of a bare negative number.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace ildvs::dds {

class Error : public std::runtime_error {
 public:
  Error(std::string_view call, std::string_view context, dds_return_t code);
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Cyclone's text for a return code, e.g. "Timeout" for DDS_RETCODE_TIMEOUT.
std::string return_code_text(dds_return_t code);

// Throws Error when `result` is negative (a dds_return_t error or an invalid dds_entity_t); returns it
// otherwise.
inline dds_return_t check(dds_return_t result, std::string_view call, std::string_view context = {}) {
  if (result < 0) throw Error(call, context, result);
  return result;
}

}  // namespace ildvs::dds
