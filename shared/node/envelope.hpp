// The part of the NODE's state space the demonstrations cover, and how far a state lies outside it (issue
// 11). Off the demonstrations the network extrapolates with nothing to hold it: a belief that drifts there
// can run metres away with its box features far outside the image. The model file carries this envelope so
// the controller can fade σ out as the integrated belief leaves it.
//
// The envelope is per dimension of x = (f, p, r) (node/state_map.hpp): the demonstrations' smallest and
// largest value of every sample, and a margin beyond them. A state's weight is
//     w = min_i s(1 − e_i / m_i),   e_i = max(0, lower_i − x_i, x_i − upper_i),   s(t) = t²(3 − 2t) on [0, 1]
// (smoothstep: 1 with zero slope at the bound, 0 with zero slope at bound + margin), so w = 1 inside the
// bounds, falls smoothly to 0 at bounds + margin, and the dimension furthest out (in margins) sets it.
//
// check_envelope() is pure, allocation-free and noexcept: the controller calls it every period.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>

#include "names/enum_names.hpp"
#include "node/state_map.hpp"

namespace ildvs::node {

// The three blocks of the state, for saying which one left the envelope.
enum class StateBlock : std::uint8_t { none, features, position, orientation };

inline constexpr names::EnumName<StateBlock> state_block_names[] = {{StateBlock::none, "none"},
                                                                    {StateBlock::features, "features"},
                                                                    {StateBlock::position, "position"},
                                                                    {StateBlock::orientation, "orientation"}};
static_assert(names::enum_names_complete(state_block_names, StateBlock::orientation));

constexpr std::string_view to_string(StateBlock b) {
  return names::enum_name(state_block_names, b);
}

// The block state dimension i (0 … kStateSize − 1) belongs to.
constexpr StateBlock block_of(int i) {
  return i < kPositionOffset ? StateBlock::features
                             : (i < kOrientationOffset ? StateBlock::position : StateBlock::orientation);
}

struct StateEnvelope {
  // Per-dimension bounds in state units (f: 100·box/image, p: cm, r: 100·half-angle vector). An infinite
  // bound means "unbounded" (hand-built models); trained models have finite bounds.
  StateVector lower = StateVector::Constant(-std::numeric_limits<double>::infinity());
  StateVector upper = StateVector::Constant(std::numeric_limits<double>::infinity());
  // How far beyond a bound the weight reaches 0, state units, positive and finite.
  StateVector margin = StateVector::Ones();

  // Every bound finite.
  bool bounded() const { return lower.allFinite() && upper.allFinite(); }
};

struct EnvelopeCheck {
  double weight = 1.0;  // 1 inside the bounds, smoothly down to 0 at bounds + margin and beyond
  bool inside = true;   // every dimension within [lower, upper]
  // When outside: the dimension furthest out in margins (the one that sets the weight), its block and its
  // distance beyond its bound in state units. dimension −1, block none, excess 0 when inside.
  int dimension = -1;
  StateBlock block = StateBlock::none;
  double excess = 0.0;
};

// A NaN or infinite component counts as infinitely far out (weight 0).
EnvelopeCheck check_envelope(const StateEnvelope& envelope, const StateVector& x) noexcept;

}  // namespace ildvs::node
