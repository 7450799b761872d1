// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/campaign_run.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <stdexcept>

#include "io/number_text.h"
#include "pdm/error.h"

namespace pdm {
namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

template <typename T>
T parseField(const std::string& text, int line, const char* name) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw InputError("runs.csv", {{"line " + std::to_string(line),
                                   std::string("field ") + name + ": not a number ('" + text + "')"}});
  return value;
}

}  // namespace

CampaignRun campaignRun(const FlightResult& f) {
  CampaignRun r;
  r.seed = f.seed;
  r.outcome = f.outcome;
  r.reward = f.reward;
  r.duration_s = f.duration_s;
  r.detection_delay_s = f.detection_delay_s;
  r.replans = static_cast<int>(f.replans.size());
  r.false_alarms = f.false_alarms;
  return r;
}

std::string runsCsvText(std::vector<CampaignRun> runs) {
  std::sort(runs.begin(), runs.end(),
            [](const CampaignRun& a, const CampaignRun& b) { return a.seed < b.seed; });
  std::string out = std::string(kRunsCsvHeader) + "\n";
  for (const CampaignRun& r : runs) {
    out += std::to_string(r.seed) + "," + std::string(missionOutcomeName(r.outcome)) + "," +
           shortestNumber(r.reward) + "," + shortestNumber(r.duration_s) + "," +
           (r.detection_delay_s ? shortestNumber(*r.detection_delay_s) : "") + "," +
           std::to_string(r.replans) + "," + std::to_string(r.false_alarms) + "\n";
  }
  return out;
}

std::vector<CampaignRun> parseRunsCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kRunsCsvHeader)
    throw InputError("runs.csv", {{"line 1", std::string("must be '") + kRunsCsvHeader + "'"}});
  std::vector<CampaignRun> runs;
  for (int n = 2; std::getline(in, line); ++n) {
    const auto f = splitFields(line);
    if (f.size() != 7)
      throw InputError("runs.csv", {{"line " + std::to_string(n),
                                     "expected 7 fields, found " + std::to_string(f.size())}});
    CampaignRun r;
    r.seed = parseField<std::uint64_t>(f[0], n, "seed");
    if (f[1].empty()) throw InputError("runs.csv", {{"line " + std::to_string(n), "empty outcome"}});
    const auto outcome = parseMissionOutcome(f[1]);
    if (!outcome)
      throw InputError("runs.csv",
                       {{"line " + std::to_string(n), "field outcome: unknown outcome ('" + f[1] + "')"}});
    r.outcome = *outcome;
    r.reward = parseField<double>(f[2], n, "reward");
    r.duration_s = parseField<double>(f[3], n, "duration_s");
    if (!f[4].empty()) r.detection_delay_s = parseField<double>(f[4], n, "detection_delay_s");
    r.replans = parseField<int>(f[5], n, "replans");
    r.false_alarms = parseField<int>(f[6], n, "false_alarms");
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace pdm
