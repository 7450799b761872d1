// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/orienteering_lp.h"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <type_traits>

#include "planning/orienteering_lp_impl.h"
#include "planning/orienteering_pricing.h"

namespace pdm {
namespace {

static_assert(std::is_same_v<CoinBigIndex, int>, "orienteering_lp_impl.h keeps row starts as int");
using orienteering_lp_detail::kInf;
using orienteering_lp_detail::withSlack;
constexpr double kViolation = 1e-4;  // a cut violated by less is not added
constexpr double kBig = 1e30;        // CLP's infinite bounds are COIN_DBL_MAX; anything beyond this is one
constexpr std::size_t kCoversPerRound = 60;
constexpr double kPriceTolerance = 1e-7;  // an absent arc whose reduced cost is below this is not added
constexpr int kPurgeEvery = 10;           // rounds of a priced LP's cut loop between purges of its pool

bool infinite(double v) {
  return std::abs(v) >= kBig;
}

}  // namespace

void OrienteeringLp::Impl::build() {
  column.assign(n * n, -1);
  candidate.assign(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      bool flyable = i != j;
      for (std::size_t r = 0; r < resources.size() && flyable; ++r)
        flyable = std::isfinite(resources[r].arc_cost[i * n + j]);
      candidate[i * n + j] = flyable ? 1 : 0;
    }
  pricing = n >= std::max<std::size_t>(2, options.pricing_from_nodes);
  const std::vector<char> initial =
      !pricing ? candidate
               : initialArcs(n, resources.empty() ? std::vector<double>(n * n, 0.0) : resources[0].arc_cost,
                             candidate, end, options.arcs_per_node, options.initial_arcs);
  std::size_t cols = n;
  for (std::size_t a = 0; a < n * n; ++a)
    if (initial[a]) column[a] = static_cast<int>(cols++);
  const std::size_t rows = 2 * n + resources.size();
  objective.assign(cols, 0.0);
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> index;
  std::vector<double> value;
  std::vector<double> col_lo(cols, 0.0), col_hi(cols, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    objective[static_cast<std::size_t>(y(i))] = reward[i];
    index.insert(index.end(), {outRow(i), inRow(i)});
    value.insert(value.end(), {-1.0, -1.0});
    starts.push_back(static_cast<CoinBigIndex>(index.size()));
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (arc(i, j) < 0) continue;
      index.insert(index.end(), {outRow(i), inRow(j)});
      value.insert(value.end(), {1.0, 1.0});
      for (std::size_t r = 0; r < resources.size(); ++r) {
        const double cost = resources[r].arc_cost[i * n + j];
        if (cost != 0.0) {
          index.push_back(resourceRow(r));
          value.push_back(cost);
        }
      }
      starts.push_back(static_cast<CoinBigIndex>(index.size()));
    }
  std::vector<double> row_lo(rows, 0.0), row_hi(rows, 0.0);
  for (std::size_t r = 0; r < resources.size(); ++r) {
    row_lo[static_cast<std::size_t>(resourceRow(r))] = -COIN_DBL_MAX;
    row_hi[static_cast<std::size_t>(resourceRow(r))] = COIN_DBL_MAX;
  }
  std::vector<int> lengths(cols);
  for (std::size_t c = 0; c < cols; ++c) lengths[c] = static_cast<int>(starts[c + 1] - starts[c]);
  const CoinPackedMatrix matrix(true, static_cast<int>(rows), static_cast<int>(cols),
                                static_cast<CoinBigIndex>(index.size()), value.data(), index.data(),
                                starts.data(), lengths.data());
  lp->setLogLevel(0);
  lp->messageHandler()->setLogLevel(0);
  lp->loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(), row_hi.data());
  lp->setOptimizationDirection(-1.0);  // maximise the reward
  lp->scaling(0);  // 0/1 coefficients and costs of one kind: scaling buys nothing and costs every solve
  computeShortestPaths();
  addPlaceRows();
}

void OrienteeringLp::Impl::computeShortestPaths() {
  // Between places: m places, the cheapest arc between two of them, closed by Floyd-Warshall in O(m^3)
  // (the copies' n^3 would be the LP's slowest step). A path between two copies passes the places in
  // between, so the places' distance bounds it from below; two copies of one place are 0 apart.
  std::vector<std::size_t> at(n);
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    at[i] = placeOf(i);
    m = std::max(m, at[i] + 1);
  }
  for (const Resource& r : resources) {
    std::vector<double> sp(m * m, kInf);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (i != j) sp[at[i] * m + at[j]] = std::min(sp[at[i] * m + at[j]], r.arc_cost[i * n + j]);
    for (std::size_t i = 0; i < m; ++i) sp[i * m + i] = 0.0;
    for (std::size_t k = 0; k < m; ++k)
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < m; ++j)
          sp[i * m + j] = std::min(sp[i * m + j], sp[i * m + k] + sp[k * m + j]);
    if (!placed()) {
      shortest.push_back(std::move(sp));
      continue;
    }
    std::vector<double> copies(n * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) copies[i * n + j] = i == j ? 0.0 : sp[at[i] * m + at[j]];
    shortest.push_back(std::move(copies));
  }
}

void OrienteeringLp::Impl::addPlaceRows() {
  if (options.place.empty()) return;
  std::vector<std::vector<std::size_t>> copies;
  for (std::size_t i = 0; i < n && i < options.place.size(); ++i) {
    if (options.place[i] >= copies.size()) copies.resize(options.place[i] + 1);
    copies[options.place[i]].push_back(i);
  }
  for (std::vector<std::size_t>& nodes : copies) {
    if (nodes.size() < 2) continue;
    Cut cut;
    cut.kind = Cut::Place;
    cut.member.assign(n, 0);
    std::vector<int> index;
    for (std::size_t v : nodes) {
      cut.member[v] = 1;
      index.push_back(y(v));
    }
    queueRow(index, std::vector<double>(nodes.size(), 1.0), -COIN_DBL_MAX, 1.0);
    cut.nodes = std::move(nodes);
    cut.id = next_cut_id++;
    cuts.push_back(std::move(cut));
  }
  flushRows();
}

void OrienteeringLp::Impl::addArcColumns(const std::vector<std::size_t>& arcs) {
  if (arcs.empty()) return;
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> index;
  std::vector<double> value;
  for (std::size_t a : arcs) {
    const std::size_t i = a / n, j = a % n;
    index.insert(index.end(), {outRow(i), inRow(j)});
    value.insert(value.end(), {1.0, 1.0});
    for (std::size_t r = 0; r < resources.size(); ++r)
      if (resources[r].arc_cost[a] != 0.0) {
        index.push_back(resourceRow(r));
        value.push_back(resources[r].arc_cost[a]);
      }
    for (std::size_t c = 0; c < cuts.size(); ++c) {
      const Cut& cut = cuts[c];
      const bool holds = cut.kind == Cut::Inner  ? cut.member[i] && cut.member[j]
                         : cut.kind == Cut::Into ? !cut.member[i] && cut.member[j]
                                                 : false;
      if (holds) {
        index.push_back(cutRow(c));
        value.push_back(1.0);
      }
    }
    starts.push_back(static_cast<CoinBigIndex>(index.size()));
    column[a] = static_cast<int>(objective.size());
    objective.push_back(0.0);
  }
  const std::vector<double> lo(arcs.size(), 0.0), hi(arcs.size(), 1.0), obj(arcs.size(), 0.0);
  lp->addColumns(static_cast<int>(arcs.size()), lo.data(), hi.data(), obj.data(), starts.data(), index.data(),
                 value.data());
}

std::size_t OrienteeringLp::Impl::price(const Query& q, const Multipliers& m) {
  if (!pricing || m.arc_d.empty()) return 0;
  const std::vector<std::size_t> add = arcsToPrice(m.arc_d, absentForQuery(q), kPriceTolerance, 2 * n + 50);
  addArcColumns(add);
  return add.size();
}

std::size_t OrienteeringLp::Impl::addQueryArcs(const Query& q) {
  if (!pricing) return 0;
  const std::vector<char> absent = absentForQuery(q);
  std::vector<std::size_t> add;
  for (std::size_t j = 0; j < n; ++j)
    if (absent[q.start * n + j]) add.push_back(q.start * n + j);
  for (const auto& [i, j] : q.arcs_on)
    if (candidate[i * n + j] && column[i * n + j] < 0 && i != q.start) add.push_back(i * n + j);
  addArcColumns(add);
  return add.size();
}

std::size_t OrienteeringLp::Impl::addEveryAbsentArc(const Query& q) {
  std::vector<std::size_t> add;
  const std::vector<char> absent = absentForQuery(q);
  for (std::size_t a = 0; a < absent.size(); ++a)
    if (absent[a]) add.push_back(a);
  addArcColumns(add);
  return add.size();
}

void OrienteeringLp::Impl::prepare(const Query& q) {
  for (std::size_t i = 0; i < n; ++i)
    lp->setColumnBounds(y(i), forced(q, i) ? 1.0 : 0.0, open(q, i) ? 1.0 : 0.0);
  for (int c : fixed_arcs) lp->setColumnBounds(c, 0.0, 1.0);
  fixed_arcs.clear();
  for (const auto& [i, j] : q.arcs_off) {
    if (arc(i, j) < 0) continue;
    fixed_arcs.push_back(arc(i, j));
    lp->setColumnBounds(arc(i, j), 0.0, 0.0);
  }
  for (const auto& [i, j] : q.arcs_on) {
    if (arc(i, j) < 0) continue;
    fixed_arcs.push_back(arc(i, j));
    lp->setColumnBounds(arc(i, j), 1.0, 1.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    lp->setRowBounds(outRow(i), 0.0, 0.0);
    lp->setRowBounds(inRow(i), 0.0, 0.0);
  }
  if (q.start != end) {  // a path: nothing enters the start, nothing leaves the end
    lp->setRowBounds(inRow(q.start), -1.0, -1.0);
    lp->setRowBounds(outRow(end), -1.0, -1.0);
  }
  for (std::size_t r = 0; r < resources.size(); ++r) {
    const double cap = capacity(q, r);
    lp->setRowBounds(resourceRow(r), -COIN_DBL_MAX, std::isfinite(cap) ? withSlack(cap) : COIN_DBL_MAX);
  }
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const Cut& cut = cuts[c];
    const bool ok = valid(cut, q);
    if (cut.kind == Cut::Into)
      lp->setRowBounds(cutRow(c), ok ? 0.0 : -COIN_DBL_MAX, COIN_DBL_MAX);
    else
      lp->setRowBounds(cutRow(c), -COIN_DBL_MAX,
                       !ok                        ? COIN_DBL_MAX
                       : cut.kind == Cut::Cover   ? static_cast<double>(cut.nodes.size()) - 1.0
                       : cut.kind == Cut::Place   ? 1.0
                       : cut.kind == Cut::Rounded ? cut.rounded.rhs
                                                  : 0.0);
  }
}

// The current LP duals (times `sign`), made valid multipliers: one whose side of its row is unbounded would
// make the bound infinite, and 0 is as valid. With them the reduced costs d = r - A^T pi.
OrienteeringLp::Multipliers OrienteeringLp::Impl::multipliers(double sign) const {
  const int rows = lp->numberRows(), cols = lp->numberColumns();
  const double* price = lp->getRowPrice();
  const double* row_lo = lp->getRowLower();
  const double* row_hi = lp->getRowUpper();
  Multipliers m;
  m.pi.resize(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    double p = sign * price[r];
    if (p > 0.0 && infinite(row_hi[r])) p = 0.0;
    if (p < 0.0 && infinite(row_lo[r])) p = 0.0;
    m.pi[static_cast<std::size_t>(r)] = p;
  }
  const CoinPackedMatrix* a = lp->matrix();
  const CoinBigIndex* start = a->getVectorStarts();
  const int* length = a->getVectorLengths();
  const int* index = a->getIndices();
  const double* element = a->getElements();
  m.d.resize(static_cast<std::size_t>(cols));
  for (int c = 0; c < cols; ++c) {
    double v = objective[static_cast<std::size_t>(c)];
    for (CoinBigIndex k = start[c]; k < start[c] + length[c]; ++k)
      v -= element[k] * m.pi[static_cast<std::size_t>(index[k])];
    m.d[static_cast<std::size_t>(c)] = v;
  }
  // Every flyable arc's reduced cost: from its row memberships (an absent arc is a column held at 0), the
  // columns' own where they have one (unpriced, every flyable arc has one).
  m.arc_d.assign(n * n, 0.0);
  if (pricing) m.arc_d = absentArcReducedCosts(m);
  for (std::size_t a = 0; a < n * n; ++a)
    if (column[a] >= 0) m.arc_d[a] = m.d[static_cast<std::size_t>(column[a])];
  return m;
}

void OrienteeringLp::Impl::queueRow(const std::vector<int>& index, const std::vector<double>& value,
                                    double lo, double hi) {
  pending.lo.push_back(lo);
  pending.hi.push_back(hi);
  pending.index.insert(pending.index.end(), index.begin(), index.end());
  pending.value.insert(pending.value.end(), value.begin(), value.end());
  pending.starts.push_back(static_cast<CoinBigIndex>(pending.index.size()));
}

void OrienteeringLp::Impl::flushRows() {
  if (!pending.lo.empty())
    lp->addRows(static_cast<int>(pending.lo.size()), pending.lo.data(), pending.hi.data(),
                pending.starts.data(), pending.index.data(), pending.value.data());
  pending = PendingRows();
}

std::size_t OrienteeringLp::Impl::separate(const Query& q) {
  const double* x = lp->getColSolution();
  std::vector<double> arc_value(n * n, 0.0), yv(x, x + n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (arc(i, j) >= 0) arc_value[i * n + j] = x[arc(i, j)];
  std::vector<char> alive(n);
  for (std::size_t i = 0; i < n; ++i) alive[i] = open(q, i) ? 1 : 0;
  std::size_t added = placed() ? separatePlaceSubtours(q, arc_value, yv, alive) : 0;
  if (added == 0)
    for (const SubtourSet& s : separateSubtours(n, arc_value, yv, q.start, alive, kViolation)) {
      addSubtourCut(s);
      ++added;
    }
  std::vector<double> caps;
  for (std::size_t r = 0; r < resources.size(); ++r) caps.push_back(withSlack(capacity(q, r)));
  for (auto& nodes : separateCovers(n, yv, q.start, end, shortest, caps, kViolation, kCoversPerRound)) {
    const std::size_t before = cuts.size();
    addCoverCut(std::move(nodes));
    added += cuts.size() - before;
  }
  if (!pricing) added += separateRounded(q, arc_value);
  flushRows();
  return added;
}

std::size_t OrienteeringLp::Impl::separatePlaceSubtours(const Query& q, const std::vector<double>& arc_value,
                                                        const std::vector<double>& yv,
                                                        const std::vector<char>& alive) {
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, placeOf(i) + 1);
  std::vector<double> xp(m * m, 0.0), yp(m, 0.0);
  std::vector<char> alive_p(m, 0);
  std::vector<std::size_t> representative(m, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t pi = placeOf(i);
    yp[pi] += yv[i];
    if (alive[i]) alive_p[pi] = 1;
    if (representative[pi] == n || yv[i] > yv[representative[pi]]) representative[pi] = i;
    for (std::size_t j = 0; j < n; ++j)
      if (arc(i, j) >= 0 && placeOf(j) != pi) xp[pi * m + placeOf(j)] += arc_value[i * n + j];
  }
  std::size_t added = 0;
  for (const SubtourSet& s : separateSubtours(m, xp, yp, placeOf(q.start), alive_p, kViolation)) {
    SubtourSet lifted;
    lifted.k = representative[s.k];
    lifted.member.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      lifted.member[i] = s.member[placeOf(i)] && (alive[i] || placeOf(i) == s.k) ? 1 : 0;
    addSubtourCut(lifted);
    ++added;
  }
  return added;
}

void OrienteeringLp::Impl::describeSolution(Result& r) const {
  const double* x = lp->getColSolution();
  constexpr double kWhole = 1e-6;
  r.y.assign(x, x + n);
  double most = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    // The fractional node with the most reward at stake: its fractionality times its reward (docs/planning.md
    // section 13: measured, fewer nodes than the most fractional alone).
    const double frac = std::min(x[i], 1.0 - x[i]);
    const double f = frac > kWhole ? frac * std::max(reward[i], 1e-9) : 0.0;
    if (f > 0.0 && (f > most + 1e-9 ||
                    (std::abs(f - most) <= 1e-9 && r.branch_node < n && reward[i] > reward[r.branch_node]))) {
      most = f;
      r.branch_node = i;
    }
  }
  if (most > 0.0) return;
  double arc_most = -1.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (arc(i, j) < 0) continue;
      const double v = x[arc(i, j)], f = std::min(v, 1.0 - v);
      if (f > kWhole && f > arc_most) {
        arc_most = f;
        r.branch_arc = {i, j};
      }
    }
  r.integral = arc_most < 0.0;
}

// Cuts the pool no longer needs: once it has grown past its cap, those slack in the last solution.
bool OrienteeringLp::Impl::purge() {
  const std::size_t cap = 4 * n + 200;
  if (cuts.size() <= cap) return false;
  const double* activity = lp->getRowActivity();
  const double* row_lo = lp->getRowLower();
  const double* row_hi = lp->getRowUpper();
  std::vector<int> gone;
  std::vector<Cut> kept;
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const int row = cutRow(c);
    const double slack = cuts[c].kind == Cut::Into
                             ? (infinite(row_lo[row]) ? 1.0 : activity[row] - row_lo[row])
                             : (infinite(row_hi[row]) ? 1.0 : row_hi[row] - activity[row]);
    if (cuts[c].kind != Cut::Place && slack > 1e-3 && gone.size() + cap / 2 < cuts.size()) {
      gone.push_back(row);
      if (cuts[c].kind == Cut::Cover) cover_sets.erase(cuts[c].nodes);
    } else {
      kept.push_back(std::move(cuts[c]));
    }
  }
  cuts = std::move(kept);  // every cut was moved out of `cuts`, the kept ones into `kept`
  if (gone.empty()) return false;
  lp->deleteRows(static_cast<int>(gone.size()), gone.data());
  return true;
}

OrienteeringLp::OrienteeringLp(std::vector<double> rewards, std::vector<Resource> resources, std::size_t end,
                               Options options)
    : impl_(std::make_unique<Impl>()) {
  impl_->lp = std::make_unique<ClpSimplex>();
  impl_->n = rewards.size();
  impl_->end = end;
  impl_->options = std::move(options);
  impl_->reward = std::move(rewards);
  impl_->resources = std::move(resources);
  impl_->build();
}

OrienteeringLp::~OrienteeringLp() = default;

std::unique_ptr<OrienteeringLp> OrienteeringLp::without(const std::vector<char>& drop) const {
  const Impl& m = *impl_;
  std::vector<Resource> resources = m.resources;
  for (Resource& r : resources)
    for (std::size_t a = 0; a < drop.size() && a < r.arc_cost.size(); ++a)
      if (drop[a]) r.arc_cost[a] = kInf;
  // Priced, the copy starts with the columns this LP has priced in so far.
  Options options = m.options;
  options.initial_arcs.assign(m.n * m.n, 0);
  for (std::size_t a = 0; a < m.n * m.n; ++a) options.initial_arcs[a] = m.column[a] >= 0 ? 1 : 0;
  auto out = std::make_unique<OrienteeringLp>(m.reward, std::move(resources), m.end, std::move(options));
  Impl& o = *out->impl_;
  for (const Cut& c : m.cuts) {
    if (c.kind == Cut::Place) continue;  // the copy's constructor made its own (the same options)
    if (c.kind == Cut::Cover)
      o.addCoverCut(c.nodes);
    else if (c.kind == Cut::Rounded)
      o.addRoundedCut(c.rounded, c.start, c.resource, c.capacity);
    else
      o.addSubtourCut(SubtourSet{c.member, c.k});
  }
  o.flushRows();
  return out;
}

std::size_t OrienteeringLp::end() const {
  return impl_->end;
}

std::size_t OrienteeringLp::columns() const {
  return static_cast<std::size_t>(impl_->lp->numberColumns());
}

bool OrienteeringLp::priced() const {
  return impl_->pricing;
}

std::size_t OrienteeringLp::poolSize() const {
  return impl_->cuts.size();
}

std::shared_ptr<const OrienteeringLp::Basis> OrienteeringLp::basis() const {
  const Impl& m = *impl_;
  if (!m.lp->statusExists()) return nullptr;  // never solved
  auto b = std::make_shared<Basis>();
  b->owner = &m;
  const unsigned char* status = m.lp->statusArray();
  const std::size_t cols = static_cast<std::size_t>(m.lp->numberColumns());
  const std::size_t fixed = static_cast<std::size_t>(m.cutRow(0));
  b->columns.assign(status, status + cols);
  b->fixed_rows.assign(status + cols, status + cols + fixed);
  for (std::size_t c = 0; c < m.cuts.size(); ++c)
    b->cut_rows.emplace_back(m.cuts[c].id, status[cols + fixed + c]);
  return b;
}

void OrienteeringLp::Impl::restore(const Basis& b) {
  if (b.owner != this || !lp->statusExists()) return;
  unsigned char* status = lp->statusArray();
  const std::size_t cols = static_cast<std::size_t>(lp->numberColumns());
  const std::size_t fixed = static_cast<std::size_t>(cutRow(0));
  std::copy_n(b.columns.begin(), std::min(cols, b.columns.size()), status);
  std::copy_n(b.fixed_rows.begin(), std::min(fixed, b.fixed_rows.size()), status + cols);
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const auto it = std::lower_bound(b.cut_rows.begin(), b.cut_rows.end(), std::make_pair(cuts[c].id, 0),
                                     [](const auto& p, const auto& q) { return p.first < q.first; });
    const bool known = it != b.cut_rows.end() && it->first == cuts[c].id;
    status[cols + fixed + c] = known ? it->second : static_cast<unsigned char>(ClpSimplex::basic);
  }
}

OrienteeringLp::Result OrienteeringLp::quickBound(const Query& q) const {
  if (impl_->last.d.empty()) return Result();
  Result r = impl_->evaluate(q, impl_->last);
  if (r.solved && q.start == impl_->end) r.bound = std::max(r.bound, 0.0);
  return r;
}

OrienteeringLp::Result OrienteeringLp::solve(const Query& q) {
  Impl& m = *impl_;
  const std::size_t pool_before = m.cuts.size();
  int priced = static_cast<int>(m.addQueryArcs(q));
  m.prepare(q);
  if (q.warm_start) m.restore(*q.warm_start);
  Result best;
  int rounds = 0, arc_rounds = 0;  // LP solves; those after a round that only added arcs
  std::vector<double> history;
  bool clean = false;  // the last solution violates no cut the separation knows, and no absent arc prices
  bool stale = false;  // rows were purged since the best round's multipliers were taken
  for (;;) {
    // Keep the work areas and the factorisation between solves (startFinishOptions 1): a node re-solves
    // the same LP a few rows or bounds away, and re-allocating them took a third of the time.
    m.lp->dual(0, 1);
    ++rounds;
    if (m.lp->isProvenPrimalInfeasible() && m.pricing) {
      // The arcs of every path may be among those left out: only the whole LP can prove there is none.
      const std::size_t added = m.addEveryAbsentArc(q);
      if (added > 0) {
        priced += static_cast<int>(added);
        ++arc_rounds;
        continue;
      }
    }
    if (m.lp->isProvenPrimalInfeasible()) {
      best = Result();
      best.solved = true;
      best.feasible = false;
      best.bound = -kInf;
      best.first_arc.assign(m.n, -kInf);
      best.capacity_price.assign(m.resources.size(), 0.0);
      break;
    }
    if (!m.lp->isProvenOptimal()) {
      best = Result();
      break;
    }
    // Weak duality holds for any multipliers: whichever sign convention the solver uses, the smaller wins.
    Multipliers plus = m.multipliers(1.0), minus = m.multipliers(-1.0);
    Result r = m.evaluate(q, plus);
    const Result flipped = m.evaluate(q, minus);
    const bool use_minus = flipped.solved && (!r.solved || flipped.bound < r.bound);
    if (use_minus) r = flipped;
    Multipliers& current = use_minus ? minus : plus;
    if (r.solved && (!best.solved || r.bound <= best.bound)) {
      best = r;
      m.last = current;
      stale = false;
    }
    history.push_back(best.bound);
    if (best.bound < q.cutoff || rounds - arc_rounds >= q.max_rounds ||
        (q.stop_requested && q.stop_requested()))
      break;
    if (history.size() > 3 &&
        history[history.size() - 4] - best.bound < q.tailing * std::max(1.0, std::abs(best.bound)))
      break;
    // A priced LP's long loop (a large root) also sheds the cuts its solutions no longer touch: every row
    // makes each re-solve dearer. The best round's multipliers then serve the fixing bounds only (their
    // reduced costs do not depend on the rows), not quickBound().
    if (m.pricing && rounds % kPurgeEvery == 0 && m.purge()) stale = true;
    // Cuts first, then the arcs that price under this round's multipliers (with their coefficients in the
    // new cuts too). Rounds that only add arcs do not count against the round limit: there are finitely many.
    const std::size_t new_cuts = m.separate(q);
    const std::size_t new_arcs = r.solved ? m.price(q, current) : 0;
    priced += static_cast<int>(new_arcs);
    if (new_cuts == 0 && new_arcs == 0) {
      clean = r.solved || !m.pricing;  // unpriced arcs without multipliers to price them: not converged
      break;
    }
    if (new_cuts == 0) ++arc_rounds;
  }
  if (best.solved && best.feasible) {
    m.addFixingBounds(q, m.last, best);
    m.describeSolution(best);
    best.integral = best.integral && clean;  // a whole solution is a path only if it breaks no cut
  }
  // A cycle may also stay at its start: the empty completion, which the degree equations leave out.
  if (best.solved && q.start == m.end) {
    best.feasible = true;
    best.bound = std::max(best.bound, 0.0);
  }
  best.rounds = rounds;
  best.cuts_added = static_cast<int>(m.cuts.size() - pool_before);
  best.arcs_priced = priced;
  best.converged = clean;
  if (m.purge() || stale) m.last = Multipliers();  // its rows are gone
  return best;
}

}  // namespace pdm
