// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where the labels of a plot's vertical time markers go (the waypoint arrivals of several routes, the fault,
// a failure): along the top of the plotting area, each label beside its own line (right of it, else left)
// in the first of a few rows down from the top where it covers no other label and crosses no marker line
// (label_placer.h does the bookkeeping). Markers are taken in time order. Screen pixels; a pure function.
#include <QRectF>
#include <QSizeF>
#include <QVector>

namespace pdm::gui {

inline constexpr int kMarkerLabelRows = 4;

// `line_x_px` the markers' lines, `label_sizes` their labels (an empty size: no label; its line still stays
// clear). Returns one box per marker, empty for those without a label.
[[nodiscard]] QVector<QRectF> layOutMarkerLabels(const QRectF& plot_area, const QVector<double>& line_x_px,
                                                 const QVector<QSizeF>& label_sizes);

}  // namespace pdm::gui
