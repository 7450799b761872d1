// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::simulate: the JSON of `pdm simulate --json` and the table of `simulate --csv` / `--legs`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api_test_support.h"

namespace pdm::api {
namespace {

namespace fs = std::filesystem;

// A CSV file as its header names and its rows of numbers (an empty cell is NaN).
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

Csv readCsv(const fs::path& path) {
  std::ifstream in(path);
  Csv csv;
  std::string line, cell;
  std::getline(in, line);
  for (std::istringstream s(line); std::getline(s, cell, ',');) csv.names.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream s(line);
    while (std::getline(s, cell, ',')) row.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    if (line.back() == ',') row.push_back(std::nan(""));
    csv.rows.push_back(row);
  }
  return csv;
}

void expectSameTable(const Table& t, const Csv& csv) {
  ASSERT_GE(csv.names.size(), 1u);
  EXPECT_EQ(t.names, csv.names);
  ASSERT_EQ(t.rows(), csv.rows.size());
  for (std::size_t k = 0; k < csv.rows.size(); ++k)
    for (std::size_t c = 0; c < csv.names.size(); ++c) {
      const double a = t.columns[c][k], b = csv.rows[k][c];
      if (std::isnan(b))
        EXPECT_TRUE(std::isnan(a)) << csv.names[c] << " row " << k;
      else
        EXPECT_EQ(a, b) << csv.names[c] << " row " << k;  // the CSV holds the shortest exact text
    }
}

TEST(ApiSimulate, ARouteGivesTheJsonAndTablesOfPdmSimulate) {
  const fs::path dir = fs::temp_directory_path() / ("pdm_api_sim_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = test::scenarioPath("paper-10wp.json");
  const Flight f = simulate({test::scenario("paper-10wp.json"), {4, 8, 9, 7, 1}});
  EXPECT_EQ(f.status, "ok");
  const nlohmann::json cli = test::pdmJson("simulate " + path + " --route 4,8,9,7,1 --json --csv " +
                                           (dir / "t.csv").string() + " --legs " + (dir / "l.csv").string());
  EXPECT_EQ(nlohmann::json::parse(toJson(f)), cli);
  expectSameTable(f.trajectory, readCsv(dir / "t.csv"));
  expectSameTable(f.legs, readCsv(dir / "l.csv"));
  fs::remove_all(dir);
}

TEST(ApiSimulate, WithoutARouteItFliesTheInitialRoute) {
  const Flight f = simulate({test::scenario("paper-08wp.json"), {}});
  EXPECT_EQ(nlohmann::json::parse(toJson(f)),
            test::pdmJson("simulate " + test::scenarioPath("paper-08wp.json") + " --json"));
  EXPECT_EQ(f.trajectory.column("t_s").front(), 0.0);
}

TEST(ApiSimulate, ARouteThatDoesNotEndAtHomeIsRejected) {
  try {
    (void)simulate({test::scenario("paper-08wp.json"), {4, 5}});
    FAIL();
  } catch (const ConfigurationError& e) {
    EXPECT_EQ(e.where(), "route");
  }
  EXPECT_THROW((void)simulate({test::scenario("paper-08wp.json"), {99, 1}}), ConfigurationError);
}

}  // namespace
}  // namespace pdm::api
