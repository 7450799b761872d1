// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One search trajectory of the `lns` planner (planning/lns_planner.h): large neighbourhood search for the
// orienteering problem on a surrogate graph (planning/surrogate_graph.h, a rung's fast model). Each
// iteration removes waypoints (at random, the worst by reward per cost saved, a stretch of the route, or a
// waypoint with its nearest neighbours on the route, chosen by adaptive weights), re-inserts by reward per
// cost of the cheapest insertion with noise, shortens the route by 2-opt and or-opt
// (planning/surrogate_tour.h), fills the room that frees, and swaps waypoints on the route for better ones
// outside it; acceptance is simulated annealing on reward, the cost breaking ties; long stagnation restarts
// from the best route with a large removal. Everything stays within a capacity of the surrogate's cost, which
// the planner lowers when the evaluator finds a route the surrogate thought fits does not. Its random numbers
// are its own (seeded), so what it does never depends on the thread that runs it. Borrows the graph; one
// thread at a time.
#include <cstdint>
#include <vector>

#include "mission/seeded_random.h"
#include "planning/operator_weights.h"
#include "planning/surrogate_tour.h"

namespace pdm {

class LnsWalker {
 public:
  struct Settings {
    double removal_share = 0.3;  // a destroy removes 1 .. this share of the route (at least 2)
    double noise = 0.25;         // insertion ratios are multiplied by a factor in [1 - noise, 1 + noise]
    long cooling = 1000;         // iterations of one annealing cycle, after which it is hot again
    long stagnation = 600;       // iterations without a better route of its own before a restart
  };

  LnsWalker(const SurrogateGraph& graph, double capacity, std::uint64_t seed, const Settings& settings);

  void construct();
  void iterate();

  [[nodiscard]] const SurrogateTour& best() const { return best_; }
  // Whether best() changed since the last takeBest(); takeBest() clears the flag.
  [[nodiscard]] bool improved() const { return improved_; }
  const SurrogateTour& takeBest() {
    improved_ = false;
    return best_;
  }
  // A route within the old capacity did not fly: from now on at most `capacity`, the routes repaired to it.
  void lowerCapacity(double capacity);
  [[nodiscard]] double capacity() const { return capacity_; }

 private:
  enum Destroy { kRandom, kWorst, kStretch, kRelated, kDestroyOps };

  [[nodiscard]] double objective(const SurrogateTour& t) const;
  [[nodiscard]] double temperature() const;
  double jitter(double noise) { return 1.0 + noise * (2.0 * rng_.uniform01() - 1.0); }
  // Removes q nodes; returns them (flags per node).
  std::vector<char> destroy(int op, SurrogateTour& t, std::size_t q);
  // Greedy insertion by reward per cost (times the noise factor) while the capacity allows, of the nodes not
  // `banned` (a destroy's nodes may not come straight back, so that the route moves).
  void repair(SurrogateTour& t, double noise, const std::vector<char>* banned = nullptr);
  // One-for-one swaps that raise the reward within the capacity; true when one was made.
  bool exchange(SurrogateTour& t);
  // Shortens, fills and swaps until nothing more fits.
  void polish(SurrogateTour& t, double noise, const std::vector<char>* banned = nullptr);
  // Drops the nodes of least reward per saving until the tour fits the capacity.
  void fit(SurrogateTour& t);
  void consider(const SurrogateTour& t);
  // Iterated local search on the order alone: double bridges of nearby stretches, each followed by the
  // local search and kept when the route gets shorter.
  void shorten(SurrogateTour& t, int trials);
  void kick();

  const SurrogateGraph& graph_;
  double capacity_;
  SeededRandom rng_;
  Settings settings_;
  SurrogateTour current_, best_;
  bool improved_ = false;
  long iteration_ = 0, since_best_ = 0;
  double tie_weight_ = 0.0;  // reward one unit of unused capacity share is worth: ties only
  using Weights = OperatorWeights<kDestroyOps>;
  Weights weights_;  // of the destroy operators
};

}  // namespace pdm
