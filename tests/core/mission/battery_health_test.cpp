// SPDX-License-Identifier: GPL-3.0-or-later
// The pack you have (docs/battery.md, docs/battery.md): battery_health and fitted cells flow through the
// vehicle model into every prediction, the uncertainty samples and the mission loop's truth vehicle.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/battery_cell_file.h"
#include "io/scenario_io.h"
#include "io/vehicle_io.h"
#include "loop/truth_vehicle.h"
#include "mission/mission_flight.h"
#include "mission/replanning_problem.h"
#include "support/test_scenarios.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

Scenario withHealth(double f, double r) {
  Scenario s = test::bundledScenario("paper-10wp");
  s.battery_health = BatteryHealth{f, r};
  return s;
}

RouteOutcome flyInitial(const Scenario& s, Trajectory* record = nullptr) {
  auto model = std::make_shared<const VehicleModel>(missionVehicle(s), s.home.alt_amsl_m);
  Simulator sim(model, simulatorOptions(s));
  return flyInitialRoute(sim, s, false, record).outcome;
}

TEST(BatteryHealth, ScalesThePackAsTheFormatSays) {
  VehicleParams v = test::bundledScenario("paper-10wp").vehicle;
  const BatteryParams as_built = v.packParams();
  v.capacity_fraction = 0.8;
  v.resistance_factor = 1.5;
  const BatteryParams aged = v.packParams();
  EXPECT_DOUBLE_EQ(aged.qMax, 0.8 * as_built.qMax);
  EXPECT_DOUBLE_EQ(aged.CMax, 0.8 * as_built.CMax);
  for (double BatteryParams::*m :
       {&BatteryParams::Cbp0, &BatteryParams::Cbp1, &BatteryParams::Cbp2, &BatteryParams::Cbp3})
    EXPECT_DOUBLE_EQ(aged.*m, 0.8 * (as_built.*m));
  for (double BatteryParams::*m : {&BatteryParams::Rs, &BatteryParams::Rcp0, &BatteryParams::Rcp1})
    EXPECT_DOUBLE_EQ(aged.*m, 1.5 * (as_built.*m));
  for (double BatteryParams::*m :
       {&BatteryParams::Cs, &BatteryParams::Ccp, &BatteryParams::Rp, &BatteryParams::Rcp2,
        &BatteryParams::VEOD, &BatteryParams::Jt, &BatteryParams::ha})
    EXPECT_EQ(aged.*m, as_built.*m);
}

TEST(BatteryHealth, OneAndOneFliesExactlyAsAbsent) {
  Scenario absent = test::bundledScenario("paper-10wp");
  Trajectory a, b;
  const RouteOutcome ra = flyInitial(absent, &a);
  const RouteOutcome rb = flyInitial(withHealth(1.0, 1.0), &b);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].voltage_v, b.samples[i].voltage_v);
    EXPECT_EQ(a.samples[i].soc, b.samples[i].soc);
  }
  EXPECT_EQ(ra.end.t_s, rb.end.t_s);
}

// Paper-10's initial route without its fault: it lands with SoC ~0.13 (docs/calibration.md).
Scenario noFault(std::optional<BatteryHealth> health) {
  Scenario s = test::bundledScenario("paper-10wp");
  s.faults.clear();
  s.battery_health = health;
  return s;
}

TEST(BatteryHealth, AnAgedPackEndsLowerAndAResistivePackSagsMore) {
  const Scenario healthy = noFault(std::nullopt);
  Trajectory h, weak, sag;
  const RouteOutcome rh = flyInitial(healthy, &h);
  ASSERT_TRUE(rh.ok());
  (void)flyInitial(noFault(BatteryHealth{0.85, 1.0}), &weak);
  (void)flyInitial(noFault(BatteryHealth{1.0, 3.0}), &sag);
  // Half-way through the healthy flight (both are sampled every dt from take-off, so index i is the same time):
  // the same energy from 85 % of the pack, so the SoC has fallen at least 1/0.85 as far (a lower SoC is a lower
  // voltage, so a little more charge), not much more; the resistive pack's voltage sags below the healthy one.
  const std::size_t mid = h.samples.size() / 2;
  ASSERT_LT(mid, weak.samples.size());
  ASSERT_LT(mid, sag.samples.size());
  ASSERT_EQ(weak.samples[mid].t_s, h.samples[mid].t_s);
  const double soc_h = h.samples[mid].soc, soc_w = weak.samples[mid].soc;
  EXPECT_LT(soc_w, soc_h);
  EXPECT_GE((1.0 - soc_w) / (1.0 - soc_h), 1.0 / 0.85);
  EXPECT_LE((1.0 - soc_w) / (1.0 - soc_h), 1.1 / 0.85);
  EXPECT_LT(sag.samples[mid].voltage_v, h.samples[mid].voltage_v);
  EXPECT_LT(weak.samples.back().soc, h.samples.back().soc);
  // A pack at half its capacity does not bring the paper's route home.
  EXPECT_FALSE(flyInitial(noFault(BatteryHealth{0.5, 1.0})).ok());
}

TEST(BatteryHealth, EveryPredictionPathSeesIt) {
  const Scenario s = withHealth(0.8, 1.4);
  const auto nominal = buildReplanningProblem(s);
  EXPECT_EQ(nominal->model->params().capacity_fraction, 0.8);
  EXPECT_EQ(nominal->model->params().resistance_factor, 1.4);
  const double qmax = test::bundledScenario("paper-10wp").vehicle.packParams().qMax;
  EXPECT_DOUBLE_EQ(nominal->model->battery().params().qMax, 0.8 * qmax);
  // An uncertainty sample: its capacity draw on top of the health.
  SampleDraw d;
  d.capacity_scale = 1.1;
  d.fault_efficiency.assign(s.faults.size(), s.faults.front().efficiency);
  d.fault_growth_per_min.assign(s.faults.size(), 0.0);
  const auto sample = makeSampleProblem(*nominal, d, nullptr);
  EXPECT_NEAR(sample->model->battery().params().qMax, 0.8 * 1.1 * qmax, 1e-9 * qmax);
  // The mission loop's truth vehicle.
  const TruthVehicle truth(s, 1, 1.0);
  EXPECT_EQ(truth.problem().model->params().capacity_fraction, 0.8);
  EXPECT_NEAR(truth.problem().model->battery().params().qMax / (0.8 * qmax), truth.draw().capacity_scale,
              1e-9);
}

TEST(BatteryHealth, ScenarioFilesCarryItAndCheckItsRanges) {
  const Scenario s = withHealth(0.9, 1.2);
  const ScenarioLoadResult back = parseScenarioText(writeScenarioText(s), PDM_SOURCE_DIR "/scenarios");
  ASSERT_TRUE(back.ok());
  ASSERT_TRUE(back.scenario->battery_health);
  EXPECT_EQ(*back.scenario->battery_health, (BatteryHealth{0.9, 1.2}));
  EXPECT_FALSE(
      parseScenarioText(writeScenarioText(test::bundledScenario("paper-10wp")), PDM_SOURCE_DIR "/scenarios")
          .scenario->battery_health);
  auto issues = [](const std::string& health) {
    nlohmann::json j = nlohmann::json::parse(writeScenarioText(test::bundledScenario("paper-10wp")));
    j["battery_health"] = nlohmann::json::parse(health);
    std::string all;
    for (const auto& i : parseScenarioText(j.dump(), PDM_SOURCE_DIR "/scenarios").issues)
      all += i.toString() + "\n";
    return all;
  };
  EXPECT_NE(
      issues(R"({"capacity_fraction": 0, "resistance_factor": 1})").find("/battery_health/capacity_fraction"),
      std::string::npos);
  EXPECT_NE(issues(R"({"capacity_fraction": 1.6, "resistance_factor": 1})").find("capacity_fraction"),
            std::string::npos);
  EXPECT_NE(issues(R"({"capacity_fraction": 1, "resistance_factor": 0.4})")
                .find("/battery_health/resistance_factor"),
            std::string::npos);
  EXPECT_NE(issues(R"({"capacity_fraction": 1})").find("/battery_health/resistance_factor: required"),
            std::string::npos);
  EXPECT_NE(
      issues(R"({"capacity_fraction": 1, "resistance_factor": 1, "age": 3})").find("/battery_health/age"),
      std::string::npos);
  EXPECT_EQ(issues(R"({"capacity_fraction": 1.5, "resistance_factor": 5})"), "");
}

// A vehicle whose battery_cell names a fitted cell file, in a directory of its own.
class FittedCellVehicle : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("pdm_fitted_cell_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "cells");
    BatteryCellFile cell;
    cell.params = BatteryParams::defaultCell().withHealth(0.865, 1.0);
    cell.params.Rs = 0.0377;
    cell.initial_soc = 0.98;
    std::ofstream(dir_ / "cells" / "b0005.json") << writeBatteryCellText(cell);
    cell_ = cell;
    nlohmann::json v = nlohmann::json::parse(writeVehicleText(test::bundledScenario("paper-10wp").vehicle));
    v["battery_cell"] = "cells/b0005.json";
    v["parameters"]["cells_parallel"] = {{"value", 8}, {"unit", "-"}, {"source", "eight 18650 in parallel"}};
    std::ofstream(dir_ / "pack.json") << v.dump(2);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  BatteryCellFile cell_;
};

TEST_F(FittedCellVehicle, LoadsTheCellAndBuildsThePackOfIt) {
  const VehicleLoadResult r = loadVehicleFile(dir_ / "pack.json");
  ASSERT_TRUE(r.ok()) << (r.issues.empty() ? "" : r.issues.front().toString());
  const VehicleParams& v = *r.vehicle;
  EXPECT_TRUE(v.fittedCell());
  EXPECT_EQ(v.battery_cell_file, "cells/b0005.json");
  EXPECT_EQ(v.cell, cell_.params);
  EXPECT_EQ(v.cells_parallel, 8.0);
  EXPECT_EQ(v.parallelFactor(), 8.0);
  // A real cell: the LiPo scales of the bundled cell do not apply.
  EXPECT_EQ(v.adjustedCell(), cell_.params);
  EXPECT_DOUBLE_EQ(v.packParams().Rs, cell_.params.Rs * 10 / 8);
  EXPECT_DOUBLE_EQ(v.packParams().qMax, cell_.params.qMax * 8);
  EXPECT_DOUBLE_EQ(v.startSoc(), 0.98);  // a full pack is the cell as its charger leaves it
  // Written back as the path, and read back equal.
  const nlohmann::json j = nlohmann::json::parse(writeVehicleText(v));
  EXPECT_EQ(j["battery_cell"], "cells/b0005.json");
  EXPECT_EQ(j["parameters"]["cells_parallel"]["value"], 8);
  const VehicleLoadResult back = parseVehicleText(writeVehicleText(v), dir_);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back.vehicle, v);
}

TEST_F(FittedCellVehicle, WithoutCellsParallelThePackKeepsItsCharge) {
  nlohmann::json v = nlohmann::json::parse(std::ifstream(dir_ / "pack.json"));
  v["parameters"].erase("cells_parallel");
  const VehicleLoadResult r = parseVehicleText(v.dump(), dir_);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.vehicle->parallelFactor(), r.vehicle->pack_charge_c / cell_.params.qMax);
  EXPECT_DOUBLE_EQ(r.vehicle->packParams().qMax, r.vehicle->pack_charge_c);
}

TEST_F(FittedCellVehicle, UncertaintySamplesScaleItsHealth) {
  VehicleParams v = *loadVehicleFile(dir_ / "pack.json").vehicle;
  v.capacity_fraction = 0.9;
  const VehicleParams s = sampleVehicle(v, 1.1, 1.2, 25.0);
  EXPECT_DOUBLE_EQ(s.capacity_fraction, 0.9 * 1.1);
  EXPECT_DOUBLE_EQ(s.resistance_factor, 1.2);
  EXPECT_EQ(s.resistance_scale, v.resistance_scale);
  EXPECT_EQ(s.ambient_temp_c, 25.0);
}

TEST_F(FittedCellVehicle, AMissingOrBadCellFileIsNamed) {
  nlohmann::json v = nlohmann::json::parse(std::ifstream(dir_ / "pack.json"));
  v["battery_cell"] = "cells/none.json";
  VehicleLoadResult r = parseVehicleText(v.dump(), dir_);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.issues.front().path, "/battery_cell");
  EXPECT_NE(r.issues.front().message.find("none.json"), std::string::npos);
  std::ofstream(dir_ / "cells" / "bad.json") << R"({"Rs": -1})";
  v["battery_cell"] = "cells/bad.json";
  r = parseVehicleText(v.dump(), dir_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.issues.front().message.find("Rs must be > 0"), std::string::npos);
  v["battery_cell"] = "";
  EXPECT_FALSE(parseVehicleText(v.dump(), dir_).ok());
}

TEST_F(FittedCellVehicle, AScenarioFliesIt) {
  Scenario s = test::bundledScenario("paper-10wp");
  s.vehicle = *loadVehicleFile(dir_ / "pack.json").vehicle;
  Trajectory t;
  (void)flyInitial(s, &t);
  ASSERT_FALSE(t.samples.empty());
  EXPECT_NEAR(t.samples.front().soc, 0.98, 1e-9);
  EXPECT_GT(t.samples.front().voltage_v, 10 * 3.0);  // ten cells in series
}

}  // namespace
}  // namespace pdm
