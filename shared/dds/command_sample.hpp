// Glue between the Command_ wire type and the pure validator in command/command.hpp.
#pragma once

#include "command/command.hpp"
#include "dds/msgs.hpp"

namespace ildvs::dds {

// A view of a received sample's fields for command::validate_command (valid while `sample` lives).
inline command::CommandText command_text(const msg::Command& sample) {
  return {sample.request_id, sample.seq, sample.stamp_ns, msg::text(sample.verb), msg::text(sample.args)};
}

}  // namespace ildvs::dds
