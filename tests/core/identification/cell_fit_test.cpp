// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/cell_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string_view>

#include "identification/cell_fit_parameters.h"
#include "identification/discharge_prediction.h"
#include "io/discharge_csv_reader.h"
#include "mission/seeded_random.h"
#include "model/battery_model.h"
#include "model/battery_param_names.h"
#include "pdm/error.h"

namespace pdm {
namespace {

const std::filesystem::path kFitBatteryData = std::filesystem::path(PDM_TEST_DATA_DIR) / "battery";

// A cell of the size and shape of NASA's B0005 (what a fit of its first cycle gives), and the default
// fitted names' values of it.
BatteryCellFile knownCell() {
  BatteryCellFile c;
  c.params = BatteryParams::defaultCell().withHealth(0.865, 1.0);
  c.params.qMax = 6800.0;
  c.params.CMax = 6730.0;
  c.params.Rs = 0.038;
  c.params.Cs = 1900.0;
  c.params.Rcp0 = 0.10;
  c.params.Rcp1 = 1e-10;
  c.params.Rcp2 = 21.4;
  c.params.Ta = 297.0;
  return c;
}

double valueOf(const BatteryCellFile& c, const std::string& name) {
  return name == kInitialSocName ? c.initial_soc : c.params.*findBatteryParam(name)->member;
}

// A record like NASA's: a rest row, then 2 A (with a ripple) sampled every 18 s from a load that began 9 s
// before the first loaded row, down to 2.8 V; the voltage simulated from `cell`, plus N(0, noise) with a
// seed.
MeasuredDischarge syntheticDischarge(const BatteryCellFile& cell, double noise_v, std::uint64_t seed) {
  MeasuredDischarge d;
  d.file = "synthetic.csv";
  d.load_lead_s = 9.0;
  for (int k = 0; k < 260; ++k) {
    d.t_s.push_back(18.0 * k);
    d.current_a.push_back(2.0 + 0.01 * std::sin(0.37 * k));
  }
  d.voltage_v = simulateMeasuredDischarge(cell, d);
  EXPECT_EQ(d.voltage_v.size(), d.t_s.size());
  std::size_t end = 0;
  while (end < d.size() && d.voltage_v[end] > 2.8) ++end;
  d.t_s.resize(end);
  d.current_a.resize(end);
  d.voltage_v.resize(end);
  const BatteryModel model(cell.params);
  d.rest_voltage_v = model.terminalVoltage(model.initialState(cell.initial_soc));
  SeededRandom rng(seed);
  for (double& v : d.voltage_v) v += noise_v * rng.normal();
  d.rest_voltage_v += noise_v * rng.normal();
  return d;
}

// Every default name 5 % off the truth, so that the fit has somewhere to go; the charges larger, as the fit's
// own start is (scaled to the data's charge), since a cell smaller than its data runs dry before its end.
CellFitOptions perturbedStart(const BatteryCellFile& truth) {
  CellFitOptions o;
  o.start = truth;
  o.scale_start_to_data = false;  // the truth's C_b polynomial is the start's: nothing to scale
  o.ambient_from_data = false;
  int i = 0;
  for (const auto& name : CellFitParameters::defaultNames()) {
    const bool charge = name == "qMax" || name == "CMax";
    o.start.params.*findBatteryParam(name)->member *= charge ? 1.05 : (i++ % 2 ? 0.95 : 1.05);
  }
  return o;
}

TEST(CellFit, NoiseFreeDataGiveTheirParametersBack) {
  const BatteryCellFile truth = knownCell();
  const MeasuredDischarge d = syntheticDischarge(truth, 0.0, 1);
  ASSERT_GT(d.size(), 150u);
  const CellFitResult r = fitCell({d}, perturbedStart(truth));
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.rmse_mv, 0.05);
  for (std::size_t i = 0; i < r.names.size(); ++i)
    EXPECT_NEAR(valueOf(r.cell, r.names[i]) / valueOf(truth, r.names[i]), 1.0, 2e-3) << r.names[i];
}

TEST(CellFit, NoisyDataGiveTheirParametersBackWithinTheirStandardErrors) {
  const BatteryCellFile truth = knownCell();
  const double noise_v = 0.003;
  const MeasuredDischarge d = syntheticDischarge(truth, noise_v, 7);
  const CellFitResult r = fitCell({d}, perturbedStart(truth));
  EXPECT_TRUE(r.converged) << r.message;
  // ~170 residuals: the sample RMSE of N(0, 3 mV) has a relative sd of 1/sqrt(2 n) ~ 5.4 %; 3 sd is 16 %.
  EXPECT_NEAR(r.rmse_mv, 1000.0 * noise_v, 0.16 * 1000.0 * noise_v);
  ASSERT_EQ(r.std_errors.size(), r.names.size());
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    const double se = r.std_errors[i];
    ASSERT_TRUE(std::isfinite(se) && se > 0.0) << r.names[i];
    // Each estimate within 3 of its standard errors (a Gaussian estimator misses that in 0.3 % of seeds).
    EXPECT_LT(std::abs(valueOf(r.cell, r.names[i]) - valueOf(truth, r.names[i])), 3.0 * se) << r.names[i];
  }
}

TEST(CellFit, AStartTooSmallForItsDataIsScaledToIt) {
  const BatteryCellFile truth = knownCell();
  const MeasuredDischarge d = syntheticDischarge(truth, 0.0, 1);
  CellFitOptions o;
  o.start = truth;
  o.start.params = truth.params.withHealth(0.7, 1.0);  // 30 % too small: dry long before 3.0 V
  const CellFitResult r = fitCell({d}, o);
  EXPECT_TRUE(r.converged) << r.message;
  // The same voltage curve over the truth's charge: back to within the integration's noise of it.
  EXPECT_LT(r.rmse_mv, 0.5);
  EXPECT_NEAR(r.cell.params.qMax / truth.params.qMax, 1.0, 0.01);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.back().find("scaled"), std::string::npos);
}

TEST(CellFit, IsDeterministic) {
  const MeasuredDischarge d = *readDischargeCsv(kFitBatteryData / "b0005_cycle1.csv").discharge;
  const CellFitResult a = fitCell({d}, {});
  const CellFitResult b = fitCell({d}, {});
  EXPECT_EQ(a.cell, b.cell);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.std_errors, b.std_errors);
  EXPECT_EQ(a.rmse_mv, b.rmse_mv);
}

TEST(CellFit, CycleOneOfB0005PredictsCycleTwo) {
  const MeasuredDischarge c1 = *readDischargeCsv(kFitBatteryData / "b0005_cycle1.csv").discharge;
  const MeasuredDischarge c2 = *readDischargeCsv(kFitBatteryData / "b0005_cycle2.csv").discharge;
  const CellFitResult r = fitCell({c1}, {});
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.rmse_mv, 5.0);
  EXPECT_NEAR(r.cell.params.Ta, 24.326 + 273.15, 1e-3);  // from the rest row's temperature
  const DischargeComparison p = compareDischarge(r.cell, c2, 3.0);
  ASSERT_TRUE(p.ok);
  ASSERT_TRUE(p.measured_time_s && p.predicted_time_s);
  // The targets of docs/battery.md: <= 10 mV and within 1 % of the time to 3.0 V on the held-out cycle.
  EXPECT_LE(p.rmse_mv, 10.0);
  EXPECT_LT(std::abs(*p.predicted_time_s / *p.measured_time_s - 1.0), 0.01);
  // The bundled cell, for scale: far off.
  EXPECT_GT(compareDischarge(BatteryCellFile{}, c2, 3.0).rmse_mv, 50.0);
}

TEST(CellFit, FitsSeveralFilesJointly) {
  const MeasuredDischarge c1 = *readDischargeCsv(kFitBatteryData / "b0005_cycle1.csv").discharge;
  const MeasuredDischarge c2 = *readDischargeCsv(kFitBatteryData / "b0005_cycle2.csv").discharge;
  const CellFitResult r = fitCell({c1, c2}, {});
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(r.files[0].rows, 173);  // rows 2..174 of the discharge: the first under load is left out
  EXPECT_LT(r.rmse_mv, 10.0);
  for (const FileFit& f : r.files) EXPECT_LT(f.rmse_mv, 10.0) << f.file;
}

TEST(CellFit, NamesThatTheVoltageDoesNotShowAreRejected) {
  const MeasuredDischarge d = syntheticDischarge(knownCell(), 0.0, 1);
  for (const char* bad : {"VEOD", "Jt", "ha", "capacity"}) {
    CellFitOptions o;
    o.names = {"qMax", bad};
    try {
      (void)fitCell({d}, o);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const pdm::ConfigurationError& e) {
      EXPECT_EQ(e.where(), bad);  // the name refused, for a program to point at
    }
  }
  CellFitOptions twice;
  twice.names = {"Rs", "Rs"};
  EXPECT_THROW((void)fitCell({d}, twice), std::invalid_argument);
  EXPECT_THROW((void)fitCell({}, {}), std::invalid_argument);
}

TEST(CellFit, ItsWorkControlStopsTheFitAndTheBestPointIsKept) {
  const MeasuredDischarge d = syntheticDischarge(knownCell(), 0.0, 1);
  CellFitOptions o;
  int calls = 0;
  long reported = -1;
  o.control = WorkControl([&](long done, long total, std::string_view) {
    EXPECT_EQ(total, o.max_iterations);
    reported = done;
  });
  o.progress = [&](const CellFitProgress& p) {
    ++calls;
    EXPECT_GT(p.evaluations, 0);
    if (p.iteration >= 2) o.control.requestStop();  // a copy: the fit holds another
  };
  const CellFitResult r = fitCell({d}, o);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(reported, 2);
  EXPECT_TRUE(std::isfinite(r.rmse_mv));
}

TEST(CellFit, FastTimeConstantsStayAboveOneSecond) {
  const MeasuredDischarge d = syntheticDischarge(knownCell(), 0.0, 1);
  CellFitOptions o;
  o.names = {"qMax", "CMax", "Rs", "Cs", "Rcp0", "Ccp"};
  const CellFitResult r = fitCell({d}, o);
  EXPECT_GE(r.cell.params.Rs * r.cell.params.Cs, 1.0 - 1e-9);
  EXPECT_GE(r.cell.params.Rcp0 * r.cell.params.Ccp, 1.0 - 1e-9);
}

}  // namespace
}  // namespace pdm
