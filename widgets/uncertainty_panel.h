// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The mission's uncertainty (docs/uncertainty.md section 1): a preset (none, the paper's fault uncertain, a windy
// day; uncertainty/uncertainty_preset.h) or the scenario's own blocks, a summary of what is uncertain, and
// the Monte-Carlo samples behind the P(failure) column, the bands and the failure marks. Emits the
// operator's intents (presetChosen, predictionSamplesChanged); never edits the scenario. GUI thread only.
#include <QWidget>

#include "mission/scenario.h"
#include "uncertainty/uncertainty_preset.h"

class QComboBox;
class QLabel;
class QSpinBox;

namespace pdm::gui {

class UncertaintyPanel : public QWidget {
  Q_OBJECT

 public:
  explicit UncertaintyPanel(QWidget* parent = nullptr);

  // Shows the scenario's blocks: its preset, or "the scenario's own" when it matches none.
  void setScenario(const Scenario& scenario);
  [[nodiscard]] int predictionSamples() const;
  [[nodiscard]] QComboBox* presetCombo() const { return preset_; }

 signals:
  void presetChosen(pdm::UncertaintyPreset preset);
  void predictionSamplesChanged(int samples);

 private:
  QComboBox* preset_;
  QLabel* summary_;
  QSpinBox* samples_;
};

}  // namespace pdm::gui
