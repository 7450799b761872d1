// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Admissible bounds of the kinematic rung (planning/kinematic_model.h, mission/node_bounds.h) on what a
// search node — a point at a waypoint with so much of the budget left and some waypoints still open — can
// still collect on its way to the end: reachability through shortest paths (a waypoint is worth counting
// only when start -> it -> end fits the budget left), sharpened (BoundOptions::strong) by the
// linear-programming relaxation of the orienteering problem (planning/orienteering_lp.h), which also prices
// each first leg by its reduced cost, and rounded down to what a sum of the rewards can be (a multiple of
// their greatest common divisor). The margin of every route of the kinematic point is 1, so the margin
// bounds stay +inf. Copies what it needs of the model; evaluate() may be
// called from several threads (the LP is guarded by a mutex).
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "mission/node_bounds.h"
#include "planning/orienteering_symmetry.h"

namespace pdm {

class KinematicModel;
class OrienteeringLp;

class KinematicBounds : public NodeBoundSource {
 public:
  KinematicBounds(const KinematicModel& model, const BoundOptions& options);
  ~KinematicBounds() override;

  [[nodiscard]] NodeBounds evaluate(const VehicleState& state, const std::vector<int>& unvisited,
                                    double cutoff) const override;

 private:
  std::size_t n_ = 0;
  std::vector<int> ids_;
  std::vector<double> reward_;
  std::vector<double> length_;    // n x n
  std::vector<double> shortest_;  // n x n, closed under shortest paths (rounded lengths break the triangle)
  std::size_t end_ = 0;
  double budget_ = 0.0, tolerance_ = 0.0;
  double reward_gcd_ = 0.0;                       // > 0: every reward is a whole multiple of it
  std::unique_ptr<OrienteeringLp> lp_;            // BoundOptions::strong only
  std::vector<OrienteeringSymmetry> symmetries_;  // of the instance (orbital branching)
  long node_limit_ = 500;  // branch-and-bound nodes per bound below the start (none at the start)
  std::function<bool()> stop_requested_;  // BoundOptions::stop_requested
  mutable std::mutex lp_mutex_;

  [[nodiscard]] std::size_t indexOf(int id) const;
  // A completion's reward rounded down to what a sum of rewards can be.
  [[nodiscard]] double roundDown(double completion) const;
  void sharpen(const VehicleState& s, std::size_t v, const std::vector<std::size_t>& items,
               const std::vector<char>& reachable, bool end_open, double left, double cutoff,
               NodeBounds& out) const;
};

}  // namespace pdm
