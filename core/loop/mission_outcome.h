// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How a rehearsed flight ended (docs/mission_loop.md): home, safely at a rally point (no home reward), or a
// failure with its reason. Written out only at the boundaries (`fly --json`, runs.csv, the public API's
// FlyReport::outcome) as "home", "rally" or the failure's name, and read back from runs.csv. Plain value.
#include <optional>
#include <string_view>

#include "sim/failure_reason.h"

namespace pdm {

struct MissionOutcome {
  enum class Kind { Home, Rally, Failed };
  Kind kind = Kind::Home;
  FailureReason failure = FailureReason::None;  // Kind::Failed: why

  [[nodiscard]] static constexpr MissionOutcome home() { return {Kind::Home, FailureReason::None}; }
  [[nodiscard]] static constexpr MissionOutcome rally() { return {Kind::Rally, FailureReason::None}; }
  [[nodiscard]] static constexpr MissionOutcome failed(FailureReason r) { return {Kind::Failed, r}; }
  [[nodiscard]] constexpr bool landed() const { return kind != Kind::Failed; }  // safe, either way
  bool operator==(const MissionOutcome&) const = default;
};

// "home", "rally" or failureReasonName(failure) (docs/formats.md#flights-and-campaigns).
[[nodiscard]] constexpr std::string_view missionOutcomeName(const MissionOutcome& o) {
  switch (o.kind) {
    case MissionOutcome::Kind::Home:
      return "home";
    case MissionOutcome::Kind::Rally:
      return "rally";
    case MissionOutcome::Kind::Failed:
      return failureReasonName(o.failure);
  }
  return "home";
}

// The outcome of a name missionOutcomeName writes; nullopt for any other text.
[[nodiscard]] std::optional<MissionOutcome> parseMissionOutcome(std::string_view name);

}  // namespace pdm
