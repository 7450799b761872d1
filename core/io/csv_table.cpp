// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/csv_table.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace pdm {
namespace {

std::string trimmed(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  s = s.substr(a, b - a);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return std::string(s);
}

std::vector<std::string> splitCells(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trimmed(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

bool blank(std::string_view line) {
  for (char c : line)
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  return true;
}

bool equalNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

std::optional<std::size_t> CsvTable::findColumn(std::span<const std::string_view> names) const {
  for (std::string_view name : names)
    for (std::size_t i = 0; i < header.size(); ++i)
      if (equalNoCase(header[i], name)) return i;
  return std::nullopt;
}

std::string CsvTable::where(std::size_t row, std::size_t column) const {
  std::ostringstream s;
  s << file << ": row " << row + 1 << " (line " << lines.at(row) << "), column \"" << header.at(column)
    << "\"";
  return s.str();
}

CsvReadResult parseCsvText(std::string_view text, const std::string& file) {
  CsvReadResult result;
  CsvTable table;
  table.file = file;
  int line_no = 0;
  bool have_header = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte-order mark
    if (blank(line)) {
      if (pos > text.size()) break;
      continue;
    }
    auto cells = splitCells(line);
    if (!have_header) {
      table.header = std::move(cells);
      have_header = true;
      continue;
    }
    if (cells.size() > table.header.size()) {
      result.error = file + ": line " + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                     " cells, but the header names " + std::to_string(table.header.size()) + " columns";
      return result;
    }
    cells.resize(table.header.size());
    table.rows.push_back(std::move(cells));
    table.lines.push_back(line_no);
  }
  if (!have_header) {
    result.error = file + ": empty file (expected a header line naming the columns)";
    return result;
  }
  result.table = std::move(table);
  return result;
}

CsvReadResult readCsvFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, path.string() + ": cannot open the file"};
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseCsvText(buffer.str(), path.string());
}

CsvNumbers numberColumn(const CsvTable& table, std::size_t column) {
  CsvNumbers out;
  out.values.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& cell = table.rows[r][column];
    if (cell.empty()) {
      out.error = table.where(r, column) + ": empty cell (expected a number)";
      return out;
    }
    double v = 0.0;
    const char* first = cell.data();
    const char* last = first + cell.size();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last) {
      out.error = table.where(r, column) + ": not a number (\"" + cell + "\")";
      return out;
    }
    if (!std::isfinite(v)) {
      out.error = table.where(r, column) + ": must be a finite number (found \"" + cell + "\")";
      return out;
    }
    out.values.push_back(v);
  }
  return out;
}

}  // namespace pdm
