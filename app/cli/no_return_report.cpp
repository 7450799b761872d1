// SPDX-License-Identifier: GPL-3.0-or-later
#include "no_return_report.h"

#include "io/number_text.h"
#include "io/prediction_json.h"

namespace pdm::cli {

nlohmann::json pointOfNoReturnJson(const PointOfNoReturn& p) {
  return pdm::pointOfNoReturnJson<nlohmann::json>(p);  // the writer the public API uses too
}

std::string pointOfNoReturnText(const PointOfNoReturn& p, const std::string& rally) {
  switch (p.kind) {
    case PointOfNoReturn::Kind::Never:
      return rally.empty() ? "none (a direct return home never gets there)"
                           : "none (a direct flight to " + rally + " never lands there)";
    case PointOfNoReturn::Kind::Always:
      return rally.empty() ? "none needed (a direct return gets home from every point)"
                           : "none needed (a direct flight lands at " + rally + " from every point)";
    case PointOfNoReturn::Kind::At:
      return "t = " + fixedNumber(p.t_s, 0) + " s at x " + fixedNumber(p.x_m, 0) + " m, y " +
             fixedNumber(p.y_m, 0) + " m";
  }
  return {};
}

}  // namespace pdm::cli
