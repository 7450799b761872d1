// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How a battery fit and an aging forecast are drawn, shared by the station's Battery tab and the figures
// of `pdm battery aging --png` / `pdm bench battery`: measured discharges as points under the fitted lines
// (and the residuals in mV), and a capacity history (training rows dark, later rows grey) under the
// forecast's median with its 5-95 % band, the end-of-life line and the median's end-of-life cycle.
// Free functions over a plot the caller owns; GUI thread only.
#include <QColor>

#include "identification/aging_forecast.h"
#include "identification/capacity_history.h"
#include "identification/cell_fit.h"

namespace pdm::gui {

class TimeSeriesPlot;

// A colour per file, the same for a file's points and its fitted line. `lead_s[i]`, when given, shifts file
// i to the time since its load began.
void plotFitCurves(TimeSeriesPlot& voltage, TimeSeriesPlot* residuals, const CellFitResult& fit,
                   const std::vector<double>& lead_s = {});
// The band and median run to the data's last cycle, or 20 cycles past the median's end of life.
void plotFadeForecast(TimeSeriesPlot& plot, const CapacityHistory& history, const AgingForecast& forecast);

// The colours of the battery plots, one per curve index.
[[nodiscard]] QColor batteryPlotColor(int index);

}  // namespace pdm::gui
