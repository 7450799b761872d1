// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The fractional knapsack: the largest value a set of items can reach when any fraction of an item may be
// taken, under one capacity. Items of weight <= 0 (a cooling leg in the thermal balance) are always taken
// and their margin is added back to the capacity, which keeps the relaxation an upper bound. A pure function.
#include <vector>

namespace pdm {

struct KnapsackItem {
  double value = 0.0;   // >= 0
  double weight = 0.0;  // any sign
};

// The optimum of the LP relaxation; -infinity when even the items of negative weight leave the capacity
// below zero (no subset fits). Reorders `items`.
[[nodiscard]] double fractionalKnapsack(std::vector<KnapsackItem>& items, double capacity);

}  // namespace pdm
