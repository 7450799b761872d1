// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One line of a campaign's runs.csv (docs/formats.md#flights-and-campaigns) and the file's text both ways: the header
// `seed,outcome,reward,duration_s,detection_delay_s,replans,false_alarms`, lines sorted by seed, numbers in
// their shortest round-trip form, a null as an empty field, every line ending in a newline. Reading the
// text back gives the same values, so shards merge exactly. Pure functions.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "loop/flight_result.h"

namespace pdm {

struct CampaignRun {
  std::uint64_t seed = 0;
  MissionOutcome outcome;
  double reward = 0.0;
  double duration_s = 0.0;
  std::optional<double> detection_delay_s;
  int replans = 0;
  int false_alarms = 0;
  bool operator==(const CampaignRun&) const = default;
};

inline constexpr const char* kRunsCsvHeader =
    "seed,outcome,reward,duration_s,detection_delay_s,replans,false_alarms";

[[nodiscard]] CampaignRun campaignRun(const FlightResult& f);
// The runs sorted by seed, as the file's text.
[[nodiscard]] std::string runsCsvText(std::vector<CampaignRun> runs);
// Throws pdm::InputError (a std::invalid_argument) naming the line and the field for a text that is not
// such a file (an outcome other than "home", "rally" or a failure reason's name included).
[[nodiscard]] std::vector<CampaignRun> parseRunsCsv(const std::string& text);

}  // namespace pdm
