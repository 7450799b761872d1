// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/profile_drag_table.h"
#include "support/test_units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pdm {
namespace {

using test::kDeg;

// cd = 0.01 + 0.001 alpha_deg + 1e-8 Re at the nodes: bilinear interpolation of a bilinear function is exact.
ProfileDragTable planeTable() {
  const std::vector<double> alpha = {0, 4, 10};
  const std::vector<double> re = {1e5, 5e5, 1e6};
  std::vector<std::vector<double>> cd;
  for (double r : re) {
    std::vector<double> row;
    for (double a : alpha) row.push_back(0.01 + 0.001 * a + 1e-8 * r);
    cd.push_back(row);
  }
  return ProfileDragTable(alpha, re, cd, "plane");
}

TEST(ProfileDragTable, ReturnsTableValuesAtTheNodes) {
  const ProfileDragTable t({0, 2}, {1e5, 2e5}, {{0.01, 0.02}, {0.03, 0.05}});
  EXPECT_DOUBLE_EQ(t.cd(0.0, 1e5), 0.01);
  EXPECT_DOUBLE_EQ(t.cd(2 * kDeg, 1e5), 0.02);
  EXPECT_DOUBLE_EQ(t.cd(0.0, 2e5), 0.03);
  EXPECT_DOUBLE_EQ(t.cd(2 * kDeg, 2e5), 0.05);
}

TEST(ProfileDragTable, CellCentreIsTheMeanOfItsCorners) {
  const ProfileDragTable t({0, 2}, {1e5, 2e5}, {{0.01, 0.02}, {0.03, 0.05}});
  EXPECT_NEAR(t.cd(1 * kDeg, 1.5e5), (0.01 + 0.02 + 0.03 + 0.05) / 4, 1e-15);
}

TEST(ProfileDragTable, BilinearFunctionIsReproducedExactlyBetweenNodes) {
  const auto t = planeTable();
  for (double a : {0.5, 3.0, 4.0, 7.25, 9.9})
    for (double re : {1.2e5, 5e5, 7.7e5, 9.99e5})
      EXPECT_NEAR(t.cd(a * kDeg, re), 0.01 + 0.001 * a + 1e-8 * re, 1e-14) << a << " deg, Re " << re;
}

TEST(ProfileDragTable, UsesTheMagnitudeOfAlpha) {
  const auto t = planeTable();
  EXPECT_DOUBLE_EQ(t.cd(-3 * kDeg, 3e5), t.cd(3 * kDeg, 3e5));
  EXPECT_NEAR(t.cd(-3 * kDeg, 3e5), 0.01 + 0.003 + 3e-3, 1e-14);
}

TEST(ProfileDragTable, ClampsBothAxesToTheTableRange) {
  const auto t = planeTable();
  EXPECT_DOUBLE_EQ(t.cd(40 * kDeg, 5e5), t.cd(10 * kDeg, 5e5));
  EXPECT_DOUBLE_EQ(t.cd(2 * kDeg, 1e3), t.cd(2 * kDeg, 1e5));
  EXPECT_DOUBLE_EQ(t.cd(2 * kDeg, 1e9), t.cd(2 * kDeg, 1e6));
  EXPECT_DOUBLE_EQ(t.cd(-90 * kDeg, 0.0), 0.01 + 0.01 + 1e-3);
}

TEST(ProfileDragTable, SinglePointAxesGiveAConstant) {
  const ProfileDragTable t({0}, {1e6}, {{0.007}});
  EXPECT_DOUBLE_EQ(t.cd(0.2, 1e4), 0.007);
  EXPECT_DOUBLE_EQ(t.cd(-0.1, 5e6), 0.007);
}

TEST(ProfileDragTable, EmptyTableContributesNoDrag) {
  const ProfileDragTable t;
  EXPECT_TRUE(t.empty());
  EXPECT_EQ(t.cd(0.1, 1e6), 0.0);
}

TEST(ProfileDragTable, NanInputGivesNan) {
  EXPECT_TRUE(std::isnan(planeTable().cd(std::nan(""), 1e6)));
}

TEST(ProfileDragTable, KeepsAxesValuesAndSource) {
  const auto t = planeTable();
  EXPECT_EQ(t.alphaDeg(), (std::vector<double>{0, 4, 10}));
  EXPECT_EQ(t.reynolds(), (std::vector<double>{1e5, 5e5, 1e6}));
  EXPECT_EQ(t.values().size(), 3u);
  EXPECT_EQ(t.source(), "plane");
}

TEST(ProfileDragTable, RejectsAxesThatAreNotStrictlyIncreasing) {
  EXPECT_THROW(ProfileDragTable({0, 2, 2}, {1e5}, {{0.01, 0.02, 0.03}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0, 4, 2}, {1e5}, {{0.01, 0.02, 0.03}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0}, {2e5, 1e5}, {{0.01}, {0.02}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0, std::nan("")}, {1e5}, {{0.01, 0.02}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({}, {1e5}, {{}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0}, {}, {}), std::invalid_argument);
}

TEST(ProfileDragTable, RejectsATableThatIsNotRectangular) {
  EXPECT_THROW(ProfileDragTable({0, 2}, {1e5, 2e5}, {{0.01, 0.02}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0, 2}, {1e5, 2e5}, {{0.01, 0.02}, {0.03}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0, 2}, {1e5}, {{0.01, 0.02, 0.03}}), std::invalid_argument);
  EXPECT_THROW(ProfileDragTable({0, 2}, {1e5}, {{0.01, INFINITY}}), std::invalid_argument);
}

TEST(ProfileDragTable, ErrorNamesTheProblem) {
  try {
    ProfileDragTable({0, 4, 2}, {1e5}, {{0.01, 0.02, 0.03}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_deg is not strictly increasing at index 2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pdm
