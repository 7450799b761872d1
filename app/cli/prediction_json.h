// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The JSON of a prediction under uncertainty (docs/formats.md#prediction-under-uncertainty-the-command-line,
// `predict --json`) and the CSV of its banded curves (`predict --csv`). The object is
// core/io/prediction_json.h's, the one the public API writes.
#include <nlohmann/json.hpp>
#include <ostream>

#include "uncertainty/banded_curves.h"
#include "uncertainty/prediction_summary.h"

namespace pdm::cli {

[[nodiscard]] nlohmann::ordered_json predictionJson(const PredictionSummary& p);
void writeBandedCurvesCsv(const BandedCurves& curves, std::ostream& out);

}  // namespace pdm::cli
