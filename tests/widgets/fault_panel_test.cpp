// SPDX-License-Identifier: GPL-3.0-or-later
// The fault panel lists the scenario's faults, loads the selected one into its editor and turns Add, Apply
// and Remove into intents carrying the edited fault, without rounding a file's values.
#include <QComboBox>
#include <QDoubleSpinBox>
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
};

PDM_WIDGET_TEST_MAIN(FaultPanelTest)
#include "fault_panel_test.moc"
