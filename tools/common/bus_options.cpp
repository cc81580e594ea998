#include "common/bus_options.hpp"

#include <stdexcept>

#include "bus/bus_config.hpp"
#include "config/yaml_config.hpp"

namespace ildvs::tools {

void add_bus_options(cli::ArgParser& args, BusOptions& o) {
  args.option("--config", o.config, "YAML file with a top-level bus: section (e.g. config/bus.yaml)");
  args.choice("--backend", o.backend, {"socketcan", "udp"}, "override bus.backend");
  args.option("--interface", o.interface, "override bus.interface (socketcan)");
  args.choice("--protocol", o.protocol, {"pose", "joint"}, "override bus.protocol");
  args.choice("--can-fd", o.can_fd, {"true", "false"}, "override bus.can_fd");
  args.option("--rate", o.rate_hz,
              "control cycle rate, Hz (the bus-load check and the integration step use it)");
}

bus::BusSettings load_bus_settings(const BusOptions& o) {
  if (o.config.empty()) throw std::invalid_argument("--config is required");
  if (!(o.rate_hz > 0.0 && o.rate_hz <= 10000.0))
    throw std::invalid_argument("--rate must be in (0, 10000] Hz");
  const config::Node root = config::Node::load_file(o.config);
  const config::Node section = root.child("bus");
  bus::BusSettings s = bus::parse_bus_config(section, o.rate_hz);
  section.reject_unknown_keys();
  if (!o.backend.empty())
    s.transport.kind = o.backend == "udp" ? bus::TransportKind::udp : bus::TransportKind::socketcan;
  if (!o.interface.empty()) s.transport.interface = o.interface;
  if (!o.protocol.empty()) s.protocol = o.protocol == "joint" ? bus::Protocol::joint : bus::Protocol::pose;
  if (!o.can_fd.empty()) s.can_fd = o.can_fd == "true";
  if (s.can_fd && s.bitrates.data_bps <= 0.0) s.bitrates.data_bps = 5e6;  // FD requested on the command line
  const std::string problem = bus::check_settings(s);
  if (!problem.empty())
    throw std::invalid_argument(o.config + " with the command-line overrides: " + problem);
  return s;
}

}  // namespace ildvs::tools
