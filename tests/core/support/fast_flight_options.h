// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The mission loop's options for tests that fly whole missions: fewer samples than the defaults so that a
// flight takes a fraction of a second, two planner threads (results do not depend on them).
#include "loop/flight_runner.h"

namespace pdm::test {

inline FlightOptions fastFlightOptions() {
  FlightOptions o;
  o.dm.samples = 20;        // the planner's samples
  o.dm.band_samples = 200;  // two samples beyond each 1 % quantile of the band
  o.dm.threads = 2;
  return o;
}

}  // namespace pdm::test
