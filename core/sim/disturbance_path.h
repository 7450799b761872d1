// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The random paths of one uncertainty sample on a fixed 1 s grid from its origin (docs/uncertainty.md section
// 3): gusts (added to the mean wind) and process noise (random-walk rates of SoC and temperatures), held
// constant within each cell. Cells are indexed by mission time, never by integrator step, so the same prefix
// in the same sample always meets the same values and the prefix cache stays valid per sample. Cells are
// generated on first use by a pure generator (cell k from cell k-1 and k): the values never depend on the
// order or thread of access. Thread-safe; shared read-only by the simulators of one sample.
#include <cmath>
#include <cstddef>
#include <functional>
#include <mutex>
#include <vector>

#include "sim/block_vector.h"
#include "sim/wind.h"

namespace pdm {

struct DisturbanceCell {
  WindVector gust;              // added to the mean wind
  double soc_rate_per_s = 0.0;  // dSoC/dt added over the cell
  double battery_temp_rate_kps = 0.0;
  double motor1_temp_rate_kps = 0.0;
  double motor2_temp_rate_kps = 0.0;
};

class DisturbancePath {
 public:
  static constexpr double kCell_s = 1.0;
  // Cells are made and read 32 at a time: one lock and one generator call per chunk, not per cell (the
  // cells past a flight's end are pure functions of their index: making them early changes nothing).
  static constexpr std::size_t kChunk = 32;
  // Cells first .. first + count - 1 into out, cell k from cell k - 1 and k (`previous`: cell first - 1,
  // nullptr for first = 0); must be a pure function of its arguments. In batches: one call per chunk.
  using Generator = std::function<void(std::size_t first, std::size_t count, const DisturbanceCell* previous,
                                       DisturbanceCell* out)>;

  DisturbancePath(double origin_s, bool gusts, bool noise, Generator generator);

  [[nodiscard]] double origin() const { return origin_s_; }
  [[nodiscard]] bool hasGusts() const { return gusts_; }
  [[nodiscard]] bool hasNoise() const { return noise_; }
  // The cell holding mission time t (t before the origin: the first cell).
  [[nodiscard]] std::size_t cellIndex(double t_s) const {
    if (!(t_s > origin_s_)) return 0;
    // A time on a boundary belongs to the cell it starts (the 1e-9 absorbs rounding of origin + k).
    return static_cast<std::size_t>(std::floor((t_s - origin_s_) / kCell_s + 1e-9));
  }
  [[nodiscard]] double cellStart(std::size_t k) const { return origin_s_ + static_cast<double>(k) * kCell_s; }
  // The first cell boundary after t (the origin while t is before it, within 1e-9 s).
  [[nodiscard]] double nextCellStart(double t_s) const {
    return t_s < origin_s_ - 1e-9 ? origin_s_ : cellStart(cellIndex(t_s) + 1);
  }
  [[nodiscard]] DisturbanceCell cell(std::size_t k) const;
  // Cells first .. first + count - 1 into out[0 .. count - 1] in one lock (a reader walking a flight's
  // cells takes them in chunks, into a buffer of its own).
  void copyCells(std::size_t first, std::size_t count, DisturbanceCell* out) const;
  // The integral of the gusts over [t0, t1]: the drift they add to the ground position.
  [[nodiscard]] WindVector gustDisplacement(double t0_s, double t1_s) const;
  // The largest |gust| over the first `cells` cells (for admissible planning bounds).
  [[nodiscard]] double maxGust(std::size_t cells) const;

 private:
  void extendTo(std::size_t k) const;  // under mutex_

  double origin_s_;
  bool gusts_, noise_;
  Generator generator_;
  mutable std::mutex mutex_;
  // Blocks, not a vector: growing it never moves the cells (the generator reads the previous one by
  // reference) and never reallocates one large block per sample, whose fresh pages cost more than the cells.
  mutable BlockVector<DisturbanceCell, 256> cells_;
  // maxGust's answer for its largest count so far: the simulator asks it for every segment of a fenced
  // flight in gusts, always over the same horizon, so the scan runs once per sample.
  mutable std::size_t max_gust_cells_ = 0;
  mutable double max_gust_ = 0.0;
};

}  // namespace pdm
