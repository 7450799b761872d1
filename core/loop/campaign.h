// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A campaign (docs/mission_loop.md#campaigns, docs/formats.md#flights-and-campaigns): N rehearsed flights over truth seeds
// S + k, k = 0..N-1, of which shard I of M flies exactly the k with k mod M = I; and its summary, a pure
// function of the runs (computed from runs.csv's text, so a merge of shards gives the very same bytes).
// Flights run in parallel on the core's worker pool, one thread each, every flight writing only its own
// slot: the result does not depend on the thread count.
#include <cstdint>
#include <string>
#include <vector>

#include "loop/campaign_run.h"
#include "loop/flight_runner.h"
#include "mission/scenario.h"
#include "parallel/work_control.h"

namespace pdm {

struct CampaignOptions {
  int runs = 1;
  std::uint64_t seed = 1;
  int shard_index = 0;
  int shard_count = 1;
  int threads = 1;
  FlightOptions flight;
  [[nodiscard]] bool valid() const {
    return runs >= 1 && threads >= 1 && shard_count >= 1 && shard_index >= 0 && shard_index < shard_count;
  }
};

// Throws std::invalid_argument for invalid options; `control` hears report(done, total) after each flight
// (serialised); once it is stopped no further flight starts and only the flights flown are returned.
[[nodiscard]] std::vector<CampaignRun> flyCampaign(const Scenario& scenario, const CampaignOptions& options,
                                                   const WorkControl& control = {});

// summary.json's text (2-space indented, ending in a newline) of the runs in `runs_csv`.
[[nodiscard]] std::string campaignSummaryJson(const std::string& runs_csv);

}  // namespace pdm
