// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A comma-separated text file with a header line, read for its numeric columns (the measured-battery files
// of docs/battery.md). Cells stay text until a reader asks for a column, so columns it ignores may hold
// anything (the NASA files end with an empty `ic`). Errors name the file, the data row (1-based, the header
// excluded), its line and the column. Plain value type and stateless functions, thread-safe.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pdm {

struct CsvTable {
  std::string file;                            // as given, for messages
  std::vector<std::string> header;             // trimmed, unquoted names as written
  std::vector<std::vector<std::string>> rows;  // data rows, cells trimmed and unquoted
  std::vector<int> lines;                      // 1-based line of each row in the file

  // The first column whose name equals one of `names` ignoring ASCII case; nullopt when none does.
  [[nodiscard]] std::optional<std::size_t> findColumn(std::span<const std::string_view> names) const;
  // "FILE: row R (line L), column "NAME"" for messages about one cell.
  [[nodiscard]] std::string where(std::size_t row, std::size_t column) const;
};

struct CsvReadResult {
  std::optional<CsvTable> table;  // set exactly when error is empty
  std::string error;
};

// Blank lines are skipped; a row with fewer cells than the header is padded with empty cells, one with more
// is an error. Double quotes around a cell are removed (no embedded commas).
[[nodiscard]] CsvReadResult parseCsvText(std::string_view text, const std::string& file);
[[nodiscard]] CsvReadResult readCsvFile(const std::filesystem::path& path);

// The column as finite numbers, or the message for its first cell that is empty, not a number, NaN or
// infinite. Numbers use '.' whatever the locale.
struct CsvNumbers {
  std::vector<double> values;
  std::string error;
};
[[nodiscard]] CsvNumbers numberColumn(const CsvTable& table, std::size_t column);

}  // namespace pdm
