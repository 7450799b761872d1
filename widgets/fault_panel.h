// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Lists the scenario's motor faults and edits one at a time (motor, surviving efficiency, magnitude, onset on
// a leg of the initial route at a fraction, or at a mission time, each fault its own). Shows copies given by
// setFaults(); Add, Apply and Remove emit intents (faultAddRequested, faultEditRequested,
// faultRemoveRequested) for the owner to turn into undo commands. The editor's values are checked first
// (problems(): a surviving efficiency above the vehicle's nominal one is refused, docs/formats.md) and
// what several faults mean together is said under the list (docs/simulator.md); a refusal from the owner's
// own check is shown beside the fault it concerns (showEditProblem). GUI thread only.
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

  // The vehicle the faults act on: its name and its healthy motor efficiency, the most a survivor keeps.
  void setVehicle(const QString& name, double eta_nominal);
  // What is wrong with `fault` for this vehicle and initial route, one message per rule; empty when fine.
  [[nodiscard]] QStringList problems(const MotorFault& fault) const;
  // The owner's last refusal and the editor's problems, as the panel shows them (empty when none).
  [[nodiscard]] QString messageText() const;
  // How the scenario's faults act together, as shown under the list; empty for one fault or none.
  [[nodiscard]] static QString compositionNote(const std::vector<MotorFault>& faults);
  [[nodiscard]] QPushButton* addButton() const { return add_; }
  [[nodiscard]] QPushButton* applyButton() const { return apply_; }
  [[nodiscard]] QListWidget* list() const { return list_; }

  [[nodiscard]] static QString describe(const MotorFault& fault);

 public slots:
  // The owner refused an edit of fault `index` (-1: a new one) for `message`: shown under the editor.
  void showEditProblem(int index, const QString& message);

 signals:
  void faultAddRequested(const pdm::MotorFault& fault);
  void faultEditRequested(int index, const pdm::MotorFault& fault);
  void faultRemoveRequested(int index);

 private:
  void updateEnabled();
  void selectLeg(int from, int to);
  void checkEditor();

  std::vector<MotorFault> faults_;
  std::vector<int> route_;
  QString vehicle_name_ = QStringLiteral("the vehicle");
  double eta_nominal_ = 0.85;
  bool select_added_ = false;  // an Add was asked: select the new fault when it arrives
  QString refusal_;            // the owner's last refusal, until the editor changes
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
  QLabel* message_;
};

}  // namespace pdm::gui
