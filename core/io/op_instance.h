// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Orienteering-problem instances of the literature (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files) and the kinematic
// scenario each becomes (`pdm import`, `pdm bench op`): the Tsiligirides / Chao text layout (first line
// `Tmax P`, then `x y score` per point; point 1 the start, point 2 the end; Euclidean) and OPLib's `.oplib`
// (a TSPLIB header with COST_LIMIT, NODE_COORD_SECTION or EDGE_WEIGHT_SECTION in any of TSPLIB's matrix
// layouts, NODE_SCORE_SECTION, DEPOT_SECTION; `KEY : value` with or without spaces). Node n becomes waypoint
// n. Readers report every problem with its line and never crash on hostile input; pure functions,
// thread-safe.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/load_issue.h"
#include "mission/kinematic_settings.h"
#include "mission/scenario.h"

namespace pdm {

struct OpInstance {
  std::string name;
  double budget = 0.0;  // Tmax, COST_LIMIT
  DistanceKind distance = DistanceKind::Euclidean;
  std::vector<double> x, y, score;  // per node, node n at n - 1
  std::vector<double> matrix;       // DistanceKind::Matrix: n x n row-major
  int end = 1;                      // the node every route ends at (the start is node 1)
  [[nodiscard]] std::size_t size() const { return score.size(); }
};

struct OpReadResult {
  std::optional<OpInstance> instance;  // set exactly when issues is empty
  std::vector<LoadIssue> issues;       // path "line N" (or "" for the file as a whole)
  [[nodiscard]] bool ok() const { return instance.has_value(); }
};

// `name`: the instance's name when the file gives none (the file's stem).
[[nodiscard]] OpReadResult readTsiligiridesText(std::string_view text, const std::string& name);
[[nodiscard]] OpReadResult readOplibText(std::string_view text, const std::string& name);
// By extension: .oplib is OPLib, anything else the Tsiligirides / Chao layout. Files over 64 MiB are refused.
[[nodiscard]] OpReadResult readOpInstanceFile(const std::filesystem::path& path);
// Whether a file name is an OP instance that readOpInstanceFile reads (.txt or .oplib).
[[nodiscard]] bool isOpInstanceFile(const std::filesystem::path& path);

// The kinematic scenario of an instance: waypoint n at the node's coordinates with its score, the budget,
// the distance, end_id the instance's end, and the initial route [1, end].
[[nodiscard]] Scenario opInstanceScenario(const OpInstance& instance);

}  // namespace pdm
