// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/profile_discharge.h"

#include <algorithm>
#include <cmath>

#include "model/battery_model.h"
#include "sim/cvode_integrator.h"
#include "sim/ode_system.h"

namespace pdm {
namespace {

// y = (q_b, q_cp, q_cs, T_b) under the interpolated current. Past its charge (q_b <= 0, or a fitted cell's
// cubic C_b no longer positive) the cell has no voltage: its charge still drains, its RC branches hold, and
// the caller reads the run as exhausted from the first output time that lands there.
class ProfileBattery final : public OdeSystem {
 public:
  ProfileBattery(const BatteryModel& model, const std::vector<double>& t_s, const std::vector<double>& i_a)
      : model_(model), t_(t_s), i_(i_a) {}

  [[nodiscard]] int size() const override { return 4; }
  void derivatives(double t, const double* y, double* ydot) override {
    const BatteryState s{y[0], y[1], y[2], y[3]};
    if (!inDomain(model_, s)) {
      std::fill(ydot, ydot + 4, 0.0);
      ydot[0] = -currentAt(t);
      return;
    }
    BatteryState ds;
    model_.derivatives(s, currentAt(t), ds);
    ydot[0] = ds.q_b;
    ydot[1] = ds.q_cp;
    ydot[2] = ds.q_cs;
    ydot[3] = ds.temp_k;
  }
  static bool inDomain(const BatteryModel& m, const BatteryState& s) {
    return s.q_b > 0.0 && m.bulkCapacitance(m.soc(s.q_b)) > 0.0;
  }

 private:
  double currentAt(double t) const {
    if (t <= t_.front()) return i_.front();
    if (t >= t_.back()) return i_.back();
    const auto hi = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    const std::size_t lo = hi - 1;
    const double w = (t - t_[lo]) / (t_[hi] - t_[lo]);
    return i_[lo] + w * (i_[hi] - i_[lo]);
  }

  const BatteryModel& model_;
  const std::vector<double>& t_;
  const std::vector<double>& i_;
};

}  // namespace

ProfileDischargeResult simulateProfileDischarge(const BatteryParams& params, const std::vector<double>& t_s,
                                                const std::vector<double>& current_a,
                                                const ProfileDischargeOptions& options) {
  ProfileDischargeResult r;
  if (t_s.empty() || t_s.size() != current_a.size() || !(t_s.front() >= 0.0)) {
    r.error = "the profile needs one current per time and times from >= 0";
    return r;
  }
  if (!(options.initial_soc > 0.0 && options.initial_soc <= 1.0)) {
    r.error = "initial_soc must be in (0, 1]";
    return r;
  }
  const BatteryModel model(params);
  ProfileBattery system(model, t_s, current_a);
  IntegratorOptions io;
  io.rtol = options.rtol;
  io.max_step_s = options.max_step_s;
  io.atol = {options.rtol * params.qMax, options.rtol * params.Ccp * params.VEOD,
             options.rtol * params.Cs * params.VEOD, options.rtol * params.Ta};
  CvodeIntegrator integrator(system, io);
  const BatteryState s0 = model.initialState(options.initial_soc);
  const double y0[4] = {s0.q_b, s0.q_cp, s0.q_cs, s0.temp_k};
  integrator.reset(0.0, y0);
  r.voltage_v.reserve(t_s.size());
  r.soc.reserve(t_s.size());
  for (double t : t_s) {
    const double* y = y0;
    if (t > 0.0 && !r.exhausted_from) {
      const auto step = integrator.advance(t);
      y = integrator.state();
      if (step.status != CvodeIntegrator::Status::ReachedTime ||
          !ProfileBattery::inDomain(model, {y[0], y[1], y[2], y[3]}))
        r.exhausted_from = r.voltage_v.size();
    }
    if (r.exhausted_from) {  // a dead cell reads 0 V from here on
      r.voltage_v.push_back(0.0);
      r.soc.push_back(r.soc.empty() ? 0.0 : r.soc.back());
      continue;
    }
    const BatteryState s{y[0], y[1], y[2], y[3]};
    const double v = model.terminalVoltage(s);
    if (!std::isfinite(v)) {
      r.exhausted_from = r.voltage_v.size();
      r.voltage_v.push_back(0.0);
      r.soc.push_back(model.soc(s.q_b));
      continue;
    }
    r.voltage_v.push_back(v);
    r.soc.push_back(model.soc(s.q_b));
  }
  r.steps = integrator.totalSteps();
  r.ok = true;
  return r;
}

}  // namespace pdm
