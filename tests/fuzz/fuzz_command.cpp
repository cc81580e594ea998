// Operator commands as the controller validates them: any verb, arguments and stamp give a command or an
// error text, never a crash; an accepted set_desired is a finite box.
#include <cmath>
#include <variant>

#include "command/command.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ildvs::fuzz::Input in(data, size);
  const auto stamp = in.take<std::int64_t>();
  const auto now = in.take<std::int64_t>();
  const std::string verb = in.text(40);
  const std::string args = in.rest();
  const ildvs::command::ValidationResult r =
      ildvs::command::validate_command({1, 2, stamp, verb, args}, now, ildvs::command::ValidationLimits{});
  if (r.ok()) {
    if (const auto* d = std::get_if<ildvs::command::SetDesired>(&r.command->command)) {
      if (!d->corners.allFinite()) __builtin_trap();
    }
  } else if (r.error.empty()) {
    __builtin_trap();  // a refusal always says why
  }
  return 0;
}
