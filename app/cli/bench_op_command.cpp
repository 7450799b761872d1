// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_op_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bench_figures.h"
#include "bench_op_references.h"
#include "bench_op_report.h"
#include "bench_runner.h"
#include "io/op_instance.h"

namespace pdm::cli {
namespace {

struct OpArgs {
  std::string dir;
  std::vector<std::string> references;
  std::string budgets = "1,5,30";
  std::string planners;  // comma-separated; empty: every planner of the registry
  std::string out = "bench-out";
  int threads = 0;  // of each planner run (0: every core)
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::optional<std::vector<double>> parseBudgets(const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : splitList(text)) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (used != item.size() || !(v > 0.0)) return std::nullopt;
    out.push_back(v);
  }
  if (out.empty()) return std::nullopt;
  std::sort(out.begin(), out.end());
  return out;
}

// Reads every table and every instance it names; false (after saying why on stderr) on bad input.
bool loadInstances(const OpArgs& a, std::vector<OpBenchInstance>& out) {
  std::vector<std::filesystem::path> tables;
  for (const std::string& r : a.references) tables.emplace_back(r);
  if (tables.empty()) tables = findOpReferenceTables(a.dir);
  if (tables.empty()) {
    std::cerr << "pdm bench op: " << a.dir
              << ": no references.csv or ea4op_scores.csv there or in its subfolders (give --references)\n";
    return false;
  }
  for (const auto& table : tables) {
    const OpReferenceTable t = readOpReferences(table);
    if (!t.ok()) {
      std::cerr << "pdm bench op: " << t.error << "\n";
      return false;
    }
    for (const OpReference& ref : t.rows) {
      OpReadResult read = readOpInstanceFile(ref.file);
      if (!read.ok()) {
        for (const LoadIssue& issue : read.issues)
          std::cerr << "pdm bench op: " << ref.file.string() << ": " << issue.toString() << "\n";
        std::cerr << "pdm bench op: (instance " << ref.instance << " of " << table.string() << ")\n";
        return false;
      }
      if (std::abs(read.instance->budget - ref.budget) > 1e-9 * std::max(1.0, ref.budget)) {
        std::cerr << "pdm bench op: " << table.string() << ": " << ref.instance << ": the table's budget "
                  << ref.budget << " is not the file's " << read.instance->budget << " (" << ref.file.string()
                  << ")\n";
        return false;
      }
      out.push_back({ref, std::move(*read.instance), nullptr});
      out.back().problem = buildReplanningProblem(opInstanceScenario(out.back().instance));
    }
  }
  return true;
}

int run(const OpArgs& a) {
  const auto budgets = parseBudgets(a.budgets);
  if (!budgets) {
    std::cerr << "pdm bench op: --budgets must be positive seconds, comma-separated (e.g. 1,5,30)\n";
    return kExitBadInput;
  }
  const PlannerRegistry registry = makePlannerRegistry();
  std::vector<std::string> planners = splitList(a.planners);
  if (planners.empty())
    for (const PlannerInfo& p : registry.planners()) planners.push_back(p.name);
  for (const std::string& p : planners)
    if (!registry.find(p)) {
      std::cerr << "pdm bench op: --planners: unknown planner \"" << p << "\"\n";
      return kExitBadInput;
    }
  std::vector<OpBenchInstance> instances;
  if (!loadInstances(a, instances)) return kExitBadInput;
  auto tables = openBenchTables(a.out, "op_tables");
  if (!tables) return kExitBadInput;

  std::vector<std::shared_ptr<const ReplanningProblem>> problems;
  for (const OpBenchInstance& inst : instances) problems.push_back(inst.problem);
  std::vector<BenchmarkJob> jobs;
  const std::string threads = std::to_string(a.threads);
  auto hasThreads = [&](const std::string& p) {
    const auto& specs = registry.find(p)->params;
    return std::any_of(specs.begin(), specs.end(), [](const ParamSpec& s) { return s.name == "threads"; });
  };
  for (int i = 0; i < static_cast<int>(instances.size()); ++i)
    for (const std::string& p : planners) {
      BenchmarkJob job{i, p, 10, 1, budgets->back(), {}};
      if (a.threads > 0 && hasThreads(p)) job.params.emplace_back("threads", threads);
      jobs.push_back(std::move(job));
    }
  std::fprintf(stderr, "pdm bench op: %zu instances x %zu planners, %g s each at most, one at a time\n",
               instances.size(), planners.size(), budgets->back());
  const std::vector<BenchmarkRun> runs = runAll(jobs, problems, registry, 1);

  OpBenchReport report(instances, planners, *budgets, runs);
  auto& [md, csv] = *tables;
  std::ostringstream text;
  report.writeMarkdown(text);
  md << text.str();
  std::cout << text.str();
  report.writeCsv(csv);
  std::ofstream routes(a.out + "/op_routes.csv");
  report.writeRoutes(routes);
  std::string error;
  if (figuresAvailable() && !report.drawFigures(a.out, &error)) {
    std::cerr << "pdm bench op: " << error << "\n";
    return kExitFailed;
  }
  std::cerr << "pdm bench op: wrote " << a.out << "/op_tables.{md,csv}, op_routes.csv"
            << (figuresAvailable() ? ", op_fraction.png, op_time_to_99.png"
                                   : " (no figures: built without the GUI libraries)")
            << "\n";
  return report.routesFailed() > 0 ? kExitFailed : kExitOk;
}

}  // namespace

void addBenchOpCommand(CLI::App& bench, CommandContext& ctx) {
  auto args = std::make_shared<OpArgs>();
  auto* sub = bench.add_subcommand(
      "op",
      "The planners against the orienteering literature: every planner on every instance of DIR's "
      "references tables (classic references.csv, OPLib ea4op_scores.csv; docs/benchmarks.md), the best "
      "score after each of --budgets seconds as a fraction of the reference, exact's proofs, every route "
      "re-checked on the instance's own distances; tables and PNGs. Exit 1 when a route fails its check");
  sub->add_option("DIR", args->dir, "folder of the instances and their references tables")->required();
  sub->add_option("--references", args->references,
                  "a references table (repeatable; default: DIR's and its subfolders' references.csv and "
                  "ea4op_scores.csv)");
  sub->add_option("--budgets", args->budgets, "seconds, comma-separated; each planner runs for the longest")
      ->capture_default_str();
  sub->add_option("--planners", args->planners, "comma-separated (default: every planner)");
  sub->add_option("--threads", args->threads, "threads of each planner run (default: all cores)");
  sub->add_option("--out", args->out, "directory for the tables and figures")->capture_default_str();
  sub->callback([&ctx, args] { runGuarded(ctx, "bench", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
