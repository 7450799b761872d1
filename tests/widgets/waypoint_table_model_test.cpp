// SPDX-License-Identifier: GPL-3.0-or-later
// The waypoint table: valid edits become intents in SI units, invalid ones a message, and the model never
// changes the waypoints it shows by itself.
#include <QSignalSpy>
#include <QTest>

#include "core_metatypes.h"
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
