// SPDX-License-Identifier: GPL-3.0-or-later
// pdm-embed-example SCENARIO: plans the scenario with the default planner and prints the JSON object that
// `pdm plan SCENARIO --json` prints. Exit 0 with a route, 1 when none gets home, 2 on bad input.
#include <pdm/pdm.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: pdm-embed-example SCENARIO\n";
    return 2;
  }
  try {
    pdm::api::PlanRequest request;
    request.scenario = pdm::api::loadScenario(argv[1]);
    const pdm::api::PlanReport report = pdm::api::plan(request);
    std::cout << pdm::api::toJson(report) << "\n";
    return report.has_solution ? 0 : 1;
  } catch (const pdm::Error& e) {
    std::cerr << "pdm-embed-example: " << e.what() << "\n";
    return 2;
  }
}
