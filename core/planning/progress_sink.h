// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Progress of a running planner (docs/planning.md section 7), as plain structs. The planner calls report() from
// its own thread; an implementation that forwards to a GUI must be thread-safe. A report only informs: to
// stop, request a stop of the planner's StopCondition (its WorkControl token); a request made during a
// report stops the search at once (it then returns the best route found so far).
#include <vector>

namespace pdm {

struct ProgressReport {
  long iteration = 0;
  long calls = 0;
  long legs = 0;
  double elapsed_s = 0.0;
  double fraction = -1.0;          // share of the search done, in [0, 1]; -1 when unknown
  bool has_solution = false;
  double best_reward = 0.0;
  std::vector<int> best_route;
};

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void report(const ProgressReport& progress) = 0;
};

}  // namespace pdm
