// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/planner_params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pdm {
namespace {

std::optional<double> parseNumber(const std::string& v) {
  double d = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size() || !std::isfinite(d)) return std::nullopt;
  return d;
}

std::string formatRange(const ParamSpec& s) {
  std::ostringstream out;
  out << "[" << s.min << ", " << s.max << "]";
  return out.str();
}

ParamSpec makeSpec(std::string name, ParamSpec::Type type, double min, double max, std::string default_value,
                   std::string help) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.min = min;
  s.max = max;
  s.default_value = std::move(default_value);
  s.help = std::move(help);
  return s;
}

}  // namespace

ParamSpec intParam(std::string name, double min, double max, std::string default_value, std::string help) {
  return makeSpec(std::move(name), ParamSpec::Type::Int, min, max, std::move(default_value), std::move(help));
}

ParamSpec doubleParam(std::string name, double min, double max, std::string default_value, std::string help) {
  return makeSpec(std::move(name), ParamSpec::Type::Double, min, max, std::move(default_value),
                  std::move(help));
}

ParamSpec boolParam(std::string name, bool default_value, std::string help) {
  return makeSpec(std::move(name), ParamSpec::Type::Bool, 0.0, 0.0, default_value ? "true" : "false",
                  std::move(help));
}

ParamSpec choiceParam(std::string name, std::vector<std::string> choices, std::string help) {
  ParamSpec s =
      makeSpec(std::move(name), ParamSpec::Type::Choice, 0.0, 0.0, choices.front(), std::move(help));
  s.choices = std::move(choices);
  return s;
}

const ParamSpec& PlannerParams::spec(const std::string& name) const {
  for (const ParamSpec& s : specs_)
    if (s.name == name) return s;
  throw ConfigurationError("no planner parameter '" + name + "'", name);
}

// The rule NAME=VALUE breaks, or nullopt.
std::optional<std::string> PlannerParams::problem(const std::string& name, const std::string& value) const {
  const auto it = std::find_if(specs_.begin(), specs_.end(), [&](const ParamSpec& s) { return s.name == name; });
  if (it == specs_.end()) {
    std::string known;
    for (const ParamSpec& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
    return "unknown parameter '" + name + "' (this planner takes: " + (known.empty() ? "none" : known) + ")";
  }
  const ParamSpec& s = *it;
  switch (s.type) {
    case ParamSpec::Type::Int: {
      const auto d = parseNumber(value);
      if (!d || std::floor(*d) != *d) return "parameter '" + name + "' must be an integer, got '" + value + "'";
      if (*d < s.min || *d > s.max) return "parameter '" + name + "' must be in " + formatRange(s) + ", got " + value;
      break;
    }
    case ParamSpec::Type::Double: {
      const auto d = parseNumber(value);
      if (!d) return "parameter '" + name + "' must be a number, got '" + value + "'";
      if (*d < s.min || *d > s.max) return "parameter '" + name + "' must be in " + formatRange(s) + ", got " + value;
      break;
    }
    case ParamSpec::Type::Bool:
      if (value != "true" && value != "false") return "parameter '" + name + "' must be true or false, got '" + value + "'";
      break;
    case ParamSpec::Type::Choice:
      if (std::find(s.choices.begin(), s.choices.end(), value) == s.choices.end()) {
        std::string c;
        for (const auto& x : s.choices) c += (c.empty() ? "" : ", ") + x;
        return "parameter '" + name + "' must be one of " + c + ", got '" + value + "'";
      }
      break;
  }
  return std::nullopt;
}

void PlannerParams::set(const std::string& name, const std::string& value) {
  if (auto why = problem(name, value)) throw ConfigurationError(*why, name);
  values_[name] = value;
}

std::string PlannerParams::text(const std::string& name) const {
  const auto it = values_.find(name);
  return it != values_.end() ? it->second : spec(name).default_value;
}

long PlannerParams::getInt(const std::string& name) const { return std::lround(*parseNumber(text(name))); }
double PlannerParams::getDouble(const std::string& name) const { return *parseNumber(text(name)); }
bool PlannerParams::getBool(const std::string& name) const { return text(name) == "true"; }
std::string PlannerParams::getChoice(const std::string& name) const { return text(name); }

}  // namespace pdm
