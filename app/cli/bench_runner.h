// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the `pdm bench` subcommands share: running many benchmark jobs on worker threads with a progress
// line, turning the runs' anytime histories into curves (best reward against legs integrated), and opening
// the table files in the output directory.
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench_figures.h"
#include "paper_benchmark.h"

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

// A figure for a table cell, printf-formatted (default: 3 significant digits).
[[nodiscard]] std::string tableNumber(double v, const char* format = "%.3g");

// The median of the values (the mean of the middle two for an even count); 0 for none.
[[nodiscard]] double median(std::vector<double> v);

// A subcommand's tables, <out>/<stem>.md and <out>/<stem>.csv.
struct BenchTableFiles {
  std::ofstream md;
  std::ofstream csv;
};
// Creates the --out directory and opens both files before any table is written, so an unwritable --out
// fails early; nullopt after printing "pdm bench: cannot write into OUT" on stderr.
[[nodiscard]] std::optional<BenchTableFiles> openBenchTables(const std::string& out, const std::string& stem);

// The worker count for --threads (0: all cores).
[[nodiscard]] int benchThreads(int requested);

}  // namespace pdm::cli
