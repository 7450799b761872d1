// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Figures of `pdm bench`, drawn offscreen with the station's plot widget (widgets/time_series_plot.h):
// Figures 4 and 5 of the paper (reward and simulator calls against scenario size, BT dashed, PF mean with
// standard-deviation bars) and anytime curves (best reward against legs integrated). Available only when
// the GUI libraries are built (PDM_HAVE_FIGURES); otherwise the functions report that and do nothing.
#include <string>
#include <vector>

#include "paper_benchmark.h"

namespace pdm::cli {

struct AnytimeCurve {
  std::string label;
  std::vector<double> legs;
  std::vector<double> best_reward;
};

// Reward against out-of-sample P(failure) of the risk-aware optima at each risk level, with the
// deterministic optimum as a separate point (risk_frontier.png of `pdm bench risk`).
struct FrontierCurve {
  std::string label;
  std::vector<double> risk, p_failure, reward;
  double deterministic_p_failure = -1.0;  // < 0: none
  double deterministic_reward = 0.0;
};

bool figuresAvailable();
// Writes figure4_reward.png and figure5_calls.png into `dir`.
bool drawPaperFigures(const PaperBenchmark& bench, const std::string& dir, std::string* error);
// `x_label`: what the curves' x values are (AnytimeCurve::legs holds them).
bool drawAnytimeFigure(const std::vector<AnytimeCurve>& curves, const std::string& title, const std::string& path,
                       std::string* error, const std::string& x_label = "legs integrated");
// Any x-y curves (AnytimeCurve's legs as x, best_reward as y) with the axis labels given.
bool drawCurveFigure(const std::vector<AnytimeCurve>& curves, const std::string& title, const std::string& x_label,
                     const std::string& y_label, const std::string& path, std::string* error);
bool drawFrontierFigure(const std::vector<FrontierCurve>& curves, const std::string& path, std::string* error);

}  // namespace pdm::cli
