// SPDX-License-Identifier: GPL-3.0-or-later
#include "generate_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "io/scenario_io.h"
#include "io/scenario_generator.h"

namespace pdm::cli {
namespace {

struct GenerateArgs {
  long waypoints = 0;
  std::string seed;
  std::string output;
  bool healthy = false;
  std::optional<double> extent_m;
};

constexpr double kMaxExtent_m = 100000.0;

int run(const GenerateArgs& a) {
  GeneratorOptions options;
  if (a.waypoints < GeneratorOptions::kMinWaypoints || a.waypoints > GeneratorOptions::kMaxWaypoints) {
    std::cerr << "pdm generate: --waypoints: must be in [" << GeneratorOptions::kMinWaypoints << ", "
              << GeneratorOptions::kMaxWaypoints << "], got " << a.waypoints << "\n";
    return kExitBadInput;
  }
  options.waypoints = static_cast<int>(a.waypoints);
  // Parsed by hand: CLI11 would wrap a negative number silently into an unsigned seed.
  if (a.seed.empty() || a.seed.find_first_not_of("0123456789") != std::string::npos || a.seed.size() > 19) {
    std::cerr << "pdm generate: --seed: must be a non-negative integer below 10^19, got '" << a.seed << "'\n";
    return kExitBadInput;
  }
  options.seed = std::stoull(a.seed);
  if (a.extent_m) {
    if (!(*a.extent_m > 0.0 && *a.extent_m <= kMaxExtent_m)) {
      std::cerr << "pdm generate: --extent: must be in (0, " << kMaxExtent_m << "] metres, got " << *a.extent_m
                << "\n";
      return kExitBadInput;
    }
    options.half_extent_m = *a.extent_m;
  }
  options.healthy = a.healthy;
  const Scenario scenario = generateScenario(options);
  try {
    saveScenarioFile(scenario, a.output);
  } catch (const FileError& e) {
    std::cerr << "pdm generate: -o: cannot write " << a.output << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << a.output << ": " << scenario.name << "\n";
  return kExitOk;
}

}  // namespace

void addGenerateCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<GenerateArgs>();
  auto* sub = app.add_subcommand(
      "generate",
      "Write a seeded random scenario: N waypoints around home (x, y within 6 km, z 300-900 m, 25-45 m/s, "
      "bank 10-30 deg, rewards 30-100), the edge540, the initial route 1..N,1 and motor 2 failing half-way "
      "along the leg 2 -> 3 (--healthy: no fault, the mission is planned before take-off). The same "
      "arguments always give the same file. Exit 0 written, 2 bad input.");
  sub->add_option("--waypoints", args->waypoints, "N, the number of waypoints including home, in [2, 200]")
      ->required();
  sub->add_option("--seed", args->seed, "S, a non-negative integer")->required();
  sub->add_option("-o,--output", args->output, "the scenario file to write")->required();
  sub->add_flag("--healthy", args->healthy, "no motor fault: plan the whole mission before take-off");
  sub->add_option("--extent", args->extent_m,
                  "M, half the side of the square around home the waypoints are drawn in (metres, default 6000)");
  sub->callback([&ctx, args] { runGuarded(ctx, "generate", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
