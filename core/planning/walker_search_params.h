// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The parameters the walker searches alns and lns share (seed, walkers, threads, rounds, patience,
// removal_share, noise): one list of names, ranges and help for both planners, one check and one reader
// into either planner's Options. What differs between the two (the defaults, the cap on rounds, what
// patience 0 means, what the noise multiplies) is passed in. Plain functions, thread-safe.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planning/planner_params.h"

namespace pdm {

// The text that tells the two searches apart in their parameter list.
struct WalkerParamText {
  long max_rounds = 0;        // the largest rounds and patience accepted
  std::string patience_rule;  // what patience 0 means, e.g. "1000 + 100 per candidate"
  std::string noise_default;  // the noise default as shown (the Options' value, written as people would)
  std::string noise_scales;   // what the noise multiplies, e.g. "insertion scores"
};

inline constexpr int kMaxWalkers = 64;

// seed, walkers, threads, rounds, patience, removal_share, noise, in that order, with these defaults.
[[nodiscard]] std::vector<ParamSpec> walkerSearchParams(std::uint64_t seed, int walkers, int threads,
                                                        long rounds, long patience,
                                                        const WalkerParamText& text);

template <class Options>
[[nodiscard]] std::vector<ParamSpec> walkerSearchParams(const Options& defaults,
                                                        const WalkerParamText& text) {
  return walkerSearchParams(defaults.seed, defaults.walkers, defaults.threads, defaults.rounds,
                            defaults.patience, text);
}

// Why the shared options (and alns's sync_every, when the Options have one) are out of range; nullopt if
// they are not.
template <class Options>
[[nodiscard]] std::optional<std::string> walkerSearchProblem(const Options& o) {
  if (o.walkers < 1 || o.walkers > kMaxWalkers) return std::string("walkers must be in [1, 64]");
  if (o.threads < 0) return std::string("threads must be >= 0");
  if (o.rounds < 0 || o.patience < 0) return std::string("rounds and patience must be >= 0");
  if constexpr (requires { o.sync_every; })
    if (o.sync_every < 0) return std::string("sync_every must be >= 0");
  if (!(o.removal_share > 0.0 && o.removal_share <= 1.0))
    return std::string("removal_share must be in (0, 1]");
  if (!(o.noise >= 0.0 && o.noise < 1.0)) return std::string("noise must be in [0, 1)");
  return std::nullopt;
}

// The shared parameters read into `o` (the others keep their values).
template <class Options>
void readWalkerSearchParams(const PlannerParams& p, Options& o) {
  o.seed = static_cast<std::uint64_t>(p.getInt("seed"));
  o.walkers = static_cast<int>(p.getInt("walkers"));
  o.threads = static_cast<int>(p.getInt("threads"));
  o.rounds = p.getInt("rounds");
  o.patience = p.getInt("patience");
  o.removal_share = p.getDouble("removal_share");
  o.noise = p.getDouble("noise");
}

}  // namespace pdm
