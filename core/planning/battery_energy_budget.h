// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Upper bounds, from the battery circuit alone, on what the pack can still give (docs/planning.md section 5):
// the electrical energy it can deliver before end of discharge, and the highest terminal voltage it can
// show, both as functions of the bulk charge q_b. Used by admissible route bounds, so every number here
// errs on the large side. Built once per problem; immutable afterwards and safe to share between threads.
#include <vector>

#include "model/battery_model.h"

namespace pdm {

class BatteryEnergyBudget {
 public:
  // `q_start_c`: the highest bulk charge the search can see (the replanning start state's).
  BatteryEnergyBudget(const BatteryModel& battery, double q_start_c);

  // Upper bound on the energy (J) the pack can deliver to the load while its bulk charge falls from `q_b_c`
  // to any charge at which the mission can still end: int_{q_floor}^{q_b} V_b(q) dq. Why it bounds:
  // the terminal voltage V <= V_b (the RC-pair charges stay >= 0 while discharging) and the bulk charge
  // falls by i + V/Rp >= i, so int V i dt <= int V_b (-dq_b).
  [[nodiscard]] double energyAbove(double q_b_c) const;
  // The inverse of energyAbove: the largest bulk charge (C) whose energyAbove is at most `energy_j` (>= 0).
  // A flight that left at most `energy_j` of this bound ends with no more bulk charge than this.
  [[nodiscard]] double chargeWithEnergyAbove(double energy_j) const;
  // Upper bound on the terminal voltage (V) at every bulk charge <= `q_b_c` (charge only falls).
  [[nodiscard]] double maxVoltage(double q_b_c) const;
  // Lowest bulk charge (C) at which a flight can still end: SoC >= 0 and V_b >= VEOD (since V <= V_b).
  [[nodiscard]] double floorCharge() const { return q_floor_; }

 private:
  [[nodiscard]] double cellAt(double q, std::size_t* index) const;

  double q_lo_ = 0.0;  // grid start (SoC 0)
  double dq_ = 1.0;    // grid step
  double q_floor_ = 0.0;
  std::vector<double> voltage_;     // V_b at the grid nodes
  std::vector<double> cell_max_;    // upper bound of V_b within each cell
  std::vector<double> prefix_max_;  // max of cell_max_ over cells 0..i
  std::vector<double> energy_;      // int_{q_floor}^{q_i} of cell_max_ (0 below the floor)
};

}  // namespace pdm
