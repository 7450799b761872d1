// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The leg-by-leg energy table of one route (the selected candidate): per leg the waypoint left and the
// target, duration, energy the pack gave up (Wh), state of charge and hottest motor housing at arrival,
// and the leg's margin min(h_e, h_h); a line above it names the route and sums it up. A leg that fails is
// red and says why. Shows copies; GUI thread only.
#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

#include "mission/leg_table.h"

class QLabel;
class QTableWidget;

namespace pdm::gui {

class LegTable : public QWidget {
  Q_OBJECT

 public:
  enum Column { kFrom, kTo, kDuration, kEnergy, kSoc, kMotorTemp, kMargin, kColumns };

  explicit LegTable(QWidget* parent = nullptr);

  // `route_label` names the route ("#1 · 4 → 8 → 1"), `color` is its colour on the map and in the curves.
  void setLegs(const QString& route_label, const QColor& color, const std::vector<LegRow>& legs);
  // No legs to show; `why` (default: no route is selected) is the line above the empty table.
  void clear(const QString& why = {});
  [[nodiscard]] int rowCount() const;
  [[nodiscard]] QString summary() const;
  [[nodiscard]] QTableWidget* table() const { return table_; }

 private:
  QLabel* summary_;
  QTableWidget* table_;
  QString summary_text_;
};

}  // namespace pdm::gui
