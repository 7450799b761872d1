// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A growable sequence stored in blocks of kBlock elements. Appending never moves an element (references
// stay valid, as in std::deque) and allocates once per block: libstdc++'s deque allocates once per 512
// bytes, i.e. every 8-10 of a sample's 1 s disturbance cells, which made those allocations a tenth of the
// cost of a noisy sample (docs/benchmarks.md). Not thread-safe; its owner locks.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace pdm {

template <class T, std::size_t kBlock>
class BlockVector {
 public:
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] T& operator[](std::size_t i) { return (*blocks_[i / kBlock])[i % kBlock]; }
  [[nodiscard]] const T& operator[](std::size_t i) const { return (*blocks_[i / kBlock])[i % kBlock]; }
  void push_back(const T& value) {
    if (size_ == blocks_.size() * kBlock) blocks_.push_back(std::make_unique<std::array<T, kBlock>>());
    (*this)[size_++] = value;
  }
  void clear() { size_ = 0; }  // keeps the blocks for the next use

 private:
  std::vector<std::unique_ptr<std::array<T, kBlock>>> blocks_;
  std::size_t size_ = 0;
};

}  // namespace pdm
