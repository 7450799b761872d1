// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/sector_completion_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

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
  if (sectors < 1 || sectors > HeadingLegBound::kGridSteps || HeadingLegBound::kGridSteps % sectors != 0)
    return "sectors must divide " + std::to_string(HeadingLegBound::kGridSteps) + ", got " + std::to_string(sectors);
  return std::nullopt;
}

std::size_t SectorCompletionTable::bytesFor(std::size_t candidates, const Options& options) {
  if (candidates > static_cast<std::size_t>(Options::kMaxCandidates)) return std::numeric_limits<std::size_t>::max();
  return (std::size_t{1} << candidates) * candidates * static_cast<std::size_t>(std::max(1, options.sectors)) *
         sizeof(float);
}

bool SectorCompletionTable::fits(std::size_t candidates, const Options& options) {
  return candidates >= 1 && bytesFor(candidates, options) <= options.max_bytes;
}

void SectorCompletionTable::sectors(const HeadingInterval& in, int& first, int& count) const {
  if (in.any()) {
    first = 0;
    count = q_;
    return;
  }
  const double width = kTwoPi / q_;
  const long lo = static_cast<long>(std::floor(in.lo_rad / width));
  const long hi = static_cast<long>(std::floor(in.hi_rad / width));
  first = static_cast<int>(((lo % q_) + q_) % q_);
  count = static_cast<int>(std::min<long>(q_, hi - lo + 1));
}

SectorCompletionTable::SectorCompletionTable(const ReplanningProblem& problem, const HeadingLegBound& legs,
                                             const Options& options)
    : m_(problem.candidates.size()), q_(options.sectors) {
  if (const auto why = options.problem()) throw std::invalid_argument("SectorCompletionTable: " + *why);
  if (!fits(m_, options)) throw std::invalid_argument("SectorCompletionTable: the table does not fit the memory cap");
  const auto& wps = problem.scenario.waypoints;
  auto indexOf = [&](int id) {
    for (std::size_t i = 0; i < wps.size(); ++i)
      if (wps[i].id == id) return i;
    throw std::out_of_range("SectorCompletionTable: no waypoint " + std::to_string(id));
  };
  std::vector<std::size_t> wp(m_ + 1);
  for (std::size_t i = 0; i < m_; ++i) wp[i] = indexOf(problem.candidates[i]);
  wp[m_] = indexOf(problem.home_id);

  // Legs out of (j, sector): their energy bound, and the sectors they reach the next candidate in.
  const std::size_t q = static_cast<std::size_t>(q_);
  const double width = kTwoPi / q_;
  std::vector<double> leg(m_ * q * (m_ + 1), std::numeric_limits<double>::infinity());
  std::vector<int> reach_first(m_ * q * m_, 0), reach_count(m_ * q * m_, q_);
  for (std::size_t j = 0; j < m_; ++j) {
    for (std::size_t s = 0; s < q; ++s) {
      const HeadingInterval in{width * static_cast<double>(s), width * static_cast<double>(s + 1)};
      for (std::size_t k = 0; k <= m_; ++k) {
        if (k == j) continue;
        leg[(j * q + s) * (m_ + 1) + k] = legs.energy(wp[j], in, wp[k]);
        if (k < m_) sectors(legs.arrival(wp[j], in, wp[k]), reach_first[(j * q + s) * m_ + k],
                            reach_count[(j * q + s) * m_ + k]);
      }
    }
  }

  // Held-Karp in increasing set order (removing a member makes the number smaller). any_[set, j] keeps the
  // minimum over j's sectors, for the legs that may arrive with any heading.
  cost_.assign((std::size_t{1} << m_) * m_ * q, kInfF);
  std::vector<float> any((std::size_t{1} << m_) * m_, kInfF);
  for (std::uint32_t set = 0; set < (std::uint32_t{1} << m_); ++set) {
    for (std::size_t j = 0; j < m_; ++j) {
      if (set >> j & 1u) continue;
      float least = kInfF;
      for (std::size_t s = 0; s < q; ++s) {
        const std::size_t base = (j * q + s);
        double best = std::numeric_limits<double>::infinity();
        if (set == 0) {
          best = leg[base * (m_ + 1) + m_];
        } else {
          for (std::size_t k = 0; k < m_; ++k) {
            if (!(set >> k & 1u)) continue;
            const double first = leg[base * (m_ + 1) + k];
            if (!(first < best)) continue;
            const std::uint32_t rest = set & ~(std::uint32_t{1} << k);
            const int f = reach_first[base * m_ + k], c = reach_count[base * m_ + k];
            float after = kInfF;
            if (c >= q_) {
              after = any[static_cast<std::size_t>(rest) * m_ + k];
            } else {
              const float* row = &cost_[at(rest, k, 0)];
              for (int t = 0, sec = f; t < c; ++t, sec = sec + 1 == q_ ? 0 : sec + 1) after = std::min(after, row[sec]);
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
}

double SectorCompletionTable::completion(std::uint32_t set, std::size_t j, const HeadingInterval& arrival) const {
  int first = 0, count = 0;
  sectors(arrival, first, count);
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < count; ++t) best = std::min(best, static_cast<double>(cost_[at(set, j, (first + t) % q_)]));
  return best;
}

}  // namespace pdm
