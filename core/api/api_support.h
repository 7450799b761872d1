// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small helpers the public API's implementation shares: the thread count a request's 0 means, the public
// mirror of a point of no return, and bridging a std::stop_token to the core's stop flags. Internal.
#include <atomic>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "mission/point_of_no_return.h"
#include "mission/scenario.h"
#include "pdm/values.h"

namespace pdm::api {

// `threads` of a request: 0 means the machine's.
[[nodiscard]] int threadsOr(int threads);

[[nodiscard]] api::PointOfNoReturn publicNoReturn(const pdm::PointOfNoReturn& p);

// A route to fly after the fault must name waypoints of the scenario and end at home; else
// ConfigurationError (where(): "route").
void checkRoute(const pdm::Scenario& scenario, const std::vector<int>& route);

// Throws ConfigurationError(field + " " + rule, field) unless ok.
void require(bool ok, const char* field, const std::string& rule);

// Sets `flag` when `token` is stopped, for as long as this object lives (an std::stop_callback wrapper).
class StopFlag {
 public:
  explicit StopFlag(const std::stop_token& token)
      : callback_(token, [this] { flag_.store(true, std::memory_order_relaxed); }) {}
  [[nodiscard]] const std::atomic<bool>* flag() const { return &flag_; }
  [[nodiscard]] bool stopped() const { return flag_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
  std::stop_callback<std::function<void()>> callback_;
};

}  // namespace pdm::api
