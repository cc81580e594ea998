#include "bus_factory.hpp"

#include <sstream>
#include <stdexcept>

#include "bus/fault_names.hpp"
#include "bus/make_robot_bus.hpp"

namespace ildvs::controld {

std::unique_ptr<bus::RobotBus> open_controld_bus(const BusConfig& c) {
  if (c.backend == "loopback") return std::make_unique<bus::LoopbackRobot>(c.loopback);
  return bus::make_robot_bus(c.hardware);
}

std::string describe_health(const bus::BusHealth& h) {
  std::ostringstream o;
  o << h.frames_sent << " frames sent, " << h.frames_received << " received, " << h.errors << " errors, "
    << (h.faults == bus::bus_fault_none ? "no faults" : "faults " + bus::fault_names(h.faults));
  if (h.foreign_dropped > 0) o << ", " << h.foreign_dropped << " foreign datagrams dropped";
  return o.str();
}

}  // namespace ildvs::controld
