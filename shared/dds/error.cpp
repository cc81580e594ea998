#include "dds/error.hpp"

namespace ildvs::dds {
namespace {

std::string message(std::string_view call, std::string_view context, dds_return_t code) {
  std::string m(call);
  if (!context.empty()) m += "(" + std::string(context) + ")";
  return m + ": " + return_code_text(code) + " (return code " + std::to_string(code) + ")";
}

}  // namespace

Error::Error(std::string_view call, std::string_view context, dds_return_t code)
    : std::runtime_error(message(call, context, code)), code_(code) {}

std::string return_code_text(dds_return_t code) {
  const char* text = dds_strretcode(code);
  return text ? text : "unknown error";
}

}  // namespace ildvs::dds
