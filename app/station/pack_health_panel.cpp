// SPDX-License-Identifier: GPL-3.0-or-later
#include "pack_health_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include "scenario_edit_command.h"

namespace pdm::station {
namespace {

QDoubleSpinBox* factorBox(QWidget* parent, const char* name, double lo, double hi, double step) {
  auto* b = new QDoubleSpinBox(parent);
  b->setObjectName(name);
  b->setRange(lo, hi);
  b->setDecimals(3);
  b->setSingleStep(step);
  b->setValue(1.0);
  return b;
}

}  // namespace

PackHealthPanel::PackHealthPanel(Document* doc, QWidget* parent)
    : QGroupBox(tr("The pack you fly"), parent), doc_(doc) {
  auto* h = new QFormLayout(this);
  pack_cycle_ = new QSpinBox(this);
  pack_cycle_->setObjectName("packCycle");
  pack_cycle_->setRange(1, 100000);
  pack_cycle_->setToolTip(
      tr("How many cycles the pack has done: its capacity is read from the history there"));
  h->addRow(tr("Pack at cycle"), pack_cycle_);
  capacity_ = factorBox(this, "capacityFraction", 0.01, 1.5, 0.01);
  h->addRow(tr("Capacity fraction"), capacity_);
  resistance_ = factorBox(this, "resistanceFactor", 0.5, 5.0, 0.05);
  h->addRow(tr("Resistance factor"), resistance_);
  auto button = [this](QHBoxLayout* row, const QString& label, const QString& tip) {
    auto* b = new QPushButton(label, this);
    b->setToolTip(tip);
    row->addWidget(b);
    return b;
  };
  auto* fill = new QHBoxLayout;
  connect(
      button(fill, tr("From forecast"),
             tr("The capacity at the pack's cycle (measured, or forecast past the history) over the first")),
      &QPushButton::clicked, this, [this] { emit fillRequested(Source::Forecast); });
  connect(button(fill, tr("From fit"), tr("The fitted cell against the vehicle's own fitted cell")),
          &QPushButton::clicked, this, [this] { emit fillRequested(Source::Fit); });
  h->addRow(fill);
  auto* set = new QHBoxLayout;
  connect(button(set, tr("Apply to the mission"), tr("Set battery_health: one undo step")),
          &QPushButton::clicked, this, [this] { apply(); });
  connect(button(set, tr("As built"), tr("Remove battery_health: the pack as the vehicle file has it")),
          &QPushButton::clicked, this, [this] { clear(); });
  h->addRow(set);
  label_ = new QLabel(this);
  label_->setObjectName("healthLabel");
  label_->setWordWrap(true);
  h->addRow(label_);
  connect(doc_, &Document::changed, this, [this] { refresh(); });
  refresh();
}

int PackHealthPanel::packCycle() const {
  return pack_cycle_->value();
}
void PackHealthPanel::setPackCycle(int cycle) {
  pack_cycle_->setValue(cycle);
}
double PackHealthPanel::capacityFraction() const {
  return capacity_->value();
}
double PackHealthPanel::resistanceFactor() const {
  return resistance_->value();
}
void PackHealthPanel::setCapacityFraction(double f) {
  capacity_->setValue(f);
}

void PackHealthPanel::setFields(double capacity_fraction, double resistance_factor) {
  capacity_->setValue(capacity_fraction);
  resistance_->setValue(resistance_factor);
}

bool PackHealthPanel::push(const std::optional<BatteryHealth>& health, const QString& what) {
  Scenario after = doc_->scenario();
  after.battery_health = health;
  if (after == doc_->scenario()) return true;
  doc_->undoStack()->push(new ScenarioEditCommand(doc_, after, what));
  emit message(what);
  return true;
}

bool PackHealthPanel::apply() {
  return push(BatteryHealth{capacity_->value(), resistance_->value()},
              tr("Battery health: capacity x %1, resistance x %2")
                  .arg(capacity_->value(), 0, 'f', 3)
                  .arg(resistance_->value(), 0, 'f', 3));
}

bool PackHealthPanel::clear() {
  return push(std::nullopt, tr("Battery health: as built"));
}

void PackHealthPanel::refresh() {
  const Scenario& s = doc_->scenario();
  const double as_built_ah =
      s.vehicle.adjustedCell().pack(s.vehicle.cells_series, s.vehicle.parallelFactor()).qMax / 3600.0;
  if (!s.battery_health) {
    label_->setText(tr("The mission flies the pack as built: %1 Ah.").arg(as_built_ah, 0, 'f', 2));
    return;
  }
  const BatteryHealth& h = *s.battery_health;
  label_->setText(tr("The mission flies %1 Ah (%2 % of %3 Ah as built), resistance x %4.")
                      .arg(as_built_ah * h.capacity_fraction, 0, 'f', 2)
                      .arg(100.0 * h.capacity_fraction, 0, 'f', 1)
                      .arg(as_built_ah, 0, 'f', 2)
                      .arg(h.resistance_factor, 0, 'f', 3));
}

}  // namespace pdm::station
