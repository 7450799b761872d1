// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/discharge_csv_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace pdm {
namespace {

const std::filesystem::path kDischargeData = std::filesystem::path(PDM_TEST_DATA_DIR) / "battery";

// A small discharge in the user's own column names: two rest rows, six under load, one after.
std::string smallCsv(const std::string& header = "time_s,current_a,voltage_v,temperature_c") {
  return header +
         "\n0,0,4.19,24\n10,0,4.19,24\n20,2,3.98,24.5\n30,2,3.95,25\n40,2,3.93,25.5\n50,2,3.91,26\n60,2,3.89,"
         "26.5\n70,2,3.87,27\n80,0,3.95,27\n";
}

DischargeReadResult parse(const std::string& text, const DischargeColumns& columns = {}) {
  return parseDischargeCsv(text, "cell.csv", columns);
}

void expectDischargeError(const std::string& text, const std::vector<std::string>& parts) {
  const DischargeReadResult r = parse(text);
  EXPECT_FALSE(r.discharge.has_value()) << text;
  for (const auto& p : parts)
    EXPECT_NE(r.error.find(p), std::string::npos) << "\"" << p << "\" not in: " << r.error;
}

TEST(DischargeCsvReader, ReadsTheNasaFileAsItIs) {
  const DischargeReadResult r = readDischargeCsv(kDischargeData / "b0005_cycle1.csv");
  ASSERT_TRUE(r.discharge) << r.error;
  const MeasuredDischarge& d = *r.discharge;
  EXPECT_TRUE(d.sign_flipped);
  EXPECT_EQ(d.first_row, 3);   // two rest rows before the load
  EXPECT_EQ(d.last_row, 180);  // the load ends where the current falls below half its median
  EXPECT_EQ(d.size(), 178u);
  EXPECT_DOUBLE_EQ(d.t_s.front(), 0.0);
  EXPECT_NEAR(d.file_time_offset_s, 35.703, 1e-9);
  EXPECT_NEAR(d.load_lead_s, 0.5 * (35.703 - 16.781), 1e-9);
  EXPECT_NEAR(d.rest_voltage_v, 4.190749067776103, 1e-12);
  EXPECT_NEAR(d.current_a.front(), 2.0125283240860368, 1e-12);  // positive: discharging
  ASSERT_TRUE(d.hasTemperature());
  EXPECT_NEAR(d.rest_temperature_c, 24.325993424022467, 1e-12);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes[0].find("sign was flipped"), std::string::npos);
}

TEST(DischargeCsvReader, FindsTheColumnsByAnyAcceptedNameIgnoringCase) {
  for (const char* header : {"time_s,current_a,voltage_v,temperature_c", "T_S,Current,VOLTAGE,Temperature",
                             "Time,Current_measured,Voltage_measured,Temperature_measured",
                             "discharge_time,current,voltage,extra"}) {
    const DischargeReadResult r = parse(smallCsv(header));
    ASSERT_TRUE(r.discharge) << header << ": " << r.error;
    EXPECT_EQ(r.discharge->size(), 6u) << header;
    EXPECT_EQ(r.discharge->first_row, 3) << header;
    EXPECT_DOUBLE_EQ(r.discharge->t_s.back(), 50.0) << header;
    EXPECT_EQ(r.discharge->hasTemperature(), std::string(header).find("extra") == std::string::npos)
        << header;
  }
}

TEST(DischargeCsvReader, TheCallerMayNameTheColumns) {
  DischargeColumns c;
  c.time = "clock";
  c.current = "amps";
  c.voltage = "volts";
  const DischargeReadResult r = parse(smallCsv("clock,amps,volts,x"), c);
  ASSERT_TRUE(r.discharge) << r.error;
  EXPECT_EQ(r.discharge->size(), 6u);
  c.voltage = "nope";
  expectDischargeError(smallCsv("clock,amps,volts,x"), {"cell.csv"});  // without the names: no time column
  EXPECT_NE(parse(smallCsv("clock,amps,volts,x"), c).error.find("no column named \"nope\""),
            std::string::npos);
}

TEST(DischargeCsvReader, WithoutARestRowTheLoadStartsAtTheFirstRow) {
  const DischargeReadResult r =
      parse("t_s,current,voltage\n0,1,4.0\n5,1,3.9\n10,1,3.8\n15,1,3.7\n20,1,3.6\n");
  ASSERT_TRUE(r.discharge) << r.error;
  EXPECT_EQ(r.discharge->load_lead_s, 0.0);
  EXPECT_TRUE(std::isnan(r.discharge->rest_voltage_v));
  EXPECT_FALSE(r.discharge->hasTemperature());
  EXPECT_TRUE(r.notes.empty());
}

TEST(DischargeCsvReader, AMissingColumnIsNamedWithTheAcceptedNames) {
  expectDischargeError("time_s,voltage_v\n0,4\n1,4\n2,4\n3,4\n4,4\n", {"cell.csv", "no current column", "current_a"});
  expectDischargeError("current,voltage\n0,4\n1,4\n2,4\n3,4\n4,4\n", {"no time column", "discharge_time"});
  expectDischargeError("time,current\n0,4\n1,4\n2,4\n3,4\n4,4\n", {"no voltage column", "voltage_measured"});
}

TEST(DischargeCsvReader, ABadCellNamesTheFileRowLineAndColumn) {
  std::string nan = smallCsv();
  nan.replace(nan.find("3.93"), 4, "nan");
  expectDischargeError(nan, {"cell.csv", "row 5 (line 6)", "column \"voltage_v\"", "finite"});
  std::string text = smallCsv();
  text.replace(text.find("25.5"), 4, "warm");
  expectDischargeError(text, {"row 5 (line 6)", "column \"temperature_c\"", "not a number (\"warm\")"});
  std::string empty = smallCsv();
  empty.replace(empty.find(",2,3.95"), 2, ",");
  expectDischargeError(empty, {"row 4 (line 5)", "column \"current_a\"", "empty"});
  expectDischargeError("t_s,current,voltage\n0,1,4\n1,1,4,5\n", {"cell.csv", "line 3", "3 columns"});
}

TEST(DischargeCsvReader, TimeGoingBackOrStandingStillIsAnError) {
  std::string back = smallCsv();
  back.replace(back.find("\n40,"), 4, "\n25,");
  expectDischargeError(back, {"row 5 (line 6)", "column \"time_s\"", "time must increase (25 after 30)"});
  std::string still = smallCsv();
  still.replace(still.find("\n40,"), 4, "\n30,");
  expectDischargeError(still, {"row 5", "time must increase"});
}

TEST(DischargeCsvReader, NoDischargeAndTooFewRowsAreErrors) {
  expectDischargeError("t_s,current,voltage\n0,0,4.1\n1,0,4.1\n2,0,4.1\n3,0,4.1\n4,0,4.1\n",
              {"cell.csv", "no discharge"});
  expectDischargeError("t_s,current,voltage\n0,1,4\n1,1,3.9\n", {"too few rows (2"});
  expectDischargeError("t_s,current,voltage\n0,0,4\n1,1,3.9\n2,1,3.8\n3,0,4\n4,0,4\n5,0,4\n",
              {"too few rows under load"});
  // A charge written with a positive current: the voltage rises under the "load".
  expectDischargeError("t_s,current,voltage\n0,1.5,3.6\n1,1.5,3.7\n2,1.5,3.8\n3,1.5,3.9\n4,1.5,4.0\n5,1.5,4.1\n",
              {"no discharge", "does not fall"});
  expectDischargeError("", {"cell.csv", "empty file"});
  EXPECT_NE(readDischargeCsv("/nonexistent/measured.csv").error.find("/nonexistent/measured.csv"),
            std::string::npos);
}

TEST(DischargeCsvReader, ANegativeDischargeCurrentIsFlippedWithANote) {
  std::string neg = smallCsv();
  for (std::size_t at = neg.find(",2,"); at != std::string::npos; at = neg.find(",2,", at + 3))
    neg.replace(at, 3, ",-2,");
  const DischargeReadResult r = parse(neg);
  ASSERT_TRUE(r.discharge) << r.error;
  EXPECT_TRUE(r.discharge->sign_flipped);
  EXPECT_DOUBLE_EQ(r.discharge->current_a.front(), 2.0);
  EXPECT_NE(r.notes.front().find("flipped"), std::string::npos);
  EXPECT_FALSE(parse(smallCsv()).discharge->sign_flipped);
}

}  // namespace
}  // namespace pdm
