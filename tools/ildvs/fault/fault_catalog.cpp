#include "fault_catalog.hpp"

#include <vector>

#include "fault_groups.hpp"

namespace ildvs::tools::fault {

std::span<const Fault> all_faults() {
  static const std::vector<Fault> faults = [] {
    std::vector<Fault> all;
    for (const auto group :
         {features_faults(), process_faults(), command_faults(), bus_faults(), file_faults()})
      all.insert(all.end(), group.begin(), group.end());
    return all;
  }();
  return faults;
}

}  // namespace ildvs::tools::fault
