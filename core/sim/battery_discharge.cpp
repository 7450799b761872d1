// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/battery_discharge.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/battery_model.h"
#include "pdm/error.h"
#include "sim/cvode_integrator.h"
#include "sim/ode_system.h"

namespace pdm {
namespace {

// y = (q_b, q_cp, q_cs, T_b) at a constant current; one event function, V - VEOD.
class ConstantCurrentBattery final : public OdeSystem {
 public:
  ConstantCurrentBattery(const BatteryModel& model, double current_a)
      : model_(model), current_a_(current_a) {}

  [[nodiscard]] int size() const override { return 4; }
  void derivatives(double /*t*/, const double* y, double* ydot) override {
    BatteryState ds;
    model_.derivatives(toState(y), current_a_, ds);
    ydot[0] = ds.q_b;
    ydot[1] = ds.q_cp;
    ydot[2] = ds.q_cs;
    ydot[3] = ds.temp_k;
  }
  [[nodiscard]] int rootCount() const override { return 1; }
  void roots(double /*t*/, const double* y, double* g) override {
    g[0] = model_.terminalVoltage(toState(y)) - model_.params().VEOD;
  }

  static BatteryState toState(const double* y) { return {y[0], y[1], y[2], y[3]}; }

 private:
  const BatteryModel& model_;
  double current_a_;
};

DischargeSample sampleAt(const BatteryModel& model, double t_s, const double* y) {
  const BatteryState s = ConstantCurrentBattery::toState(y);
  return {t_s, model.terminalVoltage(s), model.soc(s.q_b)};
}

}  // namespace

bool DischargeOptions::validate(std::string* error) const {
  const auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(std::isfinite(current_a) && current_a > 0.0)) return fail("current_a must be finite and > 0");
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return fail("dt_s must be finite and > 0");
  if (!(std::isfinite(rtol) && rtol > 0.0)) return fail("rtol must be finite and > 0");
  if (!(std::isfinite(max_time_s) && max_time_s > 0.0)) return fail("max_time_s must be finite and > 0");
  if (!(initial_soc > 0.0 && initial_soc <= 1.0)) return fail("initial_soc must be in (0, 1]");
  return true;
}

DischargeResult simulateConstantCurrentDischarge(const BatteryParams& params,
                                                 const DischargeOptions& options) {
  if (std::string error; !options.validate(&error))
    throw ConfigurationError("simulateConstantCurrentDischarge: " + error, "DischargeOptions");

  const BatteryModel model(params);
  ConstantCurrentBattery system(model, options.current_a);

  // Absolute tolerances at rtol of each component's natural scale: the full bulk charge, the charge that
  // puts VEOD across each RC pair, and the ambient temperature. They scale with the pack (charges x k,
  // VEOD x Ns, capacitances x k/Ns), so a pack and its cell take the same steps.
  IntegratorOptions io;
  io.rtol = options.rtol;
  io.max_step_s = options.dt_s;
  io.atol = {options.rtol * params.qMax, options.rtol * params.Ccp * params.VEOD,
             options.rtol * params.Cs * params.VEOD, options.rtol * params.Ta};
  CvodeIntegrator integrator(system, io);

  const BatteryState s0 = model.initialState(options.initial_soc);
  const double y0[4] = {s0.q_b, s0.q_cp, s0.q_cs, s0.temp_k};
  integrator.reset(0.0, y0);

  DischargeResult result;
  result.samples.push_back(sampleAt(model, 0.0, y0));
  if (result.samples.front().voltage_v <= params.VEOD) {
    result.reached_eod = true;
    return result;
  }

  // Sample times are k dt rather than a running sum, so they carry no accumulated rounding.
  for (long k = 1;; ++k) {
    const double t_next = std::min(static_cast<double>(k) * options.dt_s, options.max_time_s);
    auto step = integrator.advance(t_next);
    // Only a downward crossing ends the discharge; V starts above VEOD, so an upward one is a spurious touch.
    while (step.status == CvodeIntegrator::Status::Root && step.roots.at(0) >= 0)
      step = integrator.advance(t_next);
    if (step.status == CvodeIntegrator::Status::Error)
      throw std::runtime_error(
          "simulateConstantCurrentDischarge: CVODE failed near t = " + std::to_string(step.t) + " s");
    result.samples.push_back(sampleAt(model, step.t, integrator.state()));
    if (step.status == CvodeIntegrator::Status::Root) {
      result.reached_eod = true;
      result.eod_time_s = step.t;
      return result;
    }
    if (t_next >= options.max_time_s) return result;
  }
}

}  // namespace pdm
