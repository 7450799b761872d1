// SPDX-License-Identifier: GPL-3.0-or-later
// The sectors an interval of headings meets (planning/heading_leg_bound.h), which the completion table and
// the certificate's heading graph both use: a heading on a boundary belongs to the sector it starts, both
// ends of the interval count, intervals wrap round, and one that holds every heading meets them all.
#include <gtest/gtest.h>

#include <numbers>

#include "planning/heading_leg_bound.h"

namespace pdm {

TEST(SectorsMet, CountsBothEndsAndWrapsRound) {
  constexpr double kQuarter = 0.5 * std::numbers::pi;  // 4 sectors of 90 degrees
  const SectorSpan inside = sectorsMet({0.1, 0.2}, 4);
  EXPECT_EQ(inside.first, 0);
  EXPECT_EQ(inside.count, 1);
  // The upper end on a boundary: the sector it starts holds it too.
  const SectorSpan to_boundary = sectorsMet({0.1, kQuarter}, 4);
  EXPECT_EQ(to_boundary.first, 0);
  EXPECT_EQ(to_boundary.count, 2);
  // Below 0 and past 2 pi: modulo the turn.
  const SectorSpan wrapped = sectorsMet({-0.1, 0.1}, 4);
  EXPECT_EQ(wrapped.first, 3);
  EXPECT_EQ(wrapped.count, 2);
  const SectorSpan beyond = sectorsMet({4.0 * kQuarter + 0.1, 5.0 * kQuarter + 0.1}, 4);
  EXPECT_EQ(beyond.first, 0);
  EXPECT_EQ(beyond.count, 2);
  const SectorSpan all = sectorsMet(HeadingInterval::all(), 4);
  EXPECT_EQ(all.first, 0);
  EXPECT_EQ(all.count, 4);
  EXPECT_EQ(sectorsMet({0.0, 3.9 * kQuarter * 2.0}, 4).count, 4) << "never more than every sector";
}

}  // namespace pdm
