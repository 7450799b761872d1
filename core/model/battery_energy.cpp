// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/battery_energy.h"

#include <algorithm>
#include <array>

namespace pdm {
namespace {

// 4-point Gauss-Legendre on panels of 1/256 of the SoC range, laid from SoC 0 up (the last one partial):
// q / C_b(SoC(q)) turns steeply near SoC 0, where C_b is smallest, so the panels must be fine there
// whatever the state's charge; this keeps the relative error below 1e-12 (checked against a 200000-step
// trapezoid in the tests) for at most about 1000 evaluations per call.
constexpr double kPanelsPerUnitSoc = 256.0;
constexpr std::array<double, 4> kNodes = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                          0.8611363115940526};
constexpr std::array<double, 4> kWeights = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                            0.3478548451374538};

double panel(const BatteryModel& battery, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (std::size_t i = 0; i < kNodes.size(); ++i) {
    const double q = mid + half * kNodes[i];
    sum += kWeights[i] * q / battery.bulkCapacitance(battery.soc(q));
  }
  return sum * half;
}

}  // namespace

double storedEnergyJ(const BatteryModel& battery, const BatteryState& s) {
  const BatteryParams& p = battery.params();
  // From the charge at SoC 0 (eq 19), not from q = 0: C_b is fitted over the discharge range only.
  const double q_empty = p.qMax - p.CMax;
  const double width = p.CMax / kPanelsPerUnitSoc;
  double bulk = 0.0;
  // Below SoC 0 (past end of discharge) the energy counts negative.
  const double sign = s.q_b >= q_empty ? 1.0 : -1.0;
  const double lo = std::min(q_empty, s.q_b), hi = std::max(q_empty, s.q_b);
  const auto full = static_cast<long>((hi - lo) / width);
  for (long k = 0; k < full; ++k) bulk += panel(battery, lo + k * width, lo + (k + 1) * width);
  bulk += panel(battery, lo + full * width, hi);
  bulk *= sign;
  return bulk + 0.5 * s.q_cp * s.q_cp / p.Ccp + 0.5 * s.q_cs * s.q_cs / p.Cs;
}

}  // namespace pdm
