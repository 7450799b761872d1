// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The cost figures of `pdm bench latency` below its replanning table: what a Monte-Carlo sample costs with
// gusts and process noise against a calm one (on paper-10's preset route 4, 8, 9, 7, home), and what one leg
// and one uncached replanning call cost, each with today's numerics and with those of the new path's
// planning samples (the step up to 20 s, RODAS3) in the same run. CPU time per repetition, repeated until
// half a second of CPU has passed.
#include <ctime>
#include <ostream>
#include <string>
#include <vector>

#include "mission/scenario.h"

namespace pdm::cli {

// Wall and CPU (the whole process: every thread) seconds since construction.
class CpuWallClock {
 public:
  CpuWallClock();
  [[nodiscard]] double wallSeconds() const;
  [[nodiscard]] double cpuSeconds() const;

 private:
  timespec wall0_{}, cpu0_{};
};

struct SampleCostRow {
  std::string sample;  // "calm", "gusts", "process noise", "gusts and process noise"
  std::string path;    // "today" or "new"
  double us_per_sample = 0.0;
  double vs_calm = 1.0;  // against the calm sample of the same path
  int failures = 0;      // of the samples
  int samples = 0;
  double soc_end_mean = 0.0;
  double max_motor_temp_mean_c = 0.0;
};

struct LegCostRow {
  std::string what;
  std::string path;
  double us = 0.0;
  double steps = 0.0;  // integrator steps per repetition
};

// `preset`: scenarios/paper-10wp-uncertain.json.
[[nodiscard]] std::vector<SampleCostRow> measureSampleCosts(const Scenario& preset);
[[nodiscard]] std::vector<LegCostRow> measureLegCosts(const Scenario& preset);

void writeSampleCosts(const std::vector<SampleCostRow>& rows, std::ostream& md);
void writeLegCosts(const std::vector<LegCostRow>& rows, std::ostream& md);
void writeCostsCsv(const std::vector<SampleCostRow>& samples, const std::vector<LegCostRow>& legs,
                   std::ostream& csv);

}  // namespace pdm::cli
