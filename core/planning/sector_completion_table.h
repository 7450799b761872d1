// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The cheapest way home through every set of candidates (docs/planning.md section 8): for each subset S of the
// candidates, each candidate j outside it and each sector of headings the aircraft may reach j with, a lower
// bound on the energy of the legs from j through all of S (in the best order) and home. A Held-Karp dynamic
// programme over the leg bounds of planning/heading_leg_bound.h, where a leg flown from a heading sector
// reaches the next waypoint in the sectors its arrival interval covers — so turns and helix circles are
// priced along the whole completion, not just its first leg. Exponential in the number m of candidates:
// 2^m m Q floats, built only when they fit the memory cap. Immutable after construction, thread-safe.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mission/replanning_problem.h"
#include "parallel/worker_pool.h"
#include "planning/heading_leg_bound.h"

namespace pdm {

class SectorCompletionTable {
 public:
  struct Options {
    // Q: heading sectors of 360 / Q degrees, at most: the largest divisor of 360 up to it that fits.
    int sectors = 24;
    std::size_t max_bytes = 64u << 20;  // the table is not built beyond this
    static constexpr int kMaxCandidates = 24;
    [[nodiscard]] std::optional<std::string> problem() const;  // why the options cannot be used
  };

  // Whether the table of a problem with `candidates` candidates fits the options' memory cap (with one
  // sector at least), and with how many sectors it is then built.
  [[nodiscard]] static bool fits(std::size_t candidates, const Options& options);
  [[nodiscard]] static int sectorsFor(std::size_t candidates, const Options& options);
  [[nodiscard]] static std::size_t bytesFor(std::size_t candidates, int sectors);

  // Borrows `legs` (and `pool`, which may be null) only while building; the table does not depend on the
  // pool's thread count. Throws std::invalid_argument when the table does not fit.
  SectorCompletionTable(const ReplanningProblem& problem, const HeadingLegBound& legs, const Options& options,
                        WorkerPool* pool = nullptr);

  // <= the energy (J) of every flight from candidate position `j` (index into problem.candidates), reached
  // with a heading in `arrival`, through exactly the candidates of `set` (bit i: problem.candidates[i]; j not
  // in it) in any order and then home; +inf when no such flight exists.
  [[nodiscard]] double completion(std::uint32_t set, std::size_t j, const HeadingInterval& arrival) const;
  [[nodiscard]] std::size_t candidates() const { return m_; }
  [[nodiscard]] int sectors() const { return q_; }

 private:
  [[nodiscard]] std::size_t at(std::uint32_t set, std::size_t j, int sector) const {
    return (static_cast<std::size_t>(set) * m_ + j) * static_cast<std::size_t>(q_) +
           static_cast<std::size_t>(sector);
  }
  // The sectors an interval covers: first sector and count (count q_ when it holds every heading).
  void sectors(const HeadingInterval& in, int& first, int& count) const;
  // The legs out of every (candidate, sector) (defined in the .cpp): what the Held-Karp recursion reads.
  struct SectorLegs;
  [[nodiscard]] SectorLegs sectorLegs(const HeadingLegBound& legs, const std::vector<std::size_t>& wp,
                                      WorkerPool* pool) const;
  // The entries of one set (every j outside it, every sector) from those of the sets one smaller; `any`
  // keeps each (set, j)'s minimum over the sectors.
  void fillSet(std::uint32_t set, const SectorLegs& l, std::vector<float>& any);

  std::size_t m_ = 0;
  int q_ = 24;
  std::vector<float> cost_;  // rounded down, so that every entry stays a lower bound
};

}  // namespace pdm
