// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A horizontal time slider for a replay: a click anywhere on the groove moves the handle there at once (and
// a drag goes on from there), instead of the platform's page step toward the click; the arrow keys step
// singleStep(), Page Up / Down pageStep(). The owner sets the range in its own time units. GUI thread only.
#include <QSlider>

namespace pdm::gui {

class ReplaySlider : public QSlider {
  Q_OBJECT

 public:
  explicit ReplaySlider(QWidget* parent = nullptr);

  // The value under the widget x coordinate `x_px` (the handle's centre there).
  [[nodiscard]] int valueAt(int x_px) const;
  // The groove's length in pixels that the range is spread over.
  [[nodiscard]] int grooveSpanPx() const;

 protected:
  void mousePressEvent(QMouseEvent* event) override;
};

}  // namespace pdm::gui
