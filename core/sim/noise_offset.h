// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The process noise of an uncertainty sample in closed form (docs/simulator.md#numerics). Its rates are
// held per 1 s cell of the sample's DisturbancePath, so their integral Z(t) from the path's origin is
// continuous and piecewise linear. The integrator carries u = y - Z(t) instead of the state y: du/dt =
// f(t, u + Z(t)) has no jump where a cell begins (f the right-hand side without noise), so the integrator
// needs no restart for noise, while y = u + Z(t) is the same random walk. Z is cached per cell as the
// flight reaches it. One per simulator (not thread-safe); reads the shared path, which must outlive it.
#include <array>
#include <cstddef>
#include <deque>

#include "sim/disturbance_path.h"

namespace pdm {

class NoiseOffset {
 public:
  // The path's noise, the SoC rate turned into charge by `charge_per_soc_c` (the bulk capacity); nullptr or
  // a path without noise: inactive.
  void setPath(const DisturbancePath* path, double charge_per_soc_c);
  [[nodiscard]] bool active() const { return path_ != nullptr; }
  // Adds sign * Z(t) to the noisy components of the state array y (bulk charge, battery and motor
  // temperatures); before the origin Z is 0.
  void apply(double t_s, double* y, double sign);

 private:
  using Components = std::array<double, 4>;  // q_b, battery temperature, motor 1, motor 2
  void extendTo(std::size_t k);

  const DisturbancePath* path_ = nullptr;
  double charge_per_soc_c_ = 0.0;
  struct Cell {
    Components start;  // Z at the start of the cell
    Components rate;   // dZ/dt within it
  };
  std::deque<Cell> cells_;  // a deque: growing it never copies the cells or maps a new block
};

}  // namespace pdm
