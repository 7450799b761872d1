// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small helpers the public API's implementation shares: the thread count a request's 0 means, the public
// mirror of a point of no return, and bridging a std::stop_token to the core's WorkControl. Internal.
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "mission/point_of_no_return.h"
#include "mission/scenario.h"
#include "parallel/work_control.h"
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

// Stops `control()` when `token` is stopped, for as long as this object lives (an std::stop_callback
// wrapper).
class StopBridge {
 public:
  explicit StopBridge(const std::stop_token& token, WorkControl control = {})
      : control_(std::move(control)), callback_(token, [c = control_] { c.requestStop(); }) {}
  [[nodiscard]] const WorkControl& control() const { return control_; }
  [[nodiscard]] bool stopped() const { return control_.stopRequested(); }

 private:
  WorkControl control_;  // before callback_, which may run in its constructor
  std::stop_callback<std::function<void()>> callback_;
};

}  // namespace pdm::api
