// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The parameters a planner declares (name, type, range, default, help) and the values given for a run.
// Declarations are data, so the GUI builds its forms and the CLI its --param parsing from them. Values are
// validated against the declarations: an unknown name or an out-of-range value is a configuration error.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdm/error.h"

namespace pdm {

struct ParamSpec {
  enum class Type { Int, Double, Bool, Choice };
  std::string name;
  Type type = Type::Int;
  double min = 0.0;                   // Int and Double: inclusive range
  double max = 0.0;
  std::string default_value;          // as text, e.g. "10", "0.5", "true", "systematic"
  std::vector<std::string> choices;   // Choice
  std::string help;
};

// Builders for the declarations, so that every planner's table reads alike and sets only what its type uses.
[[nodiscard]] ParamSpec intParam(std::string name, double min, double max, std::string default_value,
                                 std::string help);
[[nodiscard]] ParamSpec doubleParam(std::string name, double min, double max, std::string default_value,
                                    std::string help);
[[nodiscard]] ParamSpec boolParam(std::string name, bool default_value, std::string help);
// The first choice is the default.
[[nodiscard]] ParamSpec choiceParam(std::string name, std::vector<std::string> choices, std::string help);

class PlannerParams {
 public:
  PlannerParams() = default;
  explicit PlannerParams(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {}

  // Sets NAME=VALUE. Throws pdm::ConfigurationError (a std::invalid_argument) whose message names the
  // parameter and the rule and whose where() is NAME; the value is then left as it was.
  void set(const std::string& name, const std::string& value);

  [[nodiscard]] long getInt(const std::string& name) const;
  [[nodiscard]] double getDouble(const std::string& name) const;
  [[nodiscard]] bool getBool(const std::string& name) const;
  [[nodiscard]] std::string getChoice(const std::string& name) const;
  [[nodiscard]] const std::vector<ParamSpec>& specs() const { return specs_; }
  [[nodiscard]] bool isSet(const std::string& name) const { return values_.count(name) > 0; }

 private:
  [[nodiscard]] const ParamSpec& spec(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> problem(const std::string& name, const std::string& value) const;
  [[nodiscard]] std::string text(const std::string& name) const;

  std::vector<ParamSpec> specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace pdm
