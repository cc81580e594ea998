#include "bus/bus_load.hpp"

#include <cstdio>

namespace ildvs::bus {

unsigned classic_frame_bits(std::uint8_t len, bool extended) {
  const unsigned g = extended ? 54 : 34;
  const unsigned data = 8u * len;
  return data + g + 13 + (g + data - 1) / 4;
}

double frame_time_s(const FrameShape& s, const Bitrates& r) {
  if (!s.fd) return classic_frame_bits(s.len, s.extended) / r.nominal_bps;
  // Arbitration phase: SOF, 11-bit id (29-bit: id, SRR, IDE, 18-bit extension), RRS, IDE, FDF, res, BRS.
  const unsigned arb = s.extended ? 1 + 11 + 1 + 1 + 18 + 1 + 1 + 1 : 1 + 11 + 1 + 1 + 1 + 1 + 1;
  const unsigned arb_stuffed = arb + (arb - 1) / 4;
  const unsigned tail = 1 + 1 + 1 + 7 + 3;  // CRC delimiter, ACK slot, ACK delimiter, EOF, intermission
  // Data phase: ESI, DLC, data (dynamically stuffed), stuff count (4 bits + fixed stuff bit), CRC with a
  // fixed stuff bit every 4 bits.
  const unsigned data = 8u * s.len;
  const unsigned crc = s.len > 16 ? 21 : 17;
  const unsigned dynamic = 1 + 4 + data;
  const unsigned data_phase = dynamic + (dynamic - 1) / 4 + 4 + crc + (4 + crc + 3) / 4;
  const double data_bps = (s.brs && r.data_bps > 0) ? r.data_bps : r.nominal_bps;
  return (arb_stuffed + tail) / r.nominal_bps + data_phase / data_bps;
}

BusLoad compute_bus_load(std::span<const FrameShape> frames, const Bitrates& rates, double cycle_rate_hz,
                         double max_load) {
  BusLoad l;
  l.cycle_s = 1.0 / cycle_rate_hz;
  l.max_load = max_load;
  for (const auto& f : frames) {
    l.busy_s_per_cycle += f.per_cycle * frame_time_s(f, rates);
    l.frames_per_cycle += f.per_cycle;
  }
  l.load = l.busy_s_per_cycle / l.cycle_s;
  l.fits = l.load <= max_load;
  return l;
}

std::string describe_bus_load(const BusLoad& l, const std::string& what) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: %.1f frames per cycle take %.3f ms of a %.3f ms cycle (%.1f %% load, limit %.0f %%)",
                what.c_str(), l.frames_per_cycle, l.busy_s_per_cycle * 1e3, l.cycle_s * 1e3, l.load * 100.0,
                l.max_load * 100.0);
  return buf;
}

}  // namespace ildvs::bus
