// SPDX-License-Identifier: GPL-3.0-or-later
// The waypoint table: valid edits become intents in SI units, invalid ones a message, and the model never
// changes the waypoints it shows by itself.
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <utility>
#include <vector>

#include "core_metatypes.h"
#include "io/waypoint_limits.h"
#include "waypoint_table_model.h"
#include "widget_test_support.h"

using pdm::gui::WaypointField;
using pdm::gui::WaypointTableModel;

class WaypointTableModelTest : public QObject {
  Q_OBJECT

  pdm::Scenario scenario_ = pdm::test::loadBundled("paper-10wp.json");

  void prepare(WaypointTableModel& m) {
    m.setVehicle(scenario_.vehicle, scenario_.home.alt_amsl_m);
    m.setWaypoints(scenario_.waypoints);
  }
  QModelIndex cell(WaypointTableModel& m, int id, WaypointField f) {
    return m.index(m.rowOf(id), static_cast<int>(f));
  }

 private slots:
  void showsEveryWaypointInDisplayUnits() {
    WaypointTableModel m;
    prepare(m);
    QCOMPARE(m.rowCount(), 10);
    QCOMPARE(m.columnCount(), 8);
    QCOMPARE(m.data(cell(m, 3, WaypointField::X), Qt::EditRole).toDouble(), 4500.0);
    m.setUnits({pdm::gui::UnitSystem::Aviation});
    QCOMPARE(m.data(cell(m, 3, WaypointField::Z), Qt::EditRole).toDouble(), 900.0 / 0.3048);
    QVERIFY(m.headerData(static_cast<int>(WaypointField::Z), Qt::Horizontal).toString().contains("ft"));
  }

  void validEditEmitsIntentAndLeavesDataAlone() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy edits(&m, &WaypointTableModel::editRequested);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QVERIFY(m.setData(cell(m, 4, WaypointField::Reward), QStringLiteral("80")));
    QCOMPARE(edits.count(), 1);
    QCOMPARE(rejected.count(), 0);
    QCOMPARE(edits[0][0].toInt(), 4);
    QCOMPARE(edits[0][1].value<WaypointField>(), WaypointField::Reward);
    QCOMPARE(edits[0][2].toDouble(), 80.0);
    QCOMPARE(m.waypoints()[3].reward, 71.0);  // unchanged until the owner sets new waypoints
  }

  void aviationUnitsEditIsConvertedToSi() {
    WaypointTableModel m;
    prepare(m);
    m.setUnits({pdm::gui::UnitSystem::Aviation});
    QSignalSpy edits(&m, &WaypointTableModel::editRequested);
    QVERIFY(m.setData(cell(m, 2, WaypointField::Z), 1000.0));       // feet
    QVERIFY(m.setData(cell(m, 2, WaypointField::Airspeed), 60.0));  // knots
    QCOMPARE(edits.count(), 2);
    QVERIFY(std::abs(edits[0][2].toDouble() - 304.8) < 1e-9);
    QVERIFY(std::abs(edits[1][2].toDouble() - 60.0 * 1852.0 / 3600.0) < 1e-9);
  }

  void textThatIsNotANumberIsRejected() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy edits(&m, &WaypointTableModel::editRequested);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QVERIFY(!m.setData(cell(m, 5, WaypointField::X), QStringLiteral("east")));
    QCOMPARE(edits.count(), 0);
    QCOMPARE(rejected.count(), 1);
    QVERIFY(rejected[0][0].toString().contains("not a number"));
  }

  void outOfRangeValuesAreRejectedNamingTheRule() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy edits(&m, &WaypointTableModel::editRequested);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Bank), 75.0));
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Reward), -1.0));
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Z), 25000.0));
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Y), 2e6));
    QCOMPARE(edits.count(), 0);
    QCOMPARE(rejected.count(), 4);
    QVERIFY(rejected[0][0].toString().contains("(0, 60]"));
    QVERIFY(rejected[1][0].toString().contains(">= 0"));
  }

  // The texts a user reads: the same rules, the same words as before the ranges moved to the core.
  void rangeMessagesAndTooltipsReadAsTheRules() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Z), 25000.0));
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Bank), 75.0));
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Reward), -1.0));
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Y), 2e6));
    m.setUnits({pdm::gui::UnitSystem::Aviation});
    QVERIFY(!m.setData(cell(m, 5, WaypointField::Z), -2000.0));  // feet
    QCOMPARE(rejected.count(), 5);
    QCOMPARE(rejected[0][0].toString(), QStringLiteral("Waypoint 5: altitude must be in [-500 m, 20000 m]"));
    QCOMPARE(rejected[1][0].toString(), QStringLiteral("Waypoint 5: bank must be in (0, 60] degrees"));
    QCOMPARE(rejected[2][0].toString(), QStringLiteral("Waypoint 5: reward must be >= 0"));
    QCOMPARE(rejected[3][0].toString(), QStringLiteral("Waypoint 5: y must be within ±1000000 m"));
    QCOMPARE(rejected[4][0].toString(),
             QStringLiteral("Waypoint 5: altitude must be in [-1640 ft, 65617 ft]"));

    WaypointTableModel no_vehicle;
    no_vehicle.setWaypoints(scenario_.waypoints);
    QSignalSpy refused(&no_vehicle, &WaypointTableModel::editRejected);
    QVERIFY(!no_vehicle.setData(cell(no_vehicle, 5, WaypointField::Airspeed), 0.0));
    QCOMPARE(refused[0][0].toString(), QStringLiteral("Waypoint 5: airspeed must be > 0"));
    // Without a vehicle no stall speed hides the top of the altitude range (it may refuse it first).
    const pdm::Waypoint& w5 = no_vehicle.waypoints()[static_cast<std::size_t>(no_vehicle.rowOf(5))];
    QVERIFY(!no_vehicle.validate(w5, WaypointField::Z, pdm::kWaypointZRange_m.hi));
    QVERIFY(no_vehicle.validate(w5, WaypointField::Z, pdm::kWaypointZRange_m.hi + 0.01));

    auto tip = [&](WaypointField f) {
      return m.headerData(static_cast<int>(f), Qt::Horizontal, Qt::ToolTipRole).toString();
    };
    QCOMPARE(tip(WaypointField::X), QStringLiteral("East of home in the local frame, |x| <= 1000 km"));
    QCOMPARE(tip(WaypointField::Y), QStringLiteral("North of home in the local frame, |y| <= 1000 km"));
    QCOMPARE(tip(WaypointField::Z), QStringLiteral("Height above home, from -500 m to 20 km"));
    QCOMPARE(tip(WaypointField::Bank),
             QStringLiteral("Bank angle of the turn toward this waypoint, (0, 60] degrees"));
    QCOMPARE(tip(WaypointField::Reward),
             QStringLiteral("Reward collected when the waypoint is reached, >= 0"));
  }

  // Both sides of every bound of io/waypoint_limits.h, and of the vehicle's airspeed window: the table
  // refuses exactly the values the scenario loader refuses.
  void theTableAndTheLoaderAgreeAtEveryBound() {
    WaypointTableModel m;
    prepare(m);
    const pdm::Waypoint w = m.waypoints()[static_cast<std::size_t>(m.rowOf(5))];
    const auto window = pdm::waypointAirspeedWindow(scenario_.vehicle, scenario_.home.alt_amsl_m + w.z_m);
    auto around = [](const pdm::ValueRange& r) {
      std::vector<double> v;
      for (double end : {r.lo, r.hi})
        if (std::isfinite(end)) v.insert(v.end(), {end - 0.01, end, end + 0.01});
      return v;
    };
    const std::vector<std::pair<WaypointField, std::vector<double>>> probes = {
        {WaypointField::X, around(pdm::kWaypointXYRange_m)},
        {WaypointField::Y, around(pdm::kWaypointXYRange_m)},
        {WaypointField::Z, around(pdm::kWaypointZRange_m)},
        {WaypointField::Bank, around(pdm::kWaypointBankRange_deg)},
        {WaypointField::Reward, around(pdm::kWaypointRewardRange)},
        {WaypointField::Airspeed, around(pdm::ValueRange::open(window.stall_mps, window.max_mps))},
    };
    int refused = 0;
    for (const auto& [field, values] : probes)
      for (double v : values) {
        pdm::Scenario edited = scenario_;
        edited.vehicle_ref.clear();  // inline, as the station's edit check does
        for (pdm::Waypoint& e : edited.waypoints)
          if (e.id == 5) pdm::gui::setWaypointField(e, field, v);
        const bool loader_ok = pdm::parseScenarioText(pdm::writeScenarioText(edited), {}).issues.empty();
        const bool table_ok = !m.validate(w, field, v).has_value();
        QVERIFY2(table_ok == loader_ok, qPrintable(QStringLiteral("%1 = %2: table %3, loader %4")
                                                       .arg(pdm::gui::waypointFieldName(field))
                                                       .arg(v, 0, 'g', 17)
                                                       .arg(table_ok)
                                                       .arg(loader_ok)));
        refused += loader_ok ? 0 : 1;
      }
    QVERIFY(refused >= 12);  // the probes do reach past the bounds
  }

  void airspeedBelowStallIsRejected() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QVERIFY(!m.setData(cell(m, 6, WaypointField::Airspeed), 8.0));
    QVERIFY(!m.setData(cell(m, 6, WaypointField::Airspeed), 200.0));
    QCOMPARE(rejected.count(), 2);
    QVERIFY(rejected[0][0].toString().contains("stall"));
    QVERIFY(rejected[1][0].toString().contains("twice the cruise speed"));
  }

  // 15000 m for the 16 kg electric Edge 540: at 35 m/s the thin air there cannot carry it (refused, as the
  // loader refuses it); at 45 m/s it could fly level, but the climb alone needs more than the pack stores:
  // accepted with a warning, and the cell stays marked with the reason once the document has it.
  void anAltitudeOutOfReachIsAcceptedWithAWarning() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy edits(&m, &WaypointTableModel::editRequested);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QSignalSpy warned(&m, &WaypointTableModel::editWarned);
    QVERIFY(!m.setData(cell(m, 3, WaypointField::Z), 15000.0));  // 35 m/s
    QCOMPARE(rejected.count(), 1);
    QVERIFY2(rejected[0][0].toString().contains("stall speed 35."), qPrintable(rejected[0][0].toString()));
    QVERIFY(m.setData(cell(m, 5, WaypointField::Z), 15000.0));  // 45 m/s
    QCOMPARE(edits.count(), 1);
    QCOMPARE(warned.count(), 1);
    QVERIFY2(warned[0][0].toString().startsWith("Waypoint 5: the climb to 15000 m above home"),
             qPrintable(warned[0][0].toString()));
    // Nothing is marked before the owner applies the edit.
    QVERIFY(!m.data(cell(m, 5, WaypointField::Z), Qt::BackgroundRole).isValid());
    std::vector<pdm::Waypoint> edited = m.waypoints();
    edited[static_cast<std::size_t>(m.rowOf(5))].z_m = 15000.0;
    m.setWaypoints(edited);
    QCOMPARE(m.data(cell(m, 5, WaypointField::Z), Qt::BackgroundRole).value<QColor>(),
             WaypointTableModel::kWarningBackground);
    QVERIFY(m.data(cell(m, 5, WaypointField::Z), Qt::ToolTipRole).toString().contains("cannot reach it"));
    QVERIFY(!m.data(cell(m, 5, WaypointField::Airspeed), Qt::BackgroundRole).isValid());
    QVERIFY(!m.data(cell(m, 4, WaypointField::Z), Qt::BackgroundRole).isValid());
    QCOMPARE(m.warnings(m.rowOf(5)).size(), 1);
    // Back down to a height the pack can climb to: the mark goes.
    edited[static_cast<std::size_t>(m.rowOf(5))].z_m = 750.0;
    m.setWaypoints(edited);
    QVERIFY(!m.data(cell(m, 5, WaypointField::Z), Qt::BackgroundRole).isValid());
  }

  // A turn that stalls: the airspeed cell is marked. 6000 m above home, 50 degrees of bank, between the
  // level and the turning stall speed there.
  void aTurnThatStallsMarksTheAirspeed() {
    WaypointTableModel m;
    std::vector<pdm::Waypoint> wps = scenario_.waypoints;
    pdm::Waypoint& w = wps[static_cast<std::size_t>(5)];
    w.z_m = 6000.0;
    w.bank_deg = 50.0;
    const auto window = pdm::waypointAirspeedWindow(scenario_.vehicle, scenario_.home.alt_amsl_m + w.z_m);
    w.airspeed_mps = window.stall_mps * 1.1;  // the turn's stall speed is 1 / sqrt(cos 50) = 1.25 times it
    m.setVehicle(scenario_.vehicle, scenario_.home.alt_amsl_m);
    m.setWaypoints(wps);
    const QModelIndex speed = m.index(5, static_cast<int>(WaypointField::Airspeed));
    QCOMPARE(m.data(speed, Qt::BackgroundRole).value<QColor>(), WaypointTableModel::kWarningBackground);
    QVERIFY(m.data(speed, Qt::ToolTipRole).toString().contains("stalls below"));
  }

  void idAndHomePositionAreReadOnly() {
    WaypointTableModel m;
    prepare(m);
    QVERIFY(!(m.flags(cell(m, 3, WaypointField::Id)) & Qt::ItemIsEditable));
    QVERIFY(!(m.flags(cell(m, 1, WaypointField::X)) & Qt::ItemIsEditable));
    QVERIFY(m.flags(cell(m, 1, WaypointField::Z)) & Qt::ItemIsEditable);
    QVERIFY(m.flags(cell(m, 3, WaypointField::Name)) & Qt::ItemIsEditable);
    QSignalSpy rejected(&m, &WaypointTableModel::editRejected);
    QVERIFY(!m.setData(cell(m, 1, WaypointField::X), 10.0));
    QCOMPARE(rejected.count(), 1);
  }

  void unchangedValueIsNoEdit() {
    WaypointTableModel m;
    prepare(m);
    QSignalSpy edits(&m, &WaypointTableModel::editRequested);
    QVERIFY(m.setData(cell(m, 3, WaypointField::X), 4500.0));
    QCOMPARE(edits.count(), 0);
  }
};

PDM_WIDGET_TEST_MAIN(WaypointTableModelTest)
#include "waypoint_table_model_test.moc"
