// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/mission_outcome.h"

namespace pdm {

std::optional<MissionOutcome> parseMissionOutcome(std::string_view name) {
  if (name == "home") return MissionOutcome::home();
  if (name == "rally") return MissionOutcome::rally();
  // Every FailureReason from None ("none": a flight that ended neither landed nor failed) to the last.
  for (int i = 0; i <= static_cast<int>(FailureReason::Budget); ++i) {
    const auto reason = static_cast<FailureReason>(i);
    if (name == failureReasonName(reason)) return MissionOutcome::failed(reason);
  }
  return std::nullopt;
}

}  // namespace pdm
