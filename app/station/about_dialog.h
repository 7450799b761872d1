// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The About box: what PDM Station is, its version and licence, and the versions of Qt, QCustomPlot,
// SUNDIALS and Eigen it was built with. GUI thread only.
#include <QDialog>

namespace pdm::station {

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);
  [[nodiscard]] static QString versionsText();
};

}  // namespace pdm::station
