// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A route as a rung's fast model (mission/flight_model.h, LegEstimator) sees it: the state the aircraft
// reaches each waypoint in and the energy of every leg, kept up to date from the first changed position on,
// so that a heuristic can price inserting, removing or reordering waypoints without the simulator. A value
// type; borrows the leg memo (which must outlive it and be used by one thread).
#include <vector>

#include "planning/leg_memo.h"

namespace pdm {

class PlannedRoute {
 public:
  PlannedRoute(LegMemo& legs, int terminal_id) : legs_(&legs), home_(terminal_id) { set({}); }

  // Replaces the waypoints (home excluded) and replans from the first one that differs.
  void set(const std::vector<int>& body);
  [[nodiscard]] const std::vector<int>& body() const { return body_; }
  [[nodiscard]] double energy() const { return energy_j_; }  // of the whole route, home leg included
  [[nodiscard]] bool flyable() const { return flyable_; }

  // The energy the route would draw more with `id` inserted before position `pos` (0..size()): the two new
  // legs and the next leg, which starts from a new heading, against the legs they replace; +inf when a new
  // leg cannot be flown. The legs after that change by their heading too; their change is left out.
  [[nodiscard]] double insertionEnergy(int id, std::size_t pos) const;
  // The energy saved by removing the waypoint at `pos`, priced the same way.
  [[nodiscard]] double removalSaving(std::size_t pos) const;

 private:
  [[nodiscard]] Kinematics arrivalBefore(std::size_t pos) const;  // where the leg into body[pos] starts
  [[nodiscard]] int idAt(std::size_t pos) const { return pos < body_.size() ? body_[pos] : home_; }
  [[nodiscard]] int idBefore(std::size_t pos) const { return pos == 0 ? -1 : body_[pos - 1]; }

  LegMemo* legs_;
  int home_;
  std::vector<int> body_;
  std::vector<Kinematics> at_;  // at_[i]: arrival at body_[i]
  std::vector<double> leg_j_;   // leg_j_[i]: the leg into idAt(i) (i = size(): home)
  double energy_j_ = 0.0;
  bool flyable_ = true;
};

}  // namespace pdm
