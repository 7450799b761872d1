// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The node bound of the completion table (docs/planning.md section 8). For a search node and the waypoint it
// would fly to next: the most reward a completion can still collect, found by trying the sets of open
// waypoints to leave out in order of increasing reward — the first set whose completion's energy bound
// (first leg + planning/sector_completion_table.h) fits the node's energy budget gives the bound, since
// every set worth more was shown not to fit. With it an upper bound on the margin completions of that reward
// can keep (no more than their state of charge at landing, which the energy left bounds), so that ties of
// reward are cut too (route_score.h). Borrows the table and the budget; stateless, thread-safe.
#include <cstdint>
#include <limits>
#include <vector>

#include "model/battery_model.h"
#include "planning/battery_energy_budget.h"
#include "planning/sector_completion_table.h"

namespace pdm {

class SubsetCompletionBound {
 public:
  // Sets of left-out waypoints tried per first waypoint before settling for the reward of the next untried
  // one (still an upper bound, as every set worth more was tried).
  static constexpr int kMaxSetsTried = 4096;

  struct Result {
    double reward = -std::numeric_limits<double>::infinity();  // of the completion's waypoints; -inf: none
    double margin = std::numeric_limits<double>::infinity();   // >= the margin of those worth `reward`
    bool below = false;  // nothing worth `at_least` fits (reward is then only known to be below it)
  };

  // `rewards[i]`: of problem.candidates[i].
  SubsetCompletionBound(const SectorCompletionTable& table, const BatteryEnergyBudget& budget,
                        const BatteryModel& battery, std::vector<double> rewards);

  // Completions that fly next to candidate `first` (first leg's energy bound `first_energy`, reached with a
  // heading in `arrival`) and then through open candidates only (`open`, bit i: candidates[i]; `first` in it)
  // on `budget` joules (BatteryEnergyBudget::energyAbove at the node). The reward includes `first`'s.
  // Completions worth less than `at_least` need not be told apart: when none worth at least that fits,
  // the result's reward is some value below it.
  [[nodiscard]] Result viaFirst(std::uint32_t open, std::size_t first, double first_energy,
                                const HeadingInterval& arrival, double budget,
                                double at_least = -std::numeric_limits<double>::infinity()) const;
  // >= the margin of a flight that spends at least `energy` of `budget` joules (its SoC at landing).
  [[nodiscard]] double marginAfter(double budget, double energy) const;

 private:
  const SectorCompletionTable* table_;
  const BatteryEnergyBudget* budget_;
  const BatteryModel* battery_;
  std::vector<double> rewards_;
  // Rewards are whole numbers (as every generated and bundled scenario's): sums are then exact, and a bound
  // equal to the best reward can be trusted to be a tie. Otherwise bounds get a rounding margin.
  bool whole_rewards_ = true;
};

}  // namespace pdm
