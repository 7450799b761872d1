// SPDX-License-Identifier: GPL-3.0-or-later
// validate()'s value checks and its inline vehicle (io/scenario_validator_parts.h), as the vehicle loader
// (io/vehicle_io.cpp) checks a vehicle object: the parameter tables' ranges, the profile-drag axes.
#include <cmath>

#include "io/json_object_reader.h"
#include "io/scenario_validator_parts.h"
#include "io/vehicle_param_table.h"

namespace pdm::validation {
namespace {

// A list stops at its first bad row, as the loader's does.
bool checkNumbers(const std::vector<double>& xs, const std::string& path, ValueRange range,
                  IssueList& issues) {
  bool ok = true;
  for (std::size_t i = 0; i < xs.size(); ++i)
    ok = checkNumber(xs[i], jsonPointerChild(path, i), range, issues) && ok;
  return ok;
}

void validateProfileDrag(const ProfileDragTable& table, IssueList& issues) {
  const std::string path = "/vehicle/profile_drag";
  checkNumbers(table.alphaDeg(), path + "/alpha_deg", ValueRange::closed(0.0, 90.0), issues);
  checkNumbers(table.reynolds(), path + "/reynolds", ValueRange::positive(), issues);
  const auto& rows = table.values();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!checkNumbers(rows[i], jsonPointerChild(path + "/cd", i), ValueRange::nonNegative(), issues)) break;
}

}  // namespace

bool checkNumber(double v, const std::string& path, ValueRange range, IssueList& issues) {
  if (!std::isfinite(v)) {
    issues.add(path, "must be a number (found null)");
    return false;
  }
  if (!range.contains(v)) {
    issues.add(path, range.describe());
    return false;
  }
  return true;
}

bool checkInteger(long long v, const std::string& path, ValueRange range, IssueList& issues) {
  if (!range.contains(static_cast<double>(v))) {
    issues.add(path, range.describe());
    return false;
  }
  return true;
}

bool validateVehicle(const VehicleParams& v, IssueList& issues) {
  const std::size_t before = issues.size();
  if (v.name.empty()) issues.add("/vehicle/name", "must not be empty");
  for (const auto& spec : vehicleParamSpecs()) {
    const std::string path = "/vehicle/parameters/" + std::string(spec.name) + "/value";
    // An optional parameter that is not set is not written (io/vehicle_io.cpp).
    if (spec.optional && spec.real && !(v.*spec.real > 0.0)) continue;
    if (spec.real)
      checkNumber(v.*spec.real, path, spec.range, issues);
    else
      checkInteger(v.*spec.integer, path, spec.range, issues);
  }
  if (!v.fittedCell())
    for (const auto& spec : cellParamSpecs())
      checkNumber(v.cell.*spec.member, "/vehicle/battery_cell/" + std::string(spec.name) + "/value",
                  spec.range, issues);
  validateProfileDrag(v.profile_drag, issues);
  return issues.size() == before;
}

}  // namespace pdm::validation
