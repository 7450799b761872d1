// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/motor_thermal.h"

#include <gtest/gtest.h>

#include "model/vehicle_model.h"
#include "sim/cvode_integrator.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

// eq 21 at a constant current, with an event at a target temperature.
class ConstantCurrentHeating : public OdeSystem {
 public:
  ConstantCurrentHeating(MotorThermal m, double current_a, double target_k) : m_(m), i_(current_a), target_(target_k) {}
  int size() const override { return 1; }
  int rootCount() const override { return 1; }
  void derivatives(double, const double* y, double* ydot) override { ydot[0] = m_.derivative(y[0], i_); }
  void roots(double, const double* y, double* g) override { g[0] = target_ - y[0]; }

 private:
  MotorThermal m_;
  double i_;
  double target_;
};

}  // namespace

TEST(MotorThermal, CruiseAtCruiseCurrentSettlesAtNominalTemperature) {
  const Scenario s = test::bundledScenario("paper-10wp");
  const VehicleModel model(s.vehicle, s.home.alt_amsl_m);
  const MotorThermal& m = model.motorThermal();
  const double nominal_k = s.vehicle.motor_nominal_temp_c + kCelsiusToKelvin;
  EXPECT_NEAR(m.steadyState(model.cruiseMotorCurrent()), nominal_k, 1e-9);   // eq 22
  // Integrated from ambient for ten time constants, eq 21 lands on T_o.
  ConstantCurrentHeating sys(m, model.cruiseMotorCurrent(), 1e9);
  IntegratorOptions opt;
  opt.rtol = 1e-9;
  opt.atol = {1e-9};
  opt.max_step_s = 5.0;
  CvodeIntegrator integ(sys, opt);
  const double t0 = m.ambient_k;
  integ.reset(0.0, &t0);
  const double tau = m.thermal_inertia_j_per_k / m.transfer_w_per_k;
  integ.advance(15.0 * tau);
  EXPECT_NEAR(integ.state()[0], nominal_k, 1e-3);
}

TEST(MotorThermal, ConstantCurrentFollowsClosedFormExponential) {
  MotorThermal m;
  const double current = 60.0;
  ConstantCurrentHeating sys(m, current, 1e9);
  IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = {1e-8};
  opt.max_step_s = 5.0;
  CvodeIntegrator integ(sys, opt);
  const double t0 = 318.15;
  integ.reset(0.0, &t0);
  for (double t : {60.0, 300.0, 900.0, 2400.0}) {
    integ.advance(t);
    EXPECT_NEAR(integ.state()[0], m.temperatureAfter(t0, current, t), 1e-4) << "t = " << t;
  }
}

TEST(MotorThermal, LimitCrossingFoundByRootFindingMatchesClosedForm) {
  MotorThermal m;
  const double current = 90.0;
  const double limit = 343.15;
  ConstantCurrentHeating sys(m, current, limit);
  IntegratorOptions opt;
  opt.rtol = 1e-6;
  opt.atol = {1e-6};
  opt.max_step_s = 5.0;
  CvodeIntegrator integ(sys, opt);
  const double t0 = 318.15;
  integ.reset(0.0, &t0);
  const auto adv = integ.advance(1e5);
  ASSERT_EQ(adv.status, CvodeIntegrator::Status::Root);
  EXPECT_NEAR(adv.t, m.timeToReach(t0, current, limit), 1.0);
  EXPECT_TRUE(std::isinf(m.timeToReach(t0, 1.0, limit)));   // too little current never gets there
}

}  // namespace pdm

namespace pdm {

TEST(MotorThermal, ForcedConvectionScalesTheTransferCoefficientWithAirspeed) {
  MotorThermal m;
  m.transfer_w_per_k = 0.8;
  m.reference_speed_mps = 30.0;
  EXPECT_DOUBLE_EQ(m.transferAt(45.0), 0.8);   // n = 0: the paper's constant h
  m.speed_exponent = 0.8;
  EXPECT_DOUBLE_EQ(m.transferAt(30.0), 0.8);   // unchanged at cruise, so eq 22's T_o still holds there
  EXPECT_NEAR(m.transferAt(60.0), 0.8 * std::pow(2.0, 0.8), 1e-12);
  EXPECT_DOUBLE_EQ(m.transferAt(0.0), 0.08);   // still-air floor
  // A hot motor cools faster in faster air.
  const double hot_k = 340.0;
  EXPECT_LT(m.derivative(hot_k, 0.0, 45.0), m.derivative(hot_k, 0.0, 30.0));
  EXPECT_DOUBLE_EQ(m.derivative(hot_k, 10.0, 30.0), m.derivative(hot_k, 10.0));
}

}  // namespace pdm
