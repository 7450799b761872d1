// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Why DM replanned (docs/mission_loop.md#dm-decisions): DX diagnosed a fault, or the observed telemetry left
// the stored route's predicted band. Named only where it is written out (the flight log, `fly --json`, the
// public API's ReplanRecord::reason). Pure functions.
#include <string_view>

namespace pdm {

enum class ReplanReason { FaultDetected, Deviation };

// "fault_detected" | "deviation" (docs/formats.md#flights-and-campaigns).
[[nodiscard]] constexpr std::string_view replanReasonName(ReplanReason r) {
  switch (r) {
    case ReplanReason::FaultDetected:
      return "fault_detected";
    case ReplanReason::Deviation:
      return "deviation";
  }
  return "fault_detected";
}

}  // namespace pdm
