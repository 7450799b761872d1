// SPDX-License-Identifier: GPL-3.0-or-later
#include "replay_slider.h"

#include <QMouseEvent>
#include <QStyle>
#include <QStyleOptionSlider>

namespace pdm::gui {

ReplaySlider::ReplaySlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
  setFocusPolicy(Qt::StrongFocus);  // the arrow keys step the replay
}

int ReplaySlider::grooveSpanPx() const {
  QStyleOptionSlider opt;
  initStyleOption(&opt);
  const QRect groove = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
  const QRect handle = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
  return groove.width() - handle.width();
}

int ReplaySlider::valueAt(int x_px) const {
  QStyleOptionSlider opt;
  initStyleOption(&opt);
  const QRect groove = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
  const QRect handle = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
  // The handle's left edge runs from the groove's left to its right minus the handle: centre it on the click.
  return QStyle::sliderValueFromPosition(minimum(), maximum(), x_px - groove.x() - handle.width() / 2,
                                         groove.width() - handle.width(), opt.upsideDown);
}

void ReplaySlider::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    const QRect handle = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
    // Off the handle: jump there; the press below then grabs the handle, now under the pointer, for a drag.
    if (!handle.contains(event->position().toPoint())) setValue(valueAt(event->position().toPoint().x()));
  }
  QSlider::mousePressEvent(event);
}

}  // namespace pdm::gui
