// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of `pdm battery` (docs/formats.md#command-line).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_pdm.h"

namespace pdm::test {
namespace {

struct Row {
  double t_s, voltage_v, soc;
};

// Parses the CSV strictly: the exact header, then three numbers per line.
std::vector<Row> parseCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,voltage_v,soc");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    char c1 = 0, c2 = 0;
    std::istringstream ls(line);
    ls >> r.t_s >> c1 >> r.voltage_v >> c2 >> r.soc;
    EXPECT_TRUE(ls && c1 == ',' && c2 == ',' && ls.peek() == EOF) << "bad row: " << line;
    rows.push_back(r);
  }
  return rows;
}

class TempJson {
 public:
  explicit TempJson(const std::string& content)
      : path_(std::filesystem::temp_directory_path() / ("pdm_battery_cli_" + std::to_string(::getpid()) +
                                                        "_" + std::to_string(counter_++) + ".json")) {
    std::ofstream(path_) << content;
  }
  ~TempJson() { std::filesystem::remove(path_); }
  [[nodiscard]] std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

TEST(BatteryCli, CsvHasHeaderOneRowPerDtAndLastRowAtEod) {
  const PdmRun r = runPdm("battery --cell default --current 4 --dt 10 --csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto rows = parseCsv(r.out);
  ASSERT_GE(rows.size(), 100u);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows[i].t_s, 10.0 * static_cast<double>(i));
    EXPECT_GT(rows[i + 1].t_s, rows[i].t_s);
  }
  EXPECT_NEAR(rows.front().voltage_v, 4.183, 1e-6);
  EXPECT_EQ(rows.front().soc, 1.0);
  const Row& last = rows.back();
  EXPECT_NEAR(last.t_s, 1830.8, 1.0);
  EXPECT_NE(std::fmod(last.t_s, 10.0), 0.0);  // found by root finding, not rounded to dt
  EXPECT_NEAR(last.voltage_v, 3.0, 1e-6);
  EXPECT_GT(last.soc, 0.0);
  EXPECT_LT(last.soc, rows[rows.size() - 2].soc);
}

TEST(BatteryCli, SummaryReportsEodAndVoltages) {
  const PdmRun r = runPdm("battery --current 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1830.78 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4.1830 V"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3.0000 V"), std::string::npos) << r.out;
}

TEST(BatteryCli, ParamsFileOverridesTheDefaultCell) {
  const TempJson file(R"({"VEOD": 3.2, "Rs": 0.0538926})");
  const PdmRun r = runPdm("battery --params \"" + file.path() + "\" --current 4 --dt 30 --csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parseCsv(r.out);
  ASSERT_FALSE(rows.empty());
  EXPECT_NEAR(rows.back().voltage_v, 3.2, 1e-6);
  EXPECT_LT(rows.back().t_s, 1830.0);  // a higher cut-off comes sooner
}

TEST(BatteryCli, BadCurrentExitsWith2) {
  for (const char* current : {"0", "-1", "nan", "abc", "inf"}) {
    const PdmRun r = runPdm(std::string("battery --current ") + current + " --csv");
    EXPECT_EQ(r.exit_code, 2) << current;
    EXPECT_EQ(r.out, "") << current;
    EXPECT_NE(r.err.find("--current"), std::string::npos) << current << ": " << r.err;
  }
  EXPECT_EQ(runPdm("battery --csv").exit_code, 2);  // --current is required
}

TEST(BatteryCli, BadDtExitsWith2) {
  for (const char* dt : {"0", "-5", "3601", "nan"}) {
    const PdmRun r = runPdm(std::string("battery --current 4 --dt ") + dt);
    EXPECT_EQ(r.exit_code, 2) << dt;
    EXPECT_NE(r.err.find("--dt"), std::string::npos) << dt << ": " << r.err;
  }
  EXPECT_EQ(runPdm("battery --current 4 --dt 3600").exit_code, 0);
}

TEST(BatteryCli, UnknownParamsKeyExitsWith2NamingIt) {
  const TempJson file(R"({"qMax": 7856.3254, "capacity_mah": 2200})");
  const PdmRun r = runPdm("battery --params \"" + file.path() + "\" --current 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("capacity_mah"), std::string::npos) << r.err;
}

TEST(BatteryCli, BadParamsValuesExitWith2NamingTheKey) {
  for (const char* content : {R"({"Rs": -0.05})", R"({"Rs": 0})", R"({"Rs": "0.05"})", R"({"Rs": null})"}) {
    const TempJson file(content);
    const PdmRun r = runPdm("battery --params \"" + file.path() + "\" --current 4");
    EXPECT_EQ(r.exit_code, 2) << content;
    EXPECT_NE(r.err.find("Rs"), std::string::npos) << content << ": " << r.err;
  }
  for (const char* content : {"[1, 2]", "{\"Rs\": ", ""}) {
    const TempJson file(content);
    EXPECT_EQ(runPdm("battery --params \"" + file.path() + "\" --current 4").exit_code, 2) << content;
  }
}

TEST(BatteryCli, MissingParamsFileExitsWith2) {
  const PdmRun r = runPdm("battery --params /nonexistent/pdm_cell.json --current 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/pdm_cell.json"), std::string::npos) << r.err;
}

TEST(BatteryCli, ParamsAndCellAreExclusive) {
  const TempJson file("{}");
  EXPECT_EQ(runPdm("battery --params \"" + file.path() + "\" --cell default --current 4").exit_code, 2);
  EXPECT_EQ(runPdm("battery --cell lipo --current 4").exit_code, 2);
}

TEST(BatteryCli, NoEodWithinMaxTimeExitsWith1) {
  const PdmRun r = runPdm("battery --current 0.0001 --dt 3600 --csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no end of discharge"), std::string::npos) << r.err;
}

TEST(BatteryCli, HelpExitsZeroAndDescribesTheOptions) {
  const PdmRun r = runPdm("battery --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--params", "--cell", "--current", "--dt", "--csv", "qMax", "VDropoff"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace pdm::test
