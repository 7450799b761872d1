// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A cell's measured capacity cycle after cycle (`pdm battery aging`, docs/battery.md). Plain value
// type; io/capacity_history_reader fills it. Cycle numbers are the file's (increasing, not necessarily
// consecutive); capacities in Ah.
#include <string>
#include <vector>

namespace pdm {

struct CapacityHistory {
  std::string file;
  std::vector<int> cycle;
  std::vector<double> capacity_ah;
  [[nodiscard]] std::size_t size() const { return cycle.size(); }
};

}  // namespace pdm
