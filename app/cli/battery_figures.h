// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Figures of `pdm battery aging --png` and `pdm bench battery`, drawn offscreen with the station's plot
// widget like the other `pdm bench` figures: measured discharges (points) against predicted ones (lines), and
// a capacity history with the aging forecast's 5-95 % band, its median and the end-of-life threshold.
// Available only when the GUI libraries are built (PDM_HAVE_FIGURES); otherwise they report that.
#include <string>
#include <vector>

#include "identification/aging_forecast.h"
#include "identification/capacity_history.h"

namespace pdm::cli {

struct DischargeCurve {
  std::string label;
  std::vector<double> t_s, voltage_v;
  bool measured = false;  // points; else a line
  bool dashed = false;    // a line dashed (a second model beside the first)
  int colour = -1;        // >= 0: this colour; else a measured curve starts the next, a line follows it
};

bool drawDischargeFigure(const std::vector<DischargeCurve>& curves, const std::string& title,
                         const std::string& path, std::string* error);
// The whole history (training rows and the rest), the forecast from its last training cycle.
bool drawAgingFigure(const CapacityHistory& history, const AgingForecast& forecast, const std::string& title,
                     const std::string& path, std::string* error);

}  // namespace pdm::cli
