// SPDX-License-Identifier: GPL-3.0-or-later
// The orienteering readers of io/op_instance.h: the Tsiligirides / Chao layout and OPLib's .oplib in the
// header spellings TSPLIB allows, with coordinates or an explicit matrix, node n becoming waypoint n; errors
// that name the line; the kinematic scenario each becomes, which the scenario loader accepts and which
// survives a save and a load unchanged.
#include "io/op_instance.h"

#include <gtest/gtest.h>

#include "io/scenario_io.h"

namespace pdm {
namespace {

std::string issuesText(const std::vector<LoadIssue>& issues) {
  std::string out;
  for (const LoadIssue& i : issues) out += i.toString() + "\n";
  return out;
}

bool hasIssue(const OpReadResult& r, const std::string& path, const std::string& words) {
  for (const LoadIssue& i : r.issues)
    if (i.path == path && i.message.find(words) != std::string::npos) return true;
  return false;
}

constexpr const char* kTsiligirides = "15 1\n0 0 0\n10 0 0\n\n5 0 7\n5 5 3.5\n";

constexpr const char* kOplib =
    "NAME : tiny-gen1\n"
    "COMMENT: spaced either way\n"
    "TYPE: OP\n"
    "DIMENSION :4\n"
    "COST_LIMIT : 25\n"
    "EDGE_WEIGHT_TYPE: EUC_2D\n"
    "NODE_COORD_SECTION\n"
    "1 0 0\n2 3 4.4\n3 0 2.5\n4 6 0\n"
    "NODE_SCORE_SECTION\n"
    "1 0\n2 5\n3 3\n4 8\n"
    "DEPOT_SECTION\n 1\n -1\nEOF\n";

}  // namespace

TEST(OpInstanceReader, TsiligiridesLayoutHasStartOneAndEndTwo) {
  const OpReadResult r = readTsiligiridesText(kTsiligirides, "tsi");
  ASSERT_TRUE(r.ok()) << issuesText(r.issues);
  const OpInstance& inst = *r.instance;
  EXPECT_EQ(inst.name, "tsi");
  EXPECT_EQ(inst.budget, 15.0);
  EXPECT_EQ(inst.end, 2);
  EXPECT_EQ(inst.distance, DistanceKind::Euclidean);
  EXPECT_EQ(inst.score, (std::vector<double>{0, 0, 7, 3.5}));
  EXPECT_EQ(inst.x, (std::vector<double>{0, 10, 5, 5}));
}

TEST(OpInstanceReader, TsiligiridesErrorsNameTheLine) {
  OpReadResult r = readTsiligiridesText("15 1\n0 0 0\n1 x 0\n", "bad");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasIssue(r, "line 3", "'x' is not a number")) << issuesText(r.issues);
  r = readTsiligiridesText("15 2\n0 0 0\n1 1 0\n", "team");
  EXPECT_TRUE(hasIssue(r, "line 1", "P (the number of paths) must be 1")) << issuesText(r.issues);
  r = readTsiligiridesText("15 1\n0 0 0\n1 1\n", "short");
  EXPECT_TRUE(hasIssue(r, "line 3", "\"x y score\"")) << issuesText(r.issues);
  r = readTsiligiridesText("15 1\n0 0 0\n", "one");
  EXPECT_TRUE(hasIssue(r, "", "at least two points")) << issuesText(r.issues);
  r = readTsiligiridesText("", "empty");
  EXPECT_TRUE(hasIssue(r, "", "empty file")) << issuesText(r.issues);
}

TEST(OpInstanceReader, OplibWithCoordinatesInEitherSpelling) {
  const OpReadResult r = readOplibText(kOplib, "stem");
  ASSERT_TRUE(r.ok()) << issuesText(r.issues);
  const OpInstance& inst = *r.instance;
  EXPECT_EQ(inst.name, "tiny-gen1") << "NAME wins over the file's stem";
  EXPECT_EQ(inst.budget, 25.0);
  EXPECT_EQ(inst.distance, DistanceKind::Euc2d);
  EXPECT_EQ(inst.end, 1) << "one depot: a cycle";
  EXPECT_EQ(inst.score, (std::vector<double>{0, 5, 3, 8}));
  EXPECT_EQ(inst.y[1], 4.4);
}

TEST(OpInstanceReader, OplibExplicitUpperRowMatrixIsSymmetric) {
  const std::string text =
      "NAME: m\nTYPE: OP\nDIMENSION: 3\nCOST_LIMIT: 10\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2\n3\n"
      "NODE_SCORE_SECTION\n1 0\n2 1\n3 2\nDEPOT_SECTION\n1\n-1\nEOF\n";
  const OpReadResult r = readOplibText(text, "m");
  ASSERT_TRUE(r.ok()) << issuesText(r.issues);
  EXPECT_EQ(r.instance->distance, DistanceKind::Matrix);
  EXPECT_EQ(r.instance->matrix, (std::vector<double>{0, 1, 2, 1, 0, 3, 2, 3, 0}));
}

TEST(OpInstanceReader, OplibErrorsNameTheLineOrTheMissingSection) {
  std::string text = kOplib;
  text.replace(text.find("COST_LIMIT : 25\n"), 16, "");
  OpReadResult r = readOplibText(text, "x");
  EXPECT_TRUE(hasIssue(r, "", "COST_LIMIT is missing")) << issuesText(r.issues);

  text = kOplib;
  text.replace(text.find("3 0 2.5"), 7, "9 0 2.5");  // line 10: a node outside 1..4
  r = readOplibText(text, "x");
  EXPECT_TRUE(hasIssue(r, "line 10", "node '9' is not in 1..4")) << issuesText(r.issues);

  text = kOplib;
  text.replace(text.find("EUC_2D"), 6, "MAN_2D");
  r = readOplibText(text, "x");
  EXPECT_TRUE(hasIssue(r, "line 6", "'MAN_2D' is not supported")) << issuesText(r.issues);

  text = kOplib;
  text.replace(text.find("2 5\n"), 4, "2 five\n");
  r = readOplibText(text, "x");
  EXPECT_TRUE(hasIssue(r, "line 14", "'five' is not a number")) << issuesText(r.issues);
  EXPECT_FALSE(r.ok());
}

TEST(OpInstanceReader, ScenarioOfAnInstanceLoadsAndRoundTrips) {
  for (const auto& [text, oplib] :
       {std::pair{std::string(kTsiligirides), false}, {std::string(kOplib), true}}) {
    const OpReadResult r = oplib ? readOplibText(text, "o") : readTsiligiridesText(text, "t");
    ASSERT_TRUE(r.ok());
    const Scenario s = opInstanceScenario(*r.instance);
    ASSERT_TRUE(s.kinematic.has_value());
    ASSERT_EQ(s.waypoints.size(), r.instance->size());
    for (std::size_t i = 0; i < s.waypoints.size(); ++i) {
      EXPECT_EQ(s.waypoints[i].id, static_cast<int>(i + 1)) << "node n is waypoint n";
      EXPECT_EQ(s.waypoints[i].reward, r.instance->score[i]);
    }
    EXPECT_EQ(s.kinematic->end_id, r.instance->end);
    EXPECT_EQ(s.initial_route, (std::vector<int>{1, r.instance->end}));
    const ScenarioLoadResult back = parseScenarioText(writeScenarioText(s), ".");
    ASSERT_TRUE(back.ok()) << issuesText(back.issues);
    EXPECT_EQ(*back.scenario->kinematic, *s.kinematic);
    EXPECT_EQ(back.scenario->waypoints.size(), s.waypoints.size());
  }
}

}  // namespace pdm
