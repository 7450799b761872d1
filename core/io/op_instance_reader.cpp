// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/op_instance.h"

#include <cmath>
#include <fstream>
#include <numbers>

#include "io/op_text_fields.h"
#include "io/waypoint_limits.h"
#include "model/vehicle_params.h"

namespace pdm {
namespace {

constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{64} << 20;

std::string lineRef(std::size_t line) {
  return "line " + std::to_string(line);
}

}  // namespace

OpReadResult readTsiligiridesText(std::string_view text, const std::string& name) {
  OpReadResult result;
  IssueList issues;
  OpInstance inst;
  inst.name = name;
  inst.end = 2;
  std::size_t line_no = 0, pos = 0;
  bool header = false;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const auto f = op_text::fields(line);
    if (f.empty()) continue;
    std::vector<double> v;
    for (std::string_view s : f) {
      const auto number = op_text::number(s);
      if (!number) {
        issues.add(lineRef(line_no), "'" + std::string(s) + "' is not a number");
        v.clear();
        break;
      }
      v.push_back(*number);
    }
    if (v.empty()) continue;
    if (!header) {
      header = true;
      if (v.size() != 2) {
        issues.add(lineRef(line_no),
                   "the first line must be \"Tmax P\" (found " + std::to_string(v.size()) + " values)");
      } else if (v[0] < 0.0) {
        issues.add(lineRef(line_no), "Tmax must be >= 0");
      } else if (v[1] != 1.0) {
        issues.add(lineRef(line_no),
                   "P (the number of paths) must be 1: the team orienteering problem is not supported");
      }
      if (!v.empty()) inst.budget = v[0];
      continue;
    }
    if (v.size() != 3) {
      issues.add(lineRef(line_no),
                 "a point is \"x y score\" (found " + std::to_string(v.size()) + " values)");
      continue;
    }
    if (!kWaypointXYRange_m.contains(v[0]) || !kWaypointXYRange_m.contains(v[1]))
      issues.add(lineRef(line_no), "coordinates must be within +-1e6 (the scenario's range)");
    if (v[2] < 0.0) issues.add(lineRef(line_no), "the score must be >= 0");
    inst.x.push_back(v[0]);
    inst.y.push_back(v[1]);
    inst.score.push_back(v[2]);
  }
  if (!header)
    issues.add("", "empty file: expected \"Tmax P\" and then one \"x y score\" line per point");
  else if (inst.size() < 2)
    issues.add("", "needs at least two points (the start and the end)");
  result.issues = issues.take();
  if (result.issues.empty()) result.instance = std::move(inst);
  return result;
}

bool isOpInstanceFile(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".txt" || ext == ".oplib";
}

OpReadResult readOpInstanceFile(const std::filesystem::path& path) {
  OpReadResult result;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    result.issues.push_back({"", "cannot read the file: " + ec.message()});
    return result;
  }
  if (size > kMaxFileBytes) {
    result.issues.push_back({"", "the file is larger than 64 MiB"});
    return result;
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) {
    result.issues.push_back({"", "cannot read the file"});
    return result;
  }
  const std::string stem = path.stem().string();
  return path.extension() == ".oplib" ? readOplibText(text, stem) : readTsiligiridesText(text, stem);
}

Scenario opInstanceScenario(const OpInstance& inst) {
  Scenario s;
  s.name = inst.name;
  s.vehicle_ref = "kinematic";
  const VehicleParams defaults;
  const std::size_t n = inst.size();
  for (std::size_t i = 0; i < n; ++i) {
    Waypoint w;
    w.id = static_cast<int>(i + 1);
    w.airspeed_mps = defaults.default_airspeed_mps;
    w.bank_deg = defaults.default_bank_deg;
    if (i < inst.x.size()) {
      w.x_m = inst.x[i];
      w.y_m = inst.y[i];
    } else {  // an explicit matrix without coordinates: a circle, for the map only
      const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
      w.x_m = 1000.0 * std::cos(a);
      w.y_m = 1000.0 * std::sin(a);
    }
    w.reward = inst.score[i];
    s.waypoints.push_back(std::move(w));
  }
  KinematicSettings k;
  k.distance = inst.distance;
  k.matrix = inst.matrix;
  k.budget = inst.budget;
  k.end_id = inst.end;
  s.kinematic = k;
  s.initial_route = {1, inst.end};
  return s;
}

}  // namespace pdm
