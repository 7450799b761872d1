// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_op_references.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "io/number_text.h"

namespace pdm::cli {
namespace {

// One CSV record: fields split at commas outside double quotes ("" inside quotes is a quote).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

std::string replacePrefix(const std::string& set, const std::string& from, const std::string& to) {
  return set.rfind(from, 0) == 0 ? to + set.substr(from.size()) : set;
}

}  // namespace

std::filesystem::path classicInstanceFile(const std::string& instance) {
  const std::size_t slash = instance.find('/');
  if (slash == std::string::npos) return instance + ".txt";
  std::string set = instance.substr(0, slash);
  set = replacePrefix(set, "TsiligiridesOP", "Tsiligirides_");
  set = replacePrefix(set, "ChaoOP", "ChaoSet_");
  return std::filesystem::path(set) / (instance.substr(slash + 1) + ".txt");
}

OpReferenceTable readOpReferences(const std::filesystem::path& csv) {
  OpReferenceTable t;
  std::ifstream in(csv);
  auto fail = [&](std::size_t line, const std::string& why) {
    t.error = csv.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + why;
    t.rows.clear();
    return t;
  };
  if (!in) return fail(0, "cannot read the references table");
  std::string line;
  if (!std::getline(in, line)) return fail(1, "empty: expected a header line");
  std::map<std::string, std::size_t> col;
  const std::vector<std::string> header = csvFields(line);
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  const bool classic =
      col.count("instance") && col.count("Tmax") && col.count("reference") && col.count("type");
  const bool oplib = col.count("instance") && col.count("cost_limit") && col.count("ea4op_route_score");
  if (!classic && !oplib)
    return fail(1,
                "unknown header: expected instance,Tmax,reference,type,source or "
                "instance,generation,dimension,cost_limit,ea4op_route_score,...");
  const std::filesystem::path base = csv.parent_path();
  for (std::size_t number_of_line = 2; std::getline(in, line); ++number_of_line) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> f = csvFields(line);
    auto field = [&](const char* name) { return col.at(name) < f.size() ? f[col.at(name)] : std::string(); };
    OpReference r;
    r.instance = field("instance");
    if (r.instance.empty()) return fail(number_of_line, "no instance name");
    const auto budget = finiteNumber(field(classic ? "Tmax" : "cost_limit"));
    const auto score = finiteNumber(field(classic ? "reference" : "ea4op_route_score"));
    if (!budget || *budget < 0.0) return fail(number_of_line, "the budget is not a number >= 0");
    if (!score || *score < 0.0) return fail(number_of_line, "the reference score is not a number >= 0");
    r.budget = *budget;
    r.score = *score;
    if (classic) {
      const std::string type = field("type");
      if (type != "optimal" && type != "best-known")
        return fail(number_of_line, "type must be \"optimal\" or \"best-known\" (found \"" + type + "\")");
      r.proven = type == "optimal";
      r.source = type;
      r.file = base / classicInstanceFile(r.instance);
    } else {
      r.source = "EA4OP";
      r.file = base / (r.instance + ".oplib");
    }
    t.rows.push_back(std::move(r));
  }
  return t;
}

std::vector<std::filesystem::path> findOpReferenceTables(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::vector<std::filesystem::path> folders{dir};
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_directory()) folders.push_back(e.path());
  for (const auto& folder : folders)
    for (const char* name : {"references.csv", "ea4op_scores.csv"})
      if (std::filesystem::is_regular_file(folder / name, ec)) out.push_back(folder / name);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace pdm::cli
