// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/fractional_knapsack.h"

#include <algorithm>
#include <limits>

namespace pdm {

double fractionalKnapsack(std::vector<KnapsackItem>& items, double capacity) {
  double value = 0.0;
  // Free items first: everything of non-positive weight is in the optimum and only widens the capacity.
  auto paid =
      std::partition(items.begin(), items.end(), [](const KnapsackItem& i) { return i.weight <= 0.0; });
  for (auto it = items.begin(); it != paid; ++it) {
    value += it->value;
    capacity -= it->weight;
  }
  if (capacity < 0.0) return -std::numeric_limits<double>::infinity();
  // Then by value per unit weight (cross-multiplied: no division by tiny weights).
  std::sort(paid, items.end(), [](const KnapsackItem& a, const KnapsackItem& b) {
    return a.value * b.weight > b.value * a.weight;
  });
  for (auto it = paid; it != items.end() && capacity > 0.0; ++it) {
    if (it->weight <= capacity) {
      value += it->value;
      capacity -= it->weight;
    } else {
      value += it->value * (capacity / it->weight);
      capacity = 0.0;
    }
  }
  return value;
}

}  // namespace pdm
