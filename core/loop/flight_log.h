// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The event log of a flight (docs/formats.md#flights-and-campaigns, `pdm fly --log`): one JSON object per line, in time
// order, each with a `type` and `t_s`. Only mission-time values go in (never a wall-clock value), and
// numbers are written in their shortest round-trip form, so the same seed gives the same log byte for
// byte. Not thread-safe.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop/belief_filter.h"
#include "loop/decision_maker.h"
#include "loop/deviation_trigger.h"
#include "loop/fault_detector.h"
#include "loop/truth_sample.h"
#include "sim/simulator.h"

namespace pdm {

class FlightLog {
 public:
  explicit FlightLog(bool enabled = true) : enabled_(enabled) {}

  void truthEvent(const TruthEvent& e);
  void detection(const FaultDiagnosis& d, bool false_alarm);
  void deviation(const DeviationFiring& f);
  void replan(const Decision& d, double effective_s);
  void routeCommanded(double t_s, const std::vector<int>& route);

  [[nodiscard]] const std::vector<std::string>& lines() const { return lines_; }
  [[nodiscard]] std::vector<std::string> take() { return std::move(lines_); }

 private:
  void add(const nlohmann::ordered_json& j);
  static nlohmann::ordered_json belief(const BeliefSummary& b);

  bool enabled_;
  std::vector<std::string> lines_;
};

}  // namespace pdm
