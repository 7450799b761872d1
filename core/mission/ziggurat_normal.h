// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Standard normal draws by the ziggurat method (Marsaglia and Tsang 2000, with Doornik's 2005 separation of
// the layer's bits from the uniform's), for the draws made by the thousand: the cells of gusts and process
// noise (docs/uncertainty.md section 3). About 99 % of draws cost one generator step, one multiply and one
// compare; Box-Muller (SeededRandom::normal) costs a logarithm, a square root and a cosine each, which made
// the random numbers of a noisy sample cost more than flying a calm one. Exact in law, not an approximation:
// the rare draws outside the rectangles are accepted or rejected against the density itself.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "mission/seeded_random.h"

namespace pdm {

namespace ziggurat {

// 128 layers of equal area under f(x) = exp(-x^2 / 2), the lowest holding the tail beyond x[1].
inline constexpr std::size_t kLayers = 128;

struct Layers {
  std::array<double, kLayers + 1> x{};  // x[i]: the half-width of layer i (x[0]: of the base with its tail)
  std::array<double, kLayers + 1> f{};  // f(x[i]): the layers' edges on the curve
  std::array<double, kLayers> ratio{};  // x[i + 1] / x[i]: below it a point lies under the curve for sure
  Layers();
};

// A draw's first point from one generator step: its layer (the low 7 bits) and u in [-1, 1) (the top 53).
struct FirstPoint {
  std::size_t layer;
  double u;
};
[[nodiscard]] inline FirstPoint firstPoint(std::uint64_t bits) {
  return {static_cast<std::size_t>(bits & (kLayers - 1)), 2.0 * SeededRandom::unitFromBits(bits) - 1.0};
}

// Computed once, on first use (a function-local static: thread-safe, and never read before it is built).
inline const Layers& layers() {
  static const Layers l;
  return l;
}

// The rest of a draw whose first point (layer i, u in [-1, 1)) fell outside its layer's rectangle.
[[nodiscard]] double beyondRectangle(SeededRandom& rng, std::size_t i, double u);

}  // namespace ziggurat

// One N(0, 1) value from `rng` (one 64-bit step in ~99 % of calls; a pure function of the generator's state).
[[nodiscard]] inline double zigguratNormal(SeededRandom& rng) {
  const ziggurat::Layers& l = ziggurat::layers();
  const auto [i, u] = ziggurat::firstPoint(rng.next());
  if (std::fabs(u) < l.ratio[i]) return u * l.x[i];  // inside the layer's rectangle under the curve
  return ziggurat::beyondRectangle(rng, i, u);
}

}  // namespace pdm
