// Bus-load arithmetic (docs/design.md §4.2): how long each frame occupies the bus, and whether one control
// cycle's frames fit the cycle at the configured bitrates. Worst-case bit stuffing throughout (a
// configuration that fits only with lucky payloads does not fit).
//
// Classic CAN (Davis et al., "CAN schedulability analysis refuted, revisited and revised", 2007):
//   bits = 8n + g + 13 + ⌊(g + 8n − 1)/4⌋, g = 34 (11-bit id) or 54 (29-bit id); 111..135 bits for 8 bytes.
// CAN FD (ISO 11898-1:2015): an arbitration phase at the nominal bitrate (SOF, id, RRS, IDE, FDF, res, BRS,
// with stuffing, plus CRC delimiter, ACK, EOF and intermission) and a data phase at the data bitrate when BRS
// is set (ESI, DLC, data with stuffing, stuff count, 17- or 21-bit CRC with its fixed stuff bits).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace ildvs::bus {

struct FrameShape {
  std::uint8_t len = 8;
  bool fd = false;
  bool brs = false;
  bool extended = false;
  double per_cycle = 1.0;  // how many of these a cycle carries on average (heartbeats: period / cycle)
};

struct Bitrates {
  double nominal_bps = 1e6;
  double data_bps = 0.0;  // CAN FD data phase; 0 = same as nominal
};

// Worst-case duration of one frame on the bus, in seconds (intermission included).
double frame_time_s(const FrameShape& shape, const Bitrates& rates);
// Worst-case bits of a classic frame (for tests and reports).
unsigned classic_frame_bits(std::uint8_t len, bool extended);

struct BusLoad {
  double busy_s_per_cycle = 0.0;  // the sum of the cycle's frame times
  double cycle_s = 0.0;
  double load = 0.0;  // busy / cycle
  double frames_per_cycle = 0.0;
  bool fits = false;  // load ≤ max_load
  double max_load = 0.0;
};

BusLoad compute_bus_load(std::span<const FrameShape> frames, const Bitrates& rates, double cycle_rate_hz,
                         double max_load);

// "joint mode, 7 nodes, classic CAN at 1 Mbit/s, 1000 Hz: 15.7 frames per cycle take 1.985 ms of a 1.000 ms
// cycle (198.5 % load, limit 90 %)".
std::string describe_bus_load(const BusLoad& load, const std::string& what);

}  // namespace ildvs::bus
