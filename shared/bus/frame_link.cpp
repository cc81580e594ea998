#include "bus/frame_link.hpp"

#include "bus/error_frames.hpp"

namespace ildvs::bus {

bool FrameLink::send(const CanFrame& frame) noexcept {
  switch (transport_.send(frame)) {
    case TxResult::sent:
      ++health_.frames_sent;
      return true;
    case TxResult::queue_full:
      return failed(bus_fault_tx_overflow);
    case TxResult::error:
      break;
  }
  return failed(bus_fault_io_error);
}

bool FrameLink::receive(CanFrame& out) noexcept {
  // Bounded: a storm of error frames cannot keep the RT thread here (the rest waits for the next cycle).
  for (int i = 0; i < 64; ++i) {
    switch (transport_.receive(out)) {
      case RxResult::empty:
        return false;
      case RxResult::error:
        return failed(bus_fault_io_error);
      case RxResult::frame:
        break;
    }
    if (!out.error) {
      ++health_.frames_received;
      return true;
    }
    ++health_.errors;
    health_.faults |= faults_from_error_frame(out);
  }
  return false;
}

BusHealth FrameLink::health() const noexcept {
  BusHealth h = health_;
  h.foreign_dropped = transport_.foreign_dropped();
  // Frames the kernel dropped before we read them were lost feedback: an I/O fault, reported until reset.
  if (transport_.receive_drops() > drops_at_reset_) h.faults |= bus_fault_io_error;
  return h;
}

void FrameLink::clear_faults() noexcept {
  health_.faults = bus_fault_none;
  health_.emergency_code = 0;
  health_.emergency_node = 0;
  drops_at_reset_ = transport_.receive_drops();
}

}  // namespace ildvs::bus
