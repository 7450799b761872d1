// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A route on a surrogate graph (planning/surrogate_graph.h) — the start, a body of open nodes, the end —
// with its cost and reward kept current, and the moves of a tour improvement that any cost table allows,
// asymmetric ones included (a reversal is priced by prefix sums in both directions): 2-opt and or-opt
// (segments of one to three nodes moved, either way round), tried between each node and its nearest
// neighbours by first improvement; cheapest insertion; removal savings. A value type; borrows the graph.
#include <cstddef>
#include <vector>

#include "planning/surrogate_graph.h"

namespace pdm {

class SurrogateTour {
 public:
  explicit SurrogateTour(const SurrogateGraph& graph);

  void set(std::vector<std::size_t> body);
  [[nodiscard]] const std::vector<std::size_t>& body() const { return body_; }
  [[nodiscard]] std::size_t size() const { return body_.size(); }
  [[nodiscard]] double cost() const { return fwd_.back(); }
  [[nodiscard]] double reward() const { return reward_; }  // of the body's nodes
  [[nodiscard]] bool contains(std::size_t node) const { return pos_[node] > 0; }
  // The body index a node inserted right after `node` (the start, or a body node) would take.
  [[nodiscard]] std::size_t indexAfter(std::size_t node) const {
    return node == graph_->start() ? 0 : static_cast<std::size_t>(pos_[node]);
  }
  // The node at sequence position k (0: the start, 1 .. size(): the body, size() + 1: the end).
  [[nodiscard]] std::size_t at(std::size_t k) const {
    return k == 0 ? graph_->start() : k <= body_.size() ? body_[k - 1] : graph_->end();
  }

  struct Insertion {
    std::size_t before = 0;  // insert before body()[before] (size(): before the end)
    double delta = 0.0;      // the cost it adds
  };
  [[nodiscard]] Insertion cheapestInsertion(std::size_t node) const;
  // The cheapest insertion next to one of the node's nearest neighbours on the route, or at either end of
  // it (the whole route when no neighbour is on it): what greedy insertion needs, in O(neighbours).
  [[nodiscard]] Insertion nearInsertion(std::size_t node) const;
  void insert(std::size_t node, std::size_t before);
  // What removing body()[index] saves.
  [[nodiscard]] double removalSaving(std::size_t index) const;
  void removeAt(std::size_t index);
  // Removes every body node for which `drop` is true.
  template <class Pred>
  void removeIf(Pred drop) {
    std::vector<std::size_t> keep;
    for (std::size_t v : body_)
      if (!drop(v)) keep.push_back(v);
    set(std::move(keep));
  }

  // A double bridge: the body A B C D becomes A C B D, with B starting at body index i, C at j and D at k
  // (0 < i < j < k < size()); the local search then takes it from there.
  void doubleBridge(std::size_t i, std::size_t j, std::size_t k);
  // 2-opt and or-opt moves until none shortens the route (at most `max_moves`); returns the cost saved.
  // Only nodes whose neighbours on the route changed since the last improve() are looked at (don't-look
  // bits: a local optimum stays one where nothing changed).
  double improve(int max_moves = 100000);

 private:
  [[nodiscard]] double c(std::size_t a, std::size_t b) const { return graph_->cost(a, b); }
  void refresh();
  // Moves around node `a` (the start, or a body node); true when one was made.
  bool twoOpt(std::size_t a);
  bool orOpt(std::size_t a);
  // Reverses sequence positions i .. j (1 <= i < j <= size()) if that is cheaper; true when done.
  bool tryReverse(std::size_t i, std::size_t j);
  bool trySegment(std::size_t i, std::size_t len);
  void reverse(std::size_t from, std::size_t to);  // sequence positions, inclusive, within the body
  void moveSegment(std::size_t i, std::size_t len, std::size_t after, bool reversed);

  const SurrogateGraph* graph_;
  std::vector<std::size_t> body_;
  std::vector<double> fwd_;  // fwd_[k]: cost from the start to sequence position k
  std::vector<double> rev_;  // rev_[k]: sum over 1 <= t < k of cost(at(t + 1), at(t)) (the body backwards)
  std::vector<long> pos_;    // per node: its sequence position if in the body, else 0
  double reward_ = 0.0;
  // Per node (the start included) its neighbours on the route when last refreshed, and whether it must be
  // looked at by improve().
  std::vector<std::size_t> prev_, next_;
  std::vector<char> dirty_;
  std::vector<std::size_t> dirty_list_;
};

}  // namespace pdm
