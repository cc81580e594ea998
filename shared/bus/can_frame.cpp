#include "bus/can_frame.hpp"

#include <algorithm>

namespace ildvs::bus {

bool same_wire_frame(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.len == b.len && a.fd == b.fd && a.extended == b.extended && a.error == b.error &&
         (!a.fd || a.brs == b.brs) && std::equal(a.data.begin(), a.data.begin() + a.len, b.data.begin());
}

}  // namespace ildvs::bus
