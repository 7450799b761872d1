// SPDX-License-Identifier: GPL-3.0-or-later
// BlockVector (sim/block_vector.h): appending never moves an element, indexing crosses blocks, and clear()
// keeps the blocks, so a reused vector hands out the same storage.
#include "sim/block_vector.h"

#include <gtest/gtest.h>

namespace pdm {

TEST(BlockVector, AppendingNeverMovesAnElement) {
  BlockVector<int, 16> v;
  v.push_back(7);
  const int* first = &v[0];
  for (int i = 1; i < 1000; ++i) v.push_back(i * 3);
  EXPECT_EQ(&v[0], first);
  EXPECT_EQ(v[0], 7);
  ASSERT_EQ(v.size(), 1000u);
  for (int i = 1; i < 1000; ++i) ASSERT_EQ(v[static_cast<std::size_t>(i)], i * 3) << i;
  // Neighbours within a block are contiguous; across a block boundary they need not be.
  EXPECT_EQ(&v[15] - &v[14], 1);
}

TEST(BlockVector, ClearKeepsTheBlocksForReuse) {
  BlockVector<double, 8> v;
  for (int i = 0; i < 20; ++i) v.push_back(i);
  const double* ninth = &v[9];
  v.clear();
  EXPECT_EQ(v.size(), 0u);
  for (int i = 0; i < 10; ++i) v.push_back(-i);
  EXPECT_EQ(&v[9], ninth);
  EXPECT_EQ(v[9], -9.0);
}

}  // namespace pdm
