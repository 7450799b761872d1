// SPDX-License-Identifier: GPL-3.0-or-later
#include "fault_panel.h"

#include <QButtonGroup>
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
  list_->setMinimumHeight(48);
  list_->setMaximumHeight(120);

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
      tr("Efficiency of the surviving motor once the fault has fully developed, in (0, 1]"));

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
  hint_->setWordWrap(true);
  hint_->setStyleSheet("color: #666;");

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
  layout->addWidget(hint_);
  layout->addStretch(1);

  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(faults_.size()))
      setEditorFault(faults_[static_cast<std::size_t>(row)]);
    updateEnabled();
  });
  connect(on_leg_, &QRadioButton::toggled, this, &FaultPanel::updateEnabled);
  connect(add_, &QPushButton::clicked, this, [this] { emit faultAddRequested(editorFault()); });
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (currentIndex() >= 0) emit faultEditRequested(currentIndex(), editorFault());
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (currentIndex() >= 0) emit faultRemoveRequested(currentIndex());
  });
  updateEnabled();
}

void FaultPanel::setFaults(const std::vector<MotorFault>& faults) {
  const int keep = currentIndex();
  faults_ = faults;
  const QSignalBlocker block(list_);
  list_->clear();
  for (const MotorFault& f : faults_) list_->addItem(describe(f));
  const int row = keep >= 0 && keep < list_->count() ? keep : (list_->count() > 0 ? 0 : -1);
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
  apply_->setEnabled(selected);
  remove_->setEnabled(selected);
  add_->setEnabled(!leg || leg_->count() > 0);
  hint_->setText(faults_.empty()
                     ? tr("No fault: the planner replans the whole mission from take-off.")
                     : (faults_.size() > 1 ? tr("Replanning starts at the first onset.") : QString()));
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
