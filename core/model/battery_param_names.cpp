// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/battery_param_names.h"

#include <array>
#include <cmath>
#include <sstream>

#include "model/battery_model.h"

namespace pdm {
namespace {

using P = BatteryParams;
using R = ParamRange;

// Signs follow the physics: capacities, resistances, capacitances, temperatures and thermal inertia are
// positive; the heating weights and the exponential R_cp term may vanish; the C_b polynomial coefficients
// take any sign (Cbp0 of the default cell is negative) and are checked as a whole in checkBatteryParams().
constexpr std::array kNames{
    BatteryParamName{"qMax", &P::qMax, R::Positive, "C"},
    BatteryParamName{"CMax", &P::CMax, R::Positive, "C"},
    BatteryParamName{"VEOD", &P::VEOD, R::Positive, "V"},
    BatteryParamName{"VDropoff", &P::VDropoff, R::Positive, "V"},
    BatteryParamName{"Rp", &P::Rp, R::Positive, "ohm"},
    BatteryParamName{"Cbp0", &P::Cbp0, R::Any, "F"},
    BatteryParamName{"Cbp1", &P::Cbp1, R::Any, "F"},
    BatteryParamName{"Cbp2", &P::Cbp2, R::Any, "F"},
    BatteryParamName{"Cbp3", &P::Cbp3, R::Any, "F"},
    BatteryParamName{"Rs", &P::Rs, R::Positive, "ohm"},
    BatteryParamName{"Cs", &P::Cs, R::Positive, "F"},
    BatteryParamName{"Rcp0", &P::Rcp0, R::Positive, "ohm"},
    BatteryParamName{"Rcp1", &P::Rcp1, R::NonNegative, "ohm"},
    BatteryParamName{"Rcp2", &P::Rcp2, R::Any, "-"},
    BatteryParamName{"Ccp", &P::Ccp, R::Positive, "F"},
    BatteryParamName{"Ta", &P::Ta, R::Positive, "K"},
    BatteryParamName{"Jt", &P::Jt, R::Positive, "J/K"},
    BatteryParamName{"ha", &P::ha, R::NonNegative, "W/K"},
    BatteryParamName{"hcp", &P::hcp, R::NonNegative, "-"},
    BatteryParamName{"hcs", &P::hcs, R::NonNegative, "-"},
};

}  // namespace

std::span<const BatteryParamName> batteryParamNames() {
  return kNames;
}

const BatteryParamName* findBatteryParam(std::string_view name) {
  for (const auto& entry : kNames)
    if (entry.name == name) return &entry;
  return nullptr;
}

std::string batteryParamNameList() {
  std::string out;
  for (const auto& entry : kNames) {
    if (!out.empty()) out += ", ";
    out += entry.name;
  }
  return out;
}

std::string checkBatteryParam(const BatteryParamName& entry, double value) {
  const std::string name(entry.name);
  if (!std::isfinite(value)) return name + " must be a finite number";
  if (entry.range == ParamRange::Positive && !(value > 0.0)) return name + " must be > 0";
  if (entry.range == ParamRange::NonNegative && !(value >= 0.0)) return name + " must be >= 0";
  return {};
}

std::string checkBatteryParams(const BatteryParams& params) {
  for (const auto& entry : kNames) {
    if (auto error = checkBatteryParam(entry, params.*entry.member); !error.empty()) return error;
  }
  // A cubic has at most two interior extrema, so 101 samples catch any dip below zero wider than 1% of SoC;
  // the voltage V_b = q_b / C_b needs C_b > 0 wherever the discharge goes.
  const BatteryModel model(params);
  for (int i = 0; i <= 100; ++i) {
    const double soc = i / 100.0;
    if (!(model.bulkCapacitance(soc) > 0.0)) {
      std::ostringstream s;
      s << "Cbp0..Cbp3 give a bulk capacitance <= 0 at SoC " << soc;
      return s.str();
    }
  }
  return {};
}

}  // namespace pdm
