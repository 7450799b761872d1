// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The event log of a flight as JSON Lines (docs/formats.md#flights-and-campaigns, `pdm fly --log`, the public
// API's FlyReport::log): one JSON object per typed event (loop/flight_event.h), in the order recorded, each
// with a `type` and `t_s`. Only mission-time values go in (never a wall-clock value), and numbers are written
// in their shortest round-trip form, so the same seed gives the same log byte for byte. Pure functions.
#include <string>
#include <vector>

#include "loop/flight_event.h"

namespace pdm {

// One line of the log, without its newline.
[[nodiscard]] std::string flightLogLine(const FlightEvent& event);
[[nodiscard]] std::vector<std::string> flightLogLines(const std::vector<FlightEvent>& events);
// The file's text: every line followed by a newline.
[[nodiscard]] std::string flightLogText(const std::vector<FlightEvent>& events);

}  // namespace pdm
