// The fault groups, one file each (faults_<group>.cpp): each holds its faults and their catalog rows, and
// fault_catalog.cpp lists the groups in the order `ildvs fault run` injects them.
#pragma once

#include <span>

#include "fault_catalog.hpp"

namespace ildvs::tools::fault {

std::span<const Fault> features_faults();
std::span<const Fault> process_faults();
std::span<const Fault> command_faults();
std::span<const Fault> stop_faults();
std::span<const Fault> bus_faults();
std::span<const Fault> file_faults();

}  // namespace ildvs::tools::fault
