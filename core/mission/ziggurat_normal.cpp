// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/ziggurat_normal.h"

namespace pdm::ziggurat {
namespace {

// The published R and V of 128 layers (Marsaglia and Tsang 2000); the layer edges follow from them.
constexpr double kR = 3.442619855899;
constexpr double kV = 9.91256303526217e-3;

double density(double x) {
  return std::exp(-0.5 * x * x);
}

// A draw from the tail |x| > R with the sign given (Marsaglia 1964).
double tail(SeededRandom& rng, bool negative) {
  double x = 0.0, y = 0.0;
  do {
    x = -std::log(1.0 - rng.uniform01()) / kR;  // 1 - u in (0, 1]: the logarithm is finite
    y = -std::log(1.0 - rng.uniform01());
  } while (y + y < x * x);
  return negative ? -(kR + x) : kR + x;
}

}  // namespace

Layers::Layers() {
  x[0] = kV / density(kR);
  x[1] = kR;
  for (std::size_t i = 2; i < kLayers; ++i)
    x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + density(x[i - 1])));
  x[kLayers] = 0.0;
  for (std::size_t i = 0; i <= kLayers; ++i) f[i] = density(x[i]);
  for (std::size_t i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
}

double beyondRectangle(SeededRandom& rng, std::size_t i, double u) {
  const Layers& l = layers();
  while (true) {
    if (i == 0) return tail(rng, u < 0.0);
    // The wedge: accept x where a uniform height within the layer lies under f(x).
    const double x = u * l.x[i];
    const double fx = density(x);
    const double f_bottom = l.f[i] / fx, f_top = l.f[i + 1] / fx;
    if (f_top + rng.uniform01() * (f_bottom - f_top) < 1.0) return x;
    // Rejected: a new first point, as zigguratNormal draws it.
    const FirstPoint p = firstPoint(rng.next());
    i = p.layer;
    u = p.u;
    if (std::fabs(u) < l.ratio[i]) return u * l.x[i];
  }
}

}  // namespace pdm::ziggurat
