// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The public report (include/pdm/fly.h) of a flight flyMission flew: the values of `fly --json` with the
// core's enums named as docs/formats.md names them, the telemetry as a table, the JSON Lines log written
// from the typed events (loop/flight_log.h). api::fly returns it and `pdm fly --json` prints it with
// api::toJson, so the flight's JSON has one writer. Pure function.
#include "loop/flight_result.h"
#include "pdm/fly.h"

namespace pdm::api {

// wall_s: the wall time the flight took (the report's only wall-clock value, never in the log).
[[nodiscard]] FlyReport flyReport(const FlightResult& result, double wall_s);

}  // namespace pdm::api
