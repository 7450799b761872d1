// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// "The pack you fly" on the Battery tab: the pack's cycle, its capacity fraction and resistance factor, set
// into the mission's battery_health by Apply as one undo step (As built removes it), and a line saying what
// the mission flies now. Filling the fields from a forecast or a fit is asked of the page (fillRequested).
// GUI thread only; borrows the document.
#include <QGroupBox>
#include <QString>
#include <optional>

#include "document.h"

class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace pdm::station {

class PackHealthPanel : public QGroupBox {
  Q_OBJECT

 public:
  enum class Source { Forecast, Fit };

  explicit PackHealthPanel(Document* doc, QWidget* parent = nullptr);

  [[nodiscard]] int packCycle() const;
  void setPackCycle(int cycle);
  [[nodiscard]] double capacityFraction() const;
  [[nodiscard]] double resistanceFactor() const;
  void setCapacityFraction(double f);
  void setFields(double capacity_fraction, double resistance_factor);

 public slots:
  bool apply();  // one undo step: battery_health as the fields say
  bool clear();  // one undo step: no battery_health

 signals:
  void fillRequested(pdm::station::PackHealthPanel::Source source);
  void message(const QString& text);

 private:
  bool push(const std::optional<BatteryHealth>& health, const QString& what);
  void refresh();

  Document* doc_;
  QSpinBox* pack_cycle_;
  QDoubleSpinBox* capacity_;
  QDoubleSpinBox* resistance_;
  QLabel* label_;
};

}  // namespace pdm::station
