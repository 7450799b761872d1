// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The planners the program offers, with their declared parameters and capabilities, as data: the GUI
// builds its forms from it, the CLI its --planner and --param handling. A plain value, built by
// makePlannerRegistry(); no global state.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planning/planner.h"
#include "planning/planner_params.h"

namespace pdm {

struct PlannerInfo {
  std::string name;          // as on the command line: bt, bt-safe, pf, exact, ...
  std::string title;         // for menus
  std::string description;
  std::vector<ParamSpec> params;
  bool anytime = true;
  bool deterministic = true;
  bool exact = false;        // proves optimality when it finishes
  std::function<std::unique_ptr<Planner>(const PlannerParams&)> make;
};

class PlannerRegistry {
 public:
  void add(PlannerInfo info) { planners_.push_back(std::move(info)); }
  [[nodiscard]] const std::vector<PlannerInfo>& planners() const { return planners_; }
  [[nodiscard]] const PlannerInfo* find(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;
  // The declared parameters with their defaults, ready for set().
  [[nodiscard]] PlannerParams paramsFor(const std::string& name) const;
  // Throws std::invalid_argument for an unknown name.
  [[nodiscard]] std::unique_ptr<Planner> create(const std::string& name, const PlannerParams& params) const;

  std::string default_planner = "exact";

 private:
  std::vector<PlannerInfo> planners_;
};

[[nodiscard]] PlannerRegistry makePlannerRegistry();

}  // namespace pdm
