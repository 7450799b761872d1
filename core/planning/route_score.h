// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How two routes compare (docs/uncertainty.md section 5, docs/formats.md#prediction-under-uncertainty-the-command-line "Ties"): the higher reward wins;
// among equal rewards, with the margin rule, fewer failed samples and then the larger margin win. The
// paper's rule (`bt`, `pf`) keeps the first route found among equal rewards. Plain values, pure functions.

namespace pdm {

enum class TieRule {
  FirstFound,  // the paper's strict '>': the first route found keeps a tie
  Margin,      // equal reward: fewer failures, then the larger margin
};

struct RouteScore {
  double reward = 0.0;
  int failures = 0;     // failed samples among the planning samples (0 in deterministic mode)
  double margin = 0.0;  // min over the samples that get home, and over the flight, of min(h_e, h_h)
};

// True when `a` is strictly better than `b` under `rule`.
[[nodiscard]] constexpr bool scoreBetter(const RouteScore& a, const RouteScore& b, TieRule rule) {
  if (a.reward != b.reward) return a.reward > b.reward;
  if (rule == TieRule::FirstFound) return false;
  if (a.failures != b.failures) return a.failures < b.failures;
  return a.margin > b.margin;
}

// Whether some route whose score is bounded by (reward <= reward_ub, failures >= failures_lb,
// margin <= margin_ub) could be strictly better than `best` under `rule`: the cut test of a search node.
[[nodiscard]] constexpr bool scoreMayBeat(double reward_ub, int failures_lb, double margin_ub,
                                          const RouteScore& best, TieRule rule) {
  if (reward_ub != best.reward) return reward_ub > best.reward;
  if (rule == TieRule::FirstFound) return false;
  if (failures_lb != best.failures) return failures_lb < best.failures;
  return margin_ub > best.margin;
}

}  // namespace pdm
