// SPDX-License-Identifier: GPL-3.0-or-later
// The fault panel lists the scenario's faults, loads the selected one into its editor and turns Add, Apply
// and Remove into intents carrying the edited fault, without rounding a file's values.
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTest>

#include "fault_panel.h"
#include "widget_test_support.h"

using pdm::MotorFault;
using pdm::gui::FaultPanel;

class FaultPanelTest : public QObject {
  Q_OBJECT

  template <typename T>
  T* child(FaultPanel& p, const char* name) {
    T* w = p.findChild<T*>(name);
    if (!w) qFatal("no child %s", name);
    return w;
  }

  std::vector<MotorFault> twoFaults() const {
    MotorFault a;  // motor 2, 0.4, leg 2 -> 3 at 0.5
    MotorFault b;
    b.motor = 1;
    b.efficiency = 0.7;
    b.magnitude = 0.5;
    b.onset.kind = pdm::FaultOnset::Kind::Time;
    b.onset.time_s = 420.0;
    return {a, b};
  }

 private slots:
  void listsFaultsAndLoadsTheSelectedOneIntoTheEditor() {
    FaultPanel panel;
    panel.setInitialRoute({1, 2, 3, 4, 1});
    panel.setFaults(twoFaults());
    QCOMPARE(child<QListWidget>(panel, "faultList")->count(), 2);
    QCOMPARE(panel.editorFault(), twoFaults()[0]);  // the first is selected at once
    panel.setCurrentIndex(1);
    QCOMPARE(panel.editorFault(), twoFaults()[1]);
    QVERIFY(child<QRadioButton>(panel, "faultAtTime")->isChecked());
    QVERIFY(!child<QComboBox>(panel, "faultLeg")->isEnabled());
    QVERIFY(FaultPanel::describe(twoFaults()[1]).contains("420"));
  }

  // The editor holds a file's values as they are: Apply on an untouched fault must not round it
  // (paper-10's fault is at 0.325 of its leg; two decimals would make it 0.33).
  void theEditorKeepsThreeDecimalsOfAFilesFault() {
    FaultPanel panel;
    panel.setInitialRoute({1, 2, 3, 4, 1});
    MotorFault f;
    f.efficiency = 0.375;
    f.magnitude = 0.125;
    f.onset.fraction = 0.325;
    panel.setFaults({f});
    QCOMPARE(panel.editorFault(), f);
    QSignalSpy edit(&panel, &FaultPanel::faultEditRequested);
    QTest::mouseClick(child<QPushButton>(panel, "faultApply"), Qt::LeftButton);
    QCOMPARE(edit.count(), 1);
    QCOMPARE(edit[0][1].value<MotorFault>(), f);
  }

  void legChoicesAreTheLegsOfTheInitialRoute() {
    FaultPanel panel;
    panel.setInitialRoute({1, 5, 7, 1});
    auto* legs = child<QComboBox>(panel, "faultLeg");
    QCOMPARE(legs->count(), 3);
    QCOMPARE(legs->itemText(1), QStringLiteral("5 → 7"));
  }

  void addEmitsTheEditedFault() {
    FaultPanel panel;
    panel.setInitialRoute({1, 2, 3, 4, 1});
    panel.setFaults({});
    QSignalSpy add(&panel, &FaultPanel::faultAddRequested);
    child<QComboBox>(panel, "faultMotor")->setCurrentIndex(0);
    child<QDoubleSpinBox>(panel, "faultEfficiency")->setValue(0.55);
    child<QComboBox>(panel, "faultLeg")->setCurrentIndex(2);  // 3 -> 4
    child<QDoubleSpinBox>(panel, "faultFraction")->setValue(0.25);
    QTest::mouseClick(child<QPushButton>(panel, "faultAdd"), Qt::LeftButton);
    QCOMPARE(add.count(), 1);
    const auto f = add[0][0].value<MotorFault>();
    QCOMPARE(f.motor, 1);
    QCOMPARE(f.efficiency, 0.55);
    QCOMPARE(f.onset.kind, pdm::FaultOnset::Kind::Leg);
    QCOMPARE(f.onset.leg_from, 3);
    QCOMPARE(f.onset.leg_to, 4);
    QCOMPARE(f.onset.fraction, 0.25);
  }

  void applyEmitsAnEditOfTheSelectedFault() {
    FaultPanel panel;
    panel.setInitialRoute({1, 2, 3, 4, 1});
    panel.setFaults(twoFaults());
    panel.setCurrentIndex(0);
    QSignalSpy edit(&panel, &FaultPanel::faultEditRequested);
    child<QRadioButton>(panel, "faultAtTime")->setChecked(true);
    child<QDoubleSpinBox>(panel, "faultTime")->setValue(123.0);
    QTest::mouseClick(child<QPushButton>(panel, "faultApply"), Qt::LeftButton);
    QCOMPARE(edit.count(), 1);
    QCOMPARE(edit[0][0].toInt(), 0);
    const auto f = edit[0][1].value<MotorFault>();
    QCOMPARE(f.onset.kind, pdm::FaultOnset::Kind::Time);
    QCOMPARE(f.onset.time_s, 123.0);
    QCOMPARE(panel.faults()[0], twoFaults()[0]);  // the panel shows what it was given, not the edit
  }

  void removeEmitsTheIndexAndIsDisabledWithoutFaults() {
    FaultPanel panel;
    panel.setInitialRoute({1, 2, 3, 1});
    panel.setFaults(twoFaults());
    panel.setCurrentIndex(1);
    QSignalSpy remove(&panel, &FaultPanel::faultRemoveRequested);
    QTest::mouseClick(child<QPushButton>(panel, "faultRemove"), Qt::LeftButton);
    QCOMPARE(remove.count(), 1);
    QCOMPARE(remove[0][0].toInt(), 1);
    panel.setFaults({});
    QVERIFY(!child<QPushButton>(panel, "faultRemove")->isEnabled());
    QVERIFY(!child<QPushButton>(panel, "faultApply")->isEnabled());
  }

  // docs/formats.md: e in (0, eta_nominal]. A survivor better than a healthy motor would make a second
  // fault improve the mission; the panel refuses it before the loader does, and says why.
  void anEfficiencyAboveTheVehiclesNominalIsRefusedWithAMessage() {
    FaultPanel panel;
    panel.setVehicle("edge540", 0.85);
    panel.setInitialRoute({1, 2, 3, 4, 1});
    panel.setFaults(twoFaults());
    QSignalSpy add(&panel, &FaultPanel::faultAddRequested);
    QSignalSpy edit(&panel, &FaultPanel::faultEditRequested);
    auto* efficiency = child<QDoubleSpinBox>(panel, "faultEfficiency");
    efficiency->setValue(0.9);
    QVERIFY(!panel.addButton()->isEnabled());
    QVERIFY(!panel.applyButton()->isEnabled());
    QVERIFY2(panel.messageText().contains("0.900") && panel.messageText().contains("edge540") &&
                 panel.messageText().contains("0.850"),
             qPrintable(panel.messageText()));
    QTest::mouseClick(panel.addButton(), Qt::LeftButton);
    QTest::mouseClick(panel.applyButton(), Qt::LeftButton);
    QCOMPARE(add.count() + edit.count(), 0);
    efficiency->setValue(0.85);  // the nominal itself is allowed: a fault of magnitude 0
    QVERIFY(panel.addButton()->isEnabled());
    QVERIFY(panel.messageText().isEmpty());
    // A vehicle with a lower nominal makes a listed fault wrong: marked in the list, with the reason.
    panel.setVehicle("weak", 0.6);
    panel.setFaults(twoFaults());  // #2 has 0.7
    QListWidgetItem* second = panel.list()->item(1);
    QVERIFY(second->toolTip().contains("weak's nominal motor efficiency 0.600"));
    QVERIFY(panel.list()->item(0)->toolTip().isEmpty());
  }

  // In a dock of fixed height the refusal's lines must not move the field being typed in (they appear below
  // the buttons, the list keeps its height).
  void theMessageDoesNotMoveTheEditor() {
    FaultPanel panel;
    panel.setVehicle("edge540", 0.85);
    panel.setInitialRoute({1, 2, 3, 4, 1});
    panel.setFaults(twoFaults());
    panel.resize(380, 330);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    auto* efficiency = child<QDoubleSpinBox>(panel, "faultEfficiency");
    const QRect before = efficiency->geometry();
    const QRect list_before = panel.list()->geometry();
    efficiency->setValue(0.95);
    QApplication::processEvents();
    QVERIFY(!panel.messageText().isEmpty());
    QCOMPARE(efficiency->geometry(), before);
    QCOMPARE(panel.list()->geometry(), list_before);
    QVERIFY(child<QLabel>(panel, "faultMessage")->geometry().top() > panel.addButton()->geometry().bottom());
  }

  // The owner accepts an Add by showing the longer list: the new fault is then the selected one, so that
  // its own onset can be edited at once, and Apply changes it alone.
  void aSecondFaultIsSelectedOnceAddedAndEditedOnItsOwn() {
    FaultPanel panel;
    panel.setVehicle("edge540", 0.85);
    panel.setInitialRoute({1, 2, 3, 4, 1});
    std::vector<MotorFault> faults{twoFaults()[0]};
    panel.setFaults(faults);
    QObject::connect(&panel, &FaultPanel::faultAddRequested, &panel, [&](const MotorFault& f) {
      faults.push_back(f);
      panel.setFaults(faults);
    });
    QObject::connect(&panel, &FaultPanel::faultEditRequested, &panel, [&](int i, const MotorFault& f) {
      faults[static_cast<std::size_t>(i)] = f;
      panel.setFaults(faults);
    });
    child<QComboBox>(panel, "faultMotor")->setCurrentIndex(0);  // motor 1
    child<QDoubleSpinBox>(panel, "faultEfficiency")->setValue(0.6);
    child<QRadioButton>(panel, "faultAtTime")->setChecked(true);
    child<QDoubleSpinBox>(panel, "faultTime")->setValue(400.0);
    QTest::mouseClick(panel.addButton(), Qt::LeftButton);
    QCOMPARE(faults.size(), std::size_t{2});
    QCOMPARE(panel.currentIndex(), 1);
    QCOMPARE(panel.editorFault(), faults[1]);
    QVERIFY(panel.list()->item(1)->text().startsWith("#2"));
    // Its own onset: a later time for #2 leaves #1 on its leg.
    child<QDoubleSpinBox>(panel, "faultTime")->setValue(520.0);
    QTest::mouseClick(panel.applyButton(), Qt::LeftButton);
    QCOMPARE(faults[1].onset.time_s, 520.0);
    QCOMPARE(faults[0], twoFaults()[0]);
    QCOMPARE(panel.currentIndex(), 1);
    // Both motors now fail: the note says what that means.
    QVERIFY2(child<QLabel>(panel, "faultHint")->text().contains("Both motors fail"),
             qPrintable(child<QLabel>(panel, "faultHint")->text()));
  }

  void theNoteSaysHowSeveralFaultsAct() {
    MotorFault a, b;
    b.efficiency = 0.3;
    b.onset.kind = pdm::FaultOnset::Kind::Time;
    b.onset.time_s = 400.0;
    QVERIFY(FaultPanel::compositionNote({a}).isEmpty());
    const QString same = FaultPanel::compositionNote({a, b});
    QVERIFY2(same.contains("Motor 2 fails 2 times") && same.contains("lowest efficiency"), qPrintable(same));
    QVERIFY(!same.contains("Both motors"));
    b.motor = 1;
    QVERIFY(FaultPanel::compositionNote({a, b}).contains("no motor drives"));
  }

  // A refusal from the owner's check (the loader's rules) is shown under the editor until it changes.
  void aRefusedEditIsShownUntilTheEditorChanges() {
    FaultPanel panel;
    panel.setInitialRoute({1, 2, 3, 4, 1});
    panel.setFaults(twoFaults());
    panel.showEditProblem(1, "/faults/1/efficiency: must be <= 0.85");
    QVERIFY(panel.messageText().startsWith("Fault #2 was not changed: /faults/1/efficiency"));
    child<QDoubleSpinBox>(panel, "faultMagnitude")->setValue(0.75);
    QVERIFY(panel.messageText().isEmpty());
    panel.showEditProblem(-1, "no");
    QVERIFY(panel.messageText().startsWith("The fault was not added"));
  }
};

PDM_WIDGET_TEST_MAIN(FaultPanelTest)
#include "fault_panel_test.moc"
