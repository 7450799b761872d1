// SPDX-License-Identifier: GPL-3.0-or-later
// The Vehicle tab: every parameter with its unit and source, edits checked and undoable, a vehicle file
// round-tripped through the editor, and the planner's problem built from what the tab shows.
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <fstream>

#include "document.h"
#include "io/bundled_vehicles.h"
#include "io/vehicle_io.h"
#include "io/vehicle_param_table.h"
#include "mission/replanning_problem.h"
#include "vehicle_page.h"
#include "widget_test_support.h"

using namespace pdm::station;

namespace {

std::string readText(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

class VehiclePageTest : public QObject {
  Q_OBJECT

  pdm::Scenario original_ = pdm::test::loadBundled("paper-10wp.json");

  static QString cell(VehiclePage& page, const QString& key, int column) {
    const int row = page.rowOf(key);
    return row < 0 ? QString() : page.table()->item(row, column)->text();
  }

 private slots:
  void showsEveryParameterWithItsUnitAndSource() {
    Document doc;
    doc.reset(original_, {});
    VehiclePage page(&doc);
    for (const auto& spec : pdm::vehicleParamSpecs()) {
      const QString key = QString::fromUtf8(spec.name.data(), static_cast<int>(spec.name.size()));
      QVERIFY2(page.rowOf(key) >= 0, qPrintable(key));
      QCOMPARE(cell(page, key, VehiclePage::kUnit),
               QString::fromUtf8(spec.unit.data(), static_cast<int>(spec.unit.size())));
    }
    for (const auto& spec : pdm::cellParamSpecs())
      QVERIFY(page.rowOf("battery_cell/" +
                         QString::fromUtf8(spec.name.data(), static_cast<int>(spec.name.size()))) >= 0);
    QCOMPARE(cell(page, "mass_kg", VehiclePage::kValue), QString("15.9"));
    QVERIFY(cell(page, "mass_kg", VehiclePage::kSource).contains("calibrated"));
    QCOMPARE(cell(page, "cells_parallel", VehiclePage::kValue), QString());  // derived from pack_charge_c
    QVERIFY(cell(page, "cells_parallel", VehiclePage::kSource).contains("pack_charge_c / qMax"));  // says so
  }

  void anEditIsOneUndoStepAndThePlannerSeesIt() {
    Document doc;
    doc.reset(original_, {});
    VehiclePage page(&doc);
    QSignalSpy changed(&doc, &Document::changed);
    // As a user types into the table.
    page.table()->item(page.rowOf("mass_kg"), VehiclePage::kValue)->setText("16.5");
    QCOMPARE(changed.count(), 1);
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.scenario().vehicle.mass_kg, 16.5);
    QCOMPARE(doc.scenario().vehicle_ref, std::string());  // kept inline once edited
    QCOMPARE(cell(page, "mass_kg", VehiclePage::kValue), QString("16.5"));
    QCOMPARE(pdm::buildReplanningProblem(doc.scenario())->model->params().mass_kg, 16.5);
    QVERIFY(page.editSource("mass_kg", "weighed on the bench"));
    QCOMPARE(doc.scenario().vehicle.parameter_sources.at("mass_kg"), std::string("weighed on the bench"));
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.scenario(), original_);
    QCOMPARE(cell(page, "mass_kg", VehiclePage::kValue), QString("15.9"));
  }

  void badValuesAreRefusedAndTheRowRestored() {
    Document doc;
    doc.reset(original_, {});
    VehiclePage page(&doc);
    QSignalSpy messages(&page, &VehiclePage::message);
    page.table()->item(page.rowOf("mass_kg"), VehiclePage::kValue)->setText("heavy");
    QCOMPARE(cell(page, "mass_kg", VehiclePage::kValue), QString("15.9"));
    QVERIFY(!page.editValue("eta_t", "1.5"));
    QVERIFY(!page.editValue("cells_series", "2.5"));
    QVERIFY(!page.editValue("battery_cell/Rs", "-1"));
    // A stall speed above the waypoints' airspeeds: the whole mission is checked.
    QVERIFY(!page.editValue("cl_max", "0.2"));
    QVERIFY(messages.count() >= 5);
    QVERIFY(messages.last().first().toString().contains("stall"));
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.scenario(), original_);
  }

  void roundTripsAVehicleFile() {
    QTemporaryDir dir;
    const QString first = dir.filePath("mine.json"), second = dir.filePath("again.json");
    pdm::VehicleParams v = *pdm::bundledVehicle("edge540");
    v.name = "mine";
    v.mass_kg = 14.2;
    v.parameter_sources["mass_kg"] = "scales, 2024";
    {
      std::ofstream out(first.toStdString());
      out << pdm::writeVehicleText(v);
    }
    Document doc;
    doc.reset(original_, {});
    VehiclePage page(&doc);
    page.setInteractive(false);
    QVERIFY(page.openVehicleFile(first));
    QCOMPARE(doc.scenario().vehicle, v);
    QCOMPARE(cell(page, "name", VehiclePage::kValue), QString("mine"));
    QVERIFY(page.editValue("cells_parallel", "6"));
    QVERIFY(page.saveVehicleFile(second));
    const auto back = pdm::loadVehicleFile(second.toStdString());
    QVERIFY(back.ok());
    pdm::VehicleParams expected = v;
    expected.cells_parallel = 6.0;
    QCOMPARE(*back.vehicle, expected);
    QCOMPARE(back.vehicle->parallelFactor(), 6.0);
    // Unchanged, the text is the file's own.
    QVERIFY(page.openVehicleFile(first));
    QVERIFY(page.saveVehicleFile(second));
    QCOMPARE(readText(second), readText(first));
  }

  void newVehicleFromEdge540IsOneStep() {
    Document doc;
    pdm::Scenario s = original_;
    s.vehicle.mass_kg = 20.0;
    s.vehicle_ref.clear();
    doc.reset(s, {});
    VehiclePage page(&doc);
    QVERIFY(page.newFromBundled());
    QCOMPARE(doc.scenario().vehicle, *pdm::bundledVehicle("edge540"));
    QCOMPARE(doc.scenario().vehicle_ref, std::string("edge540"));
    doc.undoStack()->undo();
    QCOMPARE(doc.scenario().vehicle.mass_kg, 20.0);
  }

  void screenshot() {
    Document doc;
    doc.reset(original_, {});
    VehiclePage page(&doc);
    page.resize(1200, 800);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    const QImage image = page.grab().toImage();
    QVERIFY(!image.isNull());
    pdm::test::keepScreenshot(image, "vehicle_page");
  }
};

PDM_WIDGET_TEST_MAIN(VehiclePageTest)
#include "vehicle_page_test.moc"
