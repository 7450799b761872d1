// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/walker_search_params.h"

namespace pdm {

std::vector<ParamSpec> walkerSearchParams(std::uint64_t seed, int walkers, int threads, long rounds,
                                          long patience, const WalkerParamText& text) {
  const auto max_rounds = static_cast<double>(text.max_rounds);
  return {
      intParam("seed", 0, 1000000000, std::to_string(seed), "S, the random seed"),
      intParam(
          "walkers", 1, kMaxWalkers, std::to_string(walkers),
          "independent search trajectories, run on the worker threads (the result depends on this, not on "
          "the thread count)"),
      intParam("threads", 0, 256, std::to_string(threads), "worker threads (0: every hardware thread)"),
      intParam(
          "rounds", 0, max_rounds, std::to_string(rounds),
          "rounds at most, one iteration per walker each (0: until `patience` rounds find nothing better)"),
      intParam("patience", 0, max_rounds, std::to_string(patience),
               "rounds without a better route before it stops (0: " + text.patience_rule + ")"),
      doubleParam("removal_share", 0.01, 1, "0.3",
                  "a destroy removes 1 .. this share of the route's waypoints"),
      doubleParam("noise", 0, 0.99, text.noise_default,
                  text.noise_scales + " are multiplied by a random factor within this share"),
  };
}

}  // namespace pdm
