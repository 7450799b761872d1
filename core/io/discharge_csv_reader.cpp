// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/discharge_csv_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace pdm {
namespace {

constexpr std::array<std::string_view, 4> kTimeNames{"time_s", "t_s", "time", "discharge_time"};
constexpr std::array<std::string_view, 3> kCurrentNames{"current_a", "current", "current_measured"};
constexpr std::array<std::string_view, 3> kVoltageNames{"voltage_v", "voltage", "voltage_measured"};
constexpr std::array<std::string_view, 3> kTemperatureNames{"temperature_c", "temperature",
                                                            "temperature_measured"};
// Rows whose |current| is below this fraction of the largest are rest rows: they do not vote on the sign
// or the load level, so a record with a long rest still finds its load.
constexpr double kLoadedFraction = 0.1;
// A largest |current| below this is no load at all (measurement noise of a resting cell).
constexpr double kNoLoad_a = 1e-3;

std::string joined(std::span<const std::string_view> names) {
  std::string s;
  for (auto n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

// The column's index; with `given` non-empty only that name matches. Sets `error` when required and absent.
std::optional<std::size_t> column(const CsvTable& t, std::span<const std::string_view> names,
                                  const std::string& given, const char* what, const char* flag, bool required,
                                  std::string& error) {
  if (!given.empty()) {
    const std::array<std::string_view, 1> one{given};
    auto c = t.findColumn(one);
    if (!c) error = t.file + ": no column named \"" + given + "\" (" + flag + ")";
    return c;
  }
  auto c = t.findColumn(names);
  if (!c && required)
    error = t.file + ": no " + what + " column (expected one of " + joined(names) + ", or name it with " +
            flag + ")";
  return c;
}

double median(std::vector<double> v) {
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + n / 2, v.end());
  const double hi = v[n / 2];
  if (n % 2) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + n / 2));
}

// The file's columns found and read as numbers, time checked to increase.
struct DischargeColumnsRead {
  std::optional<std::size_t> ti, ci, vi, tci;  // column indices (temperature optional)
  CsvNumbers time, current, voltage, temp;
};

// False with `error` set (naming the file, and the row and column where one is at fault).
bool readColumns(const CsvTable& t, const DischargeColumns& cols, DischargeColumnsRead& c,
                 std::string& error) {
  c.ti = column(t, kTimeNames, cols.time, "time", "--time-column", true, error);
  if (!error.empty()) return false;
  c.ci = column(t, kCurrentNames, cols.current, "current", "--current-column", true, error);
  if (!error.empty()) return false;
  c.vi = column(t, kVoltageNames, cols.voltage, "voltage", "--voltage-column", true, error);
  if (!error.empty()) return false;
  c.tci = column(t, kTemperatureNames, cols.temperature, "temperature", "--temperature-column", false, error);
  if (!error.empty()) return false;
  if (t.rows.size() < kMinDischargeRows) {
    error = t.file + ": too few rows (" + std::to_string(t.rows.size()) + "; a discharge needs at least " +
            std::to_string(kMinDischargeRows) + ")";
    return false;
  }
  c.time = numberColumn(t, *c.ti);
  c.current = numberColumn(t, *c.ci);
  c.voltage = numberColumn(t, *c.vi);
  if (c.tci) c.temp = numberColumn(t, *c.tci);
  for (const CsvNumbers* n : {&c.time, &c.current, &c.voltage, &c.temp})
    if (!n->error.empty()) {
      error = n->error;
      return false;
    }
  const std::vector<double>& time = c.time.values;
  for (std::size_t i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1])) {
      std::ostringstream s;
      s << t.where(i, *c.ti) << ": time must increase (" << time[i] << " after " << time[i - 1] << ")";
      error = s.str();
      return false;
    }
  return true;
}

// The rows [first, end) under load: the current above half its median under load. A negative discharge
// current (the other sign convention) is flipped in `I`, noted in `r` and in `sign_flipped`.
bool findLoad(const CsvTable& t, std::vector<double>& I, const std::vector<double>& voltage,
              std::size_t& first, std::size_t& end, bool& sign_flipped, DischargeReadResult& r) {
  double largest = 0.0;
  for (double x : I) largest = std::max(largest, std::abs(x));
  std::vector<double> loaded;
  for (double x : I)
    if (std::abs(x) >= kLoadedFraction * largest) loaded.push_back(x);
  if (largest < kNoLoad_a) {
    r.error = t.file + ": no discharge (the current never exceeds " + std::to_string(kNoLoad_a) + " A)";
    return false;
  }
  if (median(loaded) < 0.0) {
    for (double& x : I) x = -x;
    for (double& x : loaded) x = -x;
    sign_flipped = true;
    r.notes.push_back(t.file + ": the discharge current is negative in the file; its sign was flipped");
  }
  const double level = 0.5 * median(loaded);
  first = 0;
  while (first < I.size() && !(I[first] > level)) ++first;
  end = first;
  while (end < I.size() && !(I[end] < level)) ++end;
  if (first >= I.size() || !(level > 0.0)) {
    r.error = t.file + ": no discharge (no row draws a positive current)";
    return false;
  }
  if (end - first < kMinDischargeRows) {
    r.error = t.file + ": too few rows under load (" + std::to_string(end - first) + " from row " +
              std::to_string(first + 1) + "; a discharge needs at least " +
              std::to_string(kMinDischargeRows) + ")";
    return false;
  }
  if (!(voltage[end - 1] < voltage[first])) {
    r.error = t.file + ": no discharge (the voltage does not fall under the load from row " +
              std::to_string(first + 1) + " to row " + std::to_string(end) + "; a charge?)";
    return false;
  }
  return true;
}

// The loaded rows as a discharge with t = 0 at the load's start; the row before it, when there is one, gives
// the rest voltage and temperature and half its interval of load lead.
void fillDischarge(const DischargeColumnsRead& c, const std::vector<double>& I, std::size_t first,
                   std::size_t end, MeasuredDischarge& d) {
  const std::vector<double>& time = c.time.values;
  const std::vector<double>& voltage = c.voltage.values;
  d.file_time_offset_s = time[first];
  d.first_row = static_cast<int>(first + 1);
  d.last_row = static_cast<int>(end);
  for (std::size_t i = first; i < end; ++i) {
    d.t_s.push_back(time[i] - d.file_time_offset_s);
    d.current_a.push_back(I[i]);
    d.voltage_v.push_back(voltage[i]);
    if (c.tci) d.temperature_c.push_back(c.temp.values[i]);
  }
  if (c.tci) d.rest_temperature_c = c.temp.values[first > 0 ? first - 1 : 0];
  if (first > 0) {
    d.load_lead_s = 0.5 * (time[first] - time[first - 1]);
    d.rest_voltage_v = voltage[first - 1];
  }
}

}  // namespace

DischargeReadResult readDischarge(const CsvTable& t, const DischargeColumns& cols) {
  DischargeReadResult r;
  DischargeColumnsRead c;
  if (!readColumns(t, cols, c, r.error)) return r;
  std::vector<double>& I = c.current.values;
  MeasuredDischarge d;
  d.file = t.file;
  std::size_t first = 0, end = 0;
  if (!findLoad(t, I, c.voltage.values, first, end, d.sign_flipped, r)) return r;
  fillDischarge(c, I, first, end, d);
  if (first > 0 || end < I.size())
    r.notes.push_back(t.file + ": the load runs from row " + std::to_string(first + 1) + " to row " +
                      std::to_string(end) + " of " + std::to_string(I.size()) + " (t = 0 at row " +
                      std::to_string(first + 1) + ")");
  r.discharge = std::move(d);
  return r;
}

DischargeReadResult parseDischargeCsv(std::string_view text, const std::string& file,
                                      const DischargeColumns& columns) {
  CsvReadResult csv = parseCsvText(text, file);
  if (!csv.table) return {std::nullopt, csv.error, {}};
  return readDischarge(*csv.table, columns);
}

DischargeReadResult readDischargeCsv(const std::filesystem::path& path, const DischargeColumns& columns) {
  CsvReadResult csv = readCsvFile(path);
  if (!csv.table) return {std::nullopt, csv.error, {}};
  return readDischarge(*csv.table, columns);
}

}  // namespace pdm
