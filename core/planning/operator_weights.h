// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The adaptive weights of a large neighbourhood search's destroy operators (Ropke and Pisinger's ALNS),
// shared by planning/alns_walker.h and planning/lns_walker.h: an operator is drawn with a probability
// proportional to its weight, an accepted move credits the operator that made it (3 for a new best, 2 for
// better than the current route, 1 otherwise), and every 50 iterations each used weight moves a fifth of the
// way to its mean credit (never below 0.05). One per walker; not thread-safe.
#include <algorithm>
#include <array>

#include "mission/seeded_random.h"

namespace pdm {

template <int Operators>
class OperatorWeights {
 public:
  enum class Move { Best, Better, Accepted };

  // One draw of the walker's random stream.
  int draw(SeededRandom& rng) {
    double total = 0.0;
    for (double w : weights_) total += w;
    double pick = rng.uniform01() * total;
    int op = 0;
    while (op + 1 < Operators && pick >= weights_[op]) pick -= weights_[op++];
    ++uses_[op];
    return op;
  }

  void credit(int op, Move move) {
    scores_[op] += move == Move::Best ? kScoreBest : move == Move::Better ? kScoreBetter : kScoreAccepted;
  }

  // After the walker's `iteration`-th iteration.
  void endIteration(long iteration) {
    if (iteration % kPeriod != 0) return;
    for (int k = 0; k < Operators; ++k) {
      if (uses_[k] > 0) weights_[k] = (1.0 - kReaction) * weights_[k] + kReaction * scores_[k] / uses_[k];
      weights_[k] = std::max(0.05, weights_[k]);
      scores_[k] = 0.0;
      uses_[k] = 0;
    }
  }

 private:
  static constexpr double kScoreBest = 3.0, kScoreBetter = 2.0, kScoreAccepted = 1.0, kReaction = 0.2;
  static constexpr long kPeriod = 50;
  std::array<double, Operators> weights_ = [] {
    std::array<double, Operators> w{};
    w.fill(1.0);
    return w;
  }();
  std::array<double, Operators> scores_{};
  std::array<int, Operators> uses_{};
};

}  // namespace pdm
