// SPDX-License-Identifier: GPL-3.0-or-later
#include "campaign_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>

#include "flight_arguments.h"
#include "io/atomic_file_write.h"
#include "loop/campaign.h"
#include "parallel/worker_pool.h"
#include "scenario_argument.h"

namespace pdm::cli {
namespace {

struct CampaignArgs {
  std::string scenario;
  std::optional<int> runs;
  FlightArgs flight;
  bool open_loop = false;
  std::string shard;
  std::optional<int> threads;
  std::string out;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

// "I/N" with 0 <= I < N; nullopt otherwise.
std::optional<std::pair<int, int>> parseShard(const std::string& text) {
  static const std::regex kShard(R"(^([0-9]{1,9})/([0-9]{1,9})$)");
  std::smatch m;
  if (!std::regex_match(text, m, kShard)) return std::nullopt;
  const int i = std::stoi(m[1].str()), n = std::stoi(m[2].str());
  if (n < 1 || i >= n) return std::nullopt;
  return std::make_pair(i, n);
}

int writeCampaign(const std::string& runs_csv, const std::string& out, const char* command) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "pdm " << command << ": --out: cannot create " << out << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"runs.csv", runs_csv},
                                   {"summary.json", campaignSummaryJson(runs_csv)}}) {
    if (auto failure = writeFileAtomically(text, std::filesystem::path(out) / name)) {
      std::cerr << "pdm " << command << ": --out: " << failure->message << "\n";
      return kExitBadInput;
    }
  }
  return kExitOk;
}

int runCampaign(const CampaignArgs& a) {
  if (a.scenario.empty()) {
    std::cerr << "pdm campaign: SCENARIO is required\n";
    return kExitBadInput;
  }
  if (!a.runs || *a.runs < 1) {
    std::cerr << "pdm campaign: --runs: required, an integer >= 1\n";
    return kExitBadInput;
  }
  if (a.out.empty()) {
    std::cerr << "pdm campaign: --out: required\n";
    return kExitBadInput;
  }
  CampaignOptions o;
  o.runs = *a.runs;
  if (!a.shard.empty()) {
    const auto shard = parseShard(a.shard);
    if (!shard) {
      std::cerr << "pdm campaign: --shard: expected I/N with N >= 1 and 0 <= I < N (found '" << a.shard
                << "')\n";
      return kExitBadInput;
    }
    o.shard_index = shard->first;
    o.shard_count = shard->second;
  }
  if (a.threads && *a.threads < 1) {
    std::cerr << "pdm campaign: --threads: must be >= 1\n";
    return kExitBadInput;
  }
  o.threads = a.threads.value_or(WorkerPool::hardwareThreads());
  const auto scenario = loadScenarioOrReport(a.scenario, "campaign");
  if (!scenario) return kExitBadInput;
  const auto setup = flightSetupOrReport(a.flight, *scenario, "campaign");
  if (!setup) return kExitBadInput;
  if (setup->options.latency_wall) {
    std::cerr
        << "pdm campaign: --param latency=wall: a campaign must be reproducible (shards merge exactly)\n";
    return kExitBadInput;
  }
  o.seed = setup->seed;
  o.flight = setup->options;
  o.flight.open_loop = a.open_loop;
  const bool tty = ::isatty(STDERR_FILENO);
  const auto runs = flyCampaign(*scenario, o, WorkControl([tty](long done, long total, std::string_view) {
    if (tty) std::fprintf(stderr, "\r  %ld of %ld flights   ", done, total);
  }));
  if (tty) std::fprintf(stderr, "\n");
  return writeCampaign(runsCsvText(runs), a.out, "campaign");
}

int runMerge(const MergeArgs& a) {
  if (a.dirs.empty() || a.out.empty()) {
    std::cerr << "pdm campaign merge: DIR... and --out DIR are required\n";
    return kExitBadInput;
  }
  std::vector<CampaignRun> all;
  std::set<std::uint64_t> seeds;
  for (const std::string& dir : a.dirs) {
    const auto path = std::filesystem::path(dir) / "runs.csv";
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << "pdm campaign merge: " << path.string() << ": cannot read\n";
      return kExitBadInput;
    }
    std::ostringstream text;
    text << in.rdbuf();
    std::vector<CampaignRun> runs;
    try {
      runs = parseRunsCsv(text.str());
    } catch (const std::invalid_argument& e) {
      std::cerr << "pdm campaign merge: " << path.string() << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    for (CampaignRun& r : runs) {
      if (!seeds.insert(r.seed).second) {
        std::cerr << "pdm campaign merge: " << path.string() << ": seed " << r.seed
                  << " appears in more than one shard\n";
        return kExitBadInput;
      }
      all.push_back(std::move(r));
    }
  }
  return writeCampaign(runsCsvText(std::move(all)), a.out, "campaign merge");
}

}  // namespace

void addCampaignCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<CampaignArgs>();
  auto merge_args = std::make_shared<MergeArgs>();
  auto* sub = app.add_subcommand("campaign",
                                 "Fly N rehearsed missions over truth seeds S + k and summarise them in "
                                 "DIR/runs.csv and DIR/summary.json; "
                                 "--shard I/N flies the k with k mod N = I; 'campaign merge' joins shards. "
                                 "Exit 0 once written, 2 on bad "
                                 "input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON)");
  sub->add_option("--runs", args->runs, "N, the flights");
  sub->add_option("--seed", args->flight.seed,
                  "S: flight k flies truth seed S + k (default simulation.seed)");
  sub->add_option("--planner", args->flight.planner, "DM's planner (default beam)");
  sub->add_option("--risk", args->flight.risk, "DM's allowed risk (default uncertainty.risk)");
  sub->add_option("--param", args->flight.params,
                  "NAME=VALUE: a planner parameter, or samples=K, band_samples=N, max_calls=N, "
                  "risk_aware=false (plan on the belief's mean alone)");
  sub->add_flag(
      "--open-loop", args->open_loop,
      "the paper's setting: the fault known exactly at its onset, one replanning, no deviation trigger");
  sub->add_option("--shard", args->shard, "I/N: fly only the flights k with k mod N = I");
  sub->add_option("--threads", args->threads, "flights in parallel (results do not depend on it)");
  sub->add_option("--out", args->out, "output directory");
  auto* merge = sub->add_subcommand("merge", "Join the runs.csv of shard directories into one campaign.");
  merge->add_option("DIR", merge_args->dirs, "shard output directories")->required();
  merge->add_option("--out", merge_args->out, "output directory")->required();
  merge->callback(
      [&ctx, merge_args] { runGuarded(ctx, "campaign merge", [&] { return runMerge(*merge_args); }); });
  sub->callback([&ctx, args, merge] {
    if (merge->parsed()) return;
    runGuarded(ctx, "campaign", [&] { return runCampaign(*args); });
  });
}

}  // namespace pdm::cli
