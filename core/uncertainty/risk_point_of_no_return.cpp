// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/risk_point_of_no_return.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mission/mission_flight.h"
#include "mission/route_no_return.h"
#include "parallel/worker_pool.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_set.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double asTime(const PointOfNoReturn& p) {
  switch (p.kind) {
    case PointOfNoReturn::Kind::Never: return -kInf;
    case PointOfNoReturn::Kind::Always: return kInf;
    case PointOfNoReturn::Kind::At: return p.t_s;
  }
  return -kInf;
}

}  // namespace

PointOfNoReturn pointOfNoReturnAtRisk(const std::shared_ptr<const ReplanningProblem>& nominal,
                                      const UncertaintySettings& settings, const std::vector<int>& route,
                                      const RiskNoReturnOptions& options) {
  const auto n = static_cast<std::size_t>(std::max(1, options.samples));
  const SampleDrawer drawer(*nominal, settings);
  std::vector<double> t(n);
  long returns = 0;
  std::vector<long> per(n, 0);
  WorkerPool pool(options.threads);
  pool.parallelFor(n, [&](std::size_t i) {
    const auto sample = SampleSet::makeSample(*nominal, drawer, settings, options.seed, options.stream, i);
    const PointOfNoReturn p = pointOfNoReturnAfterFault(*sample, route);
    t[i] = asTime(p);
    per[i] = p.direct_returns;
  });
  for (long r : per) returns += r;
  std::sort(t.begin(), t.end());
  // The largest time at which at most floor(risk N) samples have already lost their return.
  const int allowed = UncertaintySettings::allowedFailures(options.risk, static_cast<int>(n));
  const double at = t[static_cast<std::size_t>(allowed)];
  PointOfNoReturn out;
  out.direct_returns = returns;
  if (at == -kInf) return out;  // Never
  if (at == kInf) {
    out.kind = PointOfNoReturn::Kind::Always;
    return out;
  }
  out.kind = PointOfNoReturn::Kind::At;
  out.t_s = at;
  // Where the nominal flight is then.
  auto sim = nominal->makeSimulator();
  std::vector<FlownLeg> legs;
  flyRoute(*sim, nominal->scenario, nominal->start, route, nullptr, &legs);
  if (!legs.empty() && at <= legs.back().end.t_s) {
    const VehicleState s = stateOfFlightAt(*sim, legs, std::max(at, legs.front().start.t_s));
    out.x_m = s.x_m;
    out.y_m = s.y_m;
  } else if (!legs.empty()) {
    out.x_m = legs.back().end.x_m;
    out.y_m = legs.back().end.y_m;
  }
  return out;
}

}  // namespace pdm
