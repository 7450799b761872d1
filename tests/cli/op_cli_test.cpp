// SPDX-License-Identifier: GPL-3.0-or-later
// The orienteering literature end to end (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files, docs/benchmarks.md): `pdm import` of a
// Tsiligirides / Chao .txt and of an .oplib into a kinematic scenario that `pdm validate` accepts and
// `pdm plan` solves (its reward counts the start and the end); broken files exit 2 naming the file and the
// line; `pdm bench op` on a folder with a references table: exact proves a tiny instance, every route is
// re-checked, and a broken table exits 2 naming its line.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "cli_temp_dir.h"
#include "io/scenario_io.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::CliTempDir;
using test::readWholeFile;
using test::runPdm;

// Five points: start (0,0), end (10,0), scores 7 at (5,0), 3 at (5,5), 9 far off at (50,50). With Tmax 15
// either of the near ones fits alone (10, 14.1) but not both (17.1): the optimum is the 7, route 1,3,2.
constexpr const char* kTiny = "15 1\n0 0 0\n10 0 0\n5 0 7\n5 5 3\n50 50 9\n";

constexpr const char* kOplib =
    "NAME : tiny\nTYPE: OP\nDIMENSION :4\nCOST_LIMIT : 25\nEDGE_WEIGHT_TYPE: EUC_2D\n"
    "NODE_COORD_SECTION\n1 0 0\n2 3 4.4\n3 0 2.5\n4 6 0\n"
    "NODE_SCORE_SECTION\n1 1\n2 5\n3 3\n4 8\nDEPOT_SECTION\n 1\n -1\nEOF\n";

void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace

TEST(OpCli, ImportsTsiligiridesIntoAKinematicScenarioThatPlans) {
  CliTempDir dir("op_import_txt");
  write(dir / "tiny.txt", kTiny);
  auto r = runPdm("import " + dir.quoted("tiny.txt") + " -o " + dir.quoted("tiny.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 waypoints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kinematic"), std::string::npos) << r.out;
  EXPECT_EQ(runPdm("validate " + dir.quoted("tiny.json")).exit_code, 0);
  const ScenarioLoadResult s = loadScenarioFile(dir / "tiny.json");
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s.scenario->kinematic.has_value());
  EXPECT_EQ(s.scenario->kinematic->end_id, 2);
  EXPECT_EQ(s.scenario->kinematic->budget, 15.0);
  EXPECT_EQ(s.scenario->findWaypoint(5)->reward, 9.0) << "node n is waypoint n";

  r = runPdm("plan " + dir.quoted("tiny.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reward"], 7.0) << r.out;
  EXPECT_EQ(j["route"], nlohmann::json::parse("[3, 2]")) << r.out;

  r = runPdm("simulate " + dir.quoted("tiny.json") + " --route 3,2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no physics to fly"), std::string::npos) << r.err;
}

TEST(OpCli, ImportsOplibWithTheDepotsScore) {
  CliTempDir dir("op_import_oplib");
  write(dir / "tiny.oplib", kOplib);
  auto r = runPdm("import " + dir.quoted("tiny.oplib") + " -o " + dir.quoted("tiny.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runPdm("plan " + dir.quoted("tiny.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every node fits in 25 (1 -> 3 -> 2 -> 4 -> 1 is 3 + 4 + 5 + 6 = 18 on EUC_2D): 1 + 5 + 3 + 8.
  EXPECT_EQ(nlohmann::json::parse(r.out)["reward"], 17.0) << r.out;
}

TEST(OpCli, BrokenInstancesExitTwoNamingTheFileAndTheLine) {
  CliTempDir dir("op_import_broken");
  write(dir / "bad.txt", "15 1\n0 0 0\n1 x 0\n");
  auto r = runPdm("import " + dir.quoted("bad.txt") + " -o " + dir.quoted("out.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.txt: line 3: 'x' is not a number"), std::string::npos) << r.err;
  std::string broken = kOplib;
  broken.replace(broken.find("2 5\n"), 4, "2 -5\n");
  write(dir / "bad.oplib", broken);
  r = runPdm("import " + dir.quoted("bad.oplib") + " -o " + dir.quoted("out.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.oplib"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("score below 0"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
}

TEST(OpCli, BenchOpProvesAndRechecksEveryRoute) {
  CliTempDir dir("op_bench");
  write(dir / "classic" / "Tsiligirides_1" / "tiny.txt", kTiny);
  write(dir / "classic" / "references.csv",
        "instance,Tmax,reference,type,source\nTsiligiridesOP1/tiny,15,7,best-known,\"a test, quoted\"\n");
  const auto r =
      runPdm("bench op " + dir.quoted("") + " --budgets 0.5 --planners exact,lns --out " + dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readWholeFile(dir / "out" / "op_tables.md");
  EXPECT_NE(md.find("| TsiligiridesOP1/tiny | 5 | 15 | 7 |"), std::string::npos) << md;
  EXPECT_NE(md.find("exact 7 proven"), std::string::npos) << md;
  EXPECT_NE(md.find("2 of 2 passed"), std::string::npos) << md;
  const std::string routes = readWholeFile(dir / "out" / "op_routes.csv");
  EXPECT_NE(routes.find("TsiligiridesOP1/tiny,exact,7,10,15,ok,\"1,3,2\""), std::string::npos) << routes;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "op_tables.csv"));
}

TEST(OpCli, BenchOpRefusesABrokenTableNamingItsLine) {
  CliTempDir dir("op_bench_broken");
  write(dir / "Tsiligirides_1" / "tiny.txt", kTiny);
  write(dir / "references.csv", "instance,Tmax,reference,type,source\nTsiligiridesOP1/tiny,15,7,maybe,x\n");
  auto r = runPdm("bench op " + dir.quoted("") + " --out " + dir.quoted("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("references.csv:2: type must be"), std::string::npos) << r.err;
  write(dir / "references.csv", "instance,Tmax,reference,type,source\nTsiligiridesOP1/tiny,20,7,optimal,x\n");
  r = runPdm("bench op " + dir.quoted("") + " --out " + dir.quoted("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the table's budget 20 is not the file's 15"), std::string::npos) << r.err;
  r = runPdm("bench op " + dir.quoted("nowhere") + " --out " + dir.quoted("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no references.csv"), std::string::npos) << r.err;
}

}  // namespace pdm
