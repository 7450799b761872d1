// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/campaign.h"

#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/json_pretty_writer.h"
#include "parallel/worker_pool.h"
#include "pdm/error.h"
#include "uncertainty/sample_statistics.h"

namespace pdm {

std::vector<CampaignRun> flyCampaign(const Scenario& scenario, const CampaignOptions& o,
                                     const WorkControl& control) {
  if (!o.valid())
    throw ConfigurationError("campaign: runs >= 1, threads >= 1, shard 0 <= I < N", "CampaignOptions");
  std::vector<int> ks;
  for (int k = o.shard_index; k < o.runs; k += o.shard_count) ks.push_back(k);
  std::vector<CampaignRun> runs(ks.size());
  FlightOptions flight = o.flight;
  flight.dm.threads = 1;  // parallel over flights, not inside them
  flight.record_telemetry = false;
  flight.record_log = false;
  std::vector<char> flown(ks.size(), 0);  // char, not bool: each worker writes its own slot
  std::mutex done_mutex;
  long done = 0;
  WorkerPool pool(o.threads);
  pool.parallelFor(ks.size(), [&](std::size_t i) {
    if (control.stopRequested()) return;
    runs[i] = campaignRun(flyMission(scenario, o.seed + static_cast<std::uint64_t>(ks[i]), flight));
    flown[i] = 1;
    const std::lock_guard<std::mutex> lock(done_mutex);
    control.report(++done, static_cast<long>(ks.size()));
  });
  if (done == static_cast<long>(ks.size())) return runs;
  std::vector<CampaignRun> flown_runs;
  for (std::size_t i = 0; i < ks.size(); ++i)
    if (flown[i]) flown_runs.push_back(runs[i]);
  return flown_runs;
}

std::string campaignSummaryJson(const std::string& runs_csv) {
  using J = nlohmann::ordered_json;
  const std::vector<CampaignRun> runs = parseRunsCsv(runs_csv);
  const int n = static_cast<int>(runs.size());
  int home = 0, rally = 0, replans = 0, false_alarms = 0;
  std::vector<double> rewards, delays;
  for (const CampaignRun& r : runs) {
    home += r.outcome.kind == MissionOutcome::Kind::Home ? 1 : 0;
    rally += r.outcome.kind == MissionOutcome::Kind::Rally ? 1 : 0;
    replans += r.replans;
    false_alarms += r.false_alarms;
    rewards.push_back(r.reward);
    if (r.detection_delay_s) delays.push_back(*r.detection_delay_s);
  }
  J j;
  j["runs"] = n;
  j["home"] = home;
  j["rally"] = rally;  // landed safely at a rally point, counted apart from home
  j["p_home"] = n ? jsonNumber(static_cast<double>(home) / n) : J(nullptr);
  j["p_home_lower"] = n ? jsonNumber(home == 0 ? 0.0 : clopperPearsonLower(home, n)) : J(nullptr);
  if (const auto s = summarize(rewards))
    j["reward"] = {{"mean", jsonNumber(s->mean)},
                   {"p5", jsonNumber(s->p5)},
                   {"p50", jsonNumber(s->p50)},
                   {"p95", jsonNumber(s->p95)}};
  else
    j["reward"] = nullptr;
  if (const auto s = summarize(delays))
    j["detection_delay_s"] = {
        {"mean", jsonNumber(s->mean)}, {"p50", jsonNumber(s->p50)}, {"p95", jsonNumber(s->p95)}};
  else
    j["detection_delay_s"] = nullptr;
  j["replans_per_flight"] = n ? jsonNumber(static_cast<double>(replans) / n) : J(nullptr);
  j["false_alarms"] = false_alarms;
  return j.dump(2) + "\n";
}

}  // namespace pdm
