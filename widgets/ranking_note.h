// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Why a ranked candidate stands where it does, in one line for the candidate list's tool tips: against the
// row above it (and #1 against #2), by the rules of planning/route_score.h: the higher reward; on equal
// reward fewer failed planning samples, then the larger margin; the paper's planners (`bt`, `pf`) keep the
// first route found among equal rewards for #1. Pure functions; any thread.
#include <QString>
#include <vector>

#include "planning/plan_result.h"

namespace pdm::gui {

// The note of ranked[index] (row index + 1 of the list). `planner` names the planner in the first-found note.
[[nodiscard]] QString rankingNote(const std::vector<Candidate>& ranked, std::size_t index, TieRule rule,
                                  const QString& planner);

// Two margins as text with as many decimals (2 to 6) as it takes to tell them apart: "0.12", "0.3107".
[[nodiscard]] std::pair<QString, QString> distinctMargins(double a, double b);

}  // namespace pdm::gui
