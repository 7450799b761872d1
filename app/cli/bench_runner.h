// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the `pdm bench` subcommands share: running many benchmark jobs on worker threads with a progress
// line, and turning the runs' anytime histories into curves (best reward against legs integrated).
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "bench_figures.h"
#include "planning/paper_benchmark.h"

namespace pdm::cli {

// Runs the jobs on `threads` workers (each planner run is single-threaded), with a progress line on
// stderr. Results come back in job order, so the tables do not depend on timing.
[[nodiscard]] std::vector<BenchmarkRun> runAll(const std::vector<BenchmarkJob>& jobs,
                                               const std::vector<std::shared_ptr<const ReplanningProblem>>& problems,
                                               const PlannerRegistry& registry, int threads);

// Best reward against legs integrated, as a step function sampled on the legs where any run improved or
// ended, averaged over runs (a run that has not found a route yet counts as 0; one that has ended keeps its
// final best).
[[nodiscard]] AnytimeCurve meanCurve(const std::string& label, const std::vector<const BenchmarkRun*>& runs);

// planner,legs,best_reward rows.
void writeAnytimeCsv(const std::vector<AnytimeCurve>& curves, std::ostream& out);

// The worker count for --threads (0: all cores).
[[nodiscard]] int benchThreads(int requested);

}  // namespace pdm::cli
