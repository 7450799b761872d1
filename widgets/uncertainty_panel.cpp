// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace pdm::gui {
namespace {

constexpr int kOwnSettings = -1;  // item data of "the scenario's own settings"

QString summaryOf(const Scenario& s) {
  if (!s.uncertainty) return QObject::tr("Deterministic: every prediction is one flight, as in the paper's tables.");
  const UncertaintySettings& u = *s.uncertainty;
  QStringList lines;
  auto add = [&](double v, const QString& text) {
    if (v > 0.0) lines << text.arg(v, 0, 'g', 3);
  };
  add(u.fault.efficiency_sigma, QObject::tr("fault's surviving efficiency ± %1"));
  add(u.initial_state.soc_sigma, QObject::tr("SoC at the fault ± %1"));
  add(u.initial_state.motor_temp_sigma_c, QObject::tr("motor temperatures ± %1 °C"));
  add(u.initial_state.battery_temp_sigma_c, QObject::tr("battery temperature ± %1 °C"));
  add(100.0 * u.battery.capacity_rel_sigma, QObject::tr("battery capacity ± %1 %"));
  add(100.0 * u.battery.resistance_rel_sigma, QObject::tr("battery resistance ± %1 %"));
  add(100.0 * u.motor.heat_transfer_rel_sigma, QObject::tr("motor cooling ± %1 %"));
  add(u.ambient.temp_sigma_c, QObject::tr("ambient ± %1 °C"));
  if (s.environment && s.environment->wind)
    lines << QObject::tr("wind %1 m/s from %2°").arg(s.environment->wind->speed_mps, 0, 'g', 3)
                 .arg(s.environment->wind->from_deg, 0, 'g', 3);
  add(u.wind.speed_sigma_mps, QObject::tr("wind speed ± %1 m/s"));
  add(u.wind.direction_sigma_deg, QObject::tr("wind direction ± %1°"));
  add(u.wind.gust_sigma_mps, QObject::tr("gusts %1 m/s"));
  add(u.process_noise.soc_per_sqrt_s, QObject::tr("SoC noise %1 /√s"));
  add(u.process_noise.temp_c_per_sqrt_s, QObject::tr("temperature noise %1 °C/√s"));
  const QString head = QObject::tr("Risk %1, %2 planning samples; 1 σ:").arg(u.risk, 0, 'g', 3).arg(u.samples);
  return head + QStringLiteral("<br>• ") + lines.join(QStringLiteral("<br>• "));
}

}  // namespace

UncertaintyPanel::UncertaintyPanel(QWidget* parent) : QWidget(parent) {
  preset_ = new QComboBox(this);
  preset_->setObjectName("uncertaintyPreset");
  preset_->addItem(tr("None (deterministic)"), static_cast<int>(UncertaintyPreset::None));
  preset_->addItem(tr("The paper's fault, uncertain"), static_cast<int>(UncertaintyPreset::PaperFault));
  preset_->addItem(tr("Windy day (8 m/s from the west, gusts)"), static_cast<int>(UncertaintyPreset::WindyDay));
  preset_->setToolTip(tr("What is uncertain about the rest of the mission; applying a preset is one undo step"));
  summary_ = new QLabel(this);
  summary_->setObjectName("uncertaintySummary");
  summary_->setWordWrap(true);
  summary_->setTextFormat(Qt::RichText);
  summary_->setStyleSheet("color: #444;");
  samples_ = new QSpinBox(this);
  samples_->setObjectName("predictionSamples");
  samples_->setRange(20, 5000);
  samples_->setSingleStep(100);
  samples_->setValue(200);
  samples_->setToolTip(tr("Monte-Carlo flights per route for P(failure), the bands and the failure marks "
                          "(independent of the planning samples)"));

  auto* form = new QFormLayout;
  form->addRow(tr("Preset"), preset_);
  form->addRow(tr("Prediction samples"), samples_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(summary_);
  layout->addStretch(1);

  connect(preset_, &QComboBox::activated, this, [this](int index) {
    const int data = preset_->itemData(index).toInt();
    if (data != kOwnSettings) emit presetChosen(static_cast<UncertaintyPreset>(data));
  });
  connect(samples_, &QSpinBox::editingFinished, this, [this] { emit predictionSamplesChanged(samples_->value()); });
}

void UncertaintyPanel::setScenario(const Scenario& scenario) {
  const QSignalBlocker block(preset_);
  const int own = preset_->findData(kOwnSettings);
  const std::optional<UncertaintyPreset> preset = uncertaintyPresetOf(scenario);
  if (preset) {
    if (own >= 0) preset_->removeItem(own);
    preset_->setCurrentIndex(preset_->findData(static_cast<int>(*preset)));
  } else {
    if (own < 0) preset_->addItem(tr("The scenario's own settings"), kOwnSettings);
    preset_->setCurrentIndex(preset_->findData(kOwnSettings));
  }
  summary_->setText(summaryOf(scenario));
}

int UncertaintyPanel::predictionSamples() const {
  return samples_->value();
}

}  // namespace pdm::gui
