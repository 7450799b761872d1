// SPDX-License-Identifier: GPL-3.0-or-later
#include "fault_panel.h"

#include <QButtonGroup>
#include <QColor>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace pdm::gui {

FaultPanel::FaultPanel(QWidget* parent) : QWidget(parent) {
  list_ = new QListWidget(this);
  list_->setObjectName("faultList");
  list_->setToolTip(tr("The motor faults of the scenario; select one to edit it"));
  // A fixed height (four faults), so that a message appearing below does not shrink it and move the editor
  // under the pointer while a value is typed.
  list_->setFixedHeight(4 * list_->fontMetrics().height() + 12);

  motor_ = new QComboBox(this);
  motor_->setObjectName("faultMotor");
  motor_->addItem(tr("Motor 1"), 1);
  motor_->addItem(tr("Motor 2"), 2);
  motor_->setToolTip(tr("The motor that stops producing power"));

  efficiency_ = new QDoubleSpinBox(this);
  efficiency_->setObjectName("faultEfficiency");
  efficiency_->setRange(0.01, 1.0);
  efficiency_->setSingleStep(0.05);
  efficiency_->setDecimals(3);
  efficiency_->setValue(0.4);
  efficiency_->setToolTip(
      tr("Efficiency of the surviving motor once the fault has fully developed, in (0, %1] "
         "(the vehicle's healthy efficiency)")
          .arg(eta_nominal_));

  magnitude_ = new QDoubleSpinBox(this);
  magnitude_->setObjectName("faultMagnitude");
  magnitude_->setRange(0.0, 1.0);
  magnitude_->setSingleStep(0.1);
  magnitude_->setDecimals(3);
  magnitude_->setValue(1.0);
  magnitude_->setToolTip(tr("0: no effect, 1: fully developed; eta = eta_nominal - m (eta_nominal - e)"));

  on_leg_ = new QRadioButton(tr("On leg"), this);
  on_leg_->setObjectName("faultOnLeg");
  at_time_ = new QRadioButton(tr("At time"), this);
  at_time_->setObjectName("faultAtTime");
  auto* kind = new QButtonGroup(this);
  kind->addButton(on_leg_);
  kind->addButton(at_time_);
  on_leg_->setChecked(true);

  leg_ = new QComboBox(this);
  leg_->setObjectName("faultLeg");
  leg_->setToolTip(tr("A leg of the initial route"));
  fraction_ = new QDoubleSpinBox(this);
  fraction_->setObjectName("faultFraction");
  fraction_->setRange(0.0, 1.0);
  fraction_->setSingleStep(0.05);
  fraction_->setDecimals(3);
  fraction_->setValue(0.5);
  fraction_->setToolTip(tr("Share of the leg's flight time at which the fault occurs, in [0, 1]"));
  time_ = new QDoubleSpinBox(this);
  time_->setObjectName("faultTime");
  time_->setRange(0.0, 1e6);
  time_->setDecimals(1);
  time_->setSuffix(tr(" s"));
  time_->setToolTip(tr("Mission time of the onset, seconds from take-off"));

  add_ = new QPushButton(tr("Add"), this);
  add_->setObjectName("faultAdd");
  add_->setToolTip(tr("Add a fault with the values above"));
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setObjectName("faultApply");
  apply_->setToolTip(tr("Change the selected fault to the values above"));
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setObjectName("faultRemove");
  remove_->setToolTip(tr("Remove the selected fault"));
  hint_ = new QLabel(this);
  hint_->setObjectName("faultHint");
  hint_->setWordWrap(true);
  hint_->setStyleSheet("color: #666;");
  message_ = new QLabel(this);
  message_->setObjectName("faultMessage");
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #be1e1e;");
  // Three lines kept free whether or not there is a message: one appearing must not squeeze or move the
  // editor while a value is typed (the dock is short).
  message_->setMinimumHeight(3 * message_->fontMetrics().lineSpacing());
  message_->setAlignment(Qt::AlignLeft | Qt::AlignTop);

  auto* leg_row = new QHBoxLayout;
  leg_row->addWidget(leg_, 1);
  leg_row->addWidget(new QLabel(tr("at"), this));
  leg_row->addWidget(fraction_);
  auto* form = new QFormLayout;
  form->addRow(tr("Failed motor"), motor_);
  form->addRow(tr("Surviving efficiency"), efficiency_);
  form->addRow(tr("Magnitude"), magnitude_);
  form->addRow(on_leg_, leg_row);
  form->addRow(at_time_, time_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add_);
  buttons->addWidget(apply_);
  buttons->addWidget(remove_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(list_);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(message_);  // below the buttons, its room kept: its lines come and go, the editor stays
  layout->addWidget(hint_);
  layout->addStretch(1);

  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(faults_.size()))
      setEditorFault(faults_[static_cast<std::size_t>(row)]);
    updateEnabled();
  });
  connect(on_leg_, &QRadioButton::toggled, this, &FaultPanel::updateEnabled);
  // Any change of the editor re-checks it (and forgets an earlier refusal, which was of other values).
  auto edited = [this] {
    refusal_.clear();
    updateEnabled();
  };
  for (QDoubleSpinBox* box : {efficiency_, magnitude_, fraction_, time_})
    connect(box, &QDoubleSpinBox::valueChanged, this, edited);
  connect(motor_, &QComboBox::currentIndexChanged, this, edited);
  connect(leg_, &QComboBox::currentIndexChanged, this, edited);
  connect(on_leg_, &QRadioButton::toggled, this, edited);
  connect(add_, &QPushButton::clicked, this, [this] {
    if (!problems(editorFault()).isEmpty()) return;
    select_added_ = true;  // the owner answers with setFaults() during the emit when it accepts
    emit faultAddRequested(editorFault());
    select_added_ = false;
  });
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (currentIndex() >= 0 && problems(editorFault()).isEmpty())
      emit faultEditRequested(currentIndex(), editorFault());
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (currentIndex() >= 0) emit faultRemoveRequested(currentIndex());
  });
  updateEnabled();
}

void FaultPanel::setFaults(const std::vector<MotorFault>& faults) {
  const int keep = currentIndex();
  const bool added = select_added_ && faults.size() == faults_.size() + 1;
  faults_ = faults;
  const QSignalBlocker block(list_);
  list_->clear();
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    auto* item = new QListWidgetItem(QStringLiteral("#%1  %2").arg(i + 1).arg(describe(faults_[i])), list_);
    const QStringList wrong = problems(faults_[i]);
    if (!wrong.isEmpty()) {
      item->setForeground(QColor(190, 30, 30));
      item->setToolTip(wrong.join(QLatin1Char('\n')));
    }
  }
  int row = keep >= 0 && keep < list_->count() ? keep : (list_->count() > 0 ? 0 : -1);
  if (added) row = list_->count() - 1;  // the fault just added, so that its own values can be edited
  list_->setCurrentRow(row);
  if (row >= 0) setEditorFault(faults_[static_cast<std::size_t>(row)]);
  updateEnabled();
}

void FaultPanel::setInitialRoute(const std::vector<int>& route) {
  const MotorFault keep = editorFault();
  route_ = route;
  const QSignalBlocker block(leg_);
  leg_->clear();
  for (std::size_t i = 1; i < route_.size(); ++i)
    leg_->addItem(QStringLiteral("%1 → %2").arg(route_[i - 1]).arg(route_[i]),
                  QVariantList{route_[i - 1], route_[i]});
  selectLeg(keep.onset.leg_from, keep.onset.leg_to);
  updateEnabled();
}

MotorFault FaultPanel::editorFault() const {
  MotorFault f;
  f.motor = motor_->currentData().toInt();
  f.efficiency = efficiency_->value();
  f.magnitude = magnitude_->value();
  if (on_leg_->isChecked()) {
    f.onset.kind = FaultOnset::Kind::Leg;
    const QVariantList leg = leg_->currentData().toList();
    if (leg.size() == 2) {
      f.onset.leg_from = leg[0].toInt();
      f.onset.leg_to = leg[1].toInt();
    }
    f.onset.fraction = fraction_->value();
  } else {
    f.onset.kind = FaultOnset::Kind::Time;
    f.onset.time_s = time_->value();
  }
  return f;
}

void FaultPanel::setEditorFault(const MotorFault& fault) {
  motor_->setCurrentIndex(fault.motor == 1 ? 0 : 1);
  efficiency_->setValue(fault.efficiency);
  magnitude_->setValue(fault.magnitude);
  const bool leg = fault.onset.kind == FaultOnset::Kind::Leg;
  on_leg_->setChecked(leg);
  at_time_->setChecked(!leg);
  if (leg) {
    selectLeg(fault.onset.leg_from, fault.onset.leg_to);
    fraction_->setValue(fault.onset.fraction);
  } else {
    time_->setValue(fault.onset.time_s);
  }
  updateEnabled();
}

int FaultPanel::currentIndex() const {
  const int row = list_->currentRow();
  return row >= 0 && row < static_cast<int>(faults_.size()) ? row : -1;
}

void FaultPanel::setCurrentIndex(int index) {
  list_->setCurrentRow(index);
}

QString FaultPanel::describe(const MotorFault& f) {
  QString onset = f.onset.kind == FaultOnset::Kind::Leg ? tr("on leg %1 → %2 at %3 %")
                                                              .arg(f.onset.leg_from)
                                                              .arg(f.onset.leg_to)
                                                              .arg(f.onset.fraction * 100.0, 0, 'g', 3)
                                                        : tr("at t = %1 s").arg(f.onset.time_s, 0, 'g', 6);
  QString text = tr("Motor %1 fails, surviving efficiency %2").arg(f.motor).arg(f.efficiency, 0, 'f', 2);
  if (f.magnitude != 1.0) text += tr(" (magnitude %1)").arg(f.magnitude, 0, 'f', 2);
  return text + QStringLiteral(", ") + onset;
}

void FaultPanel::updateEnabled() {
  const bool leg = on_leg_->isChecked();
  leg_->setEnabled(leg && leg_->count() > 0);
  fraction_->setEnabled(leg);
  time_->setEnabled(!leg);
  const bool selected = currentIndex() >= 0;
  const QStringList wrong = problems(editorFault());
  apply_->setEnabled(selected && wrong.isEmpty());
  remove_->setEnabled(selected);
  add_->setEnabled((!leg || leg_->count() > 0) && wrong.isEmpty());
  QStringList shown = wrong;
  if (!refusal_.isEmpty()) shown.prepend(refusal_);  // the owner's answer to the last Add / Apply first
  message_->setText(shown.join(QLatin1Char('\n')));
  efficiency_->setStyleSheet(wrong.isEmpty() ? QString() : QStringLiteral("background: #ffd6d6;"));
  hint_->setText(faults_.empty() ? tr("No fault: the planner replans the whole mission from take-off.")
                                 : compositionNote(faults_));
}

void FaultPanel::setVehicle(const QString& name, double eta_nominal) {
  vehicle_name_ = name.isEmpty() ? tr("the vehicle") : name;
  eta_nominal_ = eta_nominal;
  efficiency_->setToolTip(
      tr("Efficiency of the surviving motor once the fault has fully developed, in (0, %1] "
         "(%2's healthy efficiency: a fault cannot make a motor better)")
          .arg(eta_nominal_)
          .arg(vehicle_name_));
  updateEnabled();
}

QStringList FaultPanel::problems(const MotorFault& f) const {
  QStringList out;
  if (!(f.efficiency > 0.0)) out << tr("The surviving efficiency must be above 0.");
  // A fault leaves the survivor at most as good as healthy (docs/formats.md); the loader refuses more.
  if (f.efficiency > eta_nominal_ + 1e-12)
    out << tr("Surviving efficiency %1 is above %2's nominal motor efficiency %3: a fault cannot make the "
              "motor better than healthy. Enter at most %3.")
               .arg(f.efficiency, 0, 'f', 3)
               .arg(vehicle_name_)
               .arg(eta_nominal_, 0, 'f', 3);
  if (f.onset.kind == FaultOnset::Kind::Leg) {
    bool found = false;
    for (std::size_t i = 1; i < route_.size(); ++i)
      found = found || (route_[i - 1] == f.onset.leg_from && route_[i] == f.onset.leg_to);
    if (!found)
      out << tr("Leg %1 → %2 is not a leg of the initial route.").arg(f.onset.leg_from).arg(f.onset.leg_to);
  }
  return out;
}

QString FaultPanel::messageText() const {
  return message_->text();
}

void FaultPanel::showEditProblem(int index, const QString& message) {
  refusal_ = index >= 0 ? tr("Fault #%1 was not changed: %2").arg(index + 1).arg(message)
                        : tr("The fault was not added: %1").arg(message);
  updateEnabled();
}

QString FaultPanel::compositionNote(const std::vector<MotorFault>& faults) {
  if (faults.size() < 2) return {};
  int per_motor[3] = {0, 0, 0};
  for (const MotorFault& f : faults)
    if (f.motor == 1 || f.motor == 2) ++per_motor[f.motor];
  QStringList lines;
  if (per_motor[1] > 0 && per_motor[2] > 0)
    lines << tr(
        "Both motors fail: from the later of their onsets no motor drives, and the flight fails "
        "(not enough thrust) unless it has landed.");
  for (int m : {1, 2})
    if (per_motor[m] > 1)
      lines << tr("Motor %1 fails %2 times: from each onset the surviving motor drives at the lowest "
                  "efficiency among the faults begun.")
                   .arg(m)
                   .arg(per_motor[m]);
  lines << tr("Each fault acts from its own onset; replanning starts at the first.");
  return lines.join(QLatin1Char(' '));
}

void FaultPanel::selectLeg(int from, int to) {
  for (int i = 0; i < leg_->count(); ++i) {
    const QVariantList leg = leg_->itemData(i).toList();
    if (leg.size() == 2 && leg[0].toInt() == from && leg[1].toInt() == to) {
      leg_->setCurrentIndex(i);
      return;
    }
  }
}

}  // namespace pdm::gui
