// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Deviation bands computed once and shared by flights (docs/mission_loop.md#dm-decisions): the flights of
// `bench loop`'s modes on one truth seed coincide until the fault, so the band of the take-off route is the
// same Monte Carlo in each. Keyed by the exact bytes of the band's inputs (DecisionMaker builds the key), so
// a hit returns the very curves a computation would. One cache per DM world (a scenario without its faults
// and truth block, with one uncertainty block): the key does not hold the scenario. Thread-safe: a key
// asked for by several threads at once is computed by the first, the others wait for its result.
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "uncertainty/banded_curves.h"

namespace pdm {

class BandCache {
 public:
  using Curves = std::shared_ptr<const BandedCurves>;  // null: the Monte Carlo gave no curves

  // The curves stored under `key`, computing them with `compute` when absent (an exception thrown by
  // `compute` reaches every caller waiting for that key, and the key is forgotten).
  [[nodiscard]] Curves getOrCompute(const std::string& key, const std::function<Curves()>& compute);

  [[nodiscard]] long computed() const;  // calls of `compute` that returned
  [[nodiscard]] long hits() const;      // answers from the cache (or from another thread's computation)

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_future<Curves>> bands_;
  long computed_ = 0;
  long hits_ = 0;
};

}  // namespace pdm
