// SPDX-License-Identifier: GPL-3.0-or-later
// Every undo command does and undoes exactly its edit on the document; the edit controller refuses edits
// the loader would reject and leaves the document as it was.
#include <QSignalSpy>
#include <QTest>
#include <functional>
#include <vector>

#include "add_fault_command.h"
#include "add_waypoint_command.h"
#include "document.h"
#include "edit_controller.h"
#include "edit_fault_command.h"
#include "edit_waypoint_field_command.h"
#include "move_waypoint_command.h"
#include "remove_fault_command.h"
#include "remove_waypoint_command.h"
#include "scenario_validation.h"
#include "widget_test_support.h"

using namespace pdm::station;

class UndoCommandsTest : public QObject {
  Q_OBJECT

  pdm::Scenario original_ = pdm::test::loadBundled("paper-10wp.json");

  void undoRedoRoundTrip(Document& doc, const pdm::Scenario& expected_after) {
    QCOMPARE(doc.scenario(), expected_after);
    doc.undoStack()->undo();
    QCOMPARE(doc.scenario(), original_);
    doc.undoStack()->redo();
    QCOMPARE(doc.scenario(), expected_after);
    QVERIFY(validateScenario(doc.scenario()).empty());
  }

 private slots:
  void moveWaypoint() {
    Document doc;
    doc.reset(original_, {});
    QSignalSpy changed(&doc, &Document::changed);
    doc.undoStack()->push(new MoveWaypointCommand(&doc, 5, 700.0, -1200.0));
    QCOMPARE(changed.count(), 1);
    pdm::Scenario expected = original_;
    expected.waypoints[4].x_m = 700.0;
    expected.waypoints[4].y_m = -1200.0;
    undoRedoRoundTrip(doc, expected);
  }

  void editWaypointField() {
    Document doc;
    doc.reset(original_, {});
    doc.undoStack()->push(new EditWaypointFieldCommand(&doc, 9, pdm::gui::WaypointField::Reward, 120.0));
    doc.undoStack()->push(
        new EditWaypointFieldCommand(&doc, 9, pdm::gui::WaypointField::Name, QStringLiteral("Pier")));
    pdm::Scenario expected = original_;
    expected.waypoints[8].reward = 120.0;
    expected.waypoints[8].name = "Pier";
    QCOMPARE(doc.scenario(), expected);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.scenario(), original_);
    QCOMPARE(doc.undoStack()->redoText(), QStringLiteral("Set the reward of waypoint 9"));
  }

  void addWaypointJoinsTheRouteBeforeHome() {
    Document doc;
    doc.reset(original_, {});
    pdm::Waypoint w{11, "", -1000, 3000, 600, 30, 20, 44};
    doc.undoStack()->push(new AddWaypointCommand(&doc, w));
    pdm::Scenario expected = original_;
    expected.waypoints.push_back(w);
    expected.initial_route = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 1};
    undoRedoRoundTrip(doc, expected);
  }

  void removeWaypointLeavesTheRouteAndMovesTheFaultLeg() {
    Document doc;
    doc.reset(original_, {});
    doc.undoStack()->push(new RemoveWaypointCommand(&doc, 3));  // the fault is on leg 2 -> 3
    const pdm::Scenario& s = doc.scenario();
    QVERIFY(!s.findWaypoint(3));
    QCOMPARE(s.initial_route, (std::vector<int>{1, 2, 4, 5, 6, 7, 8, 9, 10, 1}));
    QCOMPARE(s.faults[0].onset.leg_from, 2);
    QCOMPARE(s.faults[0].onset.leg_to, 4);
    QVERIFY(validateScenario(s).empty());
    doc.undoStack()->undo();
    QCOMPARE(doc.scenario(), original_);
  }

  void addFault() {
    Document doc;
    doc.reset(original_, {});
    pdm::MotorFault f;
    f.motor = 1;
    f.onset.kind = pdm::FaultOnset::Kind::Time;
    f.onset.time_s = 600;
    doc.undoStack()->push(new AddFaultCommand(&doc, f));
    pdm::Scenario expected = original_;
    expected.faults.push_back(f);
    undoRedoRoundTrip(doc, expected);
  }

  void editFault() {
    Document doc;
    doc.reset(original_, {});
    pdm::MotorFault f = original_.faults[0];
    f.efficiency = 0.6;
    f.onset.leg_from = 3;
    f.onset.leg_to = 4;
    doc.undoStack()->push(new EditFaultCommand(&doc, 0, f));
    pdm::Scenario expected = original_;
    expected.faults[0] = f;
    undoRedoRoundTrip(doc, expected);
  }

  void removeFault() {
    Document doc;
    doc.reset(original_, {});
    doc.undoStack()->push(new RemoveFaultCommand(&doc, 0));
    pdm::Scenario expected = original_;
    expected.faults.clear();
    undoRedoRoundTrip(doc, expected);
  }

  // One edit is one change for the views (and one baseline prediction), however much of the scenario it
  // touches: the removal of a waypoint also edits the route and a fault onset.
  void everyCommandIsOneChangePerRedoAndUndo() {
    pdm::MotorFault timed;
    timed.motor = 2;
    timed.onset.kind = pdm::FaultOnset::Kind::Time;
    timed.onset.time_s = 900;
    pdm::MotorFault edited = original_.faults[0];
    edited.efficiency = 0.6;
    struct Case {
      const char* name;
      std::function<QUndoCommand*(Document*)> make;
      Document::Change what;
    };
    const std::vector<Case> cases = {
        {"add waypoint",
         [](Document* d) {
           return new AddWaypointCommand(d, {11, "", -1000, 3000, 600, 30, 20, 44});
         },
         Document::Change::Waypoints},
        {"remove waypoint", [](Document* d) { return new RemoveWaypointCommand(d, 3); },
         Document::Change::Waypoints},
        {"move waypoint", [](Document* d) { return new MoveWaypointCommand(d, 5, 700.0, -1200.0); },
         Document::Change::Waypoints},
        {"edit waypoint",
         [](Document* d) {
           return new EditWaypointFieldCommand(d, 9, pdm::gui::WaypointField::Reward, 120.0);
         },
         Document::Change::Waypoints},
        {"add fault", [&](Document* d) { return new AddFaultCommand(d, timed); }, Document::Change::Faults},
        {"edit fault", [&](Document* d) { return new EditFaultCommand(d, 0, edited); },
         Document::Change::Faults},
        {"remove fault", [](Document* d) { return new RemoveFaultCommand(d, 0); }, Document::Change::Faults},
    };
    for (const Case& c : cases) {
      Document doc;
      doc.reset(original_, {});
      QSignalSpy changed(&doc, &Document::changed);
      doc.undoStack()->push(c.make(&doc));  // push() is the first redo()
      const pdm::Scenario after = doc.scenario();
      QVERIFY2(after != original_, c.name);
      QVERIFY2(changed.count() == 1,
               qPrintable(QStringLiteral("%1: redo emitted %2").arg(c.name).arg(changed.count())));
      QCOMPARE(changed[0][0].value<Document::Change>(), c.what);
      doc.undoStack()->undo();
      QVERIFY2(changed.count() == 2,
               qPrintable(QStringLiteral("%1: undo emitted %2").arg(c.name).arg(changed.count() - 1)));
      QCOMPARE(doc.scenario(), original_);
      doc.undoStack()->redo();
      QVERIFY2(changed.count() == 3,
               qPrintable(QStringLiteral("%1: redo emitted %2").arg(c.name).arg(changed.count() - 2)));
      QCOMPARE(doc.scenario(), after);
    }
  }

  void modifiedFollowsTheCleanState() {
    Document doc;
    doc.reset(original_, "/tmp/x.json");
    QSignalSpy modified(&doc, &Document::modifiedChanged);
    QVERIFY(!doc.isModified());
    doc.undoStack()->push(new MoveWaypointCommand(&doc, 2, 0, 2000));
    QVERIFY(doc.isModified());
    doc.undoStack()->undo();
    QVERIFY(!doc.isModified());
    doc.undoStack()->redo();
    doc.markSaved();
    QVERIFY(!doc.isModified());
    QCOMPARE(modified.count(), 4);
    doc.reset(original_, {}, true);  // a recovered session is modified without an undo step
    QVERIFY(doc.isModified());
  }

  void controllerPushesValidEditsAndRefusesInvalidOnes() {
    Document doc;
    doc.reset(original_, {});
    EditController edits(&doc);
    QSignalSpy applied(&edits, &EditController::applied);
    QSignalSpy rejected(&edits, &EditController::rejected);
    edits.addWaypoint(-1500, 4500);
    QCOMPARE(applied.count(), 1);
    QCOMPARE(doc.scenario().waypoints.back().id, 11);
    // An airspeed below stall, home moved or removed, a fault on a leg the route does not have: refused.
    edits.editWaypointField(11, pdm::gui::WaypointField::Airspeed, 5.0);
    edits.moveWaypoint(1, 100, 100);
    edits.removeWaypoint(1);
    pdm::MotorFault bad = original_.faults[0];
    bad.onset.leg_from = 9;
    bad.onset.leg_to = 2;
    edits.editFault(0, bad);
    QCOMPARE(rejected.count(), 4);
    QVERIFY(rejected[0][0].toString().contains("airspeed"));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.scenario().faults, original_.faults);
    edits.removeWaypoint(11);
    QCOMPARE(doc.scenario(), original_);
  }
};

PDM_WIDGET_TEST_MAIN(UndoCommandsTest)
#include "undo_commands_test.moc"
