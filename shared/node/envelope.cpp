#include "node/envelope.hpp"

#include <algorithm>
#include <cmath>

namespace ildvs::node {

EnvelopeCheck check_envelope(const StateEnvelope& e, const StateVector& x) noexcept {
  EnvelopeCheck out;
  double worst = 0.0;  // largest excess in margins
  for (int i = 0; i < kStateSize; ++i) {
    double excess = std::max({0.0, e.lower[i] - x[i], x[i] - e.upper[i]});
    if (!std::isfinite(x[i])) excess = std::numeric_limits<double>::infinity();
    if (!(excess > 0.0)) continue;
    const double in_margins = excess / e.margin[i];
    if (out.inside || in_margins > worst) {
      worst = in_margins;
      out.inside = false;
      out.dimension = i;
      out.block = block_of(i);
      out.excess = excess;
    }
  }
  if (!out.inside) {
    const double t = std::clamp(1.0 - worst, 0.0, 1.0);
    out.weight = t * t * (3.0 - 2.0 * t);
  }
  return out;
}

}  // namespace ildvs::node
