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

}  // namespace

DischargeReadResult readDischarge(const CsvTable& t, const DischargeColumns& cols) {
  DischargeReadResult r;
  const auto ti = column(t, kTimeNames, cols.time, "time", "--time-column", true, r.error);
  if (!r.error.empty()) return r;
  const auto ci = column(t, kCurrentNames, cols.current, "current", "--current-column", true, r.error);
  if (!r.error.empty()) return r;
  const auto vi = column(t, kVoltageNames, cols.voltage, "voltage", "--voltage-column", true, r.error);
  if (!r.error.empty()) return r;
  const auto tci =
      column(t, kTemperatureNames, cols.temperature, "temperature", "--temperature-column", false, r.error);
  if (!r.error.empty()) return r;
  if (t.rows.size() < kMinDischargeRows) {
    r.error = t.file + ": too few rows (" + std::to_string(t.rows.size()) + "; a discharge needs at least " +
              std::to_string(kMinDischargeRows) + ")";
    return r;
  }

  CsvNumbers time = numberColumn(t, *ti), current = numberColumn(t, *ci), voltage = numberColumn(t, *vi);
  CsvNumbers temp;
  if (tci) temp = numberColumn(t, *tci);
  for (const CsvNumbers* c : {&time, &current, &voltage, &temp})
    if (!c->error.empty()) {
      r.error = c->error;
      return r;
    }
  for (std::size_t i = 1; i < time.values.size(); ++i)
    if (!(time.values[i] > time.values[i - 1])) {
      std::ostringstream s;
      s << t.where(i, *ti) << ": time must increase (" << time.values[i] << " after " << time.values[i - 1]
        << ")";
      r.error = s.str();
      return r;
    }

  std::vector<double>& I = current.values;
  double largest = 0.0;
  for (double x : I) largest = std::max(largest, std::abs(x));
  std::vector<double> loaded;
  for (double x : I)
    if (std::abs(x) >= kLoadedFraction * largest) loaded.push_back(x);
  if (largest < kNoLoad_a) {
    r.error = t.file + ": no discharge (the current never exceeds " + std::to_string(kNoLoad_a) + " A)";
    return r;
  }
  MeasuredDischarge d;
  d.file = t.file;
  if (median(loaded) < 0.0) {
    for (double& x : I) x = -x;
    for (double& x : loaded) x = -x;
    d.sign_flipped = true;
    r.notes.push_back(t.file + ": the discharge current is negative in the file; its sign was flipped");
  }
  const double level = 0.5 * median(loaded);
  std::size_t first = 0;
  while (first < I.size() && !(I[first] > level)) ++first;
  std::size_t end = first;
  while (end < I.size() && !(I[end] < level)) ++end;
  if (first >= I.size() || !(level > 0.0)) {
    r.error = t.file + ": no discharge (no row draws a positive current)";
    return r;
  }
  if (end - first < kMinDischargeRows) {
    r.error = t.file + ": too few rows under load (" + std::to_string(end - first) + " from row " +
              std::to_string(first + 1) + "; a discharge needs at least " +
              std::to_string(kMinDischargeRows) + ")";
    return r;
  }
  if (!(voltage.values[end - 1] < voltage.values[first])) {
    r.error = t.file + ": no discharge (the voltage does not fall under the load from row " +
              std::to_string(first + 1) + " to row " + std::to_string(end) + "; a charge?)";
    return r;
  }
  d.file_time_offset_s = time.values[first];
  d.first_row = static_cast<int>(first + 1);
  d.last_row = static_cast<int>(end);
  for (std::size_t i = first; i < end; ++i) {
    d.t_s.push_back(time.values[i] - d.file_time_offset_s);
    d.current_a.push_back(I[i]);
    d.voltage_v.push_back(voltage.values[i]);
    if (tci) d.temperature_c.push_back(temp.values[i]);
  }
  if (tci) d.rest_temperature_c = temp.values[first > 0 ? first - 1 : 0];
  if (first > 0) {
    d.load_lead_s = 0.5 * (time.values[first] - time.values[first - 1]);
    d.rest_voltage_v = voltage.values[first - 1];
  }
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
