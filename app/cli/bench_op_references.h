// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The references of `pdm bench op` (docs/benchmarks.md, docs/formats.md): the classic table
// (`instance,Tmax,reference,type,source`, type "optimal" or "best-known"; `TsiligiridesOP1/NAME` is the file
// `Tsiligirides_1/NAME.txt`, `ChaoOP64/NAME` is `ChaoSet_64/NAME.txt`) or OPLib's
// (`instance,generation,dimension,cost_limit,ea4op_route_score,...`; the instance is `NAME.oplib`), each
// instance resolved against the folder of its table. Errors name the file and the line. Pure functions.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pdm::cli {

struct OpReference {
  std::string instance;        // as the table names it
  std::filesystem::path file;  // the instance file it maps to
  double budget = 0.0;         // Tmax / cost_limit of the table
  double score = 0.0;          // the reference score
  bool proven = false;         // "optimal" (the classic table); EA4OP's scores are best found
  std::string source;          // "best-known", "optimal", "EA4OP"
};

struct OpReferenceTable {
  std::vector<OpReference> rows;
  std::string error;  // "FILE:LINE: why" when the table cannot be read
  [[nodiscard]] bool ok() const { return error.empty(); }
};

// Reads one table (either layout, told apart by its header line).
[[nodiscard]] OpReferenceTable readOpReferences(const std::filesystem::path& csv);

// The tables of DIR when --references is not given: DIR's and its immediate subfolders' references.csv and
// ea4op_scores.csv, in path order.
[[nodiscard]] std::vector<std::filesystem::path> findOpReferenceTables(const std::filesystem::path& dir);

// The instance file of a classic table's name: "TsiligiridesOP<k>/NAME" -> "Tsiligirides_<k>/NAME.txt",
// "ChaoOP<k>/NAME" -> "ChaoSet_<k>/NAME.txt", any other "SET/NAME" -> "SET/NAME.txt".
[[nodiscard]] std::filesystem::path classicInstanceFile(const std::string& instance);

}  // namespace pdm::cli
