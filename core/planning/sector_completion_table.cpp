// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/sector_completion_table.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include "pdm/error.h"

namespace pdm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr float kInfF = std::numeric_limits<float>::infinity();

// The largest float not above `v`: the table stays a lower bound after rounding.
float floorFloat(double v) {
  if (!std::isfinite(v)) return v > 0 ? kInfF : -kInfF;
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -kInfF);
  return f;
}

}  // namespace

std::optional<std::string> SectorCompletionTable::Options::problem() const {
  if (sectors < 1 || sectors > HeadingLegBound::kGridSteps)
    return "sectors must be in [1, " + std::to_string(HeadingLegBound::kGridSteps) + "], got " +
           std::to_string(sectors);
  return std::nullopt;
}

std::size_t SectorCompletionTable::bytesFor(std::size_t candidates, int sectors) {
  if (candidates > static_cast<std::size_t>(Options::kMaxCandidates))
    return std::numeric_limits<std::size_t>::max();
  return (std::size_t{1} << candidates) * candidates * static_cast<std::size_t>(std::max(1, sectors)) *
         sizeof(float);
}

int SectorCompletionTable::sectorsFor(std::size_t candidates, const Options& options) {
  for (int q = std::max(1, options.sectors); q >= 1; --q)
    if (HeadingLegBound::kGridSteps % q == 0 && bytesFor(candidates, q) <= options.max_bytes) return q;
  return 0;
}

bool SectorCompletionTable::fits(std::size_t candidates, const Options& options) {
  return candidates >= 1 && sectorsFor(candidates, options) > 0;
}

void SectorCompletionTable::sectors(const HeadingInterval& in, int& first, int& count) const {
  const SectorSpan span = sectorsMet(in, q_);
  first = span.first;
  count = span.count;
}

namespace {

// Each task writes only its own rows, so what it fills is the same on any number of threads.
void forEach(WorkerPool* pool, std::size_t n, const std::function<void(std::size_t)>& task) {
  if (pool) {
    pool->parallelFor(n, task);
  } else {
    for (std::size_t i = 0; i < n; ++i) task(i);
  }
}

// The scenario's index of each candidate, then of home (last).
std::vector<std::size_t> waypointIndices(const ReplanningProblem& problem) {
  const auto& wps = problem.scenario.waypoints;
  auto indexOf = [&](int id) {
    for (std::size_t i = 0; i < wps.size(); ++i)
      if (wps[i].id == id) return i;
    throw std::out_of_range("SectorCompletionTable: no waypoint " + std::to_string(id));
  };
  const std::size_t m = problem.candidates.size();
  std::vector<std::size_t> wp(m + 1);
  for (std::size_t i = 0; i < m; ++i) wp[i] = indexOf(problem.candidates[i]);
  wp[m] = indexOf(problem.home_id);
  return wp;
}

}  // namespace

struct SectorCompletionTable::SectorLegs {
  std::vector<double> leg;  // [(j, sector), k]: energy bound of the leg j -> k (k = m: home)
  std::vector<int> reach_first, reach_count;  // [(j, sector), k]: the sectors the leg arrives at k in
};

// Legs out of (j, sector): their energy bound, and the sectors they reach the next candidate in.
SectorCompletionTable::SectorLegs SectorCompletionTable::sectorLegs(const HeadingLegBound& legs,
                                                                    const std::vector<std::size_t>& wp,
                                                                    WorkerPool* pool) const {
  const std::size_t q = static_cast<std::size_t>(q_);
  const double width = kTwoPi / q_;
  SectorLegs l;
  l.leg.assign(m_ * q * (m_ + 1), std::numeric_limits<double>::infinity());
  l.reach_first.assign(m_ * q * m_, 0);
  l.reach_count.assign(m_ * q * m_, q_);
  forEach(pool, m_ * q, [&](std::size_t row) {
    const std::size_t j = row / q, s = row % q;
    const HeadingInterval in{width * static_cast<double>(s), width * static_cast<double>(s + 1)};
    for (std::size_t k = 0; k <= m_; ++k) {
      if (k == j) continue;
      l.leg[row * (m_ + 1) + k] = legs.energy(wp[j], in, wp[k]);
      if (k < m_)
        sectors(legs.arrival(wp[j], in, wp[k]), l.reach_first[row * m_ + k], l.reach_count[row * m_ + k]);
    }
  });
  return l;
}

void SectorCompletionTable::fillSet(std::uint32_t set, const SectorLegs& l, std::vector<float>& any) {
  const std::size_t q = static_cast<std::size_t>(q_);
  for (std::size_t j = 0; j < m_; ++j) {
    if (set >> j & 1u) continue;
    float least = kInfF;
    for (std::size_t s = 0; s < q; ++s) {
      const std::size_t base = (j * q + s);
      double best = std::numeric_limits<double>::infinity();
      if (set == 0) {
        best = l.leg[base * (m_ + 1) + m_];
      } else {
        for (std::size_t k = 0; k < m_; ++k) {
          if (!(set >> k & 1u)) continue;
          const double first = l.leg[base * (m_ + 1) + k];
          if (!(first < best)) continue;
          const std::uint32_t rest = set & ~(std::uint32_t{1} << k);
          const int f = l.reach_first[base * m_ + k], c = l.reach_count[base * m_ + k];
          float after = kInfF;
          if (c >= q_) {
            after = any[static_cast<std::size_t>(rest) * m_ + k];
          } else {
            const float* row = &cost_[at(rest, k, 0)];
            for (int t = 0, sec = f; t < c; ++t, sec = sec + 1 == q_ ? 0 : sec + 1)
              after = std::min(after, row[sec]);
          }
          best = std::min(best, first + static_cast<double>(after));
        }
      }
      const float v = floorFloat(best);
      cost_[at(set, j, static_cast<int>(s))] = v;
      least = std::min(least, v);
    }
    any[static_cast<std::size_t>(set) * m_ + j] = least;
  }
}

SectorCompletionTable::SectorCompletionTable(const ReplanningProblem& problem, const HeadingLegBound& legs,
                                             const Options& options, WorkerPool* pool)
    : m_(problem.candidates.size()), q_(sectorsFor(problem.candidates.size(), options)) {
  if (const auto why = options.problem())
    throw ConfigurationError("SectorCompletionTable: " + *why, "SectorCompletionOptions");
  if (!fits(m_, options))
    throw ConfigurationError("SectorCompletionTable: the table does not fit the memory cap",
                             "SectorCompletionOptions");
  const std::vector<std::size_t> wp = waypointIndices(problem);
  const SectorLegs l = sectorLegs(legs, wp, pool);

  // Held-Karp by set size: a set's entries need only those of the sets one smaller. any[set, j] keeps the
  // minimum over j's sectors, for the legs that may arrive with any heading.
  const std::size_t q = static_cast<std::size_t>(q_);
  cost_.assign((std::size_t{1} << m_) * m_ * q, kInfF);
  std::vector<float> any((std::size_t{1} << m_) * m_, kInfF);
  std::vector<std::vector<std::uint32_t>> by_size(m_ + 1);
  for (std::uint32_t set = 0; set < (std::uint32_t{1} << m_); ++set)
    by_size[static_cast<std::size_t>(std::popcount(set))].push_back(set);
  constexpr std::size_t kChunk = 256;
  for (const std::vector<std::uint32_t>& level : by_size) {
    forEach(pool, (level.size() + kChunk - 1) / kChunk, [&](std::size_t c) {
      for (std::size_t i = c * kChunk; i < std::min(level.size(), (c + 1) * kChunk); ++i)
        fillSet(level[i], l, any);
    });
  }
}

double SectorCompletionTable::completion(std::uint32_t set, std::size_t j,
                                         const HeadingInterval& arrival) const {
  int first = 0, count = 0;
  sectors(arrival, first, count);
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < count; ++t)
    best = std::min(best, static_cast<double>(cost_[at(set, j, (first + t) % q_)]));
  return best;
}

}  // namespace pdm
