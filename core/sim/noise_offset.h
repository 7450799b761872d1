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
#include <limits>

#include "sim/block_vector.h"
#include "sim/disturbance_path.h"
#include "sim/vehicle_state.h"

namespace pdm {

class NoiseOffset {
 public:
  // The path's noise, the SoC rate turned into charge by `charge_per_soc_c` (the bulk capacity); nullptr or
  // a path without noise: inactive.
  void setPath(const DisturbancePath* path, double charge_per_soc_c);
  [[nodiscard]] bool active() const { return path_ != nullptr; }
  // Adds sign * Z(t) to the noisy components of the state array y (bulk charge, battery and motor
  // temperatures); before the origin Z is 0. Inline: every right-hand side of a noisy sample calls it.
  void apply(double t_s, double* y, double sign) {
    if (!path_ || !(t_s > path_->origin())) return;
    if (t_s != last_t_s_) refresh(t_s);
    y[kQb] += sign * last_z_[0];
    y[kBatteryTemp] += sign * last_z_[1];
    y[kMotor1Temp] += sign * last_z_[2];
    y[kMotor2Temp] += sign * last_z_[3];
  }

 private:
  using Components = std::array<double, 4>;  // q_b, battery temperature, motor 1, motor 2
  void extendTo(std::size_t k);
  void refresh(double t_s);  // last_z_ = Z(t_s)

  const DisturbancePath* path_ = nullptr;
  double charge_per_soc_c_ = 0.0;
  struct Cell {
    Components start;  // Z at the start of the cell
    Components rate;   // dZ/dt within it
  };
  BlockVector<Cell, 256> cells_;  // blocks: growing it never copies the cells or maps a new large block
  // Z at the last time asked for: a Jacobian by differences asks seven times at one time.
  double last_t_s_ = std::numeric_limits<double>::quiet_NaN();
  Components last_z_{};
};

}  // namespace pdm
