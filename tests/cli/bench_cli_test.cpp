// SPDX-License-Identifier: GPL-3.0-or-later
// `pdm bench paper`, `large`, `preflight`, `loop` and `latency` end to end, on small settings: the files they
// promise, the paper's figures beside ours, and exit 2 on bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>

#include "cli_temp_dir.h"
#include "run_pdm.h"

namespace pdm {
namespace {

using test::CliTempDir;
using test::readWholeFile;
using test::runPdm;

TEST(BenchCli, PaperWritesTablesBesideThePapersFiguresAndTheAnytimeCurves) {
  CliTempDir dir("bench_paper");
  const auto r = runPdm("bench paper --runs 2 --threads 2 --out " + dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readWholeFile(dir / "out/paper_tables.md");
  for (const char* paper_figure : {"236", "298", "383", "413", "10117", "230.2", "1012.6"})
    EXPECT_NE(md.find(paper_figure), std::string::npos) << paper_figure << " missing from\n" << md;
  EXPECT_NE(readWholeFile(dir / "out/paper_tables.csv").find(','), std::string::npos);
  const std::string anytime = readWholeFile(dir / "out/anytime_paper-10wp.csv");
  EXPECT_EQ(anytime.rfind("planner,legs,best_reward\n", 0), 0u);
  EXPECT_NE(anytime.find("PF K=30"), std::string::npos);
  EXPECT_NE(anytime.find("exact,"), std::string::npos);
#ifdef PDM_HAVE_FIGURES
  for (const char* png : {"figure4_reward.png", "figure5_calls.png", "anytime_paper-10wp.png"})
    EXPECT_GT(std::filesystem::file_size(dir / ("out/" + std::string(png))), 5000u) << png;
#endif
}

TEST(BenchCli, LargeProvesTheBundledOptimaAndComparesTheHeuristicWithThem) {
  CliTempDir dir("bench_large");
  const auto r =
      runPdm("bench large --generated 1 --runs 1 --budget 0.5 --threads 2 --out " + dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readWholeFile(dir / "out/large_tables.md");
  for (const char* row : {"random-15wp-s1", "random-20wp-s1", "random-25wp-s1", "generated-25wp-s2"})
    EXPECT_NE(md.find(row), std::string::npos) << row << " missing from\n" << md;
  EXPECT_NE(md.find("exact proved the optimum on 6 of 6 scenarios"), std::string::npos) << md;
  const std::string csv = readWholeFile(dir / "out/large_tables.csv");
  EXPECT_EQ(csv.rfind("scenario,waypoints,best_known,exact_reward,exact_status", 0), 0u) << csv;
  EXPECT_NE(readWholeFile(dir / "out/anytime_random-25wp-s1.csv").find("beam,"), std::string::npos);
}

// exact proves this optimum after 1328 legs (docs/benchmarks.md); the long runs get 3000 legs (and 600 s),
// so the verdict depends on the legs, not on how fast (or loaded, or sanitized) the machine is.
TEST(BenchCli, PreflightWritesTheTableTheFractionsOfTheBestKnownAndTheAnytimeCurves) {
  CliTempDir dir("bench_preflight");
  const auto r = runPdm(
      "bench preflight --long 600 --long-legs 3000 --budgets 0.2,0.4 --scenario preflight-15wp-s2 --threads "
      "2 "
      "--out " +
      dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readWholeFile(dir / "out/preflight_tables.md");
  EXPECT_NE(md.find("| preflight-15wp-s2 | 15 | 1053 |"), std::string::npos) << md;
  for (const char* column : {"alns 0.2 s", "alns 0.4 s", "beam 0.4 s", "pf 0.2 s", "exact (600 s)"})
    EXPECT_NE(md.find(column), std::string::npos) << column << " missing from\n" << md;
  EXPECT_NE(md.find("exact proved the optimum on 1 of 1 scenarios"), std::string::npos) << md;
  const std::string csv = readWholeFile(dir / "out/preflight_tables.csv");
  EXPECT_EQ(csv.rfind("scenario,waypoints,best_known,planner,budget_s,reward,fraction,status", 0), 0u) << csv;
  EXPECT_NE(csv.find("preflight-15wp-s2,15,1053,exact,600,1053,1,optimal"), std::string::npos) << csv;
  EXPECT_EQ(
      readWholeFile(dir / "out/anytime_preflight-15wp-s2.csv").rfind("planner,seconds,best_reward\n", 0), 0u);
  // The certificate: an upper bound no route beats (so never below the proven optimum), and its gap.
  EXPECT_NE(md.find("| preflight-15wp-s2 | 15 | 1053 | exact (optimal) | "), std::string::npos) << md;
  EXPECT_NE(md.find("the proven optimality gap"), std::string::npos) << md;
  const std::size_t row = csv.find("preflight-15wp-s2,15,1053,exact,");
  ASSERT_NE(row, std::string::npos) << csv;
  std::vector<std::string> fields;
  std::stringstream line(csv.substr(row, csv.find('\n', row) - row));
  for (std::string f; std::getline(line, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 13u) << csv;
  const double upper = std::stod(fields[11]);
  EXPECT_GE(upper, 1053.0);
  EXPECT_NEAR(std::stod(fields[12]), (upper - 1053.0) / 1053.0, 1e-6);
#ifdef PDM_HAVE_FIGURES
  EXPECT_GT(std::filesystem::file_size(dir / "out/anytime_preflight-15wp-s2.png"), 5000u);
#endif
}

// A tiny `bench loop`: one truth seed, few samples; the figures themselves come from `--runs 200`.
TEST(BenchCli, LoopWritesItsTables) {
  const test::CliTempDir dir("bench_loop");
  const auto r =
      runPdm("bench loop --runs 1 --samples 2 --band-samples 20 --threads 2 --param max_width=8 --out " +
             dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = test::readWholeFile(dir / "out" / "loop_tables.md");
  EXPECT_NE(md.find("Beam's parameters: `max_width=8`."), std::string::npos) << md;
  for (const char* row : {"| paper-10wp | 1 / 1 |", "| paper-10wp | closed loop |",
                          "| paper-10wp | open loop |", "| random-20wp-s1 | deterministic planner |"})
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  const std::string csv = test::readWholeFile(dir / "out" / "loop_tables.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);  // header + 2 scenarios x 3 modes
}

// The figures are a pure function of scenario and seeds, flight by flight: the same on 1 and 2 threads, and
// with every band computed again in every flight (the work the shared take-off band and the open loop's
// skipped bands save).
TEST(BenchCli, LoopIsTheSameOnOneAndTwoThreadsAndWithItsBandsRecomputed) {
  const test::CliTempDir dir("bench_loop_same");
  const std::string common =
      "bench loop --scenario paper-10wp --runs 2 --samples 4 --band-samples 40 --param max_width=4 ";
  const std::pair<const char*, const char*> runs_of[] = {
      {"--threads 1", "one"}, {"--threads 2", "two"}, {"--threads 2 --recompute-bands", "again"}};
  for (const auto& [options, out] : runs_of) {
    const auto r = runPdm(common + options + " --out " + dir.quoted(out));
    ASSERT_EQ(r.exit_code, 0) << options << "\n" << r.err;
  }
  const std::string runs = readWholeFile(dir / "one/loop_runs.csv");
  EXPECT_EQ(runs.rfind("scenario,mode,seed,outcome,reward,", 0), 0u) << runs;
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 4 * 2);  // header + 4 modes x 2 seeds
  const std::string tables = readWholeFile(dir / "one/loop_tables.csv");
  for (const char* other : {"two", "again"}) {
    EXPECT_EQ(readWholeFile(dir / other / "loop_runs.csv"), runs) << other;
    EXPECT_EQ(readWholeFile(dir / other / "loop_tables.csv"), tables) << other;
  }
  // Per seed one take-off band, shared by the deterministic and healthy flights; none when recomputed.
  EXPECT_NE(readWholeFile(dir / "two/loop_tables.md").find("take-off bands computed 2, shared 4"),
            std::string::npos);
  EXPECT_NE(readWholeFile(dir / "again/loop_tables.md").find("take-off bands computed 0, shared 0"),
            std::string::npos);
}

TEST(BenchCli, LatencyComparesTodaysPathWithTheNewOneAndWritesItsTables) {
  CliTempDir dir("bench_latency");
  const auto r = runPdm(
      "bench latency --scenario paper-10wp --generated 0 --planner exact --samples 10 --threads 2 "
      "--out " +
      dir.quoted("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = readWholeFile(dir / "out/latency_tables.md");
  EXPECT_NE(md.find("| paper-10wp | 10 | exact | optimal |"), std::string::npos) << md;
  EXPECT_NE(md.find("gusts and process noise"), std::string::npos);
  EXPECT_NE(md.find("baseline: 1000 evaluations of the right-hand side"), std::string::npos);
  const std::string csv = readWholeFile(dir / "out/latency_tables.csv");
  EXPECT_NE(csv.find("replanning,paper-10wp,10,exact,today,optimal"), std::string::npos) << csv;
  EXPECT_NE(csv.find("replanning,paper-10wp,10,exact,new,optimal"), std::string::npos) << csv;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/latency_costs.csv"));
  EXPECT_EQ(runPdm("bench latency --samples 0 --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench latency --planner no-such-planner --out " + dir.quoted("o")).exit_code, 2);
}

TEST(BenchCli, BadOptionsExitTwo) {
  CliTempDir dir("bench_bad");
  EXPECT_EQ(runPdm("bench paper --runs 0 --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench large --budget 0 --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench large --waypoints 2 --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench preflight --budgets 0,1 --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench preflight --budgets one --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench preflight --scenario paper-10wp --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench").exit_code, 2);
  EXPECT_EQ(runPdm("bench loop --runs 0 --out " + dir.quoted("o")).exit_code, 2);
  EXPECT_EQ(runPdm("bench loop --scenario no-such-scenario --out " + dir.quoted("o")).exit_code, 2);
  const auto bad_param = runPdm("bench loop --param max_width=zero --out " + dir.quoted("o"));
  EXPECT_EQ(bad_param.exit_code, 2);
  EXPECT_NE(bad_param.err.find("--param"), std::string::npos) << bad_param.err;
  EXPECT_NE(bad_param.err.find("max_width"), std::string::npos) << bad_param.err;
}

}  // namespace
}  // namespace pdm
