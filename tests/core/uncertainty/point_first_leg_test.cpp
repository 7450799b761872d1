// SPDX-License-Identifier: GPL-3.0-or-later
// The per-sample bounds of risk-aware planning bound a node's first legs from the node's point
// (BoundOptions::point_first_legs, docs/uncertainty.md section 5) instead of planning each in the sample's
// wind. On the planning samples of paper-10wp-uncertain and random-15wp-s1 with the preset (winds of 3 +- 1
// m/s from 250 +- 20 degrees, and paper-10 in a 10 m/s wind), over every leg of every prefix of up to two
// waypoints: the point bound never exceeds the energy or the heat the simulator spends on the leg, it is
// never above the planned bound (so its node and child bounds are never below the planned ones, and no node
// the planned bounds keep is cut), and it is not vacuous.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

#include "mission/route_evaluator.h"
#include "planning/leg_cost_bound.h"
#include "planning/route_bounds.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty_test_support.h"

namespace pdm {
namespace {

// `wind_mps` > 0: the preset's wind that strong (its direction and spread kept).
std::shared_ptr<const ReplanningProblem> pointLegProblem(const std::string& name, int samples,
                                                         double wind_mps = 0.0) {
  const Scenario preset = test::bundledScenario("paper-10wp-uncertain");
  Scenario s = test::bundledScenario(name);
  s.environment = preset.environment;
  s.uncertainty = preset.uncertainty;
  if (wind_mps > 0.0) s.environment->wind->speed_mps = wind_mps;
  ChanceOptions c;
  c.samples = samples;
  c.risk = 0.05;
  c.seed = s.simulation.seed;
  c.threads = 1;
  return chanceConstrainedProblem(buildReplanningProblem(s), *s.uncertainty, c);
}

// Every leg of every prefix of up to `depth` waypoints on one sample: f(prefix, start state, target id,
// outcome of prefix + target).
using PointLegVisitor =
    std::function<void(const std::vector<int>&, const VehicleState&, int, const Evaluation&)>;
void forEachShortLeg(const std::shared_ptr<const ReplanningProblem>& p, std::size_t depth,
                     const PointLegVisitor& f) {
  RouteEvaluator ev(p);
  std::vector<int> prefix;
  std::function<void(const VehicleState&)> walk = [&](const VehicleState& state) {
    std::vector<int> targets = p->candidates;
    targets.push_back(p->home_id);
    for (int id : targets) {
      if (std::find(prefix.begin(), prefix.end(), id) != prefix.end()) continue;
      prefix.push_back(id);
      const Evaluation e = id == p->home_id ? ev.evaluate(prefix) : ev.evaluatePrefix(prefix);
      prefix.pop_back();
      f(prefix, state, id, e);
      if (id == p->home_id || !e.feasible || prefix.size() + 1 >= depth) continue;
      prefix.push_back(id);
      walk(*e.end);
      prefix.pop_back();
    }
  };
  walk(p->start);
}

}  // namespace

TEST(PointFirstLegs, NeverAboveTheFlownLegNorThePlannedBound) {
  long legs = 0, heat_legs = 0;
  double ratio_sum = 0.0, planned_sum = 0.0;
  struct Setting {
    const char* name;
    double wind_mps;
  };
  // The preset's 3 m/s, and 10 m/s (the along-track bound matters most in a strong wind).
  for (const Setting& c :
       {Setting{"paper-10wp", 0.0}, Setting{"random-15wp-s1", 0.0}, Setting{"paper-10wp", 10.0}}) {
    const auto problem = pointLegProblem(c.name, 12, c.wind_mps);
    for (std::size_t i = 0; i < problem->chance->samples.size(); i += 3) {
      SCOPED_TRACE(std::string(c.name) + " wind " + std::to_string(c.wind_mps) + " sample " +
                   std::to_string(i));
      const auto& sample = problem->chance->samples[i];
      RouteBounds::Options point_options;
      point_options.point_first_legs = true;
      const RouteBounds planned(sample), point(sample, point_options);
      forEachShortLeg(
          sample, 3,
          [&](const std::vector<int>& prefix, const VehicleState& from, int id, const Evaluation& e) {
            const LegCost p = point.firstLeg(from, id);
            const LegCost q = planned.firstLeg(from, id);
            ASSERT_TRUE(std::isfinite(p.energy_j));
            if (q.flyable) {
              EXPECT_LE(p.energy_j, q.energy_j) << "leg to " << id << " after " << prefix.size();
              EXPECT_LE(p.heat_j, q.heat_j) << "leg to " << id << " after " << prefix.size();
            }
            if (!e.feasible)
              return;  // a failed leg stops anywhere; the search never relies on its bound then
            ++legs;
            const double spent_energy = point.energyBudget(from) - point.energyBudget(*e.end);
            const double spent_heat = point.heatBudget(from) - point.heatBudget(*e.end);
            EXPECT_LE(p.energy_j, spent_energy) << "leg to " << id << " after " << prefix.size();
            if (std::isfinite(p.heat_j)) {
              ++heat_legs;
              EXPECT_LE(p.heat_j, spent_heat) << "leg to " << id << " after " << prefix.size();
            }
            if (spent_energy > 0.0) {
              ratio_sum += p.energy_j / spent_energy;
              planned_sum += q.energy_j / spent_energy;
            }
          });
    }
  }
  EXPECT_GT(legs, 800);
  EXPECT_GT(heat_legs, 100);
  // Not vacuous: measured 0.55 of the energy the leg takes on average (the planned bound: 0.98; 0.46 with
  // the wind's speed alone instead of its component along the leg); the point bound knows no turn.
  EXPECT_GT(ratio_sum / static_cast<double>(legs), 0.5);
  std::cout << "[ figures  ] point first legs: " << legs << " legs, mean bound / spent: point "
            << ratio_sum / static_cast<double>(legs) << ", planned "
            << planned_sum / static_cast<double>(legs) << "\n";
}

// The node bounds with point first legs are never below the planned ones: beam and exact cut no node, and
// rank no child lower, because of the cheaper bound alone (they may fly more).
TEST(PointFirstLegs, NodeAndChildBoundsAreNeverBelowThePlannedOnes) {
  long nodes = 0;
  const auto problem = pointLegProblem("random-15wp-s1", 6);
  for (std::size_t i = 0; i < problem->chance->samples.size(); i += 2) {
    const auto& sample = problem->chance->samples[i];
    RouteBounds::Options point_options;
    point_options.point_first_legs = true;
    const RouteBounds planned(sample), point(sample, point_options);
    forEachShortLeg(sample, 3,
                    [&](const std::vector<int>& prefix, const VehicleState&, int id, const Evaluation& e) {
                      if (!e.feasible || id == sample->home_id) return;
                      std::vector<int> done = prefix;
                      done.push_back(id);
                      std::vector<int> open;
                      for (int c : sample->candidates)
                        if (std::find(done.begin(), done.end(), c) == done.end()) open.push_back(c);
                      const NodeBounds a = point.evaluate(*e.end, open), b = planned.evaluate(*e.end, open);
                      ++nodes;
                      EXPECT_GE(a.upper_bound, b.upper_bound);
                      EXPECT_TRUE(a.home_reachable || !b.home_reachable);
                      ASSERT_EQ(a.child_bound.size(), b.child_bound.size());
                      for (std::size_t c = 0; c < a.child_bound.size(); ++c)
                        EXPECT_GE(a.child_bound[c], b.child_bound[c]);
                    });
  }
  EXPECT_GT(nodes, 100);
}

}  // namespace pdm

namespace pdm {

// The along-track claim itself, where it is tight: every leg of paper-10's planning samples in a 10 m/s
// wind (no gusts) flies its constant-speed stretch for at least the time the bound gives, i.e. its air path
// v1 (T - speed change) is at least LegCostBound::airPathAlong of the ground length left; and on some legs
// (a tailwind) the bound is within 5 % of the air path flown, so a bound tighter than the geometry allows
// would fail here.
TEST(PointFirstLegs, AlongWindAirPathIsBelowTheAirPathFlown) {
  const auto problem = pointLegProblem("paper-10wp", 12, 10.0);
  long legs = 0;
  double tightest = 0.0;
  for (std::size_t i = 0; i < problem->chance->samples.size(); i += 3) {
    const auto& sample = problem->chance->samples[i];
    ASSERT_FALSE(sample->disturbance && sample->disturbance->hasGusts());
    const LegCostBound bound(*sample);
    const double accel = sample->model->params().accel_mps2, wind = sample->sim_options.wind.speed();
    forEachShortLeg(
        sample, 3, [&](const std::vector<int>&, const VehicleState& from, int id, const Evaluation& e) {
          if (!e.feasible) return;
          const Waypoint& to = sample->waypoint(id);
          const double v0 = from.airspeed_mps, v1 = to.airspeed_mps;
          const double accel_s = std::abs(v1 - v0) > 1e-6 ? std::abs(v1 - v0) / accel : 0.0;
          const double flown_air = v1 * (e.end->t_s - from.t_s - accel_s);
          const double d = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
          const double reach = 0.5 * (v0 + v1) * accel_s + wind * accel_s + 2.0;
          const double ground = d - reach + 1.0;
          if (!(d > 1.01 * reach) || !(ground > 0.0)) return;
          const double spread = std::asin(reach / d) * (1.0 + 1e-6) + 1e-9;
          const double air =
              bound.airPathAlong(ground, v1, (to.x_m - from.x_m) / d, (to.y_m - from.y_m) / d, spread);
          ++legs;
          EXPECT_LE(air, flown_air + 1.0) << "leg to " << id;
          tightest = std::max(tightest, air / flown_air);
        });
  }
  EXPECT_GT(legs, 200);
  EXPECT_GT(tightest, 0.95);
  std::cout << "[ figures  ] along-track air path: " << legs << " legs, tightest bound / flown " << tightest
            << "\n";
}

}  // namespace pdm
