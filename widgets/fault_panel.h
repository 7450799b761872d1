// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Lists the scenario's motor faults and edits one at a time (motor, surviving efficiency, magnitude, onset on
// a leg of the initial route at a fraction, or at a mission time). Shows copies given by setFaults(); Add,
// Apply and Remove emit intents (faultAddRequested, faultEditRequested, faultRemoveRequested) for the owner
// to turn into undo commands. GUI thread only.
#include <QWidget>
#include <vector>

#include "core_metatypes.h"
#include "mission/motor_fault.h"

class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QPushButton;
class QRadioButton;
class QLabel;

namespace pdm::gui {

class FaultPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FaultPanel(QWidget* parent = nullptr);

  void setFaults(const std::vector<MotorFault>& faults);
  // The legs offered for a leg onset: consecutive pairs of the initial route.
  void setInitialRoute(const std::vector<int>& route);
  [[nodiscard]] const std::vector<MotorFault>& faults() const { return faults_; }

  // The editor's content, and loading a fault into it.
  [[nodiscard]] MotorFault editorFault() const;
  void setEditorFault(const MotorFault& fault);
  [[nodiscard]] int currentIndex() const;  // selected fault, -1 when none
  void setCurrentIndex(int index);

  [[nodiscard]] static QString describe(const MotorFault& fault);

 signals:
  void faultAddRequested(const pdm::MotorFault& fault);
  void faultEditRequested(int index, const pdm::MotorFault& fault);
  void faultRemoveRequested(int index);

 private:
  void updateEnabled();
  void selectLeg(int from, int to);

  std::vector<MotorFault> faults_;
  std::vector<int> route_;
  QListWidget* list_;
  QComboBox* motor_;
  QDoubleSpinBox* efficiency_;
  QDoubleSpinBox* magnitude_;
  QRadioButton* on_leg_;
  QRadioButton* at_time_;
  QComboBox* leg_;
  QDoubleSpinBox* fraction_;
  QDoubleSpinBox* time_;
  QPushButton* add_;
  QPushButton* apply_;
  QPushButton* remove_;
  QLabel* hint_;
};

}  // namespace pdm::gui
