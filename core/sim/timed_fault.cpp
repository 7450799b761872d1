// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/timed_fault.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr double kTimeEps = 1e-9;

bool begun(const TimedFault& f, double t_s) {
  return f.onset_s <= t_s + kTimeEps;
}

}  // namespace

double TimedFault::magnitudeAt(double t_s) const {
  const double m = std::clamp(magnitude, 0.0, 1.0);
  if (!grows()) return m;
  const double cells = std::floor((t_s - onset_s) * (1.0 + 1e-12) + 1e-9);  // whole seconds since onset
  return std::min(1.0, m + growth_per_s * std::max(0.0, cells));
}

DriveConfig driveAt(const std::vector<TimedFault>& faults, const VehicleParams& vehicle, double t_s) {
  double loss[2] = {0.0, 0.0};
  bool failing[2] = {false, false};
  double eta = vehicle.eta_m_nominal;
  for (const TimedFault& f : faults) {
    if (!begun(f, t_s)) continue;
    const double m = f.magnitudeAt(t_s);
    if (!(m > 0.0)) continue;  // a fault of magnitude 0 has not developed: no effect at all
    const int j = f.motor == 1 ? 0 : 1;
    failing[j] = true;
    loss[j] = std::max(loss[j], m);
    eta = std::min(eta, f.survivorEfficiencyAt(t_s, vehicle.eta_m_nominal));
  }
  if (failing[0] && failing[1]) return DriveConfig::noDrive(eta);
  if (failing[0]) return DriveConfig::withSurvivor(1, eta, loss[0]);
  if (failing[1]) return DriveConfig::withSurvivor(2, eta, loss[1]);
  return DriveConfig::healthy(vehicle);
}

double nextGrowthStep(const std::vector<TimedFault>& faults, double t_s) {
  double next = std::numeric_limits<double>::infinity();
  for (const TimedFault& f : faults)
    if (begun(f, t_s) && f.grows() && f.magnitudeAt(t_s) < 1.0)
      next = std::min(next, f.onset_s + std::floor(t_s - f.onset_s + 1e-9) + 1.0);
  return next;
}

const TimedFault* latestFaultAt(const std::vector<TimedFault>& faults, double t_s) {
  const TimedFault* latest = nullptr;
  for (const TimedFault& f : faults)
    if (begun(f, t_s) && (!latest || f.onset_s >= latest->onset_s)) latest = &f;
  return latest;
}

}  // namespace pdm
