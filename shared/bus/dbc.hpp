// A reader for the subset of the Vector DBC format config/ildvs.dbc uses: messages (BO_), signals (SG_, Intel
// and Motorola byte order, signed/unsigned, factor/offset, range, unit) and the VFrameFormat attribute that
// marks CAN FD frames. Enough to decode candump logs and to test that the codecs put every field where the
// DBC says. Not RT.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bus/can_frame.hpp"

namespace ildvs::bus::dbc {

struct Signal {
  std::string name;
  unsigned start = 0;
  unsigned length = 0;
  bool little_endian = true;  // @1 (Intel); @0 is Motorola
  bool is_signed = false;
  double factor = 1.0;
  double offset = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string unit;
  int line = 0;
};

struct Message {
  std::uint32_t id = 0;
  bool extended = false;
  std::string name;
  unsigned length = 0;
  std::string sender;
  bool fd = false;  // BA_ "VFrameFormat" BO_ <id> 14 or 15
  std::vector<Signal> signals;
  int line = 0;

  const Signal* signal(const std::string& signal_name) const;
};

struct Database {
  std::vector<Message> messages;
  const Message* message(std::uint32_t id) const;
  const Message* message(const std::string& name) const;
};

// "<file>:<line>: <problem>"
class DbcError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Database parse(const std::string& text, const std::string& source_name = "<dbc>");
Database load_file(const std::string& path);

// Raw field value (sign-extended for signed signals) and physical value raw·factor + offset.
std::int64_t raw_value(const Signal& s, const CanFrame& f);
double physical_value(const Signal& s, const CanFrame& f);

}  // namespace ildvs::bus::dbc
