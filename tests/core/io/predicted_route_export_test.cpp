// SPDX-License-Identifier: GPL-3.0-or-later
// exportPredictedRoute: the file holds the writer's text with the simulator's arrivals, and an unwritable
// path still returns the prediction with saveRouteFile's reason.
#include "io/predicted_route_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io_test_support.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

namespace fs = std::filesystem;

TEST(PredictedRouteExport, WritesTheRouteWithThePredictedArrivals) {
  const auto problem = buildReplanningProblem(test::twoWaypointScenario(1500, 2500, 300, 30, 20));
  const fs::path dir = fs::temp_directory_path() / ("pdm_predicted_export_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  RouteExportOptions options;
  options.format = RouteFormat::Csv;
  const PredictedRouteExport r = exportPredictedRoute(*problem, {2, 1}, options, dir / "r.csv");
  ASSERT_TRUE(r.written) << r.error;
  ASSERT_TRUE(r.prediction.outcome.ok());
  ASSERT_EQ(r.prediction.arrivals.size(), 2u);
  EXPECT_TRUE(r.prediction.arrivals[1].t_s);

  RouteExport e;
  e.scenario = problem->scenario;
  e.route = {2, 1};
  e.arrivals = predictRoute(*problem, {2, 1}).arrivals;
  e.options = options;
  EXPECT_EQ(test::fileText(dir / "r.csv"), writeRouteCsv(e));

  const PredictedRouteExport bad = exportPredictedRoute(*problem, {2, 1}, options, dir / "missing" / "r.csv");
  EXPECT_FALSE(bad.written);
  EXPECT_NE(bad.error.find("cannot create a file in"), std::string::npos) << bad.error;
  EXPECT_EQ(bad.prediction.arrivals.size(), 2u) << "the prediction is made before the file is written";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pdm
